"""One MoveTo goal as a plain state machine (no rclpy): settle window, timeout, outcome.

Counted in samples, so that a goal ends at the same sample in lockstep
whatever the wall clock does. The node feeds it one error per sample and
turns its outcome into the action's result.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .settle import SettleWindow

OUTCOMES = ('settled', 'timeout', 'preempted', 'canceled', 'fault', 'rejected')


@dataclass
class GoalResult:
    outcome: str
    max_abs_error: float  # [m] over the last settle window
    final_error: float  # [m]
    samples: int
    message: str

    @property
    def settled(self) -> bool:
        return self.outcome == 'settled'


class GoalTracker:
    def __init__(
        self,
        target: float,
        tolerance: float,
        settle_samples: int,
        timeout_samples: int,
        feedback_every: int = 100,
    ):
        if not (tolerance > 0 and math.isfinite(tolerance)):
            raise ValueError(f'tolerance {tolerance!r} m must be positive')
        self.target = target
        self.tolerance = tolerance
        self.window = SettleWindow(settle_samples)
        self.timeout_samples = int(timeout_samples)
        self.feedback_every = int(feedback_every)
        self.result: GoalResult | None = None
        self.feedback_due = False

    @property
    def done(self) -> bool:
        return self.result is not None

    def finish(self, outcome: str, error: float, message: str = '') -> GoalResult:
        if self.result is None:
            if outcome not in OUTCOMES:
                raise ValueError(f'outcome {outcome!r} is not one of {OUTCOMES}')
            self.result = GoalResult(
                outcome, self.window.max_abs_error, error, self.window.count, message or outcome
            )
        return self.result

    def add(self, error: float, following: bool) -> bool:
        """One sample's error; True when feedback is due. The goal settles once a
        full window in the following phase stayed within the tolerance."""
        if self.done:
            return False
        window_max = self.window.add(error)
        if following and self.window.settled(self.tolerance):
            self.finish('settled', error)
        elif self.window.count >= self.timeout_samples:
            self.finish(
                'timeout',
                error,
                f'timeout: max |error| {window_max:.3g} m over the '
                f'last {self.window.samples} samples > tolerance {self.tolerance:g} m',
            )
        return self.window.count % self.feedback_every == 0
