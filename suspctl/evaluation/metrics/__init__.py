"""Time-domain measures of one simulated run (Sect. 1.4's objectives), one kind a module:
a :class:`~suspctl.evaluation.metrics.base.RunMetric` subclass with a ``kind`` says to
which signals it applies and what it computes (:data:`suspctl.registry.METRICS`)."""
