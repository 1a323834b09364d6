"""The settle window behind MoveTo's result (max |error| over the last N samples)."""

import numpy as np
import pytest

from pam_controller.settle import SettleWindow


def test_sliding_max_matches_a_brute_force_window():
    rng = np.random.default_rng(3)
    errors = rng.normal(size=500) * 1e-6
    w = SettleWindow(25)
    for i, e in enumerate(errors):
        got = w.add(e)
        assert got == np.abs(errors[max(0, i - 24) : i + 1]).max()


def test_settled_only_once_a_full_window_is_within_tolerance():
    w = SettleWindow(3)
    for e in (5e-6, 0.5e-6, 0.5e-6):
        w.add(e)
    assert w.full and not w.settled(1e-6)  # the 5 um sample is still inside
    w.add(0.2e-6)
    assert w.settled(1e-6) and w.max_abs_error == 0.5e-6


def test_an_empty_window_is_refused():
    with pytest.raises(ValueError, match='at least 1 sample'):
        SettleWindow(0)
