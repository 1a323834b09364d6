"""The closed-loop targets T4-T6 over a grid of plants: what a plant parameter does.

    python -m pam_experiments.cli.plant_sweep --set friction_model=1 \\
        --vary static_friction=4,5,6 --vary damping=1000,2000 [--runs 10] [--json F]

For each plant of the grid (the product of the --vary lists over the default
plant with --set), the shipped 10 kHz designs (PID and proposed) run the
positioning protocol at 1 mm and at the 7 targets of Table 2 (offline, the
compiled batch, no clock): T4/T5 residual at 1 mm, the Table 2 means and
their run-to-run standard deviation (T6) and the dominant frequency of the
residual per target (3-5 s). A deterministic residual (a limit cycle) shows
as a small standard deviation and one frequency line per target; a
noise-driven one as a large standard deviation and the lowest line (0.5 Hz,
a drift within the 2 s window). docs/plant.md holds what it printed.
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
import time

import numpy as np

from pam_common.paper import TABLE2_TARGETS_MM as TARGETS_MM
from pam_controller.config import default_config_file, load_config
from pam_experiments.cli_common import parse_overrides
from pam_experiments.offline.closed_loop import dominant_frequencies, run_positioning
from pam_sim.params import PlantParams


def parse_vary(items) -> dict[str, list[float]]:
    """['damping=1000,2000'] -> {'damping': [1000.0, 2000.0]}."""
    out = {}
    for item in items or []:
        key, sep, values = item.partition('=')
        if not sep or not values:
            raise ValueError(f'--vary {item!r} must be KEY=V1,V2,... (e.g. damping=1000,2000)')
        try:
            out[key.strip()] = [float(v) for v in values.split(',')]
        except ValueError:
            raise ValueError(f'--vary {item!r}: the values must be numbers') from None
    return out


def targets_of(plant: PlantParams, runs: int) -> dict:
    """T4-T6 of one plant with the shipped 10 kHz designs; [um] and [Hz]."""
    n = runs
    targets = np.repeat(np.array(TARGETS_MM) * 1e-3, n)
    seeds = np.tile(np.arange(n), len(TARGETS_MM))
    out = {}
    for variant in ('pid', 'proposed'):
        cfg = load_config(default_config_file(), variant)
        one = run_positioning(plant, cfg, np.full(n, 1e-3), np.arange(n))
        table = run_positioning(plant, cfg, targets, seeds, trace_decimate=10)
        worst = table.max_abs_error.reshape(len(TARGETS_MM), n) * 1e6
        freq = dominant_frequencies(table).reshape(len(TARGETS_MM), n)
        out[variant] = {
            'residual_1mm': round(float(one.half_range.mean() * 1e6), 3),
            'mean': worst.mean(axis=1).round(3).tolist(),
            'std': worst.std(axis=1, ddof=1).round(3).tolist(),
            'frequency': np.median(freq, axis=1).round(1).tolist(),
        }
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--runs', type=int, default=10, help='runs per target (10)')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument('--vary', action='append', default=[], metavar='KEY=V1,V2,...')
    ap.add_argument('--json', help='append one JSON line per plant to this file')
    args = ap.parse_args(argv)
    if args.runs < 2:
        ap.error('--runs must be at least 2 (a standard deviation needs two runs)')
    try:
        base = parse_overrides(args.set)
        grid = parse_vary(args.vary)
        plants = []
        for combo in itertools.product(*grid.values()):
            over = dict(base, **dict(zip(grid, combo, strict=True)))
            plants.append((over, PlantParams.default().replace(**over)))
    except ValueError as exc:
        ap.error(str(exc))
    print(
        f'T4-T6 over {len(plants)} plants, {args.runs} runs a target, 10 kHz, offline '
        f'(set: {", ".join(args.set) or "none"}); [um], frequency [Hz]'
    )
    for over, plant in plants:
        t0 = time.perf_counter()
        r = targets_of(plant, args.runs)
        pid, pro = r['pid'], r['proposed']
        varied = ' '.join(f'{k}={over[k]:g}' for k in grid) or 'default'
        print(
            f'{varied}\n  PID  T4 {pid["residual_1mm"]:.2f}  std {min(pid["std"]):.2f}-'
            f'{max(pid["std"]):.2f}  f {pid["frequency"]}\n'
            f'  prop T5 {pro["residual_1mm"]:.2f}  means {min(pro["mean"]):.2f}-'
            f'{max(pro["mean"]):.2f}  T6 std {min(pro["std"]):.2f}-{max(pro["std"]):.2f}  '
            f'f {pro["frequency"]}  ({time.perf_counter() - t0:.0f} s)',
            flush=True,
        )
        if args.json:
            with open(args.json, 'a') as f:
                f.write(json.dumps({'plant': over, 'runs': args.runs, **r}) + '\n')
    return 0


if __name__ == '__main__':
    sys.exit(main())
