"""suspctl: design, reproduce and compare active-suspension controllers.

The stages are plain functions; each takes an experiment file path (or a loaded
:class:`Experiment`) and uses the content-hash cache for everything upstream::

    from suspctl import load_experiment, synthesize, simulate, evaluate, report
    exp = load_experiment("experiments/ch1_passive.yaml", ["vehicle.params.ms=400"])
    evaluation = evaluate(exp)
    folder = report(exp, out="reports/heavier")

The names are resolved on first use (PEP 562), so ``import suspctl`` imports nothing heavy;
it sets the linear algebra's thread pools to one thread (:mod:`suspctl.threads`) and its
kernels to AVX2's on every x86-64 CPU that has it (:mod:`suspctl.simd`), unless the
environment says otherwise.
"""

from importlib import import_module

from suspctl.simd import avx2_kernels_by_default
from suspctl.threads import one_thread_by_default

one_thread_by_default()  # before anything loads numpy
avx2_kernels_by_default()

_API = {
    "Experiment": "suspctl.config.schema",
    "load_experiment": "suspctl.config.loader",
    "synthesize": "suspctl.pipeline.api",
    "simulate": "suspctl.pipeline.api",
    "evaluate": "suspctl.pipeline.api",
    "report": "suspctl.pipeline.api",
    "run": "suspctl.pipeline.api",
}

__all__ = sorted(_API)


def __getattr__(name: str):
    if name not in _API:
        raise AttributeError(f"module 'suspctl' has no attribute {name!r}")
    value = getattr(import_module(_API[name]), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(list(globals()) + __all__)
