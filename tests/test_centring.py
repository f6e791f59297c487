"""The centring of LmiProgram: where the first backoff finds no strictly feasible point,
the least γ on the segment from phase 1's optimum to a strictly feasible centre is
certified, within a thousandth of the optimum, at the margin MARGIN (recorded)."""

from __future__ import annotations

import math

import cvxpy as cp
import numpy as np

from conftest import design, law_of
from suspctl.controllers.closed_loop import close_loop
from suspctl.evaluation.frequency import band_norm
from suspctl.limits import Limits
from suspctl.synthesis.lmi.finite_frequency import FiniteFrequencyHinfSpec
from suspctl.synthesis.lmi.program import BACKOFFS, IN_TURN, MARGIN, LmiProgram
from suspctl.vehicles.quarter_car import QuarterCarSpec

CAR = QuarterCarSpec(model="quarter_car", preset="sect_2_1", g=9.8)
LIMITS = Limits(stroke_max=0.1, force_max=2500)


def test_finite_frequency_design_is_certified_within_a_thousandth_of_its_optimum():
    """Sect. 3.1's Controller I (Table 3.1 data): at the backoff of 3e-2 alone its γ was
    1.5 % above the optimum."""
    d = design(FiniteFrequencyHinfSpec(type="finite_frequency_hinf", rho=0.9, eta=1e4,
                                       band_hz=[4.0, 8.0]), CAR, LIMITS)
    assert d.status == "optimal" and d.lmi.holds
    assert d.lmi.optimum_gamma <= d.gamma <= d.lmi.optimum_gamma * (1 + 1e-3)
    assert "above the optimum at a common margin of" in d.lmi.message
    assert -max(d.lmi.margins_scaled.values()) >= MARGIN * (1 - 1e-6)
    loop = close_loop(CAR.build().linear_plant(LIMITS), law_of(d))
    assert np.max(loop.poles().real) < 0
    assert band_norm(loop, "body_acc", (4.0, 8.0), 500)["sweep"] <= d.gamma


class _Solved:
    """What LmiProgram._least_backoff reads of a centring: the problem's status, t.value."""

    def __init__(self, status=None, value=None):
        self.status, self.value = status, value


def test_the_least_centring_backoff_is_the_one_a_scan_in_order_finds(monkeypatch):
    """For each backoff of the ladder as the least that centres (and for none), the
    search returns it, leaves the variables at its centre, tries the first IN_TURN in
    order and bisects the rest: no more than IN_TURN + ⌈log2(the rest + 1)⌉ solves."""
    for least in [*range(len(BACKOFFS)), None]:
        prog, x, calls = LmiProgram(), cp.Variable(), []
        prog.negative("x", x * np.eye(1))

        def centre(objective, best, backoff, solver):
            calls.append(backoff)
            x.value = backoff  # the centre each solve leaves: its backoff, to tell them apart
            centred = least is not None and backoff >= BACKOFFS[least]
            return _Solved("optimal"), _Solved(value=1.0 if centred else -1.0)

        monkeypatch.setattr(prog, "_centre", centre)
        status, backoff = prog._least_backoff(None, 1.0, BACKOFFS, "CLARABEL")
        assert backoff == (None if least is None else BACKOFFS[least])
        assert len(calls) <= IN_TURN + math.ceil(math.log2(len(BACKOFFS) - IN_TURN + 1))
        if least is not None:
            assert x.value == backoff
            if least < IN_TURN:
                assert calls == list(BACKOFFS[:least + 1])
