"""Settling of a motion, counted in samples (no rclpy).

A settle window is the last N samples; the motion has settled when the
maximum |error| over a full window is within the tolerance. The sliding
maximum is kept in a monotone deque: O(1) amortised per sample. The deque
lives in two arrays and is stepped by a compiled function, so that a
host's compiled loop (pam_sim.compiled_loop) steps the same window as
Python does, sample for sample.
"""

from __future__ import annotations

import numba
import numpy as np

# the window's integers: the count of samples, the deque's front and length,
# N, then the deque's sample indices (a ring of N + 1); its floats: the |e| ring
W_COUNT, W_FRONT, W_LEN, W_SAMPLES, W_RING = range(5)


@numba.njit(cache=True, nogil=True)
def window_add(wi, wf, error):
    """Take one error [m]; the max |error| over the window so far."""
    cap = wf.shape[0]
    i, a = wi[W_COUNT], abs(error)
    wi[W_COUNT] = i + 1
    while wi[W_LEN] > 0 and wf[(wi[W_FRONT] + wi[W_LEN] - 1) % cap] <= a:
        wi[W_LEN] -= 1
    back = (wi[W_FRONT] + wi[W_LEN]) % cap
    wi[W_RING + back] = i
    wf[back] = a
    wi[W_LEN] += 1
    while wi[W_RING + wi[W_FRONT]] <= i - wi[W_SAMPLES]:
        wi[W_FRONT] = (wi[W_FRONT] + 1) % cap
        wi[W_LEN] -= 1
    return wf[wi[W_FRONT]]


class SettleWindow:
    def __init__(self, samples: int):
        if samples < 1:
            raise ValueError(f'a settle window needs at least 1 sample, got {samples}')
        self.samples = int(samples)
        self.ints = np.zeros(W_RING + self.samples + 1, dtype=np.int64)
        self.ints[W_SAMPLES] = self.samples
        self.floats = np.zeros(self.samples + 1)

    @property
    def count(self) -> int:
        return int(self.ints[W_COUNT])

    def add(self, error: float) -> float:
        """Take one error [m]; return max |error| over the window so far."""
        return float(window_add(self.ints, self.floats, float(error)))

    @property
    def full(self) -> bool:
        return self.count >= self.samples

    @property
    def max_abs_error(self) -> float:
        if self.ints[W_LEN] == 0:
            return float('nan')
        return float(self.floats[self.ints[W_FRONT]])

    def settled(self, tolerance: float) -> bool:
        return self.full and self.max_abs_error <= tolerance
