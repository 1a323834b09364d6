"""Targets stamped ahead of the samples, applied exactly at their sample (no rclpy).

A target whose stamp lies after the newest sample takes effect at the first
sample stamped at or after it: in lockstep, where the runner arms a run
ahead of time, that makes a run repeat exactly whatever the wall-clock
timing of the messages. A target stamped at or before the newest sample (or
unstamped) applies at once. Times are integer nanoseconds.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass


@dataclass(frozen=True, order=True)
class StampedTarget:
    stamp_ns: int
    position: float
    restart: bool = False  # forget filters and integrator first: a new run


class TargetSchedule:
    LATE_WARNING_NS = 1_000_000  # a stamped target this late is worth a warning

    def __init__(self):
        self.pending: list[StampedTarget] = []
        self.last_sample_ns = -1

    def offer(self, stamp_ns: int, position: float, restart: bool = False) -> str:
        """'scheduled' (applies at its sample), 'now' or 'late' (apply at once)."""
        if stamp_ns > 0 and stamp_ns > self.last_sample_ns:
            bisect.insort(self.pending, StampedTarget(stamp_ns, position, restart))
            return 'scheduled'
        if 0 < stamp_ns <= self.last_sample_ns - self.LATE_WARNING_NS:
            return 'late'
        return 'now'

    def due(self, sample_ns: int) -> list[StampedTarget]:
        """The targets due at the sample stamped ``sample_ns`` (in stamp order);
        the sample becomes the newest one."""
        self.last_sample_ns = sample_ns
        k = bisect.bisect_right(self.pending, StampedTarget(sample_ns, float('inf'), True))
        out, self.pending = self.pending[:k], self.pending[k:]
        return out

    def clear(self) -> None:
        self.pending.clear()
