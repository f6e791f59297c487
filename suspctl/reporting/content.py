"""What an experiment's report says, as a :class:`Document`: purpose, model, inputs,
designs and certificates, figures, metrics, published vs reproduced, provenance."""

from __future__ import annotations

from suspctl.reporting.document import Document, Figure, Heading, Paragraph, Table
from suspctl.reporting.measures import common_measures


def fmt(x, digits: int = 4) -> str:
    if x is None:
        return "—"
    if isinstance(x, bool):
        return "yes" if x else "no"
    if isinstance(x, (int, float)):
        return f"{x:.{digits}g}"
    return str(x)


def _mapping_table(d: dict, caption: str) -> Table:
    return Table(["key", "value"], [[k, fmt(v) if not isinstance(v, list) else
                                    ", ".join(fmt(x) for x in v)] for k, v in d.items()
                                   if v is not None], caption)


def _flat(tree, prefix: str = "") -> list[tuple[str, object]]:
    if isinstance(tree, dict):
        return [kv for k, v in tree.items() for kv in _flat(v, f"{prefix}.{k}" if prefix else k)]
    return [(prefix, tree)]


def _details(metrics: dict) -> list[Table]:
    """Tables of what actuators add: loop certificates (sampled, delayed loops), loop
    metrics (the self-powered criterion) and per-run accounts (time limited, energy)."""
    tables = []
    kinds = {k for c in metrics["controllers"].values() for k in c} - _CONTROLLER_KEYS
    for c in metrics["controllers"].values():
        for key in ("sampled", "delayed"):
            if key in c["certificate"]:
                rows = [[k, fmt(v)] for k, v in _flat(c["certificate"][key]) if not isinstance(v, list)]
                tables.append(Table(["quantity", "value"], rows,
                                    f"{c['label']}: the {key} loop's certificate"))
        for key in sorted(kinds & set(c)):
            rows = [[k, fmt(v) if not isinstance(v, list) else ", ".join(fmt(x) for x in v)]
                    for k, v in _flat(c[key])]
            tables.append(Table(["quantity", "value"], rows, f"{c['label']}: {key}"))
    for name, by_key in metrics["runs"].items():
        label = metrics["controllers"][name]["label"]
        for key, run in by_key.items():
            extra = {k: v for k, v in run.items() if k not in metrics["signals"]
                     and isinstance(v, dict)}
            if extra:
                rows = [[k, fmt(v) if not isinstance(v, list) else ", ".join(fmt(x) for x in v)]
                        for k, v in _flat(extra)]
                tables.append(Table(["quantity", "value"], rows, f"{label}, input '{key}'"))
    return tables


_CONTROLLER_KEYS = {"type", "label", "status", "gamma", "gain", "certificate", "lmi", "tables",
                    "source", "design"}


def _design_rows(controllers: dict) -> list[list[str]]:
    rows = []
    for name, c in controllers.items():
        cert = c["certificate"]
        gain = c.get("gain")
        sensors = c.get("design", {}).get("sensors")
        gain_text = "—" if gain is None else "[" + ", ".join(
            fmt(g, 5) for g in (gain[0] if hasattr(gain[0], "__len__") else gain)) + "]"
        if gain is None and sensors is not None:
            gain_text = f"dynamic, y = ({', '.join(sensors['measured'])})"
        rows.append([
            c["label"], c["type"], c["status"], fmt(c.get("gamma")), gain_text,
            fmt(cert.get("stable")), fmt(cert.get("max_real_part")),
            fmt(cert.get("hinf", {}).get("slicot")), fmt(cert.get("hinf", {}).get("rel_diff"), 2),
            fmt(cert.get("band_hinf", {}).get("sweep")), fmt(cert.get("h2", {}).get("gramian")),
            fmt(cert.get("achieved_within_gamma")) + (f" ({cert['gamma_norm']})"
                                                       if "gamma_norm" in cert else ""),
        ])
    return rows


