"""Values in a report's tables are rendered: numbers to four significant digits, vectors
in brackets, numpy's arrays and scalars as the lists and numbers they hold (a delayed
loop's rightmost roots read [-1.831, -1.736], not numpy's "[-1.83134887 -1.73569599]")."""

from __future__ import annotations

import numpy as np

from suspctl.reporting.settings import fmt


def test_arrays_and_numpy_numbers_are_rendered_like_lists_and_numbers():
    assert fmt(np.array([-1.83134887, -1.73569599, 0.0])) == "[-1.831, -1.736, 0]"
    assert fmt(np.float64(8.96212)) == "8.962" and fmt(np.int64(24)) == "24"
    assert fmt(np.bool_(True)) == "yes"
    assert fmt([1.0, None]) == "[1, —]"
