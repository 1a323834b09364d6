"""The tracking protocol: point-to-point moves, ramps and sinusoids.

    python -m pam_experiments.cli.tracking [--rate 10000] [--json F] [--out DIR] [--cases a,b]
    python -m pam_experiments.cli.tracking --graph [--hosted] [--clock realtime] [--rate 10000]
    (make tracking ARGS="--json F")

Offline (the default) on the compiled sim and controller; with --graph
through the simulator graph (sim_node, controller_node or the hosted
controller, the recorder and tracking_runner, one graph per variant, in a
domain of their own), recorded as bags and judged from them.

Every case starts with the mover held at the reference's start (1 s of the
positioning law, so that the loop is in its following phase), then follows
the reference, then holds its end for the case's hold time. Variants:

- ``tracking``: the tracking controller (pam_controller.core.track): S of
  the reference plus the measured velocity and acceleration feed-forward,
  the following-phase law (Compensator D, integrator, Ka) throughout, and the
  positioning law's hold at the end;
- ``pid``: the PID baseline following the same reference (no feed-forward);
- ``positioning``: the positioning controller fed the reference as a stream
  of targets (20 per second), each with its open-loop reaching phase.

Figures per case and variant: RMS and max of x_ref - x over the reference
(lead-in included), the final error after the hold, the settle time (from
the end until |error| stays below 1 um), and for sines the phase lag of x
behind x_ref. Offline (compiled sim and controller), no clock.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from pam_controller.config import default_config_file, load_config
from pam_controller.trajectory import Limits, build_reference
from pam_experiments.cli_common import parse_overrides
from pam_experiments.graph_run import run_graph
from pam_experiments.offline.tracking import run_protocol
from pam_experiments.protocols.tracking import (
    CASES,
    HOME,
    PRE_HOLD,
    VARIANTS,
    TrackingResult,
    approach_spec,
    check_cases,
    hold_of,
    runs_from_bag,
    start_of,
    table,
)
from pam_sim.params import PlantParams

TABLE_UNITS = ' (x_ref - x; RMS and max over the reference, final after the hold) [um]'


def figures(results, out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    files = []
    for case in dict.fromkeys(r.case for r in results):
        rs = [r for r in results if r.case == case]
        fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
        shown = next((r for r in rs if r.t.size), rs[0])  # not a run tripped before it
        ax1.plot(shown.t, shown.x_ref * 1e3, 'k--', lw=1, label='reference')
        for r in rs:
            ax1.plot(r.t, r.x * 1e3, lw=0.8, label=r.variant)
            ax2.plot(r.t, (r.x_ref - r.x) * 1e6, lw=0.8, label=r.variant)
        ax1.set(ylabel='x [mm]', title=f'tracking: {case}')
        ax2.set(xlabel='t [s]', ylabel='x_ref - x [um]')
        ax2.set_ylim(-20, 20)
        ax1.legend(fontsize=7)
        fig.tight_layout()
        path = out / f'{case.replace("/", "_per_")}.png'
        fig.savefig(path, dpi=90)
        plt.close(fig)
        files.append(path)
    return files


# variant -> (the controller's variant, the runner's mode)
GRAPH_VARIANTS = {
    'tracking': ('proposed', 'trajectory'),
    'pid': ('pid', 'trajectory'),
    'positioning': ('proposed', 'stream'),
}


def run_graph_protocol(args) -> int:
    import os
    from datetime import datetime

    from pam_common.graph import claim_domain, executable, release_domain

    try:
        if args.set:
            raise ValueError('--set is offline only (the graph runs the default plant)')
        if args.runs < 1:
            raise ValueError('--runs must be at least 1')
        cases = check_cases(args.cases.split(',') if args.cases else CASES)
        variants = [v.strip() for v in args.variants.split(',') if v.strip()]
        unknown = [v for v in variants if v not in GRAPH_VARIANTS]
        if unknown or not variants:
            raise ValueError(f'unknown variants {unknown}; accepted: {list(GRAPH_VARIANTS)}')
    except ValueError as exc:
        print(f'tracking: {exc}', file=sys.stderr)
        return 2
    stamp = datetime.now().strftime('graph-%Y%m%d-%H%M%S')
    out = Path(args.out or Path('results/tracking') / stamp)
    out.mkdir(parents=True, exist_ok=True)
    mode = f'{args.clock}, controller {"hosted" if args.hosted else "external"}'
    seconds = sum(_case_seconds(c) for c in cases) * args.runs
    print(
        f'tracking protocol through the simulator graph: {len(variants)} variant(s) x '
        f'{len(cases) * args.runs} runs ({seconds:.0f} s of sample time each) at '
        f'{args.rate:g} Hz ({mode}) -> {out}',
        flush=True,
    )
    sim_time = 'true' if args.clock == 'lockstep' else 'false'
    host = 'sim_node' if args.hosted else 'controller_node'
    describe = "['sim_node']" if args.hosted else "['sim_node', 'controller_node']"
    domain = os.environ.get('PAM_EXPERIMENT_DOMAIN')  # else one claimed per graph
    bags = []
    for k, name in enumerate(variants):
        variant, runner_mode = GRAPH_VARIANTS[name]
        runner = [
            executable('pam_experiments', 'tracking_runner'),
            '--ros-args',
            '-p', f'use_sim_time:={sim_time}',
            '-p', f'cases:=[{",".join(repr(c) for c in cases)}]',
            '-p', f'runs_per_case:={args.runs}',
            '-p', f'mode:={runner_mode}',
            '-p', f'variant_label:={name}',
            '-p', f'seed_base:={args.seed}',
            '-p', f'clear_fault_service:=/{host}/clear_fault',
            '-p', 'min_recorders:=1',
            '-p', f'describe_nodes:={describe}',
        ]  # fmt: skip
        if args.config:
            runner += ['-p', f'controller_config:={args.config}']
        t = time.monotonic()
        claimed = claim_domain() if domain is None else None
        try:
            bags.append(
                run_graph(
                    name,
                    variant,
                    runner,
                    ' done (',
                    len(cases) * args.runs,
                    args,
                    out,
                    claimed or int(domain) + k,
                )  # fmt: skip
            )
        except RuntimeError as exc:
            print(f'tracking: {exc}', file=sys.stderr)
            return 1
        finally:
            if claimed:
                release_domain(claimed)
        print(f'  {name}: {time.monotonic() - t:.0f} s', flush=True)
    timing = {}
    analyse_bags(bags, out, args.json, f'through the graph at {args.rate:g} Hz ({mode})', timing)
    if args.clock == 'realtime':
        print_loop_and_floors(timing, args.rate)
    print(f'bags in {out / "bags"}')
    return 0


def print_loop_and_floors(timing: dict, rate: float) -> None:
    """A real-time figure beside how its loop answered (``timing``: analyse_bags'
    line per hosted bag) and the machine's floors, measured now (as positioning)."""
    from pam_common.realtime import floor_lines

    for bag, line in timing.items():
        print(f'  loop of {Path(bag).name}: {line}')
    for line in floor_lines(1.0 / rate, 5.0):
        print(f'  {line}')


