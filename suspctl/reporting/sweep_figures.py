"""The figures of a sweep and of Monte Carlo samples: γ and the achieved norm against a
swept value (the book's values overlaid where it publishes a point), RMS and peak ratios
against it, a heat map of γ over two swept values, and for the samples the envelope of
σ̄(w → z1), histograms of the RMS of z1 and the fraction of samples within each limit.
Each function returns (file name, PNG bytes, caption) triples."""

from __future__ import annotations

import re

import numpy as np

from suspctl.artifacts.study import Study, achieved
from suspctl.reporting.figures import _LINE_STYLES, _MARKERS, _STYLE, _png, plt
from suspctl.reporting.order import as_listed
from suspctl.vehicles.signals import Signal

Figure = tuple[str, bytes, str]
LOG_ABOVE = 20.0
"""γ is drawn on a logarithmic axis when its largest value exceeds its smallest this many times."""

NORMS = {"hinf": ("H∞ norm", "hinf: the H∞ norm by SLICOT"),
         "h2": ("H2 norm", "h2: the H2 norm from the Gramian"),
         "band": ("band H∞ norm", "band: the H∞ norm over the design band")}
"""The norms a design's γ bounds (its certificate's gamma_norm): legend and caption text."""

_POINT_GAMMA = re.compile(r"^sweep\.points\.(?P<point>[^.]+)\.controllers\.(?P<c>[^.]+)\.gamma$")


def _series(sweep: dict, c: str, get) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) over the points of a one-parameter sweep where ``get(point, c)`` is a
    number."""
    name = sweep["parameters"][0]["name"]
    xy = [(p["values"][name], get(p, c)) for p in sweep["points"].values()
          if c in p["controllers"]]
    xy = [(x, y) for x, y in xy if y is not None]
    return (np.array([x for x, _ in xy], float), np.array([y for _, y in xy], float))


def _norm(controller: dict) -> str | None:
    """The norm the design's γ bounds (hinf, h2, band), None without a guarantee."""
    norm = controller["certificate"].get("gamma_norm")
    return None if norm is None else norm.split(",")[0]


def _log_if_wide(ax, axis: str, values) -> None:
    """A logarithmic axis when the values are positive and span more than LOG_ABOVE."""
    v = np.asarray(values, float)
    if v.size and v.min() > 0 and v.max() / v.min() > LOG_ABOVE:
        (ax.set_xscale if axis == "x" else ax.set_yscale)("log")


def _gain_unit(signal: Signal) -> str:
    """The unit of a gain from the road input w (a road velocity, m/s, in every model)."""
    return f"{signal.unit} per m/s"


def _run_value(point: dict, c: str, run: str, signal: str, metric: str):
    return point["runs"][c].get(run, {}).get(signal, {}).get(metric)


def sweep_figures(study: Study, published: list, labels: dict[str, str],
                  meta: dict[str, Signal], perf: str) -> list[Figure]:
    sweep = study.sweep
    if not sweep:
        return []
    if len(sweep["parameters"]) == 1:
        return _one_parameter(sweep, published, labels, meta, perf)
    if len(sweep["parameters"]) == 2 and sweep["grid"] == "product":
        return _heat_maps(sweep, labels)
    return []


