"""The main job: a positioning experiment on the simulator graph, end to end.

    python -m pam_experiments.cli.positioning [--full] [--variants proposed,pid] [--runs N] ...
    python -m pam_experiments.cli.positioning --hosted --clock realtime --rate 10000
    python -m pam_experiments.cli.positioning --host driver --hosted --clock realtime --rate 10000

For each controller variant: starts sim_node (lockstep by default), controller_node
(or, with --hosted, the controller inside sim_node's sample loop),
the recorder and the protocol runner as separate processes (what `ros2
launch pam_experiments sim_graph.launch.py` does on a full install), in a
ROS domain of its own with localhost discovery; waits for the runs; stops
everything cleanly so the bag is closed; then analyses the bags and prints
Table 2 beside the paper and writes the report and figures.

With ``--host driver`` the rig path replaces sim_node: the board emulator
on a pseudo-terminal (the pam_sim model behind the board protocol) and
driver_node, in real time; the runner then works as on a rig (no plant
reset: each run waits settle_time at the start position).
"""

from __future__ import annotations

import dataclasses
import json
import os
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path

from pam_common.argparsing import Parser
from pam_common.graph import claim_domain, executable, release_domain
from pam_common.paper import TABLE2_TARGETS as PAPER_TARGETS
from pam_common.realtime import floor_lines
from pam_experiments.analysis import analyze_experiment, fault_lines, format_table
from pam_experiments.graph_run import HOSTS, host_node, run_graph

SHORT_TARGETS = (-0.5e-3, 0.3e-3, 1.0e-3)
# [Hz] the highest rate the external graph (sim_node + controller_node over the
# topics) held in real time here (docs/results/external-graph-2026-12-24.md)
EXTERNAL_RATE_HELD = 2000.0


def targets_outside(args) -> str:
    """Why a target lies outside the working range of the controller file the
    graph will load ('' when every one is inside): the controller would refuse
    it, and a run to a refused target measures nothing."""
    from pam_controller.config import ConfigError, default_config_file, load_config

    path = args.config or default_config_file(args.rate)
    try:
        config = load_config(path)
    except ConfigError:
        return ''  # the nodes refuse the file at start-up and say why
    low, high = config.position_min, config.position_max
    for item in (*args.controller_param, *args.host_param):
        name, _, value = item.partition(':=')
        try:  # the range set on the command line wins, as in the node
            if name.endswith('position_min'):
                low = float(value)
            elif name.endswith('position_max'):
                high = float(value)
        except ValueError:
            return ''  # the node refuses the value and says why
    ranged = dataclasses.replace(config, position_min=low, position_max=high)
    bad = [t for t in args.targets if ranged.check_target(t)]  # the controller's own test
    if not bad:
        return ''
    listed = ', '.join(f'{t * 1e3:g}' for t in bad)
    return (
        f'--targets: {listed} mm outside the working range [{low * 1e3:g}, {high * 1e3:g}] '
        f'mm of {path} (position_min, position_max); accepted targets within it'
    )


def run_variant(variant, args, out: Path, domain: int) -> Path:
    targets = '[' + ','.join(repr(float(t)) for t in args.targets) + ']'
    sim_time = 'true' if args.clock == 'lockstep' else 'false'
    owner = host_node(args.host)
    describe = f"['{owner}']" if args.hosted else f"['{owner}', 'controller_node']"
    # on the rig path nothing resets the plant: each run settles at the start
    reset = ['-p', "reset_service:=''"] if args.host == 'driver' else []
    runner = [
        executable('pam_experiments', 'positioning_runner'),
        '--ros-args',
        '-p',
        f'use_sim_time:={sim_time}',
        '-p',
        f'targets:={targets}',
        '-p',
        f'runs_per_target:={args.runs}',
        '-p',
        f'seed_base:={args.seed}',
        '-p',
        'min_recorders:=1',
        '-p',
        f'describe_nodes:={describe}',
        '-p',
        f'clear_fault_service:=/{owner if args.hosted else "controller_node"}/clear_fault',
        *reset,
    ]
    n_runs = len(args.targets) * args.runs
    return run_graph(
        variant, variant, runner, ' done (target', n_runs, args, out, domain, args.host
    )


