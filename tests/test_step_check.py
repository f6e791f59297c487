"""The half-step check (simulation.step_check) names the signal that moved most, and the
report says it in words: the signal's label, the change in per cent."""

from __future__ import annotations

from suspctl.stages.simulate import most_changed


def test_of_proportional_signals_the_first_in_the_run_is_named_whatever_the_rounding():
    load, deflection = 2.0223636662166e-05, 2.0223636662166e-05 * (1 + 4e-16)
    changes = {"body_acc": 1e-6, "tire_load_rl": load, "tire_deflection_rl": deflection,
               "stroke_rl": 1.5e-5}
    assert most_changed(changes) == ("tire_load_rl", deflection)
    changes["stroke_rl"] = 3e-5
    assert most_changed(changes) == ("stroke_rl", 3e-5)


def test_the_report_gives_the_check_in_words_with_the_signals_label_and_per_cent():
    from suspctl.artifacts.evaluation import SignalInfo
    from suspctl.reporting.content import _step_check_row

    signals = {"tire_load_rl": SignalInfo("Ftrl", "N", "tire_load", 3000.0)}
    quantity, value, unit = _step_check_row({"signal": "tire_load_rl", "change": 1.948e-05},
                                            signals)
    assert "dt is halved" in quantity and "(Ftrl)" in quantity and "tire_load" not in quantity
    assert (value, unit) == ("0.001948", "%")
