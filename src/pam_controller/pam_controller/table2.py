"""The paper's positioning protocol offline (section 4, Table 2), printed beside the paper.

    python -m pam_controller.table2 [--runs N] [--rate HZ] [--variants proposed,pid] [--json F]

5 s runs, the step at 1 s from 1 um, the figure per run is max |error| over
3-5 s; mean and standard deviation per target, for each controller variant,
on the default simulated plant with seeds 0..N-1 per target.
"""
from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from pam_sim.params import PlantParams

from .config import default_config_file, load_config
from .offline import run_positioning

TARGETS_MM = (-1.0, -0.5, 0.0, 0.3, 0.5, 0.7, 1.0)
PAPER_MEAN_UM = (0.880, 0.625, 0.655, 0.485, 0.640, 0.800, 0.850)
PAPER_STD_UM = (0.062, 0.043, 0.059, 0.035, 0.049, 0.032, 0.045)


def table2(variant: str, runs: int, rate: float, config_file=None):
    plant = PlantParams.default()
    cfg = load_config(config_file or default_config_file(), variant)
    targets = np.repeat(np.array(TARGETS_MM) * 1e-3, runs)
    seeds = np.tile(np.arange(runs), len(TARGETS_MM))
    t0 = time.perf_counter()
    res = run_positioning(plant, cfg, targets, seeds, sample_rate=rate)
    wall = time.perf_counter() - t0
    m = res.max_abs_error.reshape(len(TARGETS_MM), runs) * 1e6
    h = res.half_range.reshape(len(TARGETS_MM), runs) * 1e6
    return dict(variant=variant, runs=runs, rate_hz=rate, wall_s=wall,
                mean_um=m.mean(axis=1).tolist(), std_um=m.std(axis=1, ddof=1 if runs > 1 else 0).tolist(),
                residual_half_range_um=h.mean(axis=1).tolist())


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--runs', type=int, default=5, help='runs per target (paper: 20)')
    ap.add_argument('--rate', type=float, default=1e4, help='controller sample rate [Hz] (paper: 10 kHz)')
    ap.add_argument('--variants', default='proposed,pid,proposed_linear_d')
    ap.add_argument('--json', help='also write the figures to this JSON file')
    args = ap.parse_args(argv)
    if args.runs < 1:
        ap.error('--runs must be at least 1')
    results = []
    print(f'Table 2 protocol offline: {args.runs} runs per target, {args.rate:g} Hz, '
          f'default simulated plant (config/plant.yaml)')
    header = 'target [mm]        ' + ''.join(f'{t:>8.1f}' for t in TARGETS_MM)
    print(header)
    print('paper mean [um]    ' + ''.join(f'{v:8.3f}' for v in PAPER_MEAN_UM))
    print('paper std  [um]    ' + ''.join(f'{v:8.3f}' for v in PAPER_STD_UM))
    for variant in args.variants.split(','):
        r = table2(variant.strip(), args.runs, args.rate)
        results.append(r)
        print(f'{variant:<10} mean   ' + ''.join(f'{v:8.3f}' for v in r['mean_um']))
        print(f'{"":<10} std    ' + ''.join(f'{v:8.3f}' for v in r['std_um']))
        print(f'{"":<10} resid. ' + ''.join(f'{v:8.3f}' for v in r['residual_half_range_um'])
              + f'   ({r["wall_s"]:.1f} s)')
    print('mean/std: max |x_r - x| over 3-5 s per run; resid.: half the peak-to-peak error over 3-5 s')
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(results, f, indent=2)
    return 0


if __name__ == '__main__':
    sys.exit(main())
