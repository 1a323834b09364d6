"""Trajectories for the tracking controller (the paper's future work), no rclpy.

A ``TrajectorySpec`` (the fields of pam_msgs/Trajectory) becomes a
``Reference``: the reference position, velocity and acceleration at every
sample of the loop, built once and checked as a whole before anything
moves. Forms:

- ``samples``: given (time, position) pairs, a shape-preserving cubic
  (PCHIP) between them, checked against the limits;
- ``point_to_point``: a trapezoidal velocity profile (velocity and
  acceleration limited) smoothed by a moving average of a_max / j_max, which
  limits the jerk and keeps both limits and both end points;
- ``ramp``: the same at a constant commanded speed;
- ``sine``: offset + amplitude sin(2 pi f t) for ``cycles`` periods.

Every reference starts where the mover is: when its first position is
elsewhere, a point-to-point lead-in (within the limits) is put in front.
After its end the last position is held for ``hold_time`` (the positioning
law's sub-micrometre hold), and the run is judged (``TrajectoryRun``): RMS
and max tracking error over the trajectory, the final error, and the time
from the end until |error| stays below 1 um.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np
from scipy.interpolate import PchipInterpolator

from . import core

KINDS = ('samples', 'point_to_point', 'ramp', 'sine')
LEAD_IN_TOLERANCE = 1.0e-6  # [m] a start closer than this to the mover needs no lead-in
LEAD_IN_SHARE = 0.25  # of the velocity and acceleration limits, for the lead-in
SETTLED = 1.0e-6  # [m] settle_time: |error| below this to the end of the hold
MAX_SAMPLES = 100_000  # given samples


class TrajectoryError(ValueError):
    """A trajectory that is refused, with what is wrong and what is accepted."""


@dataclass(frozen=True)
class TrajectorySpec:
    kind: str
    times: tuple = ()
    positions: tuple = ()
    end_position: float = 0.0
    max_velocity: float = 0.0
    max_acceleration: float = 0.0
    max_jerk: float = 0.0
    offset: float = 0.0
    amplitude: float = 0.0
    frequency: float = 0.0
    cycles: float = 0.0
    hold_time: float = 0.0

    @classmethod
    def from_msg(cls, msg) -> TrajectorySpec:
        return cls(
            kind=msg.kind,
            times=tuple(msg.times),
            positions=tuple(msg.positions),
            end_position=msg.end_position,
            max_velocity=msg.max_velocity,
            max_acceleration=msg.max_acceleration,
            max_jerk=msg.max_jerk,
            offset=msg.offset,
            amplitude=msg.amplitude,
            frequency=msg.frequency,
            cycles=msg.cycles,
            hold_time=msg.hold_time,
        )


@dataclass(frozen=True)
class Limits:
    position_min: float
    position_max: float
    max_velocity: float
    max_acceleration: float
    max_jerk: float
    max_duration: float

    @classmethod
    def of(cls, config) -> Limits:
        t = config.tracking
        return cls(
            config.position_min,
            config.position_max,
            t.max_velocity,
            t.max_acceleration,
            t.max_jerk,
            t.max_duration,
        )


@dataclass
class Reference:
    rate: float
    x: np.ndarray  # [m] per sample, lead-in and trajectory (the hold is not in it)
    v: np.ndarray  # [m/s]
    a: np.ndarray  # [m/s^2]
    lead_in: int  # samples of lead-in at the start of x
    hold: int  # samples the last position is held and judged after x
    kind: str = ''

    @property
    def duration(self) -> float:
        return self.x.size / self.rate


APPROACH_VELOCITY = 0.5e-3  # [m/s] an experiment's approach to its start
APPROACH_ACCELERATION = 5.0e-3  # [m/s^2]


def approach(start: float, limits: Limits, hold: float) -> TrajectorySpec:
    """A slow point-to-point move to ``start`` (from wherever the mover is: a
    reference starts there), then held ``hold`` seconds: how a trajectory
    experiment brings the mover to its start under control. Slow on purpose
    (0.5 mm/s, the slowest ramp of the protocol): at 1 kHz a quicker approach
    left the 1 kHz loop tens of um off when the case began."""
    return TrajectorySpec(
        'point_to_point',
        end_position=start,
        max_velocity=min(APPROACH_VELOCITY, limits.max_velocity),
        max_acceleration=min(APPROACH_ACCELERATION, limits.max_acceleration),
        max_jerk=LEAD_IN_SHARE * limits.max_jerk,
        hold_time=hold,
    )


def point_to_point(x0, x1, v_max, a_max, j_max, rate) -> np.ndarray:
    """Positions at ``rate`` from x0 to x1 (both included), limits respected."""
    d = abs(x1 - x0)
    if d == 0.0:
        return np.array([x0])
    sign = 1.0 if x1 > x0 else -1.0
    t_acc = v_max / a_max
    if a_max * t_acc**2 > d:  # a triangle: v_max never reached
        t_acc = math.sqrt(d / a_max)
        v_peak = a_max * t_acc
        t_cruise = 0.0
    else:
        v_peak = v_max
        t_cruise = (d - a_max * t_acc**2) / v_max
    total = 2 * t_acc + t_cruise
    t = np.arange(int(math.ceil(total * rate)) + 1) / rate
    s = np.where(
        t < t_acc,
        0.5 * a_max * t**2,
        np.where(
            t < t_acc + t_cruise,
            0.5 * a_max * t_acc**2 + v_peak * (t - t_acc),
            d - 0.5 * a_max * np.clip(total - t, 0.0, None) ** 2,
        ),
    )
    s = np.clip(s, 0.0, d)
    s[-1] = d
    # the moving average of a_max / j_max limits the jerk to j_max
    n = max(1, int(round(a_max / j_max * rate)))
    if n > 1:
        padded = np.concatenate([np.zeros(n - 1), s, np.full(n - 1, d)])
        s = np.convolve(padded, np.ones(n) / n, mode='valid')
    return x0 + sign * s


def build_reference(spec: TrajectorySpec, rate: float, start: float, limits: Limits) -> Reference:
    """The reference at every sample, or TrajectoryError with the reason."""
    if spec.kind not in KINDS:
        raise TrajectoryError(f'trajectory kind {spec.kind!r} is not one of {list(KINDS)}')
    numbers = [
        spec.end_position,
        spec.max_velocity,
        spec.max_acceleration,
        spec.max_jerk,
        spec.offset,
        spec.amplitude,
        spec.frequency,
        spec.cycles,
        spec.hold_time,
    ]
    if not all(math.isfinite(v) for v in numbers):
        raise TrajectoryError('every number of a trajectory must be finite')
    for name in ('max_velocity', 'max_acceleration', 'max_jerk', 'hold_time'):
        if getattr(spec, name) < 0.0:
            raise TrajectoryError(f'{name} {getattr(spec, name)!r} must be >= 0 (0: the default)')
    v_max = _limit(spec.max_velocity, limits.max_velocity, 'max_velocity', 'm/s')
    a_max = _limit(spec.max_acceleration, limits.max_acceleration, 'max_acceleration', 'm/s^2')
    j_max = _limit(spec.max_jerk, limits.max_jerk, 'max_jerk', 'm/s^3')
    hold = spec.hold_time if spec.hold_time > 0.0 else 1.0

    exact = None  # the body's own (v, a) where the form gives them exactly
    if spec.kind == 'samples':
        body, exact = _from_samples(spec, rate, limits)
    elif spec.kind in ('point_to_point', 'ramp'):
        if spec.kind == 'ramp' and spec.max_velocity <= 0.0:
            raise TrajectoryError('a ramp needs its speed: max_velocity > 0 [m/s]')
        _inside(spec.end_position, limits, 'end_position')
        body = point_to_point(start, spec.end_position, v_max, a_max, j_max, rate)
    else:
        if not (spec.frequency > 0.0 and spec.cycles > 0.0 and spec.amplitude >= 0.0):
            raise TrajectoryError(
                'a sine needs frequency > 0 [Hz], cycles > 0, amplitude >= 0 [m]'
            )
        for edge in (spec.offset - spec.amplitude, spec.offset + spec.amplitude):
            _inside(edge, limits, 'offset +/- amplitude')
        w = 2.0 * math.pi * spec.frequency
        for what, value, limit, unit, power in (
            ('velocity', w * spec.amplitude, limits.max_velocity, 'm/s', 1),
            ('acceleration', w * w * spec.amplitude, limits.max_acceleration, 'm/s^2', 2),
        ):
            if value > limit * 1.0001:
                # what the sine may be: the amplitude at this frequency, or the frequency
                most_amplitude = limit / w**power
                most_frequency = (limit / spec.amplitude) ** (1.0 / power) / (2.0 * math.pi)
                raise TrajectoryError(
                    f'the sine\'s peak {what} {value:.4g} {unit} (amplitude x (2 pi f)'
                    f'{"^2" if power == 2 else ""}) exceeds tracking.max_{what} {limit:g} '
                    f'{unit}: at {spec.frequency:g} Hz the amplitude may be up to '
                    f'{most_amplitude:.3g} m, or at this amplitude the frequency up to '
                    f'{most_frequency:.3g} Hz'
                )
        t = np.arange(int(round(spec.cycles / spec.frequency * rate)) + 1) / rate
        body = spec.offset + spec.amplitude * np.sin(w * t)
    _inside(start, limits, 'the start (the mover)')
    lead = np.zeros(0)
    if abs(body[0] - start) > LEAD_IN_TOLERANCE:
        # gently, at a quarter of the limits: the lead-in is not what the user asked for
        lead = point_to_point(
            start, body[0], LEAD_IN_SHARE * v_max, LEAD_IN_SHARE * a_max, j_max, rate
        )[:-1]
    x = np.concatenate([lead, body])
    if x.size / rate > limits.max_duration:
        raise TrajectoryError(
            f'the trajectory lasts {x.size / rate:.1f} s (lead-in included), more than '
            f'tracking.max_duration {limits.max_duration:g} s'
        )
    # the sine's and the samples' interpolant's own derivatives are exact; the
    # other forms' follow from x
    v = np.gradient(x, 1.0 / rate) if x.size > 1 else np.zeros(1)
    a = np.gradient(v, 1.0 / rate) if x.size > 1 else np.zeros(1)
    if spec.kind == 'sine':
        tb = np.arange(body.size) / rate
        exact = (spec.amplitude * w * np.cos(w * tb), -spec.amplitude * w * w * np.sin(w * tb))
    if exact is not None:
        v[lead.size :], a[lead.size :] = exact
    return Reference(rate, x, v, a, lead.size, max(1, int(round(hold * rate))), spec.kind)


def _limit(asked, limit, name, unit):
    if asked == 0.0:
        return limit
    if asked > limit * 1.0001:
        raise TrajectoryError(
            f'{name} {asked:g} {unit} exceeds the controller\'s limit {limit:g} {unit} '
            f'(tracking.{name})'
        )
    return asked


def _inside(x, limits: Limits, what: str):
    if not limits.position_min <= x <= limits.position_max:
        raise TrajectoryError(
            f'{what} {x:g} m is outside the working range '
            f'[{limits.position_min:g}, {limits.position_max:g}] m'
        )


def _from_samples(spec, rate, limits) -> np.ndarray:
    t = np.asarray(spec.times, dtype=float)
    x = np.asarray(spec.positions, dtype=float)
    if t.size == 0 or x.size == 0:
        raise TrajectoryError('an empty trajectory: give times[] and positions[]')
    if t.size != x.size:
        raise TrajectoryError(f'times has {t.size} entries but positions has {x.size}')
    if t.size > MAX_SAMPLES:
        raise TrajectoryError(f'{t.size} samples: at most {MAX_SAMPLES} are accepted')
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(x))):
        raise TrajectoryError('every time and position must be finite')
    if t[0] < 0.0:
        raise TrajectoryError(f'times start at {t[0]:g} s: they count from 0 s')
    bad = np.nonzero(np.diff(t) <= 0.0)[0]
    if bad.size:
        i = int(bad[0]) + 1
        raise TrajectoryError(
            f'times must increase strictly: times[{i}] = {t[i]:g} s does not exceed '
            f'times[{i - 1}] = {t[i - 1]:g} s'
        )
    for i in (int(np.argmin(x)), int(np.argmax(x))):
        _inside(x[i], limits, f'positions[{i}]')
    if t[-1] > limits.max_duration:
        raise TrajectoryError(
            f'the trajectory lasts {t[-1]:g} s, more than tracking.max_duration '
            f'{limits.max_duration:g} s'
        )
    if t.size > 1:
        v = np.diff(x) / np.diff(t)
        i = int(np.argmax(np.abs(v)))
        if abs(v[i]) > limits.max_velocity * 1.0001:
            raise TrajectoryError(
                f'between samples {i} and {i + 1} the velocity is {v[i]:.4g} m/s, beyond '
                f'tracking.max_velocity {limits.max_velocity:g} m/s'
            )
        if t.size > 2:
            acc = np.diff(v) / (0.5 * (t[2:] - t[:-2]))
            i = int(np.argmax(np.abs(acc)))
            if abs(acc[i]) > limits.max_acceleration * 1.0001:
                raise TrajectoryError(
                    f'at sample {i + 1} the acceleration is {acc[i]:.4g} m/s^2, beyond '
                    f'tracking.max_acceleration {limits.max_acceleration:g} m/s^2'
                )
    grid = t[0] + np.arange(int(math.floor((t[-1] - t[0]) * rate)) + 1) / rate
    if t.size < 2:
        return np.interp(grid, t, x), None
    # between the samples a shape-preserving cubic (PCHIP): local, it never leaves
    # the samples' range (a spline through sparse samples swung millimetres away
    # between them), and its velocity is continuous and its acceleration bounded,
    # where straight lines asked the feed-forward for an acceleration spike at
    # every sample. It may be faster than the samples' secants (up to 3x at a
    # sharp corner), so its velocity is checked too (2 % is given for a smooth
    # curve sampled right at the limit); its acceleration, piecewise linear, is
    # only as good as the samples' spacing, which the check above bounds
    curve = PchipInterpolator(t, x)
    x_grid, v, a = curve(grid), curve(grid, 1), curve(grid, 2)
    i = int(np.argmax(np.abs(v)))
    if abs(v[i]) > 1.02 * limits.max_velocity:
        raise TrajectoryError(
            f'between the samples the interpolated velocity reaches {v[i]:.4g} m/s at '
            f't = {grid[i]:.4g} s, beyond tracking.max_velocity {limits.max_velocity:g} m/s '
            '(a sharp corner in the positions: sample it more finely or more slowly)'
        )
    return x_grid, (v, a)


@dataclass
class TrajectoryResult:
    outcome: str  # 'done', 'preempted', 'canceled', 'fault', 'rejected'
    rms_error: float  # [m]
    max_error: float  # [m]
    final_error: float  # [m]
    settle_time: float  # [s]; -1: never below SETTLED to the end of the hold
    duration: float  # [s]
    message: str

    @property
    def success(self) -> bool:
        return self.outcome == 'done'


# A run's state lives in arrays that a host's compiled loop steps as well
# (trajectory_before/after_step, in the same order as ControllerLoop.on_sample),
# so that a hosted loop follows a trajectory without the interpreter and both
# paths share one count. TI_*: ints, TF_*: floats.
TI_ACTIVE, TI_K, TI_N, TI_HOLD, TI_LAST_ABOVE, TI_FEEDBACK_EVERY, TI_FEEDBACK_DUE = range(7)
TI_FINISHED = 7  # the hold has ended: the host finishes the run ('done')
N_TI = 8
TF_SUM_SQ, TF_MAX_ABS, TF_LAST_ERROR = range(3)
N_TF = 3


@numba.njit(cache=True, nogil=True)
def trajectory_before_step(ti, tf, refs, cfg, cs, s_x, s_u):
    """This sample's reference (core.track), while the run's reference lasts;
    before the law's step."""
    k = ti[TI_K]
    if ti[TI_ACTIVE] != 0 and ti[TI_FINISHED] == 0 and k < ti[TI_N]:
        core.track(cfg, cs, refs[0, k], refs[1, k], refs[2, k], s_x, s_u)


