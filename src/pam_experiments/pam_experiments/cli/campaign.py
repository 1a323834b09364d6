"""The robustness campaign: the whole design procedure, untouched, on
random plants around the default, at each design rate, then Table 2 there.

    python -m pam_experiments.cli.campaign --plants N --seed S [--rates 1000,10000]
        [--scheduler tcp://host:8786] [--workers 2] [--out results/campaign]
    (make campaign ARGS="--plants 200 --seed 1")

Each plant is one Dask task, deterministic from (seed, index): the plant is
drawn from ``RANGES`` with numpy's generator seeded by both, the procedure
(cli.calibrate: open-loop plan, fits, closed-loop tuning with its
margin) runs at each rate, then the Table 2 protocol at that rate. Tasks run
on a dask.distributed LocalCluster (one single-threaded worker per core) by
default, or on any scheduler by address, so a lab cluster runs it unchanged
(its workers need this workspace installed). A result is appended to
``<out>/results.jsonl`` the moment it arrives: a crash loses nothing done, and
a re-run with the same seed skips what is there. The report (the
distribution, the worst plants with their parameters, a figure) is printed
and written as ``<out>/report.md`` and ``<out>/campaign.png``. Every figure
is offline (compiled sim), no clock involved but the wall time printed.
``--shipped`` runs the installed design for each rate instead of the procedure
(what a rig that skips calibrate gets), into ``<out>/shipped_seed<S>``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pam_common import paper
from pam_controller.calibration.tuning import TuningSettings, search_start
from pam_experiments.cluster import as_they_come, dask_client

# What differs between real rigs, and by how much. kind: 'rel' a factor uniform
# in [1 - a, 1 + a]; 'log' a factor log-uniform in [low, high]; 'abs' the value
# uniform in [low, high] (SI).
RANGES = {
    'mass': ('rel', 0.4, None, 'another mover or payload: 1.05-2.45 kg'),
    'damping': ('rel', 0.4, None, 'guide lubrication and temperature'),
    'coulomb_friction': ('rel', 0.4, None, 'guide preload, wear, lubrication'),
    # the breakaway force moves with the Coulomb level (same guide, same preload):
    # drawn as the Coulomb level times the default ratio 3.2/2.1 = 1.52 +/-20 %
    # (1.22-1.83; independent +/-40 % draws gave ratios 0.65-3.5, a dry or damaged
    # guide); with the level's +/-40 % it spans 1.6-5.4 N (default 3.2 N)
    'static_friction': ('ratio', 0.2, None, 'breakaway / Coulomb ratio, 1.52 +/-20 %'),
    'muscle_volume': ('rel', 0.4, None, 'another muscle size or length'),
    'tube_volume': ('rel', 0.4, None, 'tube length and fittings of each installation'),
    'valve_max_area': ('rel', 0.4, None, 'another valve size or supply line'),
    'valve_edge_width': ('log', 0.5, 2.0, "spool overlap and clearance: each valve's own"),
    'valve_bandwidth': ('rel', 0.4, None, 'another valve, or its supply pressure'),
    'supply_pressure': ('abs', 4.0e5, 6.0e5, 'the shop air: 0.4-0.6 MPa'),
    'a1': ('rel', 0.2, None, 'muscle batch and braid angle (the contraction slope follows)'),
    'b0': ('rel', 0.2, None, 'muscle stiffness: batch, pre-strain'),
    'creep_stiffness': ('rel', 0.3, None, 'rubber compound and temperature'),
    'creep_time': ('log', 0.5, 2.0, 'rubber compound and temperature'),
    'pressure_resolution': ('log', 0.5, 2.0, 'another pressure sensor or ADC'),
    'pressure_noise': ('log', 0.5, 2.0, 'sensor, cabling, grounding'),
    'command_noise': ('log', 0.5, 2.0, 'the DAC and the valve driver'),
    'supply_ripple': ('log', 0.5, 2.0, 'compressor and regulator'),
    'encoder_resolution': ('choice', (5.0e-8, 1.0e-7), None, 'a 50 or a 100 nm scale'),
}

STABLE_LIMIT_UM = 5.0  # a plant is stable at a rate when no Table 2 run exceeds this
GOAL_UM = 1.0


@dataclass(frozen=True)
class CampaignSettings:
    rates: tuple = (1000.0, 10000.0)
    table2_runs: int = 3  # runs per Table 2 target
    # tuning budget per plant and rate, within max_rig_minutes (which leaves about 20
    # trials of one run per target): from Table 1 the line searches take 20-30, the
    # CMA-ES refinement the rest (20 plants, seed 3, no rig-time cap: 30 trials 25 % /
    # 60 % below 1 um at 1 / 10 kHz, 70 trials 30 % / 65 %, at twice the CPU)
    max_trials: int = 70
    trial_runs: int = 1  # runs per tuning target
    quick_plan: bool = False  # the full open-loop plan by default
    # what a rig gets: the search from the installed design for the rate, within the
    # rig time of the whole procedure (plan, trials, tracking trials) per rate
    start_from: str = 'installed'
    max_rig_minutes: float = 15.0
    # the installed design for each rate as shipped, not re-made on the plant: what a
    # rig gets that skips calibrate (the tables are the default plant's)
    shipped: bool = False


def draw_plant(seed: int, index: int):
    """(PlantParams, the drawn values) of plant ``index`` of campaign ``seed``."""
    from pam_sim.params import PlantParams

    base = PlantParams.default()
    rng = np.random.default_rng([int(seed), int(index)])
    drawn = {}
    for name, (kind, a, b, _why) in RANGES.items():
        value = getattr(base, name)
        if kind == 'rel':
            drawn[name] = value * rng.uniform(1.0 - a, 1.0 + a)
        elif kind == 'log':
            drawn[name] = value * math.exp(rng.uniform(math.log(a), math.log(b)))
        elif kind == 'abs':
            drawn[name] = rng.uniform(a, b)
        elif kind == 'ratio':  # of the Coulomb level drawn before it
            ratio = base.static_friction / base.coulomb_friction
            drawn[name] = drawn['coulomb_friction'] * ratio * rng.uniform(1.0 - a, 1.0 + a)
        else:
            drawn[name] = a[int(rng.integers(len(a)))]
    # an ideal muscle has dV/deps = a1 (F = P dV/deps): the two move together
    drawn['volume_per_contraction'] = base.volume_per_contraction * drawn['a1'] / base.a1
    drawn = {k: float(f'{v:.6g}') for k, v in drawn.items()}
    return base.replace(**drawn), drawn


def run_plant(seed: int, index: int, settings: CampaignSettings) -> dict:
    """One task: the procedure and Table 2 at each rate on one random plant."""
    import numba

    numba.set_num_threads(1)  # one core per task: the cluster's workers are the parallelism
    from pam_controller.calibration.design import base_parameters
    from pam_controller.calibration.tuning import TuningSettings
    from pam_controller.config import default_config_file, load_config_dict
    from pam_experiments.offline.closed_loop import run_positioning
    from pam_experiments.offline.design import design_plant

    t0 = time.perf_counter()
    plant, drawn = draw_plant(seed, index)
    record = dict(seed=seed, index=index, plant=drawn, rates={}, shipped=settings.shipped)
    tuning = TuningSettings(
        max_trials=settings.max_trials,
        runs_per_target=settings.trial_runs,
        max_rig_minutes=settings.max_rig_minutes,
    )
    plant_seed = int(seed) * 100003 + int(index)
    # the open-loop relations (S, C_PV, D) do not depend on the loop's rate: measured
    # once per plant, at the first rate; the closed-loop design is per rate
    if settings.shipped:
        designs, error = {}, None
        for rate in settings.rates:
            params = base_parameters(default_config_file(rate))
            params['provenance'] = dict(
                params.get('provenance', {}),
                tuning='the shipped design for the rate, not re-made on this plant',
                tuning_trials='',
            )
            designs[rate] = (params, False)
    else:
        designs, error = design_plant(
            plant,
            settings.rates,
            tuning,
            plant_seed,
            quick=settings.quick_plan,
            start_from=settings.start_from,
        )
    if error:
        record['error'] = error
    for rate in settings.rates:
        out = dict(stable=False, below_goal=False)
        record['rates'][f'{rate:g}'] = out
        if error:
            out['error'] = error
            continue
        params, margin_met = designs[rate]
        cfg = load_config_dict(params, 'proposed')
        n = settings.table2_runs
        # a plant whose measured S spans less than +/-1 mm: Table 2 inside its working range
        wanted = np.array(paper.TABLE2_TARGETS)
        inside = np.clip(wanted, cfg.position_min, cfg.position_max)
        out['working_range_mm'] = [
            round(cfg.position_min * 1e3, 4),
            round(cfg.position_max * 1e3, 4),
        ]
        out['targets_clipped'] = bool(np.any(inside != wanted))
        targets = np.repeat(inside, n)
        runs = run_positioning(
            plant,
            cfg,
            targets,
            np.tile(np.arange(n), len(paper.TABLE2_TARGETS)) + plant_seed + 1000,
            sample_rate=rate,
        )
        m = runs.max_abs_error.reshape(len(paper.TABLE2_TARGETS), n) * 1e6
        means = m.mean(axis=1)
        # the tripped runs whose open-loop reach had left the mover beyond the trip's
        # own limit or needed a corrected reach (the feed-forward table S not fitting
        # the plant)
        misfit = (runs.reach_left > cfg.following_error_limit) | (runs.reach_corrections > 0)
        far = runs.faulted & misfit
        trials = params['provenance']['tuning_trials']
        out.update(
            mean_um=[round(float(v), 4) for v in means],
            worst_mean_um=round(float(means.max()), 4),
            worst_run_um=round(float(m.max()), 4),
            trips=int(runs.faulted.sum()),
            trips_after_far_reach=int(far.sum()),
            corrected_reach_runs=int((runs.reach_corrections > 0).sum()),
            worst_reach_left_um=round(float(runs.reach_left.max()) * 1e6, 1),
            stable=bool(runs.faulted.sum() == 0 and m.max() < STABLE_LIMIT_UM),
            below_goal=bool(means.max() < GOAL_UM),
            margin_met=bool(margin_met),
            gains={k: params['proposed'][k] for k in ('kp', 'ki', 'kd', 'ka', 'integral_band')},
            derivative_cutoff=params['derivative_cutoff'],
            trials=trials.count('index:'),
            reason=params['provenance']['tuning'],  # the search's own account
        )
    record['seconds'] = round(time.perf_counter() - t0, 2)
    return record


# --- the results file ---------------------------------------------------------
def load_results(path: Path, seed: int, shipped: bool = False) -> dict:
    """{index: record} of the results already in ``path`` for ``seed`` (and the
    designs re-made or ``shipped``)."""
    done = {}
    if path.is_file():
        for line in path.read_text().splitlines():
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                continue  # a line cut by a crash: that plant is run again
            if r.get('seed') == seed and r.get('shipped', False) == shipped:
                done[r['index']] = r
    return done


def run_campaign(
    plants: int,
    seed: int,
    settings: CampaignSettings,
    out: Path,
    scheduler: str | None = None,
    workers: int | None = None,
    progress=print,
) -> list[dict]:
    """Run what is not yet in ``out/results.jsonl`` on Dask; return every record."""
    out.mkdir(parents=True, exist_ok=True)
    path = out / 'results.jsonl'
    done = load_results(path, seed, settings.shipped)
    todo = [i for i in range(plants) if i not in done]
    progress(
        f'campaign seed {seed}: {plants} plants at {", ".join(f"{r:g}" for r in settings.rates)}'
        f' Hz; {len(done)} already in {path}, {len(todo)} to run'
    )
    if todo:
        with dask_client(scheduler, workers, progress) as client:
            t0 = time.perf_counter()
            results = as_they_come(client, run_plant, [(seed, i, settings) for i in todo])
            with path.open('a') as f:
                for k, r in enumerate(results, 1):
                    f.write(json.dumps(r) + '\n')
                    f.flush()
                    done[r['index']] = r
                    if k % max(1, len(todo) // 20) == 0 or k == len(todo):
                        rate = k / (time.perf_counter() - t0)
                        progress(
                            f'  {k}/{len(todo)} plants ({rate * 3600:.0f} per hour wall, '
                            f'{r["seconds"]:.1f} s for plant {r["index"]})'
                        )
    return [done[i] for i in range(plants)]


# --- the report ---------------------------------------------------------------
def summarize(records: list[dict], rates) -> dict:
    out = {}
    for rate in rates:
        key = f'{rate:g}'
        rs = [r['rates'].get(key, {}) for r in records]
        worst = np.array([x['worst_mean_um'] for x in rs if 'worst_mean_um' in x])
        if worst.size == 0:
            worst = np.array([math.nan])
        out[key] = dict(
            plants=len(rs),
            not_fitted=sum('worst_mean_um' not in x for x in rs),
            below_goal=float(np.mean([x.get('below_goal', False) for x in rs])),
            stable=float(np.mean([x.get('stable', False) for x in rs])),
            margin_met=float(np.mean([x.get('margin_met', False) for x in rs])),
            no_trip=float(np.mean([x.get('trips', 1) == 0 for x in rs])),
            # the goal's other half: a design neither stable nor marked MARGIN NOT MET
            unmarked=sum(x.get('margin_met', False) and not x.get('stable', False) for x in rs),
            median_worst_mean_um=float(np.median(worst)),
            p95_worst_mean_um=float(np.percentile(worst, 95)),
        )
    return out


def worst_plants(records, rate, n=5):
    """The n plants with the worst Table 2 mean at ``rate`` (those the procedure fitted)."""
    key = f'{rate:g}'
    fitted = [r for r in records if 'worst_mean_um' in r['rates'].get(key, {})]
    return sorted(fitted, key=lambda r: -r['rates'][key]['worst_mean_um'])[:n]


def report(records, settings: CampaignSettings, out: Path, wall: float | None = None) -> str:
    summary = summarize(records, settings.rates)
    if settings.shipped:
        return _report_shipped(records, settings, out, summary, wall)
    lines = [
        f'# Robustness campaign: {len(records)} random plants',
        '',
        'Each plant: the design procedure untouched (open-loop plan, fits, closed-loop tuning '
        f'with its margin) at each rate, then Table 2 ({settings.table2_runs} runs per target) '
        'at that rate; offline (compiled sim). The search starts from '
        + (
            'the installed design for the rate'
            if settings.start_from == 'installed'
            else "Table 1's gains"
            if settings.start_from == 'paper'
            else settings.start_from
        )
        + ', within '
        + (
            f'{settings.max_rig_minutes:g} min of rig time per rate (plan, trials, tracking '
            'trials)'
            if settings.max_rig_minutes > 0
            else 'no rig-time cap'
        )
        + f', at most {settings.max_trials} trials of {settings.trial_runs} run(s) per target.',
        '',
        '| rate [Hz] | below 1 um (all 7 means) | stable (no run > 5 um, no trip) | '
        'no trip | margin met | neither stable nor marked | not fitted | '
        'median worst mean [um] | 95th pct [um] |',
        '|---|---|---|---|---|---|---|---|---|',
    ]
    for key, s in summary.items():
        lines.append(
            f'| {key} | {100 * s["below_goal"]:.1f} % | {100 * s["stable"]:.1f} % | '
            f'{100 * s["no_trip"]:.1f} % | {100 * s["margin_met"]:.1f} % | {s["unmarked"]} | '
            f'{s["not_fitted"]} | '
            f'{s["median_worst_mean_um"]:.3f} | {s["p95_worst_mean_um"]:.3f} |'
        )
    seconds = [r.get('seconds', 0.0) for r in records]
    lines += [
        '',
        f'CPU per plant (all rates, one core): median {np.median(seconds):.1f} s, max '
        f'{np.max(seconds):.1f} s' + (f'; wall {wall:.0f} s for this run' if wall else ''),
        '',
        'Goals (printed, not asserted): below 1 um on >= 90 % of plants at 10 kHz and >= 75 % at '
        '1 kHz; 100 % stable at every rate, or the file marked MARGIN NOT MET (the '
        'designs that are neither are counted above).',
    ]
    for rate in settings.rates:
        lines += ['', f'Worst plants at {rate:g} Hz (their draws, relative to config/plant.yaml):']
        for r in worst_plants(records, rate):
            x = r['rates'].get(f'{rate:g}', {})
            lines.append(
                f'- plant {r["index"]}: worst mean {x.get("worst_mean_um", math.nan):.3f} um, '
                f'worst run {x.get("worst_run_um", math.nan):.3f} um, trips '
                f'{x.get("trips", "-")}, '
                + ('margin met' if x.get('margin_met') else 'MARGIN NOT MET')
                + f', gains {x.get("gains", x.get("error", ""))}; '
                + ', '.join(f'{k}={v:g}' for k, v in _relative(r['plant']).items())
            )
    failed = [r for r in records if r.get('error')]
    if failed:
        lines += ['', f'The procedure could not fit {len(failed)} plants:']
        lines += [f'- plant {r["index"]}: {r["error"]}' for r in failed]
    text = '\n'.join(lines) + '\n'
    (out / 'report.md').write_text(text)
    _figure(records, settings.rates, out / 'campaign.png')
    return text


def _report_shipped(records, settings, out: Path, summary, wall) -> str:
    """The report of the shipped designs on the plants (no procedure run)."""
    lines = [
        f'# The shipped designs on {len(records)} random plants',
        '',
        'Each plant: the controller file installed for each rate as shipped (its tables '
        "and gains are the default simulated plant's), not re-made on the plant; Table 2 "
        f'({settings.table2_runs} runs per target) at that rate; offline (compiled sim). '
        'What a rig that skips calibrate gets.',
        '',
        '| rate [Hz] | below 1 um (all 7 means) | stable (no run > 5 um, no trip) | no trip | '
        'runs with a corrected reach | tripped runs | of them after a reach S did not fit | '
        'median worst mean [um] |',
        '|---|---|---|---|---|---|---|---|',
    ]
    for key, s in summary.items():
        rs = [r['rates'].get(key, {}) for r in records]
        trips = sum(x.get('trips', 0) for x in rs)
        far = sum(x.get('trips_after_far_reach', 0) for x in rs)
        corrected = sum(x.get('corrected_reach_runs', 0) for x in rs)
        runs = len(paper.TABLE2_TARGETS) * settings.table2_runs * sum('mean_um' in x for x in rs)
        lines.append(
            f'| {key} | {100 * s["below_goal"]:.1f} % | {100 * s["stable"]:.1f} % | '
            f'{100 * s["no_trip"]:.1f} % | {corrected} of {runs} | {trips} | {far} | '
            f'{s["median_worst_mean_um"]:.3f} |'
        )
    lines += [
        '',
        'A reach that ends beyond reach_correction_band reaches again with S(x_r) '
        'corrected (reach_corrections); a trip after a reach S did not fit (one beyond '
        'following_error_limit, or corrected) says so in its FAULT message (measure the '
        'tables with calibrate); the campaign without --shipped runs the procedure on each '
        'plant.' + (f' Wall {wall:.0f} s for this run.' if wall else ''),
    ]
    text = '\n'.join(lines) + '\n'
    (out / 'report.md').write_text(text)
    _figure(records, settings.rates, out / 'campaign.png')
    return text


def _relative(drawn: dict) -> dict:
    from pam_sim.params import PlantParams

    base = PlantParams.default()
    return {
        k: round(v / getattr(base, k), 3) if k != 'supply_pressure' else v
        for k, v in drawn.items()
        if k != 'volume_per_contraction'
    }


def _figure(records, rates, path: Path):
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for rate in rates:
        w = np.sort(
            [r['rates'].get(f'{rate:g}', {}).get('worst_mean_um', np.nan) for r in records]
        )
        ax.step(w, np.arange(1, w.size + 1) / w.size, where='post', label=f'{rate:g} Hz')
    ax.axvline(GOAL_UM, color='k', ls='--', lw=0.8, label='1 um')
    ax.set_xscale('log')
    ax.set(
        xlabel='worst Table 2 mean of the plant [um]',
        ylabel='fraction of plants',
        title=f'Robustness campaign: {len(records)} random plants',
    )
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--plants', type=int, default=200, help='random plants (default 200)')
    ap.add_argument('--seed', type=int, default=1, help='campaign seed (default 1)')
    ap.add_argument('--rates', default='1000,10000', help='design rates [Hz], comma separated')
    ap.add_argument('--scheduler', default=None, help='a Dask scheduler address; default: local')
    ap.add_argument('--workers', type=int, default=None, help='LocalCluster workers (cores)')
    ap.add_argument('--out', default='results/campaign', help='results folder')
    ap.add_argument('--table2-runs', type=int, default=CampaignSettings.table2_runs)
    ap.add_argument('--max-trials', type=int, default=CampaignSettings.max_trials)
    ap.add_argument('--quick-plan', action='store_true', help='the short open-loop plan')
    ap.add_argument(
        '--start-from',
        default=CampaignSettings.start_from,
        help="where each plant's search starts: installed (the design for the rate), paper "
        '(Table 1) or a controller file (default %(default)s)',
    )
    ap.add_argument(
        '--max-rig-minutes',
        type=float,
        default=CampaignSettings.max_rig_minutes,
        help='rig time of the whole procedure per rate and plant (0: no cap; default %(default)s)',
    )
    ap.add_argument(
        '--shipped',
        action='store_true',
        help='run the installed design for each rate as shipped, not the procedure on '
        'each plant (what a rig that skips calibrate gets; its own folder under --out)',
    )
    args = ap.parse_args(argv)
    try:
        if args.plants < 1:
            raise ValueError('--plants must be at least 1')
        rates = tuple(float(r) for r in args.rates.split(','))
        settings = CampaignSettings(
            rates,
            args.table2_runs,
            args.max_trials,
            1,
            args.quick_plan,
            args.start_from,
            args.max_rig_minutes,
            args.shipped,
        )
        for rate in rates:  # a bad start or budget is refused before any plant runs
            search_start(settings.start_from, rate)
        TuningSettings(max_rig_minutes=settings.max_rig_minutes)
    except ValueError as exc:
        print(f'campaign: {exc}', file=sys.stderr)
        return 2
    out = Path(args.out) / (f'shipped_seed{args.seed}' if args.shipped else f'seed{args.seed}')
    t0 = time.perf_counter()
    records = run_campaign(args.plants, args.seed, settings, out, args.scheduler, args.workers)
    print(report(records, settings, out, time.perf_counter() - t0))
    print(f'wrote {out / "report.md"}, {out / "campaign.png"}, {out / "results.jsonl"}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
