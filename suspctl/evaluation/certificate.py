"""A posteriori certificate of a linear closed loop, computed independently of any LMI:
closed-loop poles and stability margin, the entire-frequency H∞ and the H2 norms of
w → z1 two ways each, and whether the achieved norm respects the design's guaranteed γ —
the H∞ norm, for a finite-frequency design (Sect. 3.1) the H∞ norm over its band, for an
H2 design (Sect. 2.2) the H2 norm with the design's scaling of w."""

from __future__ import annotations

import numpy as np

from suspctl.artifacts.certificate import Certificate
from suspctl.artifacts.design import Bound
from suspctl.controllers.closed_loop import ClosedLoop
from suspctl.evaluation.frequency import band_norm, h2_norm, hinf_norm


def certify(cl: ClosedLoop, gamma: float | None, bound: Bound | None) -> Certificate:
    """``bound`` None: γ bounds the H∞ norm of the loop as designed. A bound on another
    loop (a delay design's γ bounds the delayed loop) is checked by that loop's own
    certificate, not against this one."""
    bound = bound or Bound()
    poles = cl.poles()
    stable = bool(np.max(poles.real) < 0)
    parts = {
        "poles_real": poles.real, "poles_imag": poles.imag,
        "max_real_part": float(np.max(poles.real)),
        "min_damping_ratio": float(np.min(-poles.real / np.maximum(np.abs(poles), 1e-300))),
        "stable": stable,
    }
    if stable:
        parts["hinf"] = hinf_norm(cl, cl.performance, (1e-3, 1e3), 4000)
        parts["h2"] = h2_norm(cl, cl.performance)
        if bound.norm == "band":
            parts["design_band_hinf"] = {"band_hz": list(bound.band_hz),
                                         **band_norm(cl, cl.performance, tuple(bound.band_hz),
                                                     2000)}
        if gamma is not None and bound.loop != "as designed":
            parts["gamma_checked_in"] = f"the {bound.loop} loop's certificate"
        elif gamma is not None:
            achieved = {"hinf": lambda: parts["hinf"]["slicot"],
                        "h2": lambda: parts["h2"]["gramian"],
                        "band": lambda: parts["design_band_hinf"]["sweep"]}[bound.norm]()
            achieved *= bound.w_scale or 1.0
            parts["gamma_norm"] = bound.norm
            parts["achieved_for_gamma"] = achieved
            parts["achieved_within_gamma"] = bool(achieved <= gamma * (1 + 1e-6))
    return Certificate(**parts)
