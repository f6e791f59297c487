"""The report's tables of a sweep and of Monte Carlo samples: the designs, one row per
point and controller (the swept values, status, γ, the achieved value of the norm γ
bounds, how many of its a-posteriori checks hold), and for each input on the nominal
vehicle the RMS of z1 and the peak ratios at each point; one row per controller and input of the samples' fractions
stable and within each limit and the spread of the RMS of z1. The full tables are the CSV
files beside metrics.json."""

from __future__ import annotations

from suspctl.artifacts.study import Study, achieved
from suspctl.reporting.content import fmt
from suspctl.reporting.document import Heading, Paragraph, Table
from suspctl.reporting.invariants import GUARANTEED, guarantee_flags, variants_of
from suspctl.reporting.order import as_listed
from suspctl.vehicles.signals import Signal


def _header(p: dict) -> str:
    return f"{p['label']} ({p['unit']})" if p["unit"] else p["label"]


def _achieved(controller: dict) -> str:
    """"7.24 (hinf)": the achieved value of the norm γ bounds, and which norm."""
    value = achieved(controller)
    if value is None:
        return "—"
    return f"{fmt(value)} ({controller['certificate']['gamma_norm']})"


def _checks(controller: dict, variants: set[str]) -> str:
    """"12 of 12" (or which fail) for a design with a guarantee, "—" for one without."""
    if controller["status"] not in GUARANTEED:
        return "—"
    flags = guarantee_flags(controller, variants)
    failed = [path for path, value in flags if value is not True]
    held = f"{len(flags) - len(failed)} of {len(flags)}"
    return held + (f" (fails: {', '.join(failed)})" if failed else "")


def study_blocks(study: Study, labels: dict[str, str], meta: dict[str, Signal],
                 perf: str) -> list:
    blocks = []
    limited = [n for n, s in meta.items() if s.limit is not None]
    perf_label = f"RMS {meta[perf].label} ({meta[perf].unit})"
    if study.sweep:
        sweep = study.sweep
        params = sweep["parameters"]
        variants = variants_of(c for pt in sweep["points"].values()
                               for c in pt["controllers"].values())
        values = lambda pt: [fmt(pt["values"][p["name"]]) for p in params]  # noqa: E731
        designs = [values(pt) + [labels.get(c, c), res["status"].replace("_", " "),
                                 fmt(res["gamma"]),
                                 _achieved(res), _checks(res, variants)]
                   for pt in sweep["points"].values()
                   for c, res in as_listed(pt["controllers"], labels)]
        blocks += [Heading("Sweep"),
                   Paragraph(f"{len(sweep['points'])} points ({sweep['grid']} of "
                             f"{', '.join(p['label'] for p in params)}); every point is the "
                             "experiment with those values, designed, certified and run "
                             "anew. 'Checks that hold' counts the a-posteriori checks of a "
                             "design with a guarantee (its LMIs re-evaluated, closed-loop "
                             "stability and the achieved norm within γ, through the "
                             "actuators that carry their own loop certificate), as for the "
                             "experiment's designs. Every certificate: metrics.json, under "
                             "sweep.points; all metrics of every point, the runs on the "
                             "vehicle variants included: sweep.csv."),
                   Table([_header(p) for p in params]
                         + ["controller", "status", "γ", "achieved (norm γ bounds)",
                            "checks that hold"],
                         designs, "The sweep's designs")]
        runs = dict.fromkeys(r for pt in sweep["points"].values()
                             for by_run in pt["runs"].values() for r in by_run)
        for r in (r for r in runs if "@" not in r):
            rows = []
            for pt in sweep["points"].values():
                for c, by_run in as_listed(pt["runs"], labels):
                    got = by_run.get(r, {})
                    rows.append(values(pt) + [labels.get(c, c),
                                              fmt(got.get(perf, {}).get("rms"))]
                                + [fmt(got.get(s, {}).get("peak_ratio")) for s in limited])
            blocks.append(Table([_header(p) for p in params]
                                + ["controller", perf_label]
                                + [f"peak {meta[s].label} / limit (–)" for s in limited],
                                rows, f"Input '{r}' at the sweep's points"))
    if study.monte_carlo:
        mc = study.monte_carlo
        header = (["controller", "input", "samples", "fraction with a stable linear loop",
                   "diverged",
                   f"{perf_label}: median", "5–95 %"]
                  + [f"fraction within the {meta[s].label} limit" for s in limited])
        rows = []
        for c, by_input in mc["controllers"].items():
            for r, res in by_input.items():
                spread = res["metrics"].get(f"{perf}.rms", {})
                rows.append([labels.get(c, c), r, str(res["samples"]),
                             fmt(res["stable_fraction"]), str(res["diverged"]),
                             fmt(spread.get("median")),
                             f"{fmt(spread.get('q05'))}–{fmt(spread.get('q95'))}"]
                            + [fmt(res["within_limits"].get(s)) for s in limited])
        drawn = ", ".join(f"{k} {d['distribution']}" for k, d in mc["parameters"].items())
        blocks += [Heading("Monte Carlo"),
                   Paragraph(f"{mc['samples']} vehicles drawn with seed {mc['seed']} ({drawn}); "
                             "every design is the nominal one. Fractions are of all samples. "
                             "Every sample's metrics: monte_carlo.csv."),
                   Table(header, rows, "Monte Carlo samples")]
    return blocks
