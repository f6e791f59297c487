"""Metrics paths in words for the claims table: controller labels, signal symbols,
windows and pooled statistics; another path is left as it is."""

from suspctl.reporting.quantities import quantity_text

LABELS = {"s1": "S1 (anti-windup)", "passive": "Passive"}
SIGNALS = {"heave": {"label": "zc", "unit": "m"}, "stroke_front": {"label": "Δyf", "unit": "m"}}


def test_paths_read_as_words():
    said = lambda p: quantity_text(p, LABELS, SIGNALS)  # noqa: E731
    assert said("runs.s1.bump.heave.rms") == "RMS of zc (S1 (anti-windup), input 'bump')"
    assert said("runs.passive.road.windows.after_fault.stroke_front.peak_ratio") == (
        "peak / limit of Δyf (Passive, input 'road', window 'after_fault')")
    assert said("runs.s1.iso.dc_motor.capacitor_work") == (
        "dc motor capacitor work (S1 (anti-windup), input 'iso')")
    assert said("pooled.seeds.s1.heave.rms.mean") == (
        "mean over 'seeds' of the RMS of zc (S1 (anti-windup))")
    assert said("controllers.s1.certificate.h2.frequency_integral") == (
        "certificate h2 frequency integral (S1 (anti-windup))")
    assert said("derived.ratio.value") == "derived.ratio.value"


def test_units_of_the_quantities():
    from suspctl.reporting.quantities import quantity_unit

    assert quantity_unit("runs.s1.bump.heave.rms", SIGNALS) == "m"
    assert quantity_unit("runs.s1.bump.stroke_front.peak_ratio", SIGNALS) == ""
    assert quantity_unit("runs.s1.bump.heave.settling_time", SIGNALS) == "s"
    assert quantity_unit("pooled.seeds.s1.heave.rms.mean", SIGNALS) == "m"
    assert quantity_unit("runs.s1.iso.dc_motor.capacitor_work", SIGNALS) == "J"
    assert quantity_unit("controllers.s1.certificate.band_share", SIGNALS) == ""