def _one_parameter(sweep, published, labels, meta, perf) -> list[Figure]:
    p = sweep["parameters"][0]
    x_label = f"{p['label']} ({p['unit']})" if p["unit"] else p["label"]
    controllers = [c for c, _ in as_listed(dict.fromkeys(
        c for pt in sweep["points"].values() for c in pt["controllers"]), labels)]
    out = []
    with plt.rc_context(_STYLE):
        fig, ax = plt.subplots(figsize=(8.5, 3.6))
        drawn, norms = False, set()
        for i, c in enumerate(controllers):
            x, y = _series(sweep, c, lambda p, c: p["controllers"][c]["gamma"])
            if x.size:
                drawn = True
                ax.plot(x, y, color=f"C{i % 10}", marker="o", ms=3,
                        label=f"γ guaranteed, {labels.get(c, c)}")
                found = {_norm(pt["controllers"][c]) for pt in sweep["points"].values()
                         if c in pt["controllers"]} - {None}
                norms |= found
                name = NORMS[found.pop()][0] if len(found) == 1 else "norm γ bounds"
                xa, ya = _series(sweep, c, lambda p, c: achieved(p["controllers"][c]))
                ax.plot(xa, ya, color=f"C{i % 10}", ls="--", marker="x", ms=3,
                        label=f"achieved {name}, {labels.get(c, c)}")
        book = []
        for row in published:
            m = _POINT_GAMMA.match(row.quantity)
            if m and m["point"] in sweep["points"]:
                book.append((sweep["points"][m["point"]]["values"][p["name"]], row.value))
        if book:
            bx, by = zip(*book)
            ax.scatter(bx, by, marker="D", s=36, facecolors="none", edgecolors="k", zorder=3,
                       label="published")
        if drawn:
            ax.set_xlabel(x_label)
            _log_if_wide(ax, "x", [v for v in p["values"] if isinstance(v, (int, float))])
            unit = (_gain_unit(meta[perf]) if norms <= {"hinf", "band"}
                    else meta[perf].unit if norms == {"h2"} else "–")
            ax.set_ylabel(f"γ and achieved, w → {meta[perf].label} ({unit})")
            _log_if_wide(ax, "y", np.concatenate([line.get_ydata()
                                                  for line in ax.get_lines()]))
            ax.set_title(f"γ against the {p['label']}")
            ax.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
            out.append(("figures/sweep_gamma.png", _png(fig),
                        f"The design's guaranteed γ and the achieved value of the norm it "
                        f"bounds ({', '.join(NORMS[n][1] for n in sorted(norms))}) of w → "
                        f"{meta[perf].label}, computed for the linear closed loop "
                        f"independently of the LMI, at each {p['label']}; points where a "
                        "design is infeasible are missing; the book's values as diamonds."))
        else:
            plt.close(fig)
        runs = list(dict.fromkeys(r for pt in sweep["points"].values()
                                  for by_run in pt["runs"].values() for r in by_run))
        limited = [n for n, s in meta.items() if s.limit is not None]
        for run in runs:
            fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 5.4), sharex=True)
            for i, c in enumerate(controllers):
                x, y = _series(sweep, c, lambda p, c: _run_value(p, c, run, perf, "rms"))
                top.plot(x, y, color=f"C{i % 10}", marker="o", ms=3, label=labels.get(c, c))
                for j, s in enumerate(limited):
                    x, y = _series(sweep, c,
                                   lambda p, c: _run_value(p, c, run, s, "peak_ratio"))
                    bottom.plot(x, y, color=f"C{i % 10}", ls=_LINE_STYLES[j % 4],
                                marker=_MARKERS[(j + j // 4) % 4], ms=3,
                                label=f"{meta[s].label}, {labels.get(c, c)}")
            top.set_ylabel(f"RMS {meta[perf].label} ({meta[perf].unit})")
            top.set_title(f"Input '{run}' against the {p['label']}")
            top.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
            bottom.axhline(1.0, color="k", ls="--", lw=0.8)
            bottom.set_ylabel("peak / limit (–)")
            bottom.set_xlabel(x_label)
            _log_if_wide(bottom, "x", [v for v in p["values"] if isinstance(v, (int, float))])
            bottom.legend(loc="center left", bbox_to_anchor=(1.01, 0.5), frameon=False)
            name = run.replace("@", "_at_")
            out.append((f"figures/sweep_{name}.png", _png(fig),
                        f"Input '{run}' at each {p['label']}: the RMS of {meta[perf].label} "
                        "and the peak of each limited signal as a ratio to its limit "
                        "(dashed: the limit)."))
    return out


def _heat_maps(sweep, labels) -> list[Figure]:
    px, py = sweep["parameters"]
    xs, ys = px["values"], py["values"]
    controllers = [c for c, _ in as_listed(dict.fromkeys(
        c for pt in sweep["points"].values() for c in pt["controllers"]), labels)]
    out = []
    for c in controllers:
        grid = np.full((len(ys), len(xs)), np.nan)
        for pt in sweep["points"].values():
            g = pt["controllers"].get(c, {}).get("gamma")
            if g is not None:
                grid[ys.index(pt["values"][py["name"]]), xs.index(pt["values"][px["name"]])] = g
        if np.all(np.isnan(grid)):
            continue
        with plt.rc_context(_STYLE):
            fig, ax = plt.subplots(figsize=(6, 4.2))
            mesh = ax.pcolormesh(np.arange(len(xs) + 1), np.arange(len(ys) + 1), grid,
                                 shading="flat")
            ax.set_xticks(np.arange(len(xs)) + 0.5, [f"{v:g}" for v in xs], rotation=90)
            ax.set_yticks(np.arange(len(ys)) + 0.5, [f"{v:g}" for v in ys])
            ax.set_xlabel(f"{px['label']} ({px['unit']})" if px["unit"] else px["label"])
            ax.set_ylabel(f"{py['label']} ({py['unit']})" if py["unit"] else py["label"])
            fig.colorbar(mesh, ax=ax, label="γ guaranteed")
            ax.set_title(f"γ of {labels.get(c, c)}")
            out.append((f"figures/sweep_gamma_{c}.png", _png(fig),
                        f"γ guaranteed by {labels.get(c, c)} over the grid (blank: "
                        "infeasible)."))
    return out


def monte_carlo_figures(study: Study, labels: dict[str, str], meta: dict[str, Signal],
                        perf: str, band_hz: list[float]) -> list[Figure]:
    mc = study.monte_carlo
    if not mc:
        return []
    out = []
    with plt.rc_context(_STYLE):
        curves = {c: next(iter(by.values())) for c, by in study.samples.items()
                  if next(iter(by.values())).sigma is not None}
        if curves:
            fig, ax = plt.subplots(figsize=(7, 3.6))
            for i, (c, s) in enumerate(curves.items()):
                q = np.quantile(s.sigma, [0.0, 0.05, 0.5, 0.95, 1.0], axis=0)
                ax.fill_between(s.f_hz, q[0], q[4], color=f"C{i % 10}", alpha=0.15, lw=0)
                ax.fill_between(s.f_hz, q[1], q[3], color=f"C{i % 10}", alpha=0.3, lw=0)
                ax.plot(s.f_hz, q[2], color=f"C{i % 10}", label=f"{labels.get(c, c)} (median)")
            ax.axvspan(*band_hz, color="k", alpha=0.06)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("frequency (Hz)")
            ax.set_ylabel(f"σ̄ of w → {meta[perf].label} ({_gain_unit(meta[perf])})")
            ax.set_title(f"Frequency responses over {mc['samples']} sampled vehicles")
            ax.legend(loc="best")
            out.append(("figures/monte_carlo_sigma.png", _png(fig),
                        f"σ̄ of w → {meta[perf].label} of the linear closed loop on each "
                        "sampled vehicle: median, 5–95 % band (dark) and envelope (light); "
                        f"the {band_hz[0]:g}–{band_hz[1]:g} Hz band shaded."))
        for road in dict.fromkeys(r for by in study.samples.values() for r in by):
            shown = {c: by[road] for c, by in study.samples.items() if road in by}
            fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.6))
            limited = [n for n, s in meta.items() if s.limit is not None]
            width = 0.8 / max(len(shown), 1)
            for i, (c, s) in enumerate(shown.items()):
                rms = [m[perf]["rms"] for m in s.metrics if perf in m]
                left.hist(rms, bins=20, color=f"C{i % 10}", alpha=0.6, label=labels.get(c, c))
                within = mc["controllers"][c][road]["within_limits"]
                fractions = [within.get(n, np.nan) for n in limited]
                left_edges = np.arange(len(limited)) + i * width - 0.4 + width / 2
                right.bar(left_edges, fractions, width=width, color=f"C{i % 10}",
                          label=labels.get(c, c))
            left.set_xlabel(f"RMS {meta[perf].label} ({meta[perf].unit})")
            left.set_ylabel("samples")
            left.legend(loc="best")
            right.set_xticks(np.arange(len(limited)), [meta[n].label for n in limited],
                             rotation=20)
            right.set_ylim(0, 1.05)
            right.set_ylabel("fraction of samples within the limit (–)")
            fig.suptitle(f"Input '{road}' on {mc['samples']} sampled vehicles")
            out.append((f"figures/monte_carlo_{road}.png", _png(fig),
                        f"Input '{road}' on every sampled vehicle: histogram of the RMS of "
                        f"{meta[perf].label}, and the fraction of samples whose peak stays "
                        "within each limit (a diverged run counts as outside)."))
    return out
