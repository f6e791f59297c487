"""What the stages hand each other: a design per controller, a run per (controller, input),
the evaluation of an experiment and its report, each a typed record that serialises itself
for the cache (:meth:`Record.to_tree`) and, where it appears there, for metrics.json."""
