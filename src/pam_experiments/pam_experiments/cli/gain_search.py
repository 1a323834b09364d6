"""How low Table 2 can go at a rate: a gain search with far more runs than a rig has.

    python -m pam_experiments.cli.gain_search --rate 1000 [--config F] [--generations 40]
        [--population 8] [--runs 8] [--seed 100] [--check-runs 40] [--check-seed 400]
        [--extra-delay D] [--margin] [--set mass=2.0] [--json F] [--output F]

CMA-ES (the ``cmaes`` package) over the logarithms of Kp, Ki, Kd and Ka of the
design in ``--config`` (its tables, band and filters kept), each gain set
judged on the paper's protocol (Table 2: 7 targets, max |error| over 3-5 s)
with ``--runs`` seeds per target from ``--seed``; the score is the worst
target's mean plus the mean over the targets, in um, and 10 um per trip, since
Table 2's claim is per target. The best gain set of the search and the start
are then run again on other seeds (``--check-seed``, ``--check-runs`` per
target), at the loop's delay and with the design margin's probes (one more
sample of delay, the feedback x1.5): a figure of the search's seeds alone is
partly the luck of those seeds. Offline, on the simulated plant; a rig makes
its design with ``calibrate`` within its rig-time budget. ``--output`` writes
the controller file with the best gains when it holds the margin and beats
the start on the check seeds.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
import time

import numpy as np

from pam_common import paper
from pam_common.schema import load_parameter_yaml
from pam_controller.calibration.design import parameters_yaml
from pam_controller.calibration.tuning import TuningSettings, start_values, with_values
from pam_controller.config import default_config_file, load_config
from pam_experiments.cli_common import parse_overrides
from pam_experiments.offline.closed_loop import run_positioning
from pam_sim.params import PlantParams

GAINS = ('proposed.kp', 'proposed.ki', 'proposed.kd', 'proposed.ka')
TRIP_PENALTY_UM = 10.0
STABLE_LIMIT_UM = 5.0  # a probe's run beyond this is not stable (the procedure's limit)
# the design margin the procedure asks of its winner (its probes: +1 sample, x1.5)
MARGIN_DELAY = TuningSettings.margin_delay
MARGIN_GAIN = TuningSettings.margin_gain
MARGIN_PENALTY_UM = 10.0  # on the score of a gain set that fails a margin probe (--margin)


@dataclasses.dataclass
class Look:
    """One gain set on one block of seeds, at one probe."""

    means_um: list  # per target
    worst_run_um: float
    trips: int

    @property
    def score(self) -> float:
        return max(self.means_um) + float(np.mean(self.means_um)) + TRIP_PENALTY_UM * self.trips

    @property
    def stable(self) -> bool:
        return self.trips == 0 and self.worst_run_um < STABLE_LIMIT_UM


def look(plant, config, rate, targets_mm, runs, seed, extra_delay=0.0, gain_scale=1.0) -> Look:
    targets = np.repeat(np.asarray(targets_mm, dtype=float) * 1e-3, runs)
    seeds = np.tile(np.arange(runs), len(targets_mm)) + seed
    res = run_positioning(
        plant,
        config,
        targets,
        seeds,
        sample_rate=rate,
        extra_delay=extra_delay,
        gain_scale=gain_scale,
    )
    m = res.max_abs_error.reshape(len(targets_mm), runs) * 1e6
    return Look(m.mean(axis=1).round(4).tolist(), float(m.max()), int(res.faulted.sum()))


def search(
    plant,
    base,
    rate,
    *,
    generations=40,
    population=8,
    runs=8,
    seed=100,
    sigma=0.3,
    extra_delay=0.0,
    targets_mm=paper.TABLE2_TARGETS_MM,
    progress=print,
    margin=False,
):
    """CMA-ES from ``base``'s gains (a gain at 0 stays 0). Returns (best values,
    its Look on the search's seeds, the start's Look, every evaluation).

    ``margin``: the design margin is a constraint of the search, not only of the
    check: a gain set that beats the best so far is also run with one more sample
    of delay and with the feedback x1.5 on the same seeds, and is the new best
    only when both are stable; one that is not is told to CMA-ES with
    MARGIN_PENALTY_UM on its score (unconstrained, at 1 kHz with a loop delay the
    search runs to gains that trip under either probe)."""
    from cmaes import CMA

    start = start_values(base)
    keys = [k for k in GAINS if start[k] > 0.0]
    origin = np.array([start[k] for k in keys])

    def values_of(z):
        return {k: float(f'{v:.4g}') for k, v in zip(keys, origin * np.exp(z), strict=True)}

    def judge(values):
        return look(plant, with_values(base, values), rate, targets_mm, runs, seed, extra_delay)

    def holds(values):
        config = with_values(base, values)
        return all(
            look(plant, config, rate, targets_mm, runs, seed, delay, scale).stable
            for delay, scale in ((extra_delay + MARGIN_DELAY, 1.0), (extra_delay, MARGIN_GAIN))
        )

    first = judge({})
    best_values, best = {}, first
    start_holds = holds({}) if margin else None
    progress(
        f'start: score {first.score:.3f} um, means {first.means_um}'
        + ('' if start_holds is None else f', margin {"held" if start_holds else "NOT held"}')
    )
    if margin and not start_holds:
        best = Look(first.means_um, first.worst_run_um, first.trips + 1000)  # any holding set wins
    optimizer = CMA(mean=np.zeros(len(keys)), sigma=sigma, seed=1, population_size=population)
    history = []
    for generation in range(generations):
        told = []
        for _ in range(optimizer.population_size):
            z = optimizer.ask()
            values = values_of(z)
            seen = judge(values)
            row = dict(generation=generation, values=values, **dataclasses.asdict(seen))
            score = seen.score
            if margin and seen.score < best.score:
                row['holds_margin'] = holds(values)
                if not row['holds_margin']:
                    score += MARGIN_PENALTY_UM
            history.append(row)
            told.append((z, score))
            if score < best.score:
                best_values, best = values, seen
                progress(f'generation {generation}: score {seen.score:.3f} um, {values}')
        optimizer.tell(told)
    return best_values, best, first, history


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--rate', type=float, default=1000.0, help='sample rate [Hz]')
    ap.add_argument('--config', help='the start design (default: the one installed for the rate)')
    ap.add_argument('--generations', type=int, default=40)
    ap.add_argument('--population', type=int, default=8)
    ap.add_argument('--runs', type=int, default=8, help='runs per target in the search')
    ap.add_argument('--seed', type=int, default=100, help="the search's first seed per target")
    ap.add_argument('--check-runs', type=int, default=40, help='runs per target in the check')
    ap.add_argument('--check-seed', type=int, default=400, help="the check's first seed")
    ap.add_argument(
        '--extra-delay',
        type=float,
        default=0.0,
        help='[samples] the loop answer delay every run has (0: hosted)',
    )
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument(
        '--candidates',
        type=int,
        default=5,
        help="the search's best sets checked in turn for the margin (default 5)",
    )
    ap.add_argument(
        '--margin',
        action='store_true',
        help='the margin probes as a constraint of the search (about 1.5-3x its time)',
    )
    ap.add_argument('--json', help='write the search and the check to this file')
    ap.add_argument('--output', help='write the design with the best gains here (if it holds)')
    args = ap.parse_args(argv)
    least_of = (('generations', 1), ('population', 4), ('runs', 1), ('check_runs', 1))
    for name, least in least_of + (('candidates', 1),):
        if getattr(args, name) < least:
            ap.error(f'--{name.replace("_", "-")} must be at least {least}')
    try:
        overrides = parse_overrides(args.set)
        plant = PlantParams.default().replace(**overrides) if overrides else PlantParams.default()
        config_file = args.config or default_config_file(args.rate)
        base = load_config(config_file, 'proposed')
        problem = base.nyquist_problem(args.rate)
        if problem:
            raise ValueError(problem)
    except (ValueError, OSError) as exc:
        print(f'gain_search: {exc}', file=sys.stderr)
        return 2
    evaluations = args.generations * args.population
    print(
        f'gain_search: {config_file} at {args.rate:g} Hz, {evaluations} gain sets x '
        f'{len(paper.TABLE2_TARGETS_MM)} targets x {args.runs} runs (offline)'
    )
    t0 = time.perf_counter()
    best_values, _, _, history = search(
        plant,
        base,
        args.rate,
        generations=args.generations,
        population=args.population,
        runs=args.runs,
        seed=args.seed,
        extra_delay=args.extra_delay,
        margin=args.margin,
    )
    searched = time.perf_counter() - t0
    probes = (
        ('nominal', args.extra_delay, 1.0),
        ('+1 sample', args.extra_delay + MARGIN_DELAY, 1.0),
        ('x1.5', args.extra_delay, MARGIN_GAIN),
    )

    def checked(values):
        config = with_values(base, values)
        return {
            probe: look(
                plant,
                config,
                args.rate,
                paper.TABLE2_TARGETS_MM,
                args.check_runs,
                args.check_seed,
                delay,
                scale,
            )
            for probe, delay, scale in probes
        }

    def holding(seen):
        return all(v.stable for v in seen.values())

    # the search's best sets in order of their score, until one holds the margin on
    # the check's seeds (the search itself does not probe it: that would triple its
    # cost); the best of them all is reported beside it when it does not hold
    check = {'start': checked({})}
    ranked, seen_sets = [], set()
    for row in sorted(
        history, key=lambda r: Look(r['means_um'], r['worst_run_um'], r['trips']).score
    ):
        key = tuple(sorted(row['values'].items()))
        # (with --margin: not the sets the search's own probes already saw fail)
        if key not in seen_sets and row['trips'] == 0 and row.get('holds_margin', True):
            seen_sets.add(key)
            ranked.append(row['values'])
    held_values = {}
    for rank, values in enumerate(ranked[: args.candidates]):
        seen = checked(values)
        if rank == 0:
            check['best'] = seen
        if holding(seen):
            check['best holding'], held_values = seen, values
            break
    best_values = ranked[0] if ranked else {}
    if 'best' not in check:
        check['best'] = check['start']
    targets = ' '.join(f'{t:>+8.1f}' for t in paper.TABLE2_TARGETS_MM)
    print(f'\ncheck: {args.check_runs} runs a target from seed {args.check_seed}; means [um]')
    print(f'{"":24}{targets}   worst run  trips')
    for name in check:
        for probe, _, _ in probes:
            seen = check[name][probe]
            means = ' '.join(f'{m:8.3f}' for m in seen.means_um)
            print(f'{name + " " + probe:<24}{means}   {seen.worst_run_um:8.2f}  {seen.trips:5d}')
    print(f'best gains: {best_values or "the start"} ({searched:.0f} s of search)')
    if held_values:
        print(f'best gains that hold the margin: {held_values}')
    else:
        print(f'none of the best {args.candidates} gain sets holds the margin')
    holds = bool(held_values)
    chosen = check.get('best holding', check['best'])
    wins = holds and chosen['nominal'].score < check['start']['nominal'].score
    best_values = held_values or best_values
    if args.json:
        with open(args.json, 'w') as f:
            json.dump(
                dict(
                    config=str(config_file),
                    rate_hz=args.rate,
                    plant_overrides=overrides,
                    best=best_values,
                    holds_margin=holds,
                    beats_start=wins,
                    check={
                        n: {p: dataclasses.asdict(v) for p, v in c.items()}
                        for n, c in check.items()
                    },
                    history=history,
                ),
                f,
            )
    if args.output:
        if not (best_values and holds and wins):
            why = 'no gain set beat the start' if not best_values else None
            why = why or (
                f'none of the best {args.candidates} holds the margin' if not holds else None
            )
            why = (
                why or 'the best that holds the margin does not beat the start on the check seeds'
            )
            print(f'gain_search: {args.output} not written: {why}', file=sys.stderr)
            return 1
        doc = load_parameter_yaml(open(config_file).read())
        params = next(iter(doc.values()))['ros__parameters']
        for key, value in best_values.items():
            params['proposed'][key.split('.', 1)[1]] = value
        params.setdefault('provenance', {})['gain_search'] = (
            f'Kp, Ki, Kd, Ka by gain_search from {config_file}: CMA-ES, {evaluations} gain '
            f'sets x 7 targets x {args.runs} runs (seeds {args.seed}+), offline; check on '
            f'seeds {args.check_seed}+ ({args.check_runs} a target): worst mean '
            f'{max(chosen["nominal"].means_um):.3f} um against '
            f'{max(check["start"]["nominal"].means_um):.3f}, margin held'
        )
        with open(args.output, 'w') as f:
            f.write(parameters_yaml(params))
        print(f'wrote {args.output}')
    return 0 if math.isfinite(check['best']['nominal'].score) else 1


if __name__ == '__main__':
    sys.exit(main())
