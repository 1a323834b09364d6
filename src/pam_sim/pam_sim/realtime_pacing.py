"""When a real-time sim computes its samples (no rclpy).

Sample k is due at t0 + k * period on the monotonic clock. The loop sleeps
until ``spin_wait`` before the due time and spins the rest (0: sleep only;
a busy wait holds the interpreter and a core). After a stall:

- hosted (the controller in the same loop): every missed sample is computed,
  one after the other, at once; the physics never skips time, and the
  controller sees every sample (``caught_up`` counts those computed more than
  a period late);
- external (the answers come over the topics): a burst of old samples would
  only be answered late and refused as stale, so once the loop is more than
  ``resync_periods`` behind it skips ahead to now and the sim's time
  stretches over the stall (``resyncs``).

``overruns`` counts the wake-ups after which the loop was still behind. The
clock and the sleep are passed in, so tests drive it without processes.
"""

from __future__ import annotations

import math
import time


class RealtimePacer:
    def __init__(
        self,
        period: float,
        hosted: bool,
        spin_wait: float = 0.0,
        resync_periods: int = 10,
        clock=time.monotonic,
        sleep=time.sleep,
        counts: dict | None = None,
    ):
        """``counts``: the dict to count caught_up, resyncs and overruns in (a
        node's statistics, which it may reset); a new one if None."""
        if not (math.isfinite(period) and period > 0.0):
            raise ValueError(f'period {period!r} s must be > 0')
        self.period, self.hosted, self.spin_wait = float(period), hosted, max(0.0, spin_wait)
        self.resync_periods = resync_periods
        self.clock, self.sleep = clock, sleep
        self.t0 = None
        self.k = 0  # the next sample's index
        self.skipped = 0  # samples skipped by re-syncs (external)
        self.last_wake = None
        self.counts = counts if counts is not None else {}
        for key in ('caught_up', 'resyncs', 'overruns'):
            self.counts.setdefault(key, 0)

    def due(self, k: int) -> float:
        return self.t0 + k * self.period

    def start(self) -> None:
        self.t0 = self.clock()
        self.k = 0

    def wait(self) -> tuple[float, float | None]:
        """Sleep (and spin) until the next sample is due; (the wake-up time, the
        interval since the last wake-up or None)."""
        due = self.due(self.k)
        now = self.clock()
        if now < due - self.spin_wait:
            self.sleep(due - self.spin_wait - now)
            now = self.clock()
        while now < due:  # the last spin_wait seconds: wake on time
            now = self.clock()
        interval = None if self.last_wake is None else now - self.last_wake
        self.last_wake = now
        return now, interval

    def samples(self, wake: float):
        """The samples to compute now, after a wake-up at ``wake``: yields (k, the
        index of the sim's time, the due wall time), as the loop computes them."""
        behind = self.clock() - self.due(self.k)
        if not self.hosted and behind > self.resync_periods * self.period:
            skip = math.ceil(behind / self.period)
            self.t0 += skip * self.period
            self.skipped += skip
            self.counts['resyncs'] += 1
        while self.due(self.k) <= self.clock():
            due = self.due(self.k)
            if self.k and due < wake - self.period:
                self.counts['caught_up'] += 1
            yield self.k, self.k + self.skipped, due
            self.k += 1
        if self.clock() - self.due(self.k) > 0.0:
            self.counts['overruns'] += 1
