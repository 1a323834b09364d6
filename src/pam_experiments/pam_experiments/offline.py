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


@numba.njit(cache=True)
def _run_one(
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
    target,
    seed,
    n_samples,
    step_sample,
    win_start,
    win_end,
    decimate,
    trace,
):
    st = np.zeros(plant_model.N_STATE)
    rng = np.zeros(2, dtype=np.uint64)
    plant_model.reset(p, st, rng, x0, 0.0, seed)
    cs = np.zeros(core.N_STATE)
    res = p[plant_model.ENC_RES]
    # hold the start position until the step (the paper's runs start at rest)
    core.set_target(cfg, cs, x0, s_x, s_u)
    max_err = 0.0
    err_min = 1e9
    err_max = -1e9
    for k in range(n_samples):
        if k == step_sample:
            core.set_target(cfg, cs, target, s_x, s_u)
        x_meas = plant_model.encoder_counts(p, st) * res
        u = core.step(cfg, cs, x_meas, s_x, s_u, d_x, d_p, cpv_p, cpv_u)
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
        plant_model.advance(p, st, rng, u, n_sub)
    return max_err, 0.5 * (err_max - err_min), target - st[plant_model.S_X]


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
):
    for r in numba.prange(targets.shape[0]):
        a, b, c = _run_one(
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
            targets[r],
            seeds[r],
            n_samples,
            step_sample,
            win_start,
            win_end,
            decimate,
            traces[r],
        )
        out[r, 0] = a
        out[r, 1] = b
        out[r, 2] = c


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
) -> PositioningResult:
    """The positioning protocol for each (target, seed) pair, in parallel.

    trace_decimate > 0 also returns every trace_decimate-th sample of each run.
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
    n_trace = (n_samples + trace_decimate - 1) // trace_decimate if trace_decimate > 0 else 1
    traces = np.zeros((targets.size, n_trace, 5))
    out = np.zeros((targets.size, 3))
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
    )
