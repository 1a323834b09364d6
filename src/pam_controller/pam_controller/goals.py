"""One MoveTo goal as a plain state machine (no rclpy): settle window, timeout, outcome.

Counted in samples, so that a goal ends at the same sample in lockstep
whatever the wall clock does. The node feeds it one error per sample and
turns its outcome into the action's result.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from . import core
from .settle import W_COUNT, W_SAMPLES, SettleWindow, window_add

# MoveTo's fields at 0 take these (pam_msgs/action/MoveTo.action)
DEFAULT_TOLERANCE = 1.0e-6  # [m]
DEFAULT_SETTLE_TIME = 2.0  # [s]
DEFAULT_TIMEOUT = 10.0  # [s]
MAX_GOAL_TIME = 3600.0  # [s] a longer settle window or timeout is a mistyped unit


def goal_settings(tolerance: float, settle_time: float, timeout: float):
    """(tolerance [m], settle_time [s], timeout [s]) with 0 taking the default, or a
    ValueError that says which field is wrong and what is accepted."""
    fields = (
        ('tolerance', tolerance, 'm', DEFAULT_TOLERANCE, math.inf),
        ('settle_time', settle_time, 's', DEFAULT_SETTLE_TIME, MAX_GOAL_TIME),
        ('timeout', timeout, 's', DEFAULT_TIMEOUT, MAX_GOAL_TIME),
    )
    out = []
    for name, value, unit, default, high in fields:
        if not (math.isfinite(value) and 0.0 <= value <= high):
            limit = f'at most {high:g} {unit}' if math.isfinite(high) else 'finite'
            raise ValueError(
                f'goal {name} {value!r} {unit}: accepted 0 (the default, {default:g} {unit}) '
                f'or a positive number, {limit}'
            )
        out.append(value if value > 0.0 else default)
    tolerance, settle_time, timeout = out
    if settle_time > timeout:
        raise ValueError(
            f'goal settle_time {settle_time:g} s is longer than its timeout {timeout:g} s, '
            'so it could never settle; accepted: settle_time <= timeout'
        )
    return tolerance, settle_time, timeout


# a goal's integers and floats, for the compiled step (and a host's compiled loop)
G_ACTIVE, G_DONE, G_TIMEOUT, G_K_ERROR, G_K_PHASE, G_FOLLOWING, G_FAULT = range(7)
DONE_SETTLED, DONE_TIMEOUT = 1, 2
GF_TOLERANCE = 0


@numba.njit(cache=True, nogil=True)
def goal_step(gi, gf, wi, wf, error, following):
    """One sample's error into the window; marks the goal settled (a full window
    in the following phase within the tolerance) or timed out. The window's max."""
    m = window_add(wi, wf, error)
    if following and wi[W_COUNT] >= wi[W_SAMPLES] and m <= gf[GF_TOLERANCE]:
        gi[G_DONE] = DONE_SETTLED
    elif wi[W_COUNT] >= gi[G_TIMEOUT]:
        gi[G_DONE] = DONE_TIMEOUT
    return m


@numba.njit(cache=True, nogil=True)
def goal_monitor(gi, gf, wi, wf, cs):
    """A host's compiled loop calls it after every step of the law: the goal's
    sample, as ControllerLoop.on_sample takes it; 1 when the goal just ended."""
    if gi[G_ACTIVE] == 0 or gi[G_DONE] != 0:
        return 0
    phase = cs[gi[G_K_PHASE]]
    if phase == gi[G_FAULT]:
        return 0  # a trip ends the goal in Python (ControllerLoop.tripped)
    goal_step(gi, gf, wi, wf, cs[gi[G_K_ERROR]], phase == gi[G_FOLLOWING])
    return 1 if gi[G_DONE] != 0 else 0


def goal_arrays(active: bool, timeout_samples: int, tolerance: float):
    gi = np.zeros(7, dtype=np.int64)
    gi[G_ACTIVE] = int(active)
    gi[G_TIMEOUT] = int(timeout_samples)
    gi[G_K_ERROR], gi[G_K_PHASE] = core.K_ERROR, core.K_PHASE
    gi[G_FOLLOWING], gi[G_FAULT] = core.PHASE_FOLLOWING, core.PHASE_FAULT
    return gi, np.array([float(tolerance)])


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
        self.ints, self.floats = goal_arrays(True, self.timeout_samples, tolerance)
        self.last_feedback = 0  # the window's count at the last feedback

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

    @property
    def feedback_due(self) -> bool:
        return self.window.count >= self.last_feedback + self.feedback_every

    def feedback_sent(self) -> None:
        self.last_feedback = self.window.count

    def add(self, error: float, following: bool) -> None:
        """One sample's error. The goal settles once a full window in the following
        phase stayed within the tolerance."""
        if self.done:
            return
        w = self.window
        goal_step(self.ints, self.floats, w.ints, w.floats, float(error), bool(following))
        self.check(error)

    def check(self, error: float) -> None:
        """Finish the goal if its last sample (here or in a compiled loop) ended it."""
        if self.done or self.ints[G_DONE] == 0:
            return
        if self.ints[G_DONE] == DONE_SETTLED:
            self.finish('settled', error)
        else:
            self.finish(
                'timeout',
                error,
                f'timeout: max |error| {self.window.max_abs_error:.3g} m over the '
                f'last {self.window.samples} samples > tolerance {self.tolerance:g} m',
            )
