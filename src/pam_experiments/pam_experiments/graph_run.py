"""One simulated graph run to its end, as processes (a library of the CLIs).

sim_node (lockstep or real time), or the rig path (the board emulator on a
pty and driver_node, real time only), controller_node or the hosted
controller, the recorder and a protocol runner, in a ROS domain of their own
with localhost discovery; the runner's log lines count its runs; everything
is stopped cleanly so that the bag is closed. The main job and the tracking
protocol run their graphs through it.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

from pam_common.graph import Graph, executable, isolated_env

HOSTS = ('sim', 'driver')


def host_node(host: str) -> str:
    """The node that owns the valve (and hosts the controller with --hosted)."""
    return {'sim': 'sim_node', 'driver': 'driver_node'}[host]


def loop_cpus(args, host: str) -> tuple[list[str], list[str]]:
    """Real time over the topics (sim_node + controller_node): each loop process's
    threads on a CPU of its own, sim_node's on the last and controller_node's on
    the first, as ros2_control pins its update thread (cpu_affinity). Left to the
    scheduler, the two SCHED_FIFO loops at one priority now and then share a core
    and wait for each other: at 2 kHz with the recorder 51-85 % of the answers came
    within the period (three 15 s runs), pinned 79-86 %; the protocol at 1 mm held
    3 of 10 runs below 1 um against 8 of 10 pinned (2026-12-24). Not on the rig
    path, where the board emulator is a third loop (driver_node and controller_node
    pinned so at 1 kHz: 6 and 1 of 10 below 1 um at 0.3 / 1 mm, unpinned 9 and 1),
    not where a parameter names a CPU already, not on one CPU. Returns the (host,
    controller) parameter words."""
    cpus = sorted(os.sched_getaffinity(0))
    named = any(
        item.startswith('cpu_affinity:=')
        for item in (*getattr(args, 'host_param', ()), *getattr(args, 'controller_param', ()))
    )
    if args.hosted or args.clock != 'realtime' or host != 'sim' or len(cpus) < 2 or named:
        return [], []
    return ['-p', f'cpu_affinity:={cpus[-1]}'], ['-p', f'cpu_affinity:={cpus[0]}']


def param_words(items) -> list[str]:
    """NAME:=VALUE items as a node's ``-p`` command-line words."""
    return [w for item in items for w in ('-p', item)]


def start_host(graph: Graph, host: str, variant: str, args, logdir: Path) -> list:
    """sim_node, or the board emulator and driver_node; the processes to watch."""
    host_args = param_words(getattr(args, 'host_param', ())) + loop_cpus(args, host)[0]
    if args.hosted:
        host_args += ['-p', 'controller:=hosted', '-p', f'variant:={variant}']
        host_args += controller_file_args(args, 'controller_config')
    if host == 'sim':
        sim = [executable('pam_sim', 'sim_node'), '--ros-args', '-p', f'rate:={args.rate}']
        sim += ['-p', f'clock_mode:={args.clock}', *host_args]
        return [graph.start('sim', sim)]
    if args.clock != 'realtime':
        raise ValueError('the rig path (driver_node and a board) runs on the wall clock only')
    link = logdir / 'board'
    board = graph.start('board', board_emulator(link, args.rate, '--seed', str(args.seed + 1)))
    wait_for_log(graph, 'board', 'loop thread', board, 60)
    driver = graph.start('driver', driver_node(link, args.rate, *host_args))
    return [board, driver]


def controller_file_args(args, parameter: str = 'config_file') -> list[str]:
    """The controller file the run names (``args.config``) as the node's parameter:
    controller_node's ``config_file``, or a host's ``controller_config``."""
    config = getattr(args, 'config', None)
    return ['-p', f'{parameter}:={Path(config).resolve()}'] if config else []


def board_emulator(link, rate: float, *extra) -> list[str]:
    """The board emulator's command line: its pty at ``link``, its control socket at
    ``link``.ctl."""
    return [
        executable('pam_emulator', 'board_emulator'),
        '--link',
        str(link),
        '--control',
        f'{link}.ctl',
        '--rate',
        str(rate),
        *extra,
    ]


def driver_node(port, rate: float, *params) -> list[str]:
    """driver_node's command line on ``port`` at ``rate``; ``params``: further
    ``-p NAME:=VALUE`` words."""
    return [
        executable('pam_driver', 'driver_node'),
        '--ros-args',
        '-p',
        f'port:={port}',
        '-p',
        f'rate:={rate}',
        *params,
    ]


def run_graph(
    name, variant, runner_cmd, done_text, n_runs, args, out: Path, domain: int, host: str = 'sim'
) -> Path:
    """One graph (sim_node or board + driver_node, controller or hosted,
    recorder, a runner) in its own domain until the runner ends; the bag
    out/bags/<name>. The runner's log lines containing done_text count its
    runs."""
    bag = out / 'bags' / name
    logdir = out / 'logs' / name
    graph = Graph(isolated_env(domain), logdir)
    sim_time = 'true' if args.clock == 'lockstep' else 'false'
    try:
        watched = start_host(graph, host, variant, args, logdir)
        if not args.hosted:
            watched.append(
                graph.start(
                    'controller',
                    [
                        executable('pam_controller', 'controller_node'),
                        '--ros-args',
                        '-p',
                        f'use_sim_time:={sim_time}',
                        '-p',
                        f'sample_rate:={args.rate}',
                        '-p',
                        f'variant:={variant}',
                        *controller_file_args(args),
                        *param_words(getattr(args, 'controller_param', ())),
                        *loop_cpus(args, host)[1],
                    ],
                )
            )
        recorder = graph.start(
            'recorder',
            [
                executable('pam_recording', 'recorder'),
                '--ros-args',
                '-p',
                f'use_sim_time:={sim_time}',
                '-p',
                f'bag:={bag}',
                '-p',
                f'storage:={args.storage}',
            ],
        )
        watched.append(recorder)
        wait_for_log(graph, 'recorder', 'recording', recorder, 60)
        runner = graph.start('runner', runner_cmd)
        t0 = time.monotonic()
        shown = 0
        while runner.poll() is None:
            time.sleep(0.5)
            for node, proc in zip(graph.names(), graph_procs(graph), strict=True):
                if proc in watched and proc.poll() is not None:
                    raise RuntimeError(
                        f'{node} ended ({proc.returncode}) during the runs:\n'
                        f'{graph.output(node)[-3000:]}'
                    )
            done = graph.output('runner').count(done_text)
            if done != shown:
                shown = done
                left = (time.monotonic() - t0) / done * (n_runs - done)
                print(f'  {name}: {done}/{n_runs} runs, about {left:.0f} s left', flush=True)
        if runner.returncode != 0:
            raise RuntimeError(
                f'the runner failed ({runner.returncode}):\n{graph.output("runner")[-3000:]}'
            )
        # no new samples, then let the recorder take what is still in flight
        graph.stop('sim')
        graph.stop('driver')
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


def graph_procs(graph):
    return [proc for _, proc, _ in graph.procs]


def wait_for_log(graph, name, text, proc, timeout):
    deadline = time.monotonic() + timeout
    while text not in graph.output(name):
        if proc.poll() is not None or time.monotonic() > deadline:
            raise RuntimeError(f'{name} did not start:\n{graph.output(name)[-3000:]}')
        time.sleep(0.1)
