"""Does the valve act on this controller's commands? (no rclpy)

The executor of valve commands (sim_node, driver_node) puts into every
encoder sample the sequence of the sample that the last command it applied
answers (``EncoderSample.applied_sequence``). A controller over the topics
whose answers stop showing there for longer than ``limit`` samples while it
moves the mover is not controlling anything: its commands are refused (as
stale, or another source owns the valve), the valve is held safe, or they
are lost. It must say so and latch FAULT, not sit in FOLLOWING with a
constant error (the silent stall this replaces: the mover stood 290-300 um
short for a whole run).
"""

from __future__ import annotations


class AppliedWatch:
    def __init__(self, limit_samples: int):
        self.limit = int(limit_samples)
        self.first = None  # the first sample answered since the start or a reset

    def reset(self) -> None:
        self.first = None

    def check(self, sequence: int, applied: int, moving: bool) -> int:
        """The samples since a command of ours last acted, when beyond the limit
        while moving; else 0."""
        if self.first is None:
            self.first = sequence
        if self.limit <= 0 or not moving:
            return 0
        lag = sequence - max(applied, self.first)
        return lag if lag > self.limit else 0
