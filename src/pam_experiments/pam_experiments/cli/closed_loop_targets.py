"""The simulator's closed-loop calibration targets T4-T6 (design brief section 5) beside the paper.

    python -m pam_experiments.cli.closed_loop_targets [--runs 20]

T4  PID baseline, 1 mm step: residual vibration about 2.8 um
T5  proposed, 1 mm step: about 0.8 um; Table 2 errors below 1 um
T6  run-to-run scatter of the Table 2 figure: std 0.03-0.06 um over 20 runs;
    residual vibration up to about 30 Hz
Residual vibration = half the peak-to-peak error over 3-5 s; frequency = the
dominant line of the true-position error over 3-5 s. 10 kHz, default plant.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from pam_common.paper import TABLE2_MEAN_UM as PAPER_MEAN_UM
from pam_common.paper import TABLE2_TARGETS_MM as TARGETS_MM
from pam_controller.config import default_config_file, load_config
from pam_experiments.cli_common import parse_overrides
from pam_experiments.offline.closed_loop import dominant_frequencies, run_positioning
from pam_sim.params import FRICTION_NAMES, PlantParams


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--runs', type=int, default=20)
    ap.add_argument(
        '--set',
        action='append',
        default=[],
        metavar='KEY=VALUE',
        help='a plant parameter (repeatable), e.g. friction_model=1 (LuGre)',
    )
    args = ap.parse_args(argv)
    try:
        plant = PlantParams.default().replace(**parse_overrides(args.set))
    except ValueError as exc:
        ap.error(str(exc))
    n = args.runs
    out = {}
    for v in ('pid', 'proposed'):
        cfg = load_config(default_config_file(), v)
        one = run_positioning(plant, cfg, np.full(n, 1e-3), np.arange(n), trace_decimate=10)
        half = run_positioning(plant, cfg, np.full(n, 0.5e-3), np.arange(n), trace_decimate=10)
        targets = np.repeat(np.array(TARGETS_MM) * 1e-3, n)
        table = run_positioning(plant, cfg, targets, np.tile(np.arange(n), len(TARGETS_MM)))
        out[v] = (one, table, half)
    pid1, _, pid_half = out['pid']
    pro1, pro_t, pro_half = out['proposed']
    m = pro_t.max_abs_error.reshape(len(TARGETS_MM), n) * 1e6
    changed = ', '.join(args.set) or 'none'
    print(
        f'Closed-loop calibration targets, {n} runs, 10 kHz, default plant, changed: {changed} '
        f'(friction model: {FRICTION_NAMES[int(plant.friction_model)]})'
    )
    print(f'{"id":<4}{"observation":<52}{"paper":<18}{"simulator"}')
    print(
        f'{"T4":<4}{"PID residual vibration at 1 mm [um]":<52}{"2.8":<18}'
        f'{pid1.half_range.mean() * 1e6:.2f} (max |e| {pid1.max_abs_error.mean() * 1e6:.2f})'
    )
    print(
        f'{"T5":<4}{"proposed residual vibration at 1 mm [um]":<52}{"0.8":<18}'
        f'{pro1.half_range.mean() * 1e6:.2f}'
    )
    print(
        f'{"":<4}{"proposed Table 2 mean per target [um]":<52}'
        f'{" ".join(f"{v:.2f}" for v in PAPER_MEAN_UM):<18}'
    )
    print(f'{"":<56}{" ".join(f"{v:.2f}" for v in m.mean(axis=1))}')
    print(
        f'{"":<4}{"ratio PID / proposed residual at 1 mm":<52}{"3.5":<18}'
        f'{pid1.half_range.mean() / pro1.half_range.mean():.2f}'
    )
    print(
        f'{"T6":<4}{"run-to-run std of the Table 2 figure [um]":<52}{"0.03-0.06":<18}'
        f'{" ".join(f"{v:.2f}" for v in m.std(axis=1, ddof=1))}'
    )
    for label, p, q in (('1 mm', pro1, pid1), ('0.5 mm', pro_half, pid_half)):
        print(
            f'{"":<4}{"residual vibration frequency at " + label + " [Hz]":<52}{"up to ~30":<18}'
            f'proposed {np.median(dominant_frequencies(p)):.0f}, '
            f'PID {np.median(dominant_frequencies(q)):.0f} (median of runs)'
        )
    return 0


if __name__ == '__main__':
    sys.exit(main())
