"""Fitting the paper's three measured relations (section 3.2), no rclpy.

- feed-forward element S (Fig. 5a): a monotone fit of the static x-u map,
  both staircase directions averaged, the saturated ends dropped;
- C_PV (Fig. 13): the least-squares gain of P1-P2 against u over the
  unsaturated range;
- Compensator D (Fig. 8, 12, eq. 3-4): the least-squares line of the
  amplitude of P1-P2 against the amplitude of x, whose intercept is the dead
  zone;
- the tracking feed-forward (the paper's future work): the inverse of the
  valve-to-position dynamics beyond S, fitted on sinusoids of 0.25-20 Hz.
Each fit says how well the data support it (residuals, standard errors) and
refuses (FitError) when they cannot: too few points, saturated, or not
monotone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import isotonic_regression
from scipy.signal import butter, filtfilt, lfilter

from .signals import fit_amplitude_relation


class FitError(ValueError):
    """The data cannot support the fit; the message says why."""


def isotonic_increasing(y: np.ndarray) -> np.ndarray:
    """Least-squares non-decreasing fit (scipy's pool-adjacent-violators)."""
    return isotonic_regression(np.asarray(y, dtype=float), increasing=True).x


@dataclass
class FeedforwardFit:
    position: np.ndarray  # [m] strictly increasing
    voltage: np.ndarray  # [V]
    hysteresis: float  # [m] max |x_up - x_down|
    saturated_below: float  # [V] stairs at or below are saturated (dropped)
    saturated_above: float  # [V]
    monotone_violation: float  # [m] largest decrease of the averaged map before the fit
    warnings: list = field(default_factory=list)


def fit_feedforward(
    u, x_up, x_down, resolution: float, min_points: int = 6, saturation_fraction: float = 0.1
) -> FeedforwardFit:
    """S from a staircase: u increasing; x at the end of each stair going up and down."""
    u = np.asarray(u, dtype=float)
    x_up, x_down = np.asarray(x_up, dtype=float), np.asarray(x_down, dtype=float)
    if not (u.size == x_up.size == x_down.size):
        raise FitError('the staircase branches differ in length')
    if u.size < min_points:
        raise FitError(f'{u.size} stairs; S needs at least {min_points}')
    if np.any(np.diff(u) <= 0):
        raise FitError('the staircase voltages must increase')
    x = 0.5 * (x_up + x_down)
    warnings = []
    drops = -np.diff(x)
    violation = float(max(0.0, drops.max()))
    if violation > 3 * resolution:
        warnings.append(
            f'the static map decreases by {violation * 1e6:.2f} um between stairs: '
            'not monotone beyond the encoder resolution; fitted monotone'
        )
    xm = isotonic_increasing(x)
    # saturation: a stair whose local gain is below a fraction of the largest
    gain = np.gradient(xm, u)
    live = gain >= saturation_fraction * gain.max()
    idx = np.nonzero(live)[0]
    if idx.size < min_points:
        raise FitError(
            f'only {idx.size} unsaturated stairs (gain above {saturation_fraction:g} of '
            f'the largest); S needs at least {min_points}: the map is saturated'
        )
    lo, hi = idx[0], idx[-1]
    keep_u, keep_x = u[lo : hi + 1], xm[lo : hi + 1]
    strictly = np.concatenate([[True], np.diff(keep_x) > 0])
    if strictly.sum() < min_points:
        raise FitError(f'fewer than {min_points} distinct positions after the monotone fit')
    return FeedforwardFit(
        keep_x[strictly],
        keep_u[strictly],
        float(np.max(np.abs(x_up - x_down))),
        float(u[lo - 1]) if lo > 0 else float('nan'),
        float(u[hi + 1]) if hi + 1 < u.size else float('nan'),
        violation,
        warnings,
    )


@dataclass
class GainFit:
    gain: float  # [V/Pa]
    stderr: float  # [V/Pa]
    residual_rms: float  # [Pa] of P1-P2 about the line
    points: int
    warnings: list = field(default_factory=list)


def fit_cpv(u, dp, u_range: tuple[float, float], min_points: int = 4) -> GainFit:
    """C_PV: the gain u/(P1-P2) of the line P1-P2 = k u through the origin, fitted
    over the stairs with u inside u_range (the unsaturated part)."""
    u, dp = np.asarray(u, dtype=float), np.asarray(dp, dtype=float)
    sel = (u >= u_range[0]) & (u <= u_range[1])
    if sel.sum() < min_points:
        raise FitError(
            f'{int(sel.sum())} stairs inside {u_range} V; C_PV needs at least {min_points}'
        )
    us, ps = u[sel], dp[sel]
    k = float(us @ ps / (us @ us))  # [Pa/V]
    if k <= 0.0:
        raise FitError(f'P1-P2 falls with u (slope {k:g} Pa/V): the valve or sensors are crossed')
    resid = ps - k * us
    dof = max(1, us.size - 1)
    k_err = float(np.sqrt(resid @ resid / dof / (us @ us)))
    warnings = []
    if k_err > 0.1 * k:
        warnings.append(
            f'P1-P2 is far from linear in u: C_PV stderr {100 * k_err / k:.0f} % of '
            'its value; consider the table form'
        )
    return GainFit(
        1.0 / k, k_err / k**2, float(np.sqrt(np.mean(resid**2))), int(us.size), warnings
    )


@dataclass
class CompensatorFit:
    slope: float  # [Pa/m]
    dead_zone: float  # [Pa] the step of eq. (4)
    slope_stderr: float
    dead_zone_stderr: float
    residual_rms: float  # [Pa]
    points: int
    warnings: list = field(default_factory=list)


def fit_compensator(x_amp, dp_amp, resolution: float, min_points: int = 4) -> CompensatorFit:
    """Eq. (3) from the amplitudes of small sinusoids: points where the mover
    moved (x amplitude above 3 counts) give the line; its intercept is the
    dead zone."""
    x_amp, dp_amp = np.asarray(x_amp, dtype=float), np.asarray(dp_amp, dtype=float)
    moving = x_amp > 3 * resolution
    if moving.sum() < min_points:
        raise FitError(
            f'only {int(moving.sum())} sinusoids moved the mover by more than 3 encoder '
            f'counts; eq. (3) needs at least {min_points}: use larger amplitudes'
        )
    fit = fit_amplitude_relation(x_amp, dp_amp, 3 * resolution)
    if fit.slope <= 0.0:
        raise FitError(f'the amplitude relation has a non-positive slope ({fit.slope:g} Pa/m)')
    warnings = []
    if fit.dead_zone < 0.0:
        warnings.append(f'negative dead zone ({fit.dead_zone:.0f} Pa) clipped to 0')
    if fit.slope_stderr > 0.1 * fit.slope:
        warnings.append(
            f'the slope is uncertain: stderr {100 * fit.slope_stderr / fit.slope:.0f} %'
        )
    return CompensatorFit(
        fit.slope,
        max(0.0, fit.dead_zone),
        fit.slope_stderr,
        fit.dead_zone_stderr,
        fit.residual_rms,
        fit.points,
        warnings,
    )


# creep times tried by the motion fit [s]: the rubber's relaxation, from quick to slow
CREEP_TIMES = (0.05, 0.1, 0.2, 0.3, 0.5, 1.0)


@dataclass
class MotionFit:
    velocity_gain: float  # [V/(m/s)]
    acceleration_gain: float  # [V/(m/s^2)]
    r2: float  # of u - S(x) explained
    points: int
    warnings: list
    creep_gain: float = 0.0  # [V/m] on x - x low-passed at creep_time
    creep_time: float = 0.2  # [s]
    frequencies: tuple = ()  # [Hz] of the sinusoids it was fitted on


def _low_pass(x, rate: float, tau: float) -> np.ndarray:
    """x through the first-order low-pass the controller runs (core.track's x_slow)."""
    pole = np.exp(-1.0 / (rate * tau))
    return lfilter([1.0 - pole], [1.0, -pole], x, zi=[pole * x[0]])[0]


def fit_motion_feedforward(recordings, feedforward) -> MotionFit:
    """The inverse of the valve-to-position dynamics beyond S, for the tracking
    feed-forward: least squares of u - S(x) on the creep deflection x - x_slow
    (x low-passed at the creep time, the best of CREEP_TIMES), the velocity and
    the acceleration of x, over every period but the first of each sinusoid
    ([(rate, u, x, frequency)], 0.25-20 Hz by the plan). u and x go through the
    same zero-phase low-pass (4 times the top frequency) before x is
    differentiated, so the quantised encoder gives usable derivatives and the
    relation between u and x is kept; each sinusoid is weighted by its spread,
    so the fast ones, whose voltage is mostly dynamics, count as much as the slow.
    ``feedforward`` is S, position -> voltage."""
    top = max((f for *_, f in recordings), default=0.0)
    prepared = []
    for rate, u, x, f in recordings:
        u, x = np.asarray(u, dtype=float), np.asarray(x, dtype=float)
        cut = min(4.0 * max(top, 1.0), 0.4 * rate)
        b, a = butter(2, cut / (0.5 * rate))
        # the zero-phase filter's edges are not the signal's: five of its time
        # constants are left out at the end (the first period is, as transient)
        edge = int(math.ceil(5.0 * rate / cut))
        if x.size <= int(round(rate / f)) + edge + 10:
            continue  # nothing left to fit past the first period
        xf, uf = filtfilt(b, a, x), filtfilt(b, a, u)
        v = np.gradient(xf, 1.0 / rate)
        acc = np.gradient(v, 1.0 / rate)
        sl = slice(int(round(rate / f)), x.size - edge)
        y = uf[sl] - feedforward(xf[sl])
        weight = 1.0 / max(float(np.std(y)), 1e-12)
        prepared.append((rate, xf, v[sl], acc[sl], y, sl, weight))
    if not prepared or sum(p[4].size for p in prepared) < 100:
        raise FitError('no motion sinusoid was recorded: the tracking feed-forward needs one')
    best = None
    for tau in CREEP_TIMES:
        m = np.vstack(
            [
                np.column_stack([(xf - _low_pass(xf, rate, tau))[sl], v, acc]) * w
                for rate, xf, v, acc, _, sl, w in prepared
            ]
        )
        y = np.concatenate([p[4] * p[6] for p in prepared])
        sol, *_ = np.linalg.lstsq(m, y, rcond=None)
        r2 = 1.0 - float(np.var(y - m @ sol) / np.var(y)) if np.var(y) > 0 else 0.0
        if best is None or r2 > best[2]:
            best = (tau, sol, r2, y.size)
    tau, sol, r2, points = best
    warnings = []
    if r2 < 0.5:
        warnings.append(
            f'the motion feed-forward explains {100 * r2:.0f} % of u - S(x) only (r2 < 0.5)'
        )
    creep, kv, ka = (float(c) for c in sol)
    if creep < 0:
        warnings.append(f'the creep gain came out negative ({creep:.3g} V/m); set to 0')
        creep = 0.0
    if kv < 0:
        warnings.append(f'the velocity gain came out negative ({kv:.3g} V/(m/s)); set to 0')
        kv = 0.0
    freqs = tuple(sorted({float(f) for *_, f in recordings}))
    return MotionFit(kv, ka, r2, int(points), warnings, creep, tau, freqs)
