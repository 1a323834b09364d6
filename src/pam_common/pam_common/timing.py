"""Loop timing statistics with bounded memory, and a rate limit (no rclpy).

A histogram of 1 us bins up to 50 ms (longer values land in the last bin, and
the maximum is kept exactly), so a node can report medians and tails of its
loop over hours without keeping every sample.
"""

from __future__ import annotations

import numpy as np

BIN = 1e-6
N_BINS = 50_000


class Histogram:
    def __init__(self):
        self.counts = np.zeros(N_BINS, dtype=np.int64)
        self.n = 0
        self.max = 0.0

    def add(self, seconds: float) -> None:
        k = int(seconds / BIN) if seconds > 0.0 else 0
        self.counts[k if k < N_BINS else N_BINS - 1] += 1
        self.n += 1
        if seconds > self.max:
            self.max = seconds

    def add_many(self, seconds) -> None:
        """An array of values at once (the same bins as ``add``)."""
        values = np.asarray(seconds, dtype=float)
        if values.size == 0:
            return
        k = np.clip((np.maximum(values, 0.0) / BIN).astype(np.int64), 0, N_BINS - 1)
        self.counts += np.bincount(k, minlength=N_BINS)
        self.n += values.size
        self.max = max(self.max, float(values.max()))

    def quantile(self, q: float) -> float:
        """Upper edge of the bin holding the q-quantile [s]; nan when empty."""
        if self.n == 0:
            return float('nan')
        k = int(np.searchsorted(np.cumsum(self.counts), q * self.n, side='left'))
        return min((k + 1) * BIN, self.max)

    def fraction_within(self, limit: float) -> float:
        """Fraction of the values <= limit [s] (to the bin)."""
        if self.n == 0:
            return float('nan')
        return float(self.counts[: int(limit / BIN)].sum()) / self.n

    def summary(self, prefix: str, unit_scale: float = 1e6) -> dict:
        if self.n == 0:
            return {f'{prefix}_count': 0}
        return {
            f'{prefix}_count': self.n,
            f'{prefix}_p50_us': round(self.quantile(0.5) * unit_scale, 1),
            f'{prefix}_p99_us': round(self.quantile(0.99) * unit_scale, 1),
            f'{prefix}_max_us': round(self.max * unit_scale, 1),
        }


class RateLimit:
    """At most one ``ready`` per ``interval`` [s] of the caller's clock: e.g. a
    state published while no sample comes (controller_node's encoder watchdog,
    driver_node's hosted silence), 10 per second rather than once per check."""

    def __init__(self, interval: float):
        self.interval = float(interval)
        self.last = None

    def ready(self, now: float) -> bool:
        if self.last is not None and now - self.last < self.interval:
            return False
        self.last = now
        return True


class WindowsOff:
    """How many windows in a row a measured rate (or period) was off its nominal
    value by more than ``tolerance``, the same way: one off window is a stall or
    a backlog, two in a row a source at another rate (controller_node's
    SourceRate, driver_node's BoardRate)."""

    def __init__(self, tolerance: float):
        self.tolerance = float(tolerance)
        self.count = 0
        self.above = False  # which way: the measured value above the nominal one

    def reset(self) -> None:
        self.count = 0

    def judge(self, ratio: float) -> int:
        """One window's measured / nominal value; the count of windows in a row off."""
        off = ratio - 1.0
        if abs(off) > self.tolerance:
            same_way = self.count and (off > 0) == self.above
            self.count = self.count + 1 if same_way else 1
            self.above = off > 0
        else:
            self.count = 0
        return self.count


class LateArrivals:
    """How much later than usual a sample arrives: its arrival time minus its
    stamp, against the least of that over the last ``windows`` windows of
    ``window_ns`` (the transport's own delay; a constant offset between the
    stamping clock and this one cancels, and the windows follow a slow drift).

    After a transport stall the samples may come in order but hundreds of ms
    behind (a backlog that drains at the pace it fills): an answer to one of
    them reaches the valve older than its executor takes (command_max_age) and
    is refused. controller_node answers none of those, and counts them as no
    sample for its encoder watchdogs (ridden out up to encoder_fault_time).
    A clock stepped back by more than the limit looks the same until the
    windows forget the old offset."""

    def __init__(self, limit_ns: int, window_ns: int = 500_000_000, windows: int = 4):
        self.limit_ns = int(limit_ns)
        self.window_ns = int(window_ns)
        self.windows = int(windows)
        self.reset()

    def reset(self) -> None:
        self.window = None  # the current window's index
        self.current = None  # the least offset in it
        self.older = []  # the least offsets of the windows before it, newest last
        self.older_min = None

    def late_ns(self, stamp_ns: int, arrival_ns: int) -> int:
        """How much later than the least-delayed recent sample this one arrived [ns]
        (>= 0; 0 for the first)."""
        offset = arrival_ns - stamp_ns
        window = arrival_ns // self.window_ns
        if window != self.window:
            if self.current is not None:
                self.older.append((self.window, self.current))
            self.older = [(w, m) for w, m in self.older if w > window - self.windows]
            self.older_min = min((m for _, m in self.older), default=None)
            self.window, self.current = window, offset
        elif offset < self.current:
            self.current = offset
        base = self.current if self.older_min is None else min(self.current, self.older_min)
        return offset - base
