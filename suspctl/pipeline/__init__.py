"""Runs the stages of :mod:`suspctl.stages` over the content-hash cache: an experiment
becomes a graph of tasks (one design per controller, one run per controller × input ×
vehicle variant, one evaluation, one report), each keyed by a hash of exactly what its
stage function receives.

    experiments/*.yaml ─▶ synthesize ─▶ simulate ─▶ evaluate ─▶ report ─▶ reports/<name>/
                        (per controller) (per run)  (metrics)   (figures, HTML, PDF)
"""
