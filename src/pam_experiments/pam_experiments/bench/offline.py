"""Benchmarks that print figures (never asserted): controller step, offline batch.

python -m pam_experiments.bench.offline
"""

from __future__ import annotations

import time

import numpy as np

from pam_common.paper import TABLE2_TARGETS_MM as TARGETS_MM
from pam_controller.config import default_config_file, load_config
from pam_controller.controller import Controller
from pam_experiments.offline.closed_loop import run_positioning
from pam_sim.params import PlantParams
from pam_sim.plant import Plant


def controller_step_times(n=20000):
    ctrl = Controller(load_config(default_config_file()), 1e-4)
    ctrl.set_target(0.5e-3)
    xs = 0.5e-3 + 1e-7 * np.round(np.sin(np.arange(n) * 0.01) * 5)
    times = np.empty(n)
    step = ctrl.step
    for i in range(n):
        t = time.perf_counter_ns()
        step(float(xs[i]))
        times[i] = time.perf_counter_ns() - t
    return times * 1e-3


def main():
    step = controller_step_times()
    print(
        f'controller step (Python call into the compiled kernel): '
        f'median {np.median(step):.2f} us, '
        f'p99 {np.percentile(step, 99):.2f} us over {step.size} steps'
    )
    plant = Plant(PlantParams.default(), 1e-4, seed=1)
    t = time.perf_counter()
    for _ in range(50000):
        plant.step(0.3)
    print(
        f'plant alone: one 5 s run at 10 kHz (4 internal steps per sample): '
        f'{time.perf_counter() - t:.3f} s'
    )
    cfg = load_config(default_config_file())
    pp = PlantParams.default()
    run_positioning(
        pp,
        cfg,
        np.array([0.5e-3]),
        np.array([0]),
        duration=0.01,
        step_time=0.005,
        window=(0.0, 0.01),
    )  # warm the JIT
    t = time.perf_counter()
    run_positioning(pp, cfg, np.array([0.5e-3]), np.array([0]))
    print(f'closed loop: one 5 s run at 10 kHz: {time.perf_counter() - t:.3f} s')
    targets = np.repeat(np.array(TARGETS_MM) * 1e-3, 20)
    seeds = np.tile(np.arange(20), len(TARGETS_MM))
    t = time.perf_counter()
    run_positioning(pp, cfg, targets, seeds)
    print(
        f'closed loop: Table 2 protocol, {targets.size} runs x 5 s at 10 kHz, batch on all cores: '
        f'{time.perf_counter() - t:.2f} s'
    )
    print(
        'convergence of the Table 2 statistics with the plant step (mean max|e| per target, um):'
    )
    for h in (5e-5, 2.5e-5, 1.25e-5):
        r = run_positioning(pp.replace(time_step=h), cfg, targets, seeds)
        m = r.max_abs_error.reshape(len(TARGETS_MM), -1).mean(axis=1) * 1e6
        print(
            f'  step {h * 1e6:5.2f} us: '
            + ' '.join(f'{v:.3f}' for v in m)
            + f'   overall {r.max_abs_error.mean() * 1e6:.3f}'
        )


if __name__ == '__main__':
    main()
