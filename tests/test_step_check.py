"""The half-step check (simulation.step_check) names the signal that moved most."""

from __future__ import annotations

from suspctl.stages.simulate import most_changed


def test_of_proportional_signals_the_first_in_the_run_is_named_whatever_the_rounding():
    load, deflection = 2.0223636662166e-05, 2.0223636662166e-05 * (1 + 4e-16)
    changes = {"body_acc": 1e-6, "tire_load_rl": load, "tire_deflection_rl": deflection,
               "stroke_rl": 1.5e-5}
    assert most_changed(changes) == ("tire_load_rl", deflection)
    changes["stroke_rl"] = 3e-5
    assert most_changed(changes) == ("stroke_rl", 3e-5)