def analyse_bags(
    bags, out: Path, json_path, title: str, timing: dict | None = None
) -> list[TrackingResult]:
    """Judge the runs of tracking bags (tracking_runner's events); print the
    table, write out/summary.json, the JSON asked for and the figures.
    ``timing``: filled with each hosted bag's loop_timing line (its blocks'
    latencies), from the same read."""
    from pam_experiments.analysis import loop_timing
    from pam_recording.bag import read_bag

    results = []
    for bag in bags:
        data = read_bag(bag, targets=True)
        if timing is not None and data.latency.size and data.sample_period > 0:
            line = loop_timing(data.latency, data.sample_period)
            if line:
                timing[str(bag)] = line
        results += runs_from_bag(data)
    order = {c: i for i, c in enumerate(CASES)}
    results.sort(
        key=lambda r: (order.get(r.case, len(order)), r.run, VARIANTS.index(r.variant)
                       if r.variant in VARIANTS else len(VARIANTS))
    )  # fmt: skip
    print(table(results, f'Tracking protocol {title}' + TABLE_UNITS))
    agree = [r for r in results if r.action_rms_um is not None]
    if agree:
        worst = max(abs(r.rms_um - r.action_rms_um) for r in agree)
        print(
            f'the bag and the follow_trajectory results agree on the RMS within {worst:.3f} um '
            f'({len(agree)} runs)'
        )
    records = [r.record() for r in results]
    out.mkdir(parents=True, exist_ok=True)
    (out / 'summary.json').write_text(json.dumps(records, indent=1))
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        Path(json_path).write_text(json.dumps(records, indent=1))
        print(f'wrote {json_path}')
    files = figures(results, out / 'figures')
    print(f'wrote {len(files)} figures in {out / "figures"}')
    return results


