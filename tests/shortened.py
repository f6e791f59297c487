"""A shipped experiment shortened for tests and benchmarks of the pipeline's mechanics:
its vehicle, variants, road inputs, actuator chains, windows and spectra as the file
states them, each input cut to a fraction of a second (its windows to within it), and
each controller that an LMI search designs replaced by a given gain on the same actuator
chain (the designs have their own tests). What is left out is what refers to the full
runs: published numbers, claims, metric plots and derived ratios; a sweep keeps two
values of each parameter (and only the keys a given gain still has), a Monte Carlo run
four samples."""

from __future__ import annotations

from pathlib import Path

import yaml

from small import SMALL

DESIGNED_BY_SEARCH = {"entire_hinf", "load_dependent_h2", "constant_gain_h2",
                      "finite_frequency_hinf", "entire_frequency_slack_hinf",
                      "finite_frequency_output_feedback", "entire_frequency_output_feedback",
                      "input_delay_hinf", "sampled_data_hinf", "from_experiment"}
DURATION = 0.3


def _sets_a_design_of(key: str, given: set[str]) -> bool:
    parts = key.split(".")
    return (len(parts) > 2 and parts[0] == "controllers" and parts[1] in given
            and parts[2] != "actuator")


def _keys_of_the_given(sweep: dict, given: set[str]) -> None:
    """Drop the swept keys that set a design setting of a controller now given (a given
    gain has no load range), the parameters left without keys, the sweep left without
    parameters."""
    kept = []
    for parameter in sweep["parameters"]:
        keys = [parameter["key"]] if isinstance(parameter["key"], str) else parameter["key"]
        keys = [k for k in keys if not _sets_a_design_of(k, given)]
        if keys:
            kept.append({**parameter, "key": keys})
    sweep["parameters"] = kept


def shortened(path: Path) -> dict:
    data = yaml.safe_load(path.read_text())
    given = set()
    for name, c in data["controllers"].items():
        if c["type"] in DESIGNED_BY_SEARCH:
            given.add(name)
            data["controllers"][name] = {
                "type": "given_gain", "label": c.get("label", name),
                "gain": SMALL["controllers"]["active"]["gain"],
                **({"actuator": c["actuator"]} if "actuator" in c else {})}
    if "sweep" in data:
        _keys_of_the_given(data["sweep"], given)
        if not data["sweep"]["parameters"]:
            del data["sweep"]
    for road in data["inputs"].values():
        road["duration"] = min(road["duration"], DURATION)
    evaluation = data.setdefault("evaluation", {})
    evaluation["psd_segment"] = DURATION / 2
    evaluation["n_frequencies"] = 50
    evaluation.pop("derived", None)
    for window in evaluation.get("windows", {}):
        evaluation["windows"][window] = [DURATION / 2, DURATION]
    data.get("simulation", {}).pop("step_check", None)
    for key in ("published", "claims"):
        data.pop(key, None)
    for parameter in data.get("sweep", {}).get("parameters", []):  # two points a parameter
        if "range" in parameter:
            parameter["range"]["num"] = 2
        else:
            parameter["values"] = parameter["values"][:2]
    if "monte_carlo" in data:
        data["monte_carlo"].update(samples=4, batch=2)
    data.get("report", {}).pop("plots", None)
    return data
