"""Compiled kernels: the run-time equations of a model, a law or an actuator as plain
functions over float arrays, which the RK4 engine runs compiled (numba) when every part of
a loop has them, and which the parts' own Python methods call, so each equation is
written once.

A kernel takes its parameters as one float array ``p`` first (constants, and for an
actuator with memory its memory too, which ``begin`` updates), then the arguments of the
protocol method it stands for (:data:`ROLES`). Helpers that kernels call are marked
:func:`jitable`. numba is imported at the first compilation only, so ``import suspctl``
and loading an experiment do not pay for it; the machine code is cached on disk
(``NUMBA_CACHE_DIR``, else ``~/.cache/suspctl/numba-<digest of the kernels' sources>``, so a
changed source never runs stale code) and loads in milliseconds in the next process.
Compiled code follows numpy's error model: a division by zero gives inf or nan (which the
engines report as a diverged run), not an exception from inside the loop.
"""

from __future__ import annotations

import hashlib
import os
import warnings
from contextlib import contextmanager
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any, Callable

import numpy as np

_V = "float64[::1]"
ROLES: dict[str, str] = {
    # vehicle model: ẋ = rhs(t, x, u, zr, żr)
    "rhs": f"{_V}({_V}, float64, {_V}, {_V}, {_V}, {_V})",
    # law: u* = output(t, ξ, x, measured force), ξ̇ = derivative(t, ξ, x, u*, u)
    "output": f"{_V}({_V}, float64, {_V}, {_V}, {_V})",
    "derivative": f"{_V}({_V}, float64, {_V}, {_V}, {_V}, {_V})",
    # actuator: begin(k, xa, u*, x) latches; applied(t, xa, u*, x); rate(t, xa, u*, x) = ẋa;
    # measured(t, xa, x)
    "begin": f"none({_V}, int64, {_V}, {_V}, {_V})",
    "applied": f"{_V}({_V}, float64, {_V}, {_V}, {_V})",
    "rate": f"{_V}({_V}, float64, {_V}, {_V}, {_V})",
    "measured": f"{_V}({_V}, float64, {_V}, {_V})",
}
"""The signature of each kernel role (numba's notation)."""


@dataclass(frozen=True, eq=False)
class Kernel:
    """A part's kernels by role (plain Python functions) and its parameter array."""

    functions: dict[str, Callable]
    params: np.ndarray

    def compiled(self) -> dict[str, Any]:
        """The compiled kernels by role."""
        return {role: compile_kernel(fn, role) for role, fn in self.functions.items()}


_JITABLE: list[Callable] = []


def jitable(fn: Callable) -> Callable:
    """Mark a helper that kernels call: plain Python when called from Python, compiled
    into the kernel that calls it."""
    _JITABLE.append(fn)
    if numba.cache_info().currsize:  # numba is loaded: register now
        _register(fn)
    return fn


def _register(fn: Callable) -> None:
    from numba.extending import register_jitable

    register_jitable(fn)


def dot(a, b):
    """a @ b, matrix by matrix or by vector: numpy's in Python; in a kernel plain loops,
    which for products of a few rows and columns cost less than a BLAS call."""
    return np.dot(a, b)


def _dot_loops(a, b):
    """The compiled :func:`dot` (numba's ``overload``)."""
    if b.ndim == 1:
        def matrix_vector(a, b):
            out = np.zeros(a.shape[0])
            for i in range(a.shape[0]):
                s = 0.0
                for j in range(a.shape[1]):
                    s += a[i, j] * b[j]
                out[i] = s
            return out
        return matrix_vector

    def matrix_matrix(a, b):
        out = np.zeros((a.shape[0], b.shape[1]))
        for i in range(a.shape[0]):
            for c in range(b.shape[1]):
                s = 0.0
                for j in range(a.shape[1]):
                    s += a[i, j] * b[j, c]
                out[i, c] = s
        return out
    return matrix_matrix


@contextmanager
def quiet():
    """Silence numba's warning that first-class function types are experimental: the engine
    passes kernels as arguments by design (pytest resets warning filters per test, so a
    filter set once at import would not hold)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", numba().NumbaExperimentalFeatureWarning)
        yield


@cache
def numba():
    """numba, configured: the disk cache, :func:`dot` and the helpers registered."""
    import numba as nb
    from numba.extending import overload

    if not os.environ.get("NUMBA_CACHE_DIR"):
        nb.config.CACHE_DIR = str(Path.home() / ".cache" / "suspctl" / f"numba-{_digest()}")
    overload(dot)(_dot_loops)
    for fn in _JITABLE:
        _register(fn)
    return nb


def _digest() -> str:
    """Of the sources that define kernels and their helpers: numba checks only the cached
    function's own file, not those of the helpers it calls."""
    h = hashlib.sha256()
    for path in sorted(Path(__file__).parent.rglob("*.py")):
        text = path.read_bytes()
        if path.name == "kernels.py" or b"suspctl.kernels import" in text:
            h.update(text)
    return h.hexdigest()[:16]


@cache
def signature(role: str):
    """The numba signature of a role."""
    args, returns = numba().core.sigutils.normalize_signature(ROLES[role])
    return returns(*args)


@cache
def function_type(role: str):
    """The first-class function type of a role, for the engine's arguments."""
    with quiet():
        return numba().types.FunctionType(signature(role))


@cache
def compile_kernel(fn: Callable, role: str):
    """``fn`` compiled for its role (cached on disk)."""
    return numba().njit(signature(role), cache=True, error_model="numpy")(fn)


@cache
def compiled(fn: Callable):
    """``fn`` compiled for the types it is called with (cached on disk): a kernel's helper
    called from Python."""
    return numba().njit(cache=True, error_model="numpy")(fn)


def vector(v) -> np.ndarray:
    """v as a contiguous float array, as compiled functions called from Python take it."""
    return np.ascontiguousarray(v, dtype=float)


def _outputs(output, p, t, xi, x, measured, out):
    """out[k] = output(p, t[k], xi[k], x[k], measured[k]) at every sample k."""
    for k in range(t.size):
        out[k] = output(p, t[k], xi[k], x[k], measured[k])


@cache
def _outputs_loop():
    types = numba().types
    vec, mat = types.float64[::1], types.float64[:, ::1]
    return compile_function(_outputs, types.none(function_type("output"), vec, vec, mat, mat,
                                                 mat, mat))


def outputs(kernel: Kernel, t, xi, x, measured, size: int) -> np.ndarray:
    """A law's ``size`` outputs (its kernel's role "output") at every sample of a run,
    one row an output, in one compiled loop: the same machine code as its Python method
    runs sample by sample, without a call from Python a sample (Sect. 7.2's ARC law: 0.115
    s for 20 000 samples one by one, 0.025 s here). ``xi``, ``x``, ``measured``: one column
    a sample."""
    rows = [np.ascontiguousarray(np.asarray(a, dtype=float).T) for a in (xi, x, measured)]
    out = np.empty((len(t), size))
    with quiet():
        _outputs_loop()(kernel.compiled()["output"], kernel.params, vector(t), *rows, out)
    return out.T


@cache
def compile_function(fn: Callable, signature_: Any):
    """``fn`` compiled for a signature built from numba types (the engine's loops)."""
    with quiet():
        return numba().njit(signature_, cache=True, error_model="numpy")(fn)
