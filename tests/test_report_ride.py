"""What a report says of the ride on a random road, and of its strokes and tires: the
comfort class of ISO 2631-1 Annex C beside a_w and VDV (on a stationary road only), the
Wk-weighted spectrum, the stroke and tire transmissibilities of the linear loops, and a
figure of differences where two controllers' responses coincide."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

import suspctl
from suspctl.evaluation.iso2631_comfort import comfort_class


def test_ride_figures_and_comfort_class(write_experiment, small_data):
    active = small_data["controllers"]["active"]
    near = [active["gain"][0] * 1.002] + active["gain"][1:]  # coincides to the eye only
    small_data["controllers"]["same"] = dict(active, gain=near, label="K (2.44) nearly")
    small_data["controllers"]["twin"] = dict(active, label="K (2.44) again")  # identical
    folder = Path(suspctl.run(write_experiment(small_data), out="out"))
    m = json.loads((folder / "metrics.json").read_text())
    figures = {p.name for p in (folder / "figures").iterdir()}
    assert {"frequency_response_stroke.png", "frequency_response_tire_deflection.png",
            "psd_weighted_road.png", "response_road_differences.png",
            "response_bump_differences.png"} <= figures
    assert "psd_weighted_bump.png" not in figures  # a bump is no stationary road

    html = (folder / "index.html").read_text()
    a_w = m["runs"]["active"]["road"]["body_acc"]["iso2631_weighted_rms"]
    assert html.count("comfort (ISO 2631-1 Annex C)") == 1  # the road's table, not the bump's
    assert f"<td>{comfort_class(a_w)}</td>" in html
    assert "their differences in the next figure" in html
    # an identical response is said so, not drawn as a figure of zeros
    assert "K (2.44) again: exactly the response of K (2.44)" in html


def test_transmissibility_is_the_stroke_ratio_response(small_data, write_experiment):
    from suspctl.controllers.closed_loop import close_loop
    from suspctl.controllers.linear import LinearController
    from suspctl.evaluation.frequency import response

    evaluation = suspctl.evaluate(write_experiment(small_data))
    curves = evaluation.curves
    experiment = suspctl.load_experiment(write_experiment(small_data))
    plant = experiment.vehicle.build().linear_plant(experiment.limits)
    gain = np.array([small_data["controllers"]["active"]["gain"]])
    loop = close_loop(plant, LinearController.static(gain))
    expected = np.abs(response(loop, "stroke", curves.f_hz)[:, 0, 0]) / 0.1
    np.testing.assert_allclose(curves.transmissibility["stroke"]["active"], expected,
                               rtol=1e-12)
    static = next(o.signal.limit for o in plant.outputs if o.signal.name == "tire_deflection")
    tire = np.abs(response(loop, "tire_deflection", curves.f_hz)[:, 0, 0]) / static
    np.testing.assert_allclose(curves.transmissibility["tire_deflection"]["active"], tire,
                               rtol=1e-12)
