"""The main job: a positioning experiment on the simulator graph, end to end.

    python -m pam_experiments.main_job [--full] [--variants proposed,pid] [--runs N] ...

For each controller variant: starts sim_node (lockstep), controller_node,
the recorder and the protocol runner as separate processes (what `ros2
launch pam_experiments sim_graph.launch.py` does on a full install), in a
ROS domain of its own with localhost discovery; waits for the runs; stops
everything cleanly so the bag is closed; then analyses the bags and prints
Table 2 beside the paper and writes the report and figures.
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from datetime import datetime
from pathlib import Path

from ament_index_python.packages import get_package_prefix

from pam_common.paper import TABLE2_TARGETS as PAPER_TARGETS

from .analysis import format_table
from .analyze_bags import analyze

SHORT_TARGETS = (-0.5e-3, 0.3e-3, 1.0e-3)


def executable(package: str, name: str) -> str:
    return os.path.join(get_package_prefix(package), 'lib', package, name)


class Graph:
    """The processes of one experiment; always ended, even on error."""

    def __init__(self, env, logdir: Path):
        self.env, self.logdir, self.procs = env, logdir, []

    def start(self, name, argv):
        log = open(self.logdir / f'{name}.log', 'w')
        p = subprocess.Popen(
            argv, env=self.env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
        )
        self.procs.append((name, p, log))
        return p

    def stop(self, name=None, timeout=20.0):
        for n, p, log in reversed(self.procs):
            if name is not None and n != name:
                continue
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGINT)
                try:
                    p.wait(timeout=timeout)
                except subprocess.TimeoutExpired:
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait()
            log.close()

    def output(self, name) -> str:
        return (self.logdir / f'{name}.log').read_text()


def run_variant(variant, args, out: Path, domain: int) -> Path:
    bag = out / 'bags' / variant
    logdir = out / 'logs' / variant
    logdir.mkdir(parents=True, exist_ok=True)
    env = dict(
        os.environ,
        ROS_DOMAIN_ID=str(domain),
        ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST',
        PYTHONUNBUFFERED='1',
    )
    graph = Graph(env, logdir)
    targets = '[' + ','.join(repr(float(t)) for t in args.targets) + ']'
    try:
        graph.start(
            'sim',
            [
                executable('pam_sim', 'sim_node'),
                '--ros-args',
                '-p',
                f'rate:={args.rate}',
                '-p',
                'clock_mode:=lockstep',
            ],
        )
        graph.start(
            'controller',
            [
                executable('pam_controller', 'controller_node'),
                '--ros-args',
                '-p',
                'use_sim_time:=true',
                '-p',
                f'sample_rate:={args.rate}',
                '-p',
                f'variant:={variant}',
            ],
        )
        recorder = graph.start(
            'recorder',
            [
                executable('pam_experiments', 'recorder'),
                '--ros-args',
                '-p',
                'use_sim_time:=true',
                '-p',
                f'bag:={bag}',
                '-p',
                f'storage:={args.storage}',
            ],
        )
        wait_for_log(graph, 'recorder', 'recording', recorder, 60)
        runner = graph.start(
            'runner',
            [
                executable('pam_experiments', 'positioning'),
                '--ros-args',
                '-p',
                'use_sim_time:=true',
                '-p',
                f'targets:={targets}',
                '-p',
                f'runs_per_target:={args.runs}',
                '-p',
                f'seed_base:={args.seed}',
                '-p',
                'min_recorders:=1',
            ],
        )
        n_runs = len(args.targets) * args.runs
        t0 = time.monotonic()
        shown = 0
        while runner.poll() is None:
            time.sleep(0.5)
            done = graph.output('runner').count(' done (target')
            if done != shown:
                shown = done
                left = (time.monotonic() - t0) / done * (n_runs - done)
                print(f'  {variant}: {done}/{n_runs} runs, about {left:.0f} s left', flush=True)
        if runner.returncode != 0:
            raise RuntimeError(
                f'the runner failed ({runner.returncode}):\n{graph.output("runner")[-3000:]}'
            )
        # no new samples, then let the recorder take what is still in flight
        graph.stop('sim')
        graph.stop('controller')
        time.sleep(1.0)
        graph.stop('recorder')
        print(
            '  '
            + next(
                line
                for line in graph.output('recorder').splitlines()
                if line.startswith('recorder: ')
            ),
            flush=True,
        )
    finally:
        graph.stop()
    return bag


def wait_for_log(graph, name, text, proc, timeout):
    deadline = time.monotonic() + timeout
    while text not in graph.output(name):
        if proc.poll() is not None or time.monotonic() > deadline:
            raise RuntimeError(f'{name} did not start:\n{graph.output(name)[-3000:]}')
        time.sleep(0.1)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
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
    ap.add_argument('--storage', default='mcap', choices=('mcap', 'sqlite3'))
    ap.add_argument('--seed', type=int, default=0, help='seed of the first run')
    ap.add_argument(
        '--out',
        type=Path,
        default=None,
        help='results folder (default results/positioning/<time>)',
    )
    args = ap.parse_args(argv)
    if args.full:
        args.targets, args.runs = PAPER_TARGETS, 20
    elif args.targets:
        args.targets = tuple(float(t) * 1e-3 for t in args.targets.split(','))
    else:
        args.targets = SHORT_TARGETS
    if args.runs < 1:
        ap.error('--runs must be at least 1')
    out = args.out or Path('results/positioning') / datetime.now().strftime('%Y%m%d-%H%M%S')
    out.mkdir(parents=True, exist_ok=True)
    variants = [v.strip() for v in args.variants.split(',') if v.strip()]
    n = len(args.targets) * args.runs
    print(
        f'positioning experiment on the simulator graph: {len(variants)} variant(s) x {n} runs x '
        f'5 s at {args.rate:g} Hz (lockstep) -> {out}',
        flush=True,
    )
    domain = int(os.environ.get('PAM_EXPERIMENT_DOMAIN', (os.getpid() % 90) + 101))
    bags = []
    for k, variant in enumerate(variants):
        t = time.monotonic()
        # a domain per graph: the previous graph's participants linger in discovery
        bags.append(run_variant(variant, args, out, domain + k))
        print(f'  {variant}: {time.monotonic() - t:.0f} s', flush=True)
    _, rows, files = analyze(bags, out, f'Graph at {args.rate:g} Hz, lockstep, recorded as bags.')
    print(format_table(rows))
    (out / 'summary.json').write_text(json.dumps([r.__dict__ for r in rows], indent=2))
    print(f'report: {out / "report.md"} ({len(files)} files)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