def main(argv=None):
    ap = Parser(description=__doc__.split('\n\n')[0])
    ap.add_argument(
        '--full',
        action='store_true',
        help='the paper protocol: 7 targets x 20 runs (overrides --targets/--runs)',
    )
    ap.add_argument(
        '--variants', default='proposed,pid', help='controller variants, comma separated'
    )
    ap.add_argument('--targets', default=None, help='targets in mm, comma separated')
    ap.add_argument('--runs', type=int, default=2, help='runs per target')
    ap.add_argument('--rate', type=float, default=1000.0, help='sample rate of the graph [Hz]')
    ap.add_argument(
        '--hosted',
        action='store_true',
        help='the controller inside sim_node (controller:=hosted), no controller_node',
    )
    ap.add_argument(
        '--host',
        default='sim',
        choices=HOSTS,
        help='the valve\'s owner: sim_node, or driver_node on the board emulator (the rig '
        'path, real time only)',
    )
    ap.add_argument(
        '--clock',
        default='lockstep',
        choices=('lockstep', 'realtime'),
        help='sim time waits for the graph (lockstep) or runs by the wall clock',
    )
    ap.add_argument(
        '--load',
        type=int,
        default=0,
        metavar='N',
        help='real time: N other processes busy on a core each for the whole run (a rig '
        'PC\'s recorder, GUI or build); the floors are measured under it too',
    )
    ap.add_argument(
        '--config',
        type=Path,
        default=None,
        help='the controller file for every variant (default: the one installed for the rate)',
    )
    ap.add_argument(
        '--host-param',
        action='append',
        default=[],
        metavar='NAME:=VALUE',
        help='a parameter of the host (sim_node, or driver_node), repeatable: another plant '
        '(plant.mass:=2.5), command_hold_after:=0, ...',
    )
    ap.add_argument(
        '--controller-param',
        action='append',
        default=[],
        metavar='NAME:=VALUE',
        help='a parameter of controller_node (not --hosted), repeatable: '
        'state_rate:=1000.0, cpu_affinity:=0, ...',
    )
    ap.add_argument('--storage', default='mcap', choices=('mcap', 'sqlite3'))
    ap.add_argument('--seed', type=int, default=0, help='seed of the first run')
    ap.add_argument(
        '--out',
        type=Path,
        default=None,
        help='results folder (default results/positioning/<time>)',
    )
    args = ap.parse_args(argv)
    for flag, items in (
        ('--host-param', args.host_param),
        ('--controller-param', args.controller_param),
    ):
        for item in items:
            if ':=' not in item or item.startswith(':='):
                ap.error(f'{flag} {item!r}: accepted NAME:=VALUE (e.g. plant.mass:=2.5)')
    if args.controller_param and args.hosted:
        ap.error(
            '--controller-param: with --hosted there is no controller_node (use --host-param)'
        )
    if args.full:
        args.targets, args.runs = PAPER_TARGETS, 20
    elif args.targets:
        try:
            args.targets = tuple(float(t) * 1e-3 for t in args.targets.split(','))
        except ValueError:
            ap.error(f'--targets {args.targets!r}: accepted numbers in mm, e.g. -0.5,0.3,1')
    else:
        args.targets = SHORT_TARGETS
    if args.runs < 1:
        ap.error('--runs must be at least 1')
    if args.host == 'driver' and args.clock != 'realtime':
        ap.error('--host driver runs on the wall clock: add --clock realtime')
    if args.load and args.clock != 'realtime':
        ap.error('--load is for real time (lockstep waits for the graph whatever the load)')
    if args.load < 0:
        ap.error('--load must be 0 or more')
    if args.config is not None and not args.config.is_file():
        ap.error(f'--config {args.config}: no such file (a controller YAML, e.g. config/*.yaml)')
    outside = targets_outside(args)
    if outside:
        ap.error(outside)
    if args.clock == 'realtime' and not args.hosted and args.rate > EXTERNAL_RATE_HELD:
        # not refused: a faster PC may hold more; but say it before the runs fail
        print(
            f'positioning: warning: over the topics in real time this 2-core machine holds '
            f'the graph up to {EXTERNAL_RATE_HELD:g} Hz (docs/realtime.md); at '
            f'{args.rate:g} Hz the samples, commands and the recorder fall behind (at 10 '
            'kHz the recorder missed the runner\'s first event for 30 s): --hosted runs the '
            'controller beside the valve at any rate',
            file=sys.stderr,
            flush=True,
        )
    out = args.out or Path('results/positioning') / datetime.now().strftime('%Y%m%d-%H%M%S')
    out.mkdir(parents=True, exist_ok=True)
    variants = [v.strip() for v in args.variants.split(',') if v.strip()]
    n = len(args.targets) * args.runs
    mode = f'{args.clock}, controller {"hosted" if args.hosted else "external"}'
    if args.host == 'driver':
        mode += ', driver_node on the board emulator'
    if args.load:
        mode += f', {args.load} busy process(es) beside it'
    where = 'rig path (emulated board)' if args.host == 'driver' else 'simulator graph'
    print(
        f'positioning experiment on the {where}: {len(variants)} variant(s) x {n} runs x '
        f'5 s at {args.rate:g} Hz ({mode}) -> {out}',
        flush=True,
    )
    domain = os.environ.get('PAM_EXPERIMENT_DOMAIN')  # else one claimed per graph
    busy = [subprocess.Popen([sys.executable, '-c', 'while True: pass']) for _ in range(args.load)]
    try:
        return run_all(args, variants, out, domain, mode)
    except RuntimeError as exc:
        # a node that refused its parameters, one that ended, a runner that failed:
        # said as the node said it; the logs and what was recorded stay in out/
        print(f'positioning: {exc}\n(logs: {out / "logs"})', file=sys.stderr)
        return 2 if 'refusing to start' in str(exc) else 1
    finally:
        for proc in busy:
            proc.kill()


def run_all(args, variants, out, domain, mode) -> int:
    bags = []
    for k, variant in enumerate(variants):
        t = time.monotonic()
        # a domain per graph: the previous graph's participants linger in discovery
        claimed = claim_domain() if domain is None else None
        try:
            bags.append(run_variant(variant, args, out, claimed or int(domain) + k))
        finally:
            if claimed:
                release_domain(claimed)
        print(f'  {variant}: {time.monotonic() - t:.0f} s', flush=True)
    timing = {}
    results, rows, files = analyze_experiment(
        bags, out, f'Graph at {args.rate:g} Hz, {mode}, recorded as bags.', timing
    )
    print(format_table(rows))
    for line in fault_lines(results):
        print(f'  {line}')
    if args.clock == 'realtime':
        for bag, line in timing.items():
            print(f'  loop of {Path(bag).name}: {line}')
        # the machine's floor beside the figure, measured now
        for line in floor_lines(1.0 / args.rate, 5.0):
            print(f'  {line}')
    (out / 'summary.json').write_text(json.dumps([r.__dict__ for r in rows], indent=2))
    print(f'report: {out / "report.md"} ({len(files)} files)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
