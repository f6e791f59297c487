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


def test_the_report_gives_each_runs_check_in_one_table_with_the_signals_label_and_per_cent():
    from types import SimpleNamespace

    from suspctl.artifacts.evaluation import SignalInfo
    from suspctl.reporting.content import _details, _step_check_table

    signals = {"tire_load_rl": SignalInfo("Ftrl", "N", "tire_load", 3000.0)}
    runs = {"passive": {"bump": {"step_check": {"signal": "tire_load_rl", "change": 1.948e-05}},
                        "sine": {}}}
    evaluation = SimpleNamespace(signals=signals, runs=runs, controllers={})
    experiment = SimpleNamespace(controllers={})
    [table] = _step_check_table(evaluation, {"passive": "Passive"})
    assert table.rows == [["Passive", "bump", "tire load, Ftrl", "0.001948"]]
    assert "(%)" in table.header[-1]
    assert _details(experiment, evaluation, {"passive": "Passive"}) == []  # no actuator