@numba.njit(cache=True, nogil=True)
def trajectory_after_step(ti, tf, refs, cfg, cs, s_x, s_u):
    """The sample's x_ref - x into the run's figures; at the reference's end the
    positioning law holds its last x_r (core.end_tracking). 1 when the hold has
    ended (the host finishes the run), else 0. A sample that tripped is not
    counted: the host ends the run in FAULT."""
    if ti[TI_ACTIVE] == 0 or ti[TI_FINISHED] != 0 or cs[core.K_PHASE] == core.PHASE_FAULT:
        return 0
    error = cs[core.K_ERROR]
    n = ti[TI_N]
    k = ti[TI_K]
    tf[TF_LAST_ERROR] = error
    if k < n:
        tf[TF_SUM_SQ] += error * error
        tf[TF_MAX_ABS] = max(tf[TF_MAX_ABS], abs(error))
    elif abs(error) >= SETTLED:
        ti[TI_LAST_ABOVE] = k - n
    k += 1
    ti[TI_K] = k
    if k % ti[TI_FEEDBACK_EVERY] == 0:
        # latched until the interface sent it: it looks on a timer, not every sample
        ti[TI_FEEDBACK_DUE] = 1
    if k == n:
        core.end_tracking(cfg, cs, s_x, s_u)
    if k >= n + ti[TI_HOLD]:
        ti[TI_FINISHED] = 1
        return 1
    return 0


