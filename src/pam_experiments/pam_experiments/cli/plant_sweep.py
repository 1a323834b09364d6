"""The simulator's targets T1-T6 over a grid of plants: what a plant parameter does.

    python -m pam_experiments.cli.plant_sweep --set friction_model=1 \\
        --vary static_friction=4,5,6 --vary damping=1000,2000 [--runs 10] [--json F]
        [--redesign [--rate 10000] [--max-trials 70] [--no-integral-band]]
        [--scheduler ADDR] [--workers N]

For each plant of the grid (the product of the --vary lists over the default
plant with --set): the open-loop targets T1 (stroke at +/-1.2 V, centre gain,
hysteresis) and T3 (the amplitude relation's slope and dead zone), as
``make calibrate-sim`` measures them; then the PID (the shipped file's, the
paper's Table 1 gains) and the proposed design run the positioning protocol
at 1 mm and at the 7 targets of Table 2 (offline, the compiled batch, no
clock): T4/T5 residual at 1 mm, the Table 2 means and their run-to-run
standard deviation (T6) and the dominant frequency of the residual per
target (3-5 s), and per target the runs that hold (within half an encoder
count over the window: the error reads 0 and nothing moves). The proposed
design is the shipped 10 kHz one, or with ``--redesign`` the one the design
procedure makes on that plant at ``--rate`` (as calibrate and the campaign
run it; ``--no-integral-band`` keeps it to the paper's structure, no
integral dead band): a candidate plant is only judged with the controller
the procedure would give it.

A deterministic residual (a limit cycle) shows as a small standard deviation
and one frequency line per target; a noise-driven one as a large standard
deviation and the lowest line (0.5 Hz, a drift within the 2 s window). The
plants are independent Dask tasks (pam_experiments.cluster). docs/plant.md
holds what it printed.
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
import json
import sys
import time

import numpy as np

from pam_common.paper import TABLE2_TARGETS_MM as TARGETS_MM
from pam_experiments.cli_common import parse_overrides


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


def closed_loop_targets(plant, cfg, runs: int, rate: float = 1.0e4) -> dict:
    """T4/T5 (the residual at 1 mm), Table 2 means, their std (T6) and the residual's
    line per target of one design on one plant; [um] and [Hz]."""
    from pam_experiments.offline.closed_loop import dominant_frequencies, run_positioning

    n = runs
    targets = np.repeat(np.array(TARGETS_MM) * 1e-3, n)
    seeds = np.tile(np.arange(n), len(TARGETS_MM))
    one = run_positioning(plant, cfg, np.full(n, 1e-3), np.arange(n), sample_rate=rate)
    table = run_positioning(plant, cfg, targets, seeds, sample_rate=rate, trace_decimate=10)
    worst = table.max_abs_error.reshape(len(TARGETS_MM), n) * 1e6
    half_count_um = 0.5 * plant.encoder_resolution * 1e6
    freq = dominant_frequencies(table).reshape(len(TARGETS_MM), n)
    return {
        'residual_1mm': round(float(one.half_range.mean() * 1e6), 3),
        'mean': worst.mean(axis=1).round(3).tolist(),
        'std': worst.std(axis=1, ddof=1).round(3).tolist(),
        'frequency': np.median(freq, axis=1).round(1).tolist(),
        'held': (worst < half_count_um).sum(axis=1).tolist(),
        'trips': int(table.faulted.sum()),
    }


def open_loop_targets(plant) -> dict:
    """T1 and T3 as calibrate-sim measures them (mm, mm/V, um, MPa/mm, MPa)."""
    from pam_experiments.offline.open_loop_targets import t1_static, t3_amplitude

    t1, fit = t1_static(plant), t3_amplitude(plant)['fit']
    return {
        'stroke_mm': [round(v, 3) for v in t1['x_range_mm']],
        'gain_centre_mm_per_v': round(t1['gain_centre_mm_per_v'], 3),
        'hysteresis_um': round(t1['hysteresis_um'], 1),
        'slope_mpa_per_mm': round(fit.slope * 1e-9, 3),  # Pa/m -> MPa/mm
        'dead_zone_mpa': round(fit.dead_zone * 1e-6, 5),
    }


def sweep_plant(
    over: dict, runs: int, redesign: bool, rate: float, max_trials: int, band: bool = True
) -> dict:
    """One task: T1-T6 of the default plant with ``over`` applied."""
    import numba

    numba.set_num_threads(1)  # one core per task: the cluster's workers are the parallelism
    from pam_controller.calibration.tuning import TuningSettings
    from pam_controller.config import default_config_file, load_config, load_config_dict
    from pam_experiments.offline.design import design_plant
    from pam_sim.params import PlantParams

    t0 = time.perf_counter()
    plant = PlantParams.default().replace(**over)
    out = {'plant': over, 'runs': runs, 'rate': rate, 'open_loop': open_loop_targets(plant)}
    pid = load_config(default_config_file(), 'pid')
    out['pid'] = closed_loop_targets(plant, pid, runs, 1.0e4)  # T4: the paper's 10 kHz loop
    if redesign:
        # the plant's best design: the cold search, no rig-time cap (a fit, not a rig)
        tuning = TuningSettings(max_trials=max_trials, max_rig_minutes=0.0)
        if not band:
            tuning = dataclasses.replace(tuning, integral_band_counts=(0.0,))
        designs, error = design_plant(plant, [rate], tuning, 0)
        if error:
            out['error'] = error
            out['seconds'] = round(time.perf_counter() - t0, 1)
            return out
        params, margin_met = designs[rate]
        cfg = load_config_dict(params, 'proposed')
        out['design'] = {
            'margin_met': margin_met,
            **{k: params['proposed'][k] for k in ('kp', 'ki', 'kd', 'ka', 'integral_band')},
            'derivative_cutoff': params['derivative_cutoff'],
        }
    else:
        cfg = load_config(default_config_file(rate), 'proposed')
    out['proposed'] = closed_loop_targets(plant, cfg, runs, rate)
    out['seconds'] = round(time.perf_counter() - t0, 1)
    return out


def describe(r: dict, varied) -> str:
    ol, pid, pro = r['open_loop'], r['pid'], r.get('proposed')
    name = ' '.join(f'{k}={r["plant"][k]:g}' for k in varied) or 'default'
    lines = [
        f'{name}  ({r["seconds"]:.0f} s)',
        f'  open loop: stroke {ol["stroke_mm"][0]:+.3f}/{ol["stroke_mm"][1]:+.3f} mm, '
        f'{ol["gain_centre_mm_per_v"]:.2f} mm/V, hysteresis {ol["hysteresis_um"]:.0f} um, '
        f'T3 {ol["slope_mpa_per_mm"]:.3f} MPa/mm, dead zone {ol["dead_zone_mpa"]:.4f} MPa',
        f'  PID  T4 {pid["residual_1mm"]:.2f}  std {min(pid["std"]):.2f}-{max(pid["std"]):.2f}'
        f'  f {pid["frequency"]}',
    ]
    if 'error' in r:
        lines.append(f'  proposed: {r["error"]}')
    else:
        design = r.get('design')
        made = (
            f'  designed: Kp {design["kp"]:.3g} Ki {design["ki"]:.3g} Kd {design["kd"]:.3g} '
            f'Ka {design["ka"]:.3g} f_d {design["derivative_cutoff"]:g}'
            f'{"" if design["margin_met"] else " MARGIN NOT MET"}'
            if design
            else ''
        )
        lines.append(
            f'  prop T5 {pro["residual_1mm"]:.2f}  means {min(pro["mean"]):.2f}-'
            f'{max(pro["mean"]):.2f}  T6 std {min(pro["std"]):.2f}-{max(pro["std"]):.2f}  '
            f'f {pro["frequency"]}  held {pro.get("held")}  trips {pro["trips"]}{made}'
        )
    return '\n'.join(lines)


def main(argv=None):
    from pam_experiments.cluster import as_they_come, dask_client
    from pam_sim.params import PlantParams

    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--runs', type=int, default=10, help='runs per target (10)')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument('--vary', action='append', default=[], metavar='KEY=V1,V2,...')
    ap.add_argument(
        '--redesign',
        action='store_true',
        help='the proposed design made by the procedure on each plant (else the shipped one)',
    )
    ap.add_argument('--rate', type=float, default=1.0e4, help='the proposed loop rate [Hz]')
    ap.add_argument('--max-trials', type=int, default=70, help='the tuning budget (70)')
    ap.add_argument(
        '--no-integral-band',
        action='store_true',
        help='with --redesign: the paper\'s structure, no integral dead band',
    )
    ap.add_argument('--scheduler', default=None, help='a Dask scheduler address')
    ap.add_argument('--workers', type=int, default=None, help='LocalCluster workers (cores)')
    ap.add_argument('--json', help='append one JSON line per plant to this file')
    args = ap.parse_args(argv)
    if args.runs < 2:
        ap.error('--runs must be at least 2 (a standard deviation needs two runs)')
    if not 1.0 <= args.rate <= 20000.0:
        ap.error(f'--rate {args.rate:g}: expected a rate in [1, 20000] Hz')
    try:
        base = parse_overrides(args.set)
        grid = parse_vary(args.vary)
        plants = []
        for combo in itertools.product(*grid.values()):
            over = dict(base, **dict(zip(grid, combo, strict=True)))
            PlantParams.default().replace(**over)  # refused here, not in a worker
            plants.append(over)
    except ValueError as exc:
        ap.error(str(exc))
    if not args.redesign and args.rate != 1.0e4:
        from pam_controller.config import default_config_file

        print(f'the shipped design for {args.rate:g} Hz: {default_config_file(args.rate)}')
    print(
        f'T1-T6 over {len(plants)} plants, {args.runs} runs a target, offline; PID at 10 kHz, '
        f'proposed at {args.rate:g} Hz ({"designed per plant" if args.redesign else "shipped"})'
        f' (set: {", ".join(args.set) or "none"}); [um], frequency [Hz]',
        flush=True,
    )
    t0 = time.perf_counter()
    if args.no_integral_band and not args.redesign:
        ap.error('--no-integral-band needs --redesign (the shipped designs are what they are)')
    band = not args.no_integral_band
    tasks = [(over, args.runs, args.redesign, args.rate, args.max_trials, band) for over in plants]
    with dask_client(args.scheduler, args.workers) as client:
        for r in as_they_come(client, sweep_plant, tasks):
            print(describe(r, grid), flush=True)
            if args.json:
                with open(args.json, 'a') as f:
                    f.write(json.dumps(r) + '\n')
    print(f'{len(plants)} plants in {time.perf_counter() - t0:.0f} s wall')
    return 0


if __name__ == '__main__':
    sys.exit(main())
