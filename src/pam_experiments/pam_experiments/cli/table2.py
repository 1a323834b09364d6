"""The paper's positioning protocol offline (section 4, Table 2), printed beside the paper.

    python -m pam_experiments.cli.table2 [--runs N] [--rates 10000,1000] [--variants proposed,pid]
                                    [--set mass=2.0 --set static_friction=3.2] [--json F]

5 s runs, the step at 1 s from 1 um, the figure per run is max |error| over
3-5 s; mean and standard deviation per target, for each controller variant
and sample rate, on the simulated plant (config/plant.yaml with --set
overrides, SI units) with seeds seed..seed+N-1 per target. Vectorised over
runs (pam_controller.offline): Monte Carlo studies, and the paper's open
question of how low the sampling rate can go (--rates).
"""

from __future__ import annotations

import json
import sys
import time

import numpy as np

from pam_common import paper
from pam_common.argparsing import Parser
from pam_controller.config import default_config_file, load_config
from pam_experiments.cli_common import parse_overrides
from pam_experiments.offline.closed_loop import run_positioning
from pam_sim.params import PlantParams

TARGETS_MM = paper.TABLE2_TARGETS_MM
PAPER_MEAN_UM = paper.TABLE2_MEAN_UM
PAPER_STD_UM = paper.TABLE2_STD_UM


def offline_table2(
    variant: str,
    runs: int,
    rate: float,
    config_file=None,
    plant=None,
    seed=0,
    targets_mm=TARGETS_MM,
    extra_delay=0,
    gain_scale=1.0,
):
    plant = plant or PlantParams.default()
    cfg = load_config(config_file or default_config_file(rate), variant)
    targets = np.repeat(np.array(targets_mm) * 1e-3, runs)
    seeds = np.tile(np.arange(runs), len(targets_mm)) + seed
    t0 = time.perf_counter()
    res = run_positioning(
        plant,
        cfg,
        targets,
        seeds,
        sample_rate=rate,
        extra_delay=extra_delay,
        gain_scale=gain_scale,
    )
    wall = time.perf_counter() - t0
    # a file designed for other rates is run all the same (people script this), and said so
    notice = cfg.rate_notice(rate)
    m = res.max_abs_error.reshape(len(targets_mm), runs) * 1e6
    h = res.half_range.reshape(len(targets_mm), runs) * 1e6
    return dict(
        variant=variant,
        runs=runs,
        rate_hz=rate,
        wall_s=wall,
        targets_mm=list(targets_mm),
        mean_um=m.mean(axis=1).tolist(),
        std_um=m.std(axis=1, ddof=1 if runs > 1 else 0).tolist(),
        residual_half_range_um=h.mean(axis=1).tolist(),
        trips=res.faulted.reshape(len(targets_mm), runs).sum(axis=1).tolist(),
        design_rates_hz=list(cfg.design_rates),
        rate_warning=notice[1] if notice else '',
        # faster than designed: said, not warned (the nodes run it so)
        rate_faster=bool(notice and notice[0] == 'note'),
    )


def main(argv=None):
    ap = Parser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--runs', type=int, default=5, help='runs per target (paper: 20)')
    ap.add_argument(
        '--rates',
        default='10000',
        help='controller sample rates [Hz], comma separated '
        '(paper: 10 kHz); each must be a whole number of plant time steps',
    )
    ap.add_argument('--variants', default='proposed,pid,proposed_linear_d')
    ap.add_argument(
        '--targets', default=None, help='targets [mm], comma separated (default: Table 2)'
    )
    ap.add_argument('--seed', type=int, default=0, help='seed of the first run of each target')
    ap.add_argument(
        '--set',
        action='append',
        metavar='KEY=VALUE',
        default=[],
        help='plant parameter override in SI units, e.g. --set mass=2.0 (repeatable)',
    )
    ap.add_argument(
        '--config', default=None, help='controller YAML (default: config/controller.yaml)'
    )
    ap.add_argument('--json', help='also write the figures to this JSON file')
    ap.add_argument(
        '--extra-delay',
        type=float,
        default=0,
        help='samples of extra command delay (the margin check; default 0)',
    )
    ap.add_argument(
        '--gain-scale',
        type=float,
        default=1.0,
        help='factor on the feedback part of the command (default 1)',
    )
    args = ap.parse_args(argv)
    if args.runs < 1:
        ap.error('--runs must be at least 1')
    try:
        overrides = parse_overrides(args.set)
        plant = PlantParams.default().replace(**overrides) if overrides else PlantParams.default()
        rates = [float(r) for r in args.rates.split(',')]
        targets = tuple(float(t) for t in args.targets.split(',')) if args.targets else TARGETS_MM
    except ValueError as exc:  # ParameterError is a ValueError
        print(f'table2: {exc}', file=sys.stderr)
        return 2
    results = []
    print(
        f'Table 2 protocol offline: {args.runs} runs per target, simulated plant '
        f'(config/plant.yaml{", " + ", ".join(args.set) if args.set else ""})'
    )
    print(f'{"target [mm]":<24}' + ''.join(f'{t:>8.1f}' for t in targets))
    if targets == TARGETS_MM:
        print(f'{"paper mean [um]":<24}' + ''.join(f'{v:8.3f}' for v in PAPER_MEAN_UM))
        print(f'{"paper std  [um]":<24}' + ''.join(f'{v:8.3f}' for v in PAPER_STD_UM))
    for rate in rates:
        for variant in args.variants.split(','):
            try:
                r = offline_table2(
                    variant.strip(),
                    args.runs,
                    rate,
                    plant=plant,
                    seed=args.seed,
                    targets_mm=targets,
                    config_file=args.config,
                    extra_delay=args.extra_delay,
                    gain_scale=args.gain_scale,
                )
            except (ValueError, OSError) as exc:  # ConfigError is a ValueError
                print(f'table2: {exc}', file=sys.stderr)
                return 2
            r['plant_overrides'] = overrides
            results.append(r)
            print(f'{variant} at {rate:g} Hz')
            if r['rate_warning'] and variant.strip() != 'pid':
                label = 'note' if r.get('rate_faster') else 'WARNING'
                print(f'  {label}: {r["rate_warning"]}')
            print(f'{"  mean":<24}' + ''.join(f'{v:8.3f}' for v in r['mean_um']))
            print(f'{"  std":<24}' + ''.join(f'{v:8.3f}' for v in r['std_um']))
            print(
                f'{"  resid.":<24}'
                + ''.join(f'{v:8.3f}' for v in r['residual_half_range_um'])
                + f'   ({r["wall_s"]:.1f} s)'
            )
            if any(r['trips']):
                print(
                    f'{"  trips":<24}'
                    + ''.join(f'{v:8d}' for v in r['trips'])
                    + '   (runs ended in FAULT: the following-error trip)'
                )
    print(
        'mean/std: max |x_r - x| over 3-5 s per run [um]; resid.: half the peak-to-peak error '
        'over 3-5 s [um]'
    )
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(results, f, indent=2)
    return 0


if __name__ == '__main__':
    sys.exit(main())
