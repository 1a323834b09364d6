"""The design procedure offline: the calibration plan on the library simulator.

    python -m pam_experiments.calibrate_offline [--set mass=2.0] [--rate R] --output F --report DIR
    (make calibrate ARGS="...")

The same plan, fits and controller file as ``ros2 run pam_controller
calibrate`` through the topics of a rig or the sim (pam_controller.calibration),
played on pam_sim's compiled model instead of a graph.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from pam_controller.calibration.design import write_controller_file
from pam_controller.calibration.plan import QUICK, CalibrationPlan
from pam_sim.openloop import run_open_loop
from pam_sim.params import PlantParams

from .table2 import parse_overrides


def run_offline(plant, plan: CalibrationPlan, rate: float = 1000.0, seed: int = 0):
    """The plan on the library simulator: [(experiment, recording)]."""
    out = []
    for k, e in enumerate(plan.experiments(rate)):
        rec = run_open_loop(plant, e.u, rate, seed=seed + k, start_position=0.0)
        if np.any(np.abs(rec.x) > plan.position_limit):
            break  # as on the rig: a limit stops the procedure; what came before is kept
        out.append((e, rec))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog='calibrate_offline', description='the procedure on the library sim'
    )
    ap.add_argument('--offline', action='store_true', help='accepted for compatibility')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument('--output', default='results/calibration/controller.yaml')
    ap.add_argument('--report', default='results/calibration')
    ap.add_argument('--rate', type=float, default=1000.0)
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--quick', action='store_true', help='a shorter plan')
    ap.add_argument(
        '--position-limit',
        type=float,
        default=CalibrationPlan.position_limit,
        help='[m] a measured |x| beyond this stops the procedure (default %(default)g)',
    )
    args = ap.parse_args(argv)
    try:
        plant = PlantParams.default().replace(**parse_overrides(args.set))
    except ValueError as exc:
        print(f'calibrate: {exc}', file=sys.stderr)
        return 2
    try:
        plan = CalibrationPlan(
            **{**(QUICK if args.quick else {}), 'position_limit': args.position_limit}
        )
    except ValueError as exc:
        print(f'calibrate: {exc}', file=sys.stderr)
        return 2
    recs = run_offline(plant, plan, args.rate, args.seed)
    source = 'library simulator' + (
        f' ({", ".join(args.set)})' if args.set else ' (config/plant.yaml)'
    )
    return write_controller_file(
        recs, plan, args.rate, plant.encoder_resolution, source, args.output, args.report
    )


if __name__ == '__main__':
    sys.exit(main())
