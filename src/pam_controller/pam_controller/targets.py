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
    # a stamp further ahead of the samples than this is on another clock (a wall-clock
    # stamp sent to a graph on sim time lies 1.8e9 s ahead), not a plan: refused
    MAX_AHEAD_NS = 3600 * 1_000_000_000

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

    def ahead_problem(self, stamp_ns: int) -> str | None:
        """Why a target stamped ``stamp_ns`` cannot be scheduled, or None."""
        last = self.last_sample_ns
        if last < 0 or stamp_ns - last <= self.MAX_AHEAD_NS:
            return None
        return (
            f'target stamped {stamp_ns * 1e-9:.3f} s lies {(stamp_ns - last) * 1e-9:.0f} s '
            f'ahead of the encoder samples ({last * 1e-9:.3f} s): a stamp on another clock '
            '(the wall clock, on a graph on sim time?); accepted: a stamp at most '
            f'{self.MAX_AHEAD_NS * 1e-9:.0f} s ahead of the samples, or 0 to apply it at once'
        )

    def due(self, sample_ns: int) -> list[StampedTarget]:
        """The targets due at the sample stamped ``sample_ns`` (in stamp order);
        the sample becomes the newest one."""
        self.last_sample_ns = sample_ns
        k = bisect.bisect_right(self.pending, StampedTarget(sample_ns, float('inf'), True))
        out, self.pending = self.pending[:k], self.pending[k:]
        return out

    def clear(self) -> None:
        self.pending.clear()
