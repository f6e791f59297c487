"""The constraints of Sect. 1.4, shared by the designs that enforce them and the metrics
that report their ratios."""

from __future__ import annotations

from suspctl.section import Positive, Section


class Limits(Section):
    stroke_max: Positive = 0.1
    """Maximum suspension stroke x1max (m)."""
    tire_deflection_max: Positive | None = None
    """x2max (m); default the static tire deflection (ms+mu)g/kt, so |ratio| < 1 means the
    dynamic tire load stays below the static load (Sect. 2.1)."""
    force_max: Positive | None = None
    """Actuator limit umax (N); None: unconstrained."""