def _case_seconds(case: str) -> float:
    """Sample time of one run of the case: approach, pre-hold, reference, hold."""
    limits = Limits.of(load_config(default_config_file(), 'proposed'))
    start = start_of(case)
    approach = approach_spec(start, limits)
    reach = build_reference(approach, 1000.0, HOME, limits).duration if approach else 0.0
    ref = build_reference(CASES[case], 1000.0, start, limits)
    return reach + PRE_HOLD + ref.duration + hold_of(CASES[case])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--rate', type=float, default=10000.0, help='loop rate [Hz] (default 10 kHz)')
    ap.add_argument('--config', default=None, help='controller file (default: the rate\'s)')
    ap.add_argument('--cases', default=None, help=f'comma separated, of: {", ".join(CASES)}')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument(
        '--extra-delay',
        type=float,
        default=0.0,
        metavar='SAMPLES',
        help='offline: every answer this many samples late (a fraction: that part of a '
        'period, as an answer over the topics is); 0.75 models the external graph at 1 kHz',
    )
    ap.add_argument('--json', help='write one record per case and variant')
    ap.add_argument(
        '--out',
        default=None,
        help='figures folder ("" for none; default results/tracking, with --graph '
        'results/tracking/graph-<time>, bags included)',
    )
    graph = ap.add_argument_group('through the graph')
    graph.add_argument('--graph', action='store_true', help='run it through the sim graph')
    graph.add_argument('--hosted', action='store_true', help='the controller inside sim_node')
    graph.add_argument('--clock', default='lockstep', choices=('lockstep', 'realtime'))
    graph.add_argument(
        '--variants', default=','.join(VARIANTS), help=f'comma separated, of {VARIANTS}'
    )
    graph.add_argument('--runs', type=int, default=1, help='runs per case')
    graph.add_argument('--storage', default='mcap', choices=('mcap', 'sqlite3'))
    ap.add_argument(
        '--analyze',
        nargs='+',
        metavar='BAG',
        help='judge recorded tracking bags (tracking_runner and recorder, e.g. on a rig)',
    )
    args = ap.parse_args(argv)
    if args.analyze:
        missing = [b for b in args.analyze if not Path(b).exists()]
        if missing:
            print(f'tracking: no such bag {missing}', file=sys.stderr)
            return 2
        out = Path(args.out or Path(args.analyze[0]).parent / 'analysis')
        results = analyse_bags(args.analyze, out, args.json, 'from the bags')
        if not results:
            print('tracking: no complete tracking run in these bags', file=sys.stderr)
            return 1
        return 0
    if args.graph:
        return run_graph_protocol(args)
    args.out = 'results/tracking' if args.out is None else args.out
    try:
        plant = PlantParams.default().replace(**parse_overrides(args.set))
        cases = check_cases(args.cases.split(',') if args.cases else CASES)
        results = run_protocol(plant, args.rate, args.config, cases, args.seed, args.extra_delay)
    except (ValueError, OSError) as exc:
        print(f'tracking: {exc}', file=sys.stderr)
        return 2
    delayed = f', answers {args.extra_delay:g} sample late' if args.extra_delay else ''
    print(table(results, f'Tracking protocol offline at {args.rate:g} Hz{delayed}' + TABLE_UNITS))
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps([r.record() for r in results], indent=1))
        print(f'wrote {args.json}')
    if args.out:
        files = figures(results, Path(args.out))
        print(f'wrote {len(files)} figures in {args.out}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
