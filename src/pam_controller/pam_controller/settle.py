"""Settling of a motion, counted in samples (no rclpy).

A settle window is the last N samples; the motion has settled when the
maximum |error| over a full window is within the tolerance. The sliding
maximum is kept in a monotone deque: O(1) amortised per sample.
"""

from __future__ import annotations

import collections


class SettleWindow:
    def __init__(self, samples: int):
        if samples < 1:
            raise ValueError(f'a settle window needs at least 1 sample, got {samples}')
        self.samples = int(samples)
        self.count = 0
        self._window = collections.deque()  # (index, |e|) with decreasing |e|

    def add(self, error: float) -> float:
        """Take one error [m]; return max |error| over the window so far."""
        i, a = self.count, abs(error)
        self.count += 1
        while self._window and self._window[-1][1] <= a:
            self._window.pop()
        self._window.append((i, a))
        while self._window[0][0] <= i - self.samples:
            self._window.popleft()
        return self._window[0][1]

    @property
    def full(self) -> bool:
        return self.count >= self.samples

    @property
    def max_abs_error(self) -> float:
        return self._window[0][1] if self._window else float('nan')

    def settled(self, tolerance: float) -> bool:
        return self.full and self.max_abs_error <= tolerance
