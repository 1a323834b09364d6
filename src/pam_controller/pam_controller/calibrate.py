"""calibrate: measure S, C_PV and Compensator D and write the controller's YAML.

    ros2 run pam_controller calibrate --ros-args -p output:=config/calibrated.yaml
    python -m pam_controller.calibrate --offline [--set mass=2.0] --output F --report DIR

Through the topics (rig or sim alike; run it instead of controller_node):
answers every /pam/encoder sample with the next command of the paper's
open-loop experiments (pam_controller.calibration), inside the plan's
voltage and position limits, with progress on the log. On a limit, a fault
or an interrupt it stops, commands the safe valve state (0 V) and keeps what
it measured: the complete experiments are saved (npz) and fitted if they
suffice. --offline runs the same plan on the library simulator.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np
import yaml

from .calibration import (CalibrationPlan, analyse, controller_yaml, run_offline,
                          write_report)
from .config import default_config_file, load_config
from .fitting import FitError

QUICK = dict(step=0.25, max_voltage=1.5, dwell=0.6, sine_offsets=(0.0, 0.5),
             sine_frequencies=(5.0,), sine_amplitudes=(0.01, 0.02, 0.03, 0.05), sine_duration=1.0)


def base_parameters(path=None) -> dict:
    doc = yaml.safe_load(Path(path or default_config_file()).read_text())
    return doc['controller_node']['ros__parameters']


def finish(recordings, plan, rate, resolution, source, output, report, stopped='') -> int:
    """Fit what was measured, write YAML and report; 0 on success, 3 if the data do not suffice."""
    try:
        result = analyse(plan, recordings, resolution)
    except FitError as exc:
        print(f'calibrate: cannot fit: {exc}' + (f' (stopped: {stopped})' if stopped else ''),
              file=sys.stderr)
        return 3
    text = controller_yaml(result, base_parameters(), source, plan, rate,
                           {'stopped': stopped} if stopped else None)
    Path(output).parent.mkdir(parents=True, exist_ok=True)
    Path(output).write_text(text)
    load_config(output)          # what we wrote must load (it would refuse otherwise)
    files = write_report(report, result, source) if report else []
    f = result.fits
    print(f'calibrate ({source}):')
    print(f"  eq. (3) slope      {result.compensator_slope / 1e9:.3f} +/- "
          f"{f['compensator']['slope_stderr'] / 1e9:.3f} MPa/mm   (paper 0.4)")
    print(f"  eq. (3) dead zone  {result.compensator_step / 1e6:.4f} +/- "
          f"{f['compensator']['dead_zone_stderr'] / 1e6:.4f} MPa     (paper 0.002)")
    print(f"  C_PV               {result.cpv_gain * 1e6:.3f} V/MPa  (P1-P2 residual "
          f"{f['cpv']['residual_rms_pa'] / 1e6:.4f} MPa)")
    print(f"  S                  {f['feedforward']['points']} points over "
          f"[{result.feedforward_position[0] * 1e3:+.3f}, {result.feedforward_position[-1] * 1e3:+.3f}] mm, "
          f"hysteresis {f['feedforward']['hysteresis_m'] * 1e6:.1f} um")
    for w in result.warnings:
        print(f'  warning: {w}')
    print(f'wrote {output}' + (f' and {len(files)} report files in {report}' if files else ''))
    return 0


def save_measurements(path, recordings):
    arrays = {}
    for k, (e, r) in enumerate(recordings):
        arrays[f'{k}_u'] = r.u
        arrays[f'{k}_x'] = r.x
        arrays[f'{k}_p1'] = r.p1
        arrays[f'{k}_p2'] = r.p2
    meta = [dict(name=e.name, kind=e.kind, offset=e.offset, amplitude=e.amplitude,
                 frequency=e.frequency, dwell=e.dwell) for e, _ in recordings]
    np.savez_compressed(path, meta=json.dumps(meta), **arrays)


def offline(argv) -> int:
    from pam_sim.params import PlantParams
    from .table2 import parse_overrides
    ap = argparse.ArgumentParser(prog='calibrate --offline', description='the procedure on the library sim')
    ap.add_argument('--offline', action='store_true')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument('--output', default='results/calibration/controller.yaml')
    ap.add_argument('--report', default='results/calibration')
    ap.add_argument('--rate', type=float, default=1000.0)
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--quick', action='store_true', help='a shorter plan')
    ap.add_argument('--position-limit', type=float, default=CalibrationPlan.position_limit,
                    help='[m] a measured |x| beyond this stops the procedure (default %(default)g)')
    args = ap.parse_args(argv)
    try:
        plant = PlantParams.default().replace(**parse_overrides(args.set))
    except ValueError as exc:
        print(f'calibrate: {exc}', file=sys.stderr)
        return 2
    try:
        plan = CalibrationPlan(**{**(QUICK if args.quick else {}), 'position_limit': args.position_limit})
    except ValueError as exc:
        print(f'calibrate: {exc}', file=sys.stderr)
        return 2
    recs = run_offline(plant, plan, args.rate, args.seed)
    source = 'library simulator' + (f' ({", ".join(args.set)})' if args.set else ' (config/plant.yaml)')
    return finish(recs, plan, args.rate, plant.encoder_resolution, source, args.output, args.report)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if '--offline' in argv:
        return offline(argv)
    if '-h' in argv or '--help' in argv:
        # without --offline this is a ROS node: its options are --ros-args -p name:=value
        print(__doc__.strip())
        print('\nnode parameters: output, report, source, sample_rate, quick, voltage_limit, '
              'position_limit, encoder_timeout '
              '(ros2 param describe calibrate <name>); offline options: calibrate --offline --help')
        return 0
    from .calibrate_node import run
    return run(argv)


if __name__ == '__main__':
    sys.exit(main())
