"""Closed loop offline: the pam_sim plant and the controller in one compiled loop.

Runs the positioning protocol of the paper (section 4, design section 6) for
many runs at once -- different targets and seeds per run -- in parallel over
the machine's cores. Each run is the same code path as a single run, so a
batch gives, run for run, the single-run result. No rclpy.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from pam_controller import core
from pam_controller.config import ControllerConfig
from pam_sim import model as plant_model
from pam_sim.params import PlantParams, steps_per_period

# the probe vector: what the design procedure's checks do to a run
P_DELAY = 0  # extra samples of command delay
P_GAIN_SCALE = 1  # factor on the feedback part of the command
P_DIST_KIND = 2  # 0 none, 1 step, 2 pulse, 3 sinusoid
P_DIST_T0 = 3  # sample it starts at
P_DIST_FORCE = 4  # [N] on the mover
P_DIST_LEN = 5  # pulse length [samples]
P_DIST_W = 6  # sinusoid: angular frequency [rad per sample]
P_STALL_T0 = 7  # sample the host's first stall starts at (stalls: the valve holds its command)
P_STALL_LEN = 8  # stall length [samples]; 0: no stall
P_STALL_EVERY = 9  # a stall again every this many samples; 0: once
# samples into a stall after which the valve takes the last applied command's hold
# voltage (core.hold_voltage, as sim_node and driver_node do: command_hold_after)
P_STALL_HOLD_AFTER = 10
N_PROBE = 11
STALL_HOLD_AFTER = 3  # the executors' default
DISTURBANCES = {'none': 0, 'step': 1, 'pulse': 2, 'sine': 3}


@numba.njit(cache=True)
def _stalled(probe, k):
    """True while the host is stalled at sample k: the loop computes its answers
    late (it catches up on the samples it missed), none reaches the valve."""
    n = probe[P_STALL_LEN]
    t0 = probe[P_STALL_T0]
    if n <= 0.0 or k < t0:
        return False
    every = probe[P_STALL_EVERY]
    since = k - t0
    if every > 0.0:
        since = since % every
    return since < n


@numba.njit(cache=True)
def _disturbance(probe, k):
    kind = probe[P_DIST_KIND]
    t0 = probe[P_DIST_T0]
    if kind == 0.0 or k < t0:
        return 0.0
    if kind == 1.0:
        return probe[P_DIST_FORCE]
    if kind == 2.0:
        return probe[P_DIST_FORCE] if k < t0 + probe[P_DIST_LEN] else 0.0
    return probe[P_DIST_FORCE] * np.sin(probe[P_DIST_W] * (k - t0))


# a program's operations on one sample (bits, applied in this order before the
# sample is measured): the end of a reference, a reference sample, a target
OP_END_TRACKING, OP_TRACK, OP_SET_TARGET = 1, 2, 4
NO_PROGRAM = np.zeros(0, dtype=np.int64)
NO_VALUES = np.zeros(0)


@numba.njit(cache=True)
def closed_loop(
    p,
    n_sub,
    cfg,
    s_x,
    s_u,
    d_x,
    d_p,
    cpv_p,
    cpv_u,
    x0,
    seed,
    n_samples,
    target,
    step_sample,
    ops,
    ref_x,
    ref_v,
    ref_a,
    probe,
    win_start,
    win_end,
    decimate,
    trace,
    x_out,
    u_out,
):
    """The one closed loop offline: the plant from rest at ``x0`` holding x0, the
    law on every encoder sample, the command held one period. What the loop is
    told: ``target`` from ``step_sample`` on (positioning; -1: never) and the
    program ``ops[k]`` with ``ref_*[k]`` (tracking: OP_* bits per sample; empty:
    none). ``probe``: delay, gain scale and disturbance (make_probe). Judged:
    max |target - x| and half its range over [win_start, win_end); every
    ``decimate``-th sample into ``trace``; every sample's measured x and command
    into ``x_out``/``u_out`` when they are not empty. Returns (max |e|, half
    range, target - x_true at the end, the final phase, the reach's residual |e|
    (K_REACH_LEFT), the corrected reaches of the target (K_REACH_CORRECTED))."""
    st = np.zeros(plant_model.N_STATE)
    rng = np.zeros(2, dtype=np.uint64)
    plant_model.reset(p, st, rng, x0, 0.0, seed)
    cs = np.zeros(core.N_STATE)
    res = p[plant_model.ENC_RES]
    # hold the start position until told otherwise (the paper's runs start at rest)
    core.set_target(cfg, cs, x0, s_x, s_u)
    max_err = 0.0
    err_min = 1e9
    err_max = -1e9
    # the answer's delay [samples]: whole samples queue the command; a fraction
    # keeps the previous command for that part of the period (an answer that
    # reaches the valve mid-period, as through the topics), in plant steps
    delay = int(probe[P_DELAY])
    late_steps = int(round((probe[P_DELAY] - delay) * n_sub))
    if late_steps >= n_sub:
        delay, late_steps = delay + 1, 0
    scale = probe[P_GAIN_SCALE]
    held = np.zeros(delay + 1)  # the commands of the last delay samples
    held_hold = np.zeros(delay + 1)  # and their hold voltages
    u_applied = 0.0  # the command the valve holds from the last period
    hold_applied = 0.0  # its hold voltage
    hold_after = int(probe[P_STALL_HOLD_AFTER])
    stalled_for = 0  # samples into the current stall
    n_ops = ops.shape[0]
    keep = x_out.shape[0] > 0
    for k in range(n_samples):
        if k == step_sample:
            core.set_target(cfg, cs, target, s_x, s_u)
        if k < n_ops and ops[k] != 0:
            op = ops[k]
            if op & OP_END_TRACKING:
                core.end_tracking(cfg, cs, s_x, s_u)
            if op & OP_TRACK:
                core.track(cfg, cs, ref_x[k], ref_v[k], ref_a[k], s_x, s_u)
            if op & OP_SET_TARGET:
                core.set_target(cfg, cs, ref_x[k], s_x, s_u)
        st[plant_model.S_F_EXT] = _disturbance(probe, k)
        x_meas = plant_model.encoder_counts(p, st) * res
        u = core.step(cfg, cs, x_meas, s_x, s_u, d_x, d_p, cpv_p, cpv_u)
        hold = core.hold_voltage(cfg, cs, cpv_p, cpv_u)
        if scale != 1.0:
            # the loop gain raised: the feedback part of the command scaled
            lim = cfg[core.C_U_LIMIT]
            u = min(max(cs[core.K_U_FF] + scale * (u - cs[core.K_U_FF]), -lim), lim)
            hold = min(max(cs[core.K_U_FF] + scale * (hold - cs[core.K_U_FF]), -lim), lim)
        if delay > 0:
            # extra samples of command delay: apply what was computed delay samples ago
            held[k % (delay + 1)] = u
            held_hold[k % (delay + 1)] = hold
            u = held[(k + 1) % (delay + 1)] if k >= delay else 0.0
            hold = held_hold[(k + 1) % (delay + 1)] if k >= delay else 0.0
        if _stalled(probe, k):
            # the valve holds what it had before the stall, and after hold_after
            # samples without an answer that command's hold voltage
            stalled_for += 1
            if hold_after > 0 and stalled_for >= hold_after:
                u = hold_applied
            else:
                u = u_applied
            hold = hold_applied
        else:
            stalled_for = 0
        if win_start <= k < win_end:
            e = target - x_meas
            if abs(e) > max_err:
                max_err = abs(e)
            if e < err_min:
                err_min = e
            if e > err_max:
                err_max = e
        if decimate > 0 and k % decimate == 0:
            j = k // decimate
            trace[j, 0] = st[plant_model.S_X]
            trace[j, 1] = x_meas
            trace[j, 2] = u
            trace[j, 3] = st[plant_model.S_P1] - st[plant_model.S_P2]
            trace[j, 4] = cs[core.K_PHASE]
        if keep:
            x_out[k] = x_meas
            u_out[k] = u
        if late_steps > 0:
            plant_model.advance(p, st, rng, u_applied, late_steps)
            plant_model.advance(p, st, rng, u, n_sub - late_steps)
        else:
            plant_model.advance(p, st, rng, u, n_sub)
        u_applied = u
        hold_applied = hold
    return (
        max_err,
        0.5 * (err_max - err_min),
        target - st[plant_model.S_X],
        cs[core.K_PHASE],
        cs[core.K_REACH_LEFT],
        cs[core.K_REACH_CORRECTED],
    )


@numba.njit(cache=True, parallel=True)
def _run_batch(
    p,
    n_sub,
    cfg,
    s_x,
    s_u,
    d_x,
    d_p,
    cpv_p,
    cpv_u,
    x0,
    targets,
    seeds,
    n_samples,
    step_sample,
    win_start,
    win_end,
    decimate,
    traces,
    out,
    probe,
):
    no_ops = np.zeros(0, dtype=np.int64)
    none = np.zeros(0)
    for r in numba.prange(targets.shape[0]):
        a, b, c, phase, reach_left, corrected = closed_loop(
            p,
            n_sub,
            cfg,
            s_x,
            s_u,
            d_x,
            d_p,
            cpv_p,
            cpv_u,
            x0,
            seeds[r],
            n_samples,
            targets[r],
            step_sample,
            no_ops,
            none,
            none,
            none,
            probe,
            win_start,
            win_end,
            decimate,
            traces[r],
            none,
            none,
        )
        out[r, 0] = a
        out[r, 1] = b
        out[r, 2] = c
        out[r, 3] = phase
        out[r, 4] = reach_left
        out[r, 5] = corrected


@dataclass
class PositioningResult:
    targets: np.ndarray  # [m] per run
    seeds: np.ndarray
    max_abs_error: np.ndarray  # [m] max |x_r - x_measured| over the window (Table 2 figure)
    half_range: np.ndarray  # [m] half the peak-to-peak of the error over the window
    final_true_error: np.ndarray  # [m] x_r - x_true at the end
    traces: np.ndarray | None  # (runs, samples/decimate, 5): x_true, x_meas, u, P1-P2, phase
    sample_period: float
    decimate: int
    faulted: np.ndarray | None = None  # True where the run ended in FAULT (a trip)
    # [m] how far from its target the open-loop reach left the mover (-1: no reach)
    reach_left: np.ndarray | None = None
    # corrected reaches of the run's target (reach_corrections): S did not fit the plant
    reach_corrections: np.ndarray | None = None


def run_positioning(
    plant: PlantParams,
    controller: ControllerConfig,
    targets,
    seeds,
    sample_rate: float = 1.0e4,
    duration: float = 5.0,
    step_time: float = 1.0,
    window: tuple[float, float] = (3.0, 5.0),
    start_position: float = 1.0e-6,
    trace_decimate: int = 0,
    extra_delay: float = 0,
    gain_scale: float = 1.0,
    disturbance: dict | None = None,
    stalls: dict | None = None,
) -> PositioningResult:
    """The positioning protocol for each (target, seed) pair, in parallel.

    trace_decimate > 0 also returns every trace_decimate-th sample of each run.
    The checks of the design procedure probe a run: ``extra_delay`` samples of
    command delay, the feedback part of the command scaled by ``gain_scale``,
    and ``disturbance``, an external force on the mover: dict(kind='step' |
    'pulse' | 'sine', time [s], force [N], duration [s] (pulse), frequency
    [Hz] (sine)), and ``stalls`` of the host: dict(time [s], duration [s],
    every [s] (0 or absent: once)), while which the valve holds its command.
    """
    targets = np.ascontiguousarray(targets, dtype=np.float64)
    seeds = np.ascontiguousarray(seeds, dtype=np.int64)
    if targets.shape != seeds.shape or targets.ndim != 1:
        raise ValueError('targets and seeds must be 1-D and of the same length')
    for t in targets:
        reason = controller.check_target(float(t))
        if reason:
            raise ValueError(reason)
    period = 1.0 / sample_rate
    n_sub = steps_per_period(plant, period)
    n_samples = int(round(duration / period))
    step_sample = int(round(step_time / period))
    win_start = int(round(window[0] / period))
    win_end = int(round(window[1] / period))
    if not 0 <= win_start < win_end <= n_samples:
        raise ValueError(f'window {window} s must lie inside the run (0, {duration}] s')
    probe = make_probe(period, extra_delay, gain_scale, disturbance, stalls)
    n_trace = (n_samples + trace_decimate - 1) // trace_decimate if trace_decimate > 0 else 1
    traces = np.zeros((targets.size, n_trace, 5))
    out = np.zeros((targets.size, 6))
    _run_batch(
        plant.vector(),
        n_sub,
        controller.vector(period),
        *controller.tables(),
        float(start_position),
        targets,
        seeds,
        n_samples,
        step_sample,
        win_start,
        win_end,
        int(trace_decimate),
        traces,
        out,
        probe,
    )
    return PositioningResult(
        targets,
        seeds,
        out[:, 0],
        out[:, 1],
        out[:, 2],
        traces if trace_decimate > 0 else None,
        period,
        trace_decimate,
        out[:, 3] == core.PHASE_FAULT,
        out[:, 4],
        out[:, 5],
    )


def make_probe(
    period: float,
    extra_delay: float = 0,
    gain_scale: float = 1.0,
    disturbance: dict | None = None,
    stalls: dict | None = None,
) -> np.ndarray:
    """The probe vector of a run; ValueError with what is accepted."""
    if not (np.isfinite(extra_delay) and 0 <= extra_delay <= 1000):
        raise ValueError(
            f'extra_delay {extra_delay!r} must be a number of samples in [0, 1000] (a '
            'fraction: the answer reaches the valve that part of a period late)'
        )
    if not (np.isfinite(gain_scale) and 0.0 < gain_scale <= 100.0):
        raise ValueError(f'gain_scale {gain_scale!r} must be in (0, 100]')
    probe = np.zeros(N_PROBE)
    probe[P_DELAY] = extra_delay
    probe[P_GAIN_SCALE] = gain_scale
    if disturbance:
        d = dict(disturbance)
        kind = d.pop('kind', 'step')
        if kind not in DISTURBANCES:
            raise ValueError(f'disturbance kind {kind!r} is not one of {list(DISTURBANCES)}')
        force = float(d.pop('force'))
        if not (np.isfinite(force) and abs(force) <= 1.0e3):
            raise ValueError(f'disturbance force {force!r} N must be finite, within 1e3 N')
        probe[P_DIST_KIND] = DISTURBANCES[kind]
        probe[P_DIST_T0] = round(float(d.pop('time')) / period)
        probe[P_DIST_FORCE] = force
        probe[P_DIST_LEN] = round(float(d.pop('duration', 0.0)) / period)
        probe[P_DIST_W] = 2.0 * np.pi * float(d.pop('frequency', 0.0)) * period
        if d:
            raise ValueError(
                f'unknown disturbance keys {sorted(d)}; accepted: kind, time, '
                'force, duration, frequency'
            )
    if stalls:
        d = dict(stalls)
        try:
            t0, length = float(d.pop('time')), float(d.pop('duration'))
            every = float(d.pop('every', 0.0))
            hold_after = int(d.pop('hold_after', STALL_HOLD_AFTER))
        except KeyError as exc:
            raise ValueError(f'stalls need {exc.args[0]!r} [s]') from None
        if d:
            raise ValueError(
                f'unknown stall keys {sorted(d)}; accepted: time, duration, every, hold_after'
            )
        if not all(np.isfinite(v) and v >= 0.0 for v in (t0, length, every)):
            raise ValueError(f'stall time, duration and every must be >= 0 s: {stalls!r}')
        if hold_after < 0:
            raise ValueError(f'stall hold_after {hold_after} must be >= 0 samples (0: never)')
        if every and every <= length:
            raise ValueError(f'stalls every {every:g} s must be longer than one, {length:g} s')
        probe[P_STALL_T0] = round(t0 / period)
        probe[P_STALL_LEN] = round(length / period)
        probe[P_STALL_EVERY] = round(every / period)
        probe[P_STALL_HOLD_AFTER] = hold_after
    return probe


def dominant_frequencies(res, window_start=3.0):
    """[Hz] the strongest line of each run's true-position error after
    ``window_start`` s (the residual vibration's frequency), from its traces."""
    period = res.sample_period * res.decimate
    k0 = int(window_start / period)
    out = []
    for tr in res.traces:
        e = tr[k0:, 0] - tr[k0:, 0].mean()
        spectrum = np.abs(np.fft.rfft(e))
        out.append(np.fft.rfftfreq(e.size, period)[1 + int(np.argmax(spectrum[1:]))])
    return np.array(out)
