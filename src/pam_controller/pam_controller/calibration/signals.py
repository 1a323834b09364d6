"""Open-loop experiments and their analysis (paper section 2.3, Fig. 4-8), no rclpy.

The signals of the design procedure (section 3.2): what to command, and what
to read off the response. They serve the rig through the topics and any
simulator alike, so this module knows nothing of either.

- ``staircase``: u in steps, up then down (Fig. 4, 5: static maps, hysteresis)
- ``sinusoid``: offset + amplitude sin(2 pi f t) (Fig. 6-8)
- ``static_map``: settled x and P1-P2 at the end of each stair
- ``step_metrics``: overshoot and reversals of a step response (T2)
- ``fundamental_amplitude``: amplitude at the drive frequency (lock-in), robust
  to the sensors' quantisation; ``fit_amplitude_relation`` fits eq. (3).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from pam_common.recording import Recording

__all__ = [
    'Recording',
    'staircase',
    'sinusoid',
    'static_map',
    'step_metrics',
    'fundamental_amplitude',
    'AmplitudeFit',
    'fit_amplitude_relation',
]


# --- inputs -------------------------------------------------------------------
def staircase(
    levels, dwell: float, rate: float, both_ways: bool = True, lead_in: int = 0
) -> np.ndarray:
    """u holding each level for ``dwell`` s; up then back down when both_ways.

    lead_in extra stairs at the first level come first, so that a rig that
    creeps has reached that end of its stroke before the first measured stair
    (static_map(..., lead_in) drops them).
    """
    levels = np.asarray(levels, dtype=float)
    if both_ways:
        levels = np.concatenate([levels, levels[-2::-1]])
    levels = np.concatenate([np.repeat(levels[:1], lead_in), levels])
    n = int(round(dwell * rate))
    return np.repeat(levels, n)


def sinusoid(
    offset: float, amplitude: float, frequency: float, duration: float, rate: float
) -> np.ndarray:
    t = np.arange(int(round(duration * rate))) / rate
    return offset + amplitude * np.sin(2.0 * np.pi * frequency * t)


# --- analysis -----------------------------------------------------------------
def static_map(rec: Recording, dwell: float, settle_fraction: float = 0.5, lead_in: int = 0):
    """(u, x, P1-P2) per stair, averaged over the last part of each dwell;
    the first lead_in stairs (see staircase) are dropped."""
    n = int(round(dwell * rec.rate))
    stairs = rec.u.size // n
    keep = max(1, int(n * (1.0 - settle_fraction)))
    u = rec.u[: stairs * n].reshape(stairs, n)[lead_in:, 0]
    x = rec.x[: stairs * n].reshape(stairs, n)[lead_in:, -keep:].mean(axis=1)
    dp = rec.dp[: stairs * n].reshape(stairs, n)[lead_in:, -keep:].mean(axis=1)
    return u, x, dp


def step_metrics(x: np.ndarray, resolution: float) -> dict:
    """Overshoot and reversals of one step response, x from before the step onwards.

    overshoot: how far x goes beyond its last value (by more than one count),
    as a fraction of the step; reversals: changes of direction larger than two encoder counts
    (vibration shows as many).
    """
    x0, xf = x[0], x[-1]
    span = xf - x0
    if abs(span) < 3 * resolution:
        return dict(step=span, overshoot=0.0, reversals=0)
    s = np.sign(span)
    # beyond the final value by more than one count (the encoder's own jitter)
    overshoot = max(0.0, (np.max(s * x) - s * xf - resolution) / abs(span))
    # reversals with hysteresis of two counts
    reversals, direction, extreme = 0, 0, x[0]
    for v in x:
        if direction >= 0 and v < extreme - 2 * resolution:
            reversals += direction > 0
            direction, extreme = -1, v
        elif direction <= 0 and v > extreme + 2 * resolution:
            reversals += direction < 0
            direction, extreme = 1, v
        elif (direction >= 0 and v > extreme) or (direction <= 0 and v < extreme):
            extreme = v
    return dict(step=span, overshoot=overshoot, reversals=reversals)


def fundamental_amplitude(signal: np.ndarray, frequency: float, rate: float) -> float:
    """Amplitude of the component at ``frequency`` over whole periods (lock-in)."""
    period = int(round(rate / frequency))
    n = (signal.size // period) * period
    if n == 0:
        raise ValueError('the record is shorter than one period of the drive')
    s = signal[-n:] - np.mean(signal[-n:])
    t = np.arange(n) / rate
    c = 2.0 * np.mean(s * np.cos(2 * np.pi * frequency * t))
    d = 2.0 * np.mean(s * np.sin(2 * np.pi * frequency * t))
    return float(np.hypot(c, d))


@dataclass
class AmplitudeFit:
    """Eq. (3): amp(P1-P2) = slope * amp(x) + dead_zone, least squares."""

    slope: float  # [Pa/m]
    dead_zone: float  # [Pa]
    slope_stderr: float
    dead_zone_stderr: float
    residual_rms: float  # [Pa]
    points: int


def fit_amplitude_relation(x_amp, dp_amp, min_x_amp: float = 0.0) -> AmplitudeFit:
    """Least-squares line through the points with x amplitude above min_x_amp."""
    x_amp = np.asarray(x_amp, dtype=float)
    dp_amp = np.asarray(dp_amp, dtype=float)
    sel = x_amp > min_x_amp
    if sel.sum() < 3:
        raise ValueError(
            f'{int(sel.sum())} points move the mover by more than {min_x_amp:g} m; '
            'a line needs at least 3'
        )
    a = np.vstack([x_amp[sel], np.ones(sel.sum())]).T
    coef, res, _, _ = np.linalg.lstsq(a, dp_amp[sel], rcond=None)
    resid = dp_amp[sel] - a @ coef
    dof = max(1, sel.sum() - 2)
    cov = np.linalg.inv(a.T @ a) * (resid @ resid) / dof
    return AmplitudeFit(
        float(coef[0]),
        float(coef[1]),
        float(np.sqrt(cov[0, 0])),
        float(np.sqrt(cov[1, 1])),
        float(np.sqrt(np.mean(resid**2))),
        int(sel.sum()),
    )