def idle_trajectory_arrays() -> tuple:
    """The arrays of no run (what a compiled loop is given while none is in flight)."""
    return np.zeros(N_TI, dtype=np.int64), np.zeros(N_TF), np.zeros((3, 1))


class TrajectoryRun:
    """One reference being followed, sample by sample, and how well. Its count
    and figures are the arrays ``ints``, ``floats`` (TI_*, TF_*), stepped by
    ``before_step`` / ``after_step`` here or by a host's compiled loop; a run
    is a key of the action's handles (identity)."""

    def __init__(self, ref: Reference, feedback_every: int = 100):
        self.ref = ref
        self.result: TrajectoryResult | None = None
        self.refs = np.ascontiguousarray(np.vstack((ref.x, ref.v, ref.a)), dtype=np.float64)
        self.ints = np.zeros(N_TI, dtype=np.int64)
        self.floats = np.zeros(N_TF)
        self.ints[TI_ACTIVE] = 1
        self.ints[TI_N] = ref.x.size
        self.ints[TI_HOLD] = ref.hold
        self.ints[TI_LAST_ABOVE] = -1  # last hold sample with |e| >= SETTLED
        self.ints[TI_FEEDBACK_EVERY] = max(1, int(feedback_every))

    def kernel_arrays(self) -> tuple:
        return self.ints, self.floats, self.refs

    def before_step(self, ctrl) -> None:
        """This sample's reference into ``ctrl`` (a Controller), before its step."""
        trajectory_before_step(
            self.ints, self.floats, self.refs, ctrl._cfg, ctrl.state, *ctrl._tables[:2]
        )

    def after_step(self, ctrl) -> bool:
        """The sample just stepped, counted; True when the run's hold has ended."""
        return bool(
            trajectory_after_step(
                self.ints, self.floats, self.refs, ctrl._cfg, ctrl.state, *ctrl._tables[:2]
            )
        )

    @property
    def k(self) -> int:
        """Samples so far (reference, then hold)."""
        return int(self.ints[TI_K])

    @property
    def tracking(self) -> bool:
        return self.k < self.ref.x.size

    @property
    def finished(self) -> bool:
        """The hold has ended (the host finishes the run 'done')."""
        return bool(self.ints[TI_FINISHED])

    @property
    def done(self) -> bool:
        return self.result is not None

    @property
    def feedback_due(self) -> bool:
        return bool(self.ints[TI_FEEDBACK_DUE])

    @feedback_due.setter
    def feedback_due(self, due: bool) -> None:
        self.ints[TI_FEEDBACK_DUE] = int(due)

    @property
    def last_error(self) -> float:
        return float(self.floats[TF_LAST_ERROR])

    @property
    def max_abs(self) -> float:
        return float(self.floats[TF_MAX_ABS])

    @property
    def progress(self) -> float:
        return min(1.0, self.k / max(1, self.ref.x.size))

    @property
    def rms(self) -> float:
        return math.sqrt(float(self.floats[TF_SUM_SQ]) / max(1, min(self.k, self.ref.x.size)))

    def finish(self, outcome: str, message: str = '') -> TrajectoryResult:
        if self.result is None:
            self.ints[TI_ACTIVE] = 0  # a compiled loop steps it no further
            rate = self.ref.rate
            k, last_above = self.k, int(self.ints[TI_LAST_ABOVE])
            settle = -1.0
            if k >= self.ref.x.size + self.ref.hold:
                settle = (last_above + 1) / rate
                if last_above + 1 >= self.ref.hold:
                    settle = -1.0
            self.result = TrajectoryResult(
                outcome,
                self.rms,
                self.max_abs,
                self.last_error,
                settle,
                self.ref.duration,
                message or outcome,
            )
        return self.result
