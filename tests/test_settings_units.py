"""The model and input tables give every setting its unit: a nested section's field
without a unit of its own takes the one its section states (friction_pitch in N·m), and
a raised-cosine bump's start and end times are in seconds."""

from __future__ import annotations

from pathlib import Path

from suspctl.config.loader import load_experiment
from suspctl.reporting.settings import section_rows

EXPERIMENTS = Path(__file__).resolve().parents[1] / "experiments"


def _units(rows):
    return {k: u for k, _, u in rows}


def test_friction_amplitudes_take_their_force_or_moment_unit():
    e = load_experiment(EXPERIMENTS / "ch5_1_saturated_arc.yaml")
    units = _units(section_rows(e.vehicle, skip=("model", "preset", "params")))
    assert units["friction_heave.amplitude"] == "N"
    assert units["friction_pitch.amplitude"] == "N·m"
    assert units["friction_heave.frequency"] == "Hz"
    road = _units(section_rows(e.inputs["bump"], skip=("type",)))
    assert road["start"] == road["end"] == "s" and road["omega"] == "rad/s"


def test_result_units_by_whole_words():
    from suspctl.reporting.settings import result_rows, result_unit

    assert result_unit("capacitor_work") == "J"
    assert result_unit("final_voltage") == "V"
    assert result_unit("circuit_time.capacitor") == "s"
    assert result_unit("iso_c.energy_over_duration") == "J"
    assert result_unit("iso_c.average_power") == "W"
    assert result_unit("iso_c.band_share_force_power") == "–"
    assert result_unit("force_power") == "N²"
    assert result_unit("threshold_damping") == "N·s/m"
    assert result_unit("white_noise.frequency_integral") == ""  # not Hz
    assert result_unit("over_motor_damping.white_noise") == ""  # not N·s/m
    assert result_unit("self_powered") == ""  # "powered" is not "power"
    rows = {q: u for q, _, u in result_rows({"self_powered": True, "sign_map": {
        "self_powered": [True, False]}, "peak_hz": 3.0})}
    assert rows == {"self powered": "", "sign map, self powered": "", "peak hz": "Hz"}
