"""Ride comfort of the body's heave acceleration by ISO 2631-1: the Wk-weighted RMS a_w
and the vibration dose value VDV (:mod:`suspctl.evaluation.iso2631`)."""

from __future__ import annotations

from suspctl.evaluation.iso2631 import vdv, weighted_rms
from suspctl.evaluation.metrics.base import RunMetric
from suspctl.vehicles.signals import Kind


class Comfort(RunMetric):
    kind = "iso2631"

    @staticmethod
    def applies(signal) -> bool:
        return signal.kind is Kind.BODY_ACCELERATION

    @staticmethod
    def compute(x, dt, signal, signals) -> dict[str, float]:
        return {"iso2631_weighted_rms": float(weighted_rms(x, dt)),
                "iso2631_vdv": float(vdv(x, dt))}
