"""The ticks of the report's axes: matplotlib's own "linear" and "log" scales, with
two changes that leave the ticks drawn as they were and make them cheaper to draw.

- Their locators give only the ticks within the axis' view. matplotlib's locators give
  one or more beyond each end (a decade each side, with its minor ticks, on a log axis),
  and matplotlib builds a tick (three lines and two texts) for every one of them, then
  draws only those within the view: a quarter to a third of the positions located for a
  report's figures, where building ticks took about a sixth of drawing them. (A tick
  label measured by its axis, as ``figures._reach`` does, is then one that is drawn.)
- Log axes label in plain text with superscript digits ("10⁻²", "2×10⁻¹"), not mathtext:
  each distinct mathtext label costs a parse of about 20 ms, and a report draws hundreds.
  An axis spanning less than PLAIN_SPAN labels the numbers themselves (3, 4, 6, 10, 20).

:func:`register` puts both scales in matplotlib's place for this process (the report
stage's, which imports matplotlib for its figures alone); a colour bar of a LogNorm
takes its labels from :func:`label_log_colorbar`.
"""

from __future__ import annotations

import numpy as np
from matplotlib import rcParams
from matplotlib.scale import LinearScale, LogScale, register_scale
from matplotlib.ticker import AutoLocator, LogFormatterSciNotation, LogLocator

_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")

SLACK = 1e-6
"""How far (a fraction of the view, in the scale's coordinates) a tick may lie beyond the
view and be kept: wider than matplotlib's own test of what it draws (1e-10), so every tick
it would draw is kept."""


class _InView:
    """A locator's ticks within its axis' view (:data:`SLACK`)."""

    def __call__(self):
        locs = np.asarray(super().__call__(), dtype=float)
        transform = self.axis.get_transform()
        lo, hi = sorted(transform.transform(np.asarray(self.axis.get_view_interval())))
        slack = SLACK * (hi - lo)
        with np.errstate(invalid="ignore", divide="ignore"):
            at = transform.transform(locs)
        return locs[(at >= lo - slack) & (at <= hi + slack)]


class _InViewAutoLocator(_InView, AutoLocator):
    """matplotlib's AutoLocator, its ticks within the view."""


class _InViewLogLocator(_InView, LogLocator):
    """matplotlib's LogLocator, its ticks within the view."""


PLAIN_SPAN = 100.0
"""The largest ratio of a log axis' ends whose labels are plain numbers (3, 4, 6, 10, 20
on a colour bar of γ from 2.3 to 28), not powers (3×10⁰, …, 2×10¹)."""


class _PlainLogFormatter(LogFormatterSciNotation):
    """The labels of matplotlib's log axes ("10⁻²", "2×10⁻¹") in plain text with
    superscript digits, not mathtext; on an axis spanning less than PLAIN_SPAN, the
    numbers themselves."""

    def __call__(self, x, pos=None):
        if not super().__call__(x, pos):  # the ticks the formatter leaves unlabelled
            return ""
        lo, hi = sorted(abs(v) for v in self.axis.get_view_interval()) if self.axis else (0, 0)
        if lo > 0 and hi / lo < PLAIN_SPAN:
            return f"{x:g}"
        fx = np.log(abs(x)) / np.log(self._base)
        exponent = int(np.floor(fx + 1e-10))
        coeff = round(self._base ** (fx - exponent), 10)
        if abs(fx) < rcParams["axes.formatter.min_exponent"]:
            return f"{x:g}"
        power = f"{self._base:g}{str(exponent).translate(_SUPERSCRIPT)}"
        return power if coeff == 1 else f"{coeff:g}×{power}"


# No parameter named "axis" in the scales' constructors: matplotlib ≥ 3.11 then passes
# none (it deprecates scales that take one), while older versions pass it positionally.

class _LinearScale(LinearScale):
    """matplotlib's "linear" scale, its major ticks within the view."""

    def __init__(self, *_):
        super().__init__(None)

    def set_default_locators_and_formatters(self, axis):
        super().set_default_locators_and_formatters(axis)
        axis.set_major_locator(_InViewAutoLocator())


class _LogScale(LogScale):
    """matplotlib's "log" scale, its ticks within the view and labelled by
    :class:`_PlainLogFormatter`."""

    def __init__(self, *_, base=10, subs=None, nonpositive="clip"):
        super().__init__(None, base=base, subs=subs, nonpositive=nonpositive)

    def set_default_locators_and_formatters(self, axis):
        axis.set_major_locator(_InViewLogLocator(self.base))
        axis.set_major_formatter(_PlainLogFormatter(self.base))
        axis.set_minor_locator(_InViewLogLocator(self.base, self.subs))
        axis.set_minor_formatter(_PlainLogFormatter(self.base,
                                                    labelOnlyBase=self.subs is not None))


def label_log_colorbar(colorbar) -> None:
    """A colour bar of a LogNorm labelled as the log axes are (:class:`_PlainLogFormatter`):
    matplotlib gives it the norm's own LogScale, not the registered one."""
    colorbar.formatter = _PlainLogFormatter(10)
    colorbar.minorformatter = _PlainLogFormatter(10, labelOnlyBase=False)


def register() -> None:
    """The two scales in place of matplotlib's "linear" and "log"."""
    register_scale(_LinearScale)
    register_scale(_LogScale)