def experiment_document(exp: dict, metrics: dict, figures: dict[str, list[str]]) -> Document:
    doc = Document(exp["title"])
    doc.add(Paragraph(f"Experiment {exp['name']}"
                      + (f" — book section {exp['book_section']}" if exp["book_section"] else "")))
    if exp["description"]:
        doc.add(Paragraph(exp["description"]))

    doc.add(Heading("Model, limits and inputs"))
    vehicle = {k: v for k, v in exp["vehicle"].items() if k != "params"}
    doc.add(_mapping_table({**vehicle, **metrics["model_parameters"]},
                           "Vehicle (resolved parameters, SI units)"))
    doc.add(_mapping_table(exp["limits"], "Limits (None: default or unconstrained)"))
    doc.add(Table(["input", "type", "settings"],
                  [[n, s["type"], ", ".join(f"{k} = {fmt(v)}" for k, v in s.items()
                                            if k != "type" and v is not None)]
                   for n, s in exp["inputs"].items()], "Road inputs"))
    doc.add(_mapping_table(exp["simulation"], "Simulation"))

    doc.add(Heading("Controllers and certificates"))
    doc.add(Paragraph("Each design is checked a posteriori, independently of how it was "
                      "obtained: closed-loop poles, the entire-frequency H∞ norm of żr → z̈s "
                      "(SLICOT AB13DD, cross-checked by a refined frequency sweep; 'rel. diff' "
                      "is their relative difference), the band-limited norm over the evaluation "
                      "band, and the H2 norm from the Gramian."))
    doc.add(Table(["controller", "type", "status", "γ guaranteed", "gain K", "stable",
                   "max Re(pole)", "‖T‖∞", "rel. diff", "band ‖T‖∞", "‖T‖2",
                   "achieved ≤ γ (norm γ bounds)"],
                  _design_rows(metrics["controllers"]), "Designs"))
    lmi_rows = [[c["label"], c["lmi"]["solver"], f"{c['lmi']['solve_time']:.3g} s",
                 c["lmi"]["message"] or "—", fmt(c["lmi"].get("holds")),
                 ", ".join(f"{k}: {v:.3g}" for k, v in c["lmi"].get("margins", {}).items())]
                for c in metrics["controllers"].values() if "lmi" in c]
    if lmi_rows:
        doc.add(Table(["controller", "solver", "time", "solver note", "all LMIs hold",
                       "λmax of each LMI block, original coordinates (< 0: holds)"], lmi_rows,
                      "LMI certificates: every inequality re-evaluated with numpy at the solution"))
    for c in metrics["controllers"].values():
        for t in c.get("tables", []):
            doc.add(Table(t["header"], [[fmt(x) for x in row] for row in t["rows"]],
                          f"{c['label']}: {t['caption']}"))
    doc.add(Table(["controller", "signal", "max peak ratio over inputs"],
                  [[c["label"], s, fmt(r)] for c in metrics["controllers"].values()
                   for s, r in c["certificate"].get("simulated_peak_ratios", {}).items()],
                  "Constraint ratios seen in simulation (below 1: constraint met)"))
    details = _details(metrics)
    if details:
        doc.add(Heading("Actuators in the loop"))
        doc.add(*details)

    doc.add(Heading("Figures"))
    for path, caption in figures["all"]:
        doc.add(Figure(path, caption))

    doc.add(Heading("Metrics"))
    doc.add(Paragraph("Ratios are the worst corner's peak ratio to its limit (stroke limit, "
                      "static tire load or deflection, actuator limit); below 1: met."))
    keys = list(dict.fromkeys(k for by_key in metrics["runs"].values() for k in by_key))
    for key in keys:
        table = {c: common_measures(by_key[key], metrics["signals"])
                 for c, by_key in metrics["runs"].items() if key in by_key}
        cols = [label for label in next(iter(table.values()))
                if any(m[label] is not None for m in table.values())]
        doc.add(Table(["controller"] + cols,
                      [[metrics["controllers"][c]["label"]] + [fmt(m[label]) for label in cols]
                       for c, m in table.items()], f"Input '{key}'"))

    if metrics.get("derived"):
        doc.add(Heading("Derived quantities"))
        doc.add(Table(["name", "value", "numerator", "denominator", "formed as", "note"],
                      [[n, fmt(d["value"], 6), fmt(d["numerator"], 6), fmt(d["denominator"], 6),
                        d["of"], d["note"]] for n, d in metrics["derived"].items()]))

    doc.add(Heading("Published vs reproduced"))
    if metrics["comparisons"]:
        doc.add(Table(["quantity", "source", "published", "reproduced", "rel. diff", "status",
                       "note"],
                      [[r["quantity"], r["source"], fmt(r["published"], 6),
                        fmt(r["reproduced"], 6), f"{100 * r['rel_diff']:.2f} %",
                        f"{r['status']} (rtol {100 * r['rtol']:g} %)", r["note"]]
                       for r in metrics["comparisons"]]))
    else:
        doc.add(Paragraph("The book publishes no number for this experiment."))

    doc.add(Heading("Provenance"))
    prov = metrics["provenance"]
    doc.add(_mapping_table({k: v for k, v in prov.items() if k != "packages"}, "Provenance"))
    doc.add(_mapping_table(prov["packages"], "Package versions"))
    return doc
