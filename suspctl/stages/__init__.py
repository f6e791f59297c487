"""The four stages as pure functions: each receives the parts of the experiment it reads
and the artifacts upstream of it, and returns its own artifact. None of them calls
another; :mod:`suspctl.pipeline` runs them over the cache.

    synthesize(vehicle, limits, controller, upstream designs[, initial state]) → Design
    simulate(vehicle, limits, actuator chain, design, road input, simulation) → Run
    evaluate(evaluation inputs, designs, runs) → Evaluation
    report(experiment, evaluation, runs) → ReportFiles
"""
