"""Benchmark of the graph: sim_node and controller_node as processes.

    python -m pam_experiments.bench.graph [--mode realtime|lockstep] [--seconds 60] [--rate 1000]

Starts both nodes in a domain of its own (localhost discovery), commands a
target, runs for the given wall time and prints what sim_node measured at
the plant: achieved sample rate, the fraction of samples whose command
arrived before the next sample was due, and the command latency (sample out
-> its command in). Figures only; nothing is asserted.
"""

from __future__ import annotations

import argparse
import atexit
import json
import os
import subprocess
import sys
import tempfile
import time

import rclpy
from diagnostic_msgs.msg import DiagnosticArray
from std_srvs.srv import Trigger

from pam_common import topics
from pam_common.graph import Graph, claim_domain, executable, isolated_env
from pam_common.node import spin_once
from pam_common.realtime import floor_lines
from pam_experiments.graph_run import param_words
from pam_msgs.msg import PositionTarget


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--mode', choices=('realtime', 'lockstep'), default='realtime')
    ap.add_argument('--seconds', type=float, default=60.0, help='wall time of the measurement')
    ap.add_argument('--rate', type=float, default=1000.0, help='sample rate [Hz]')
    ap.add_argument(
        '--domain', type=int, default=None, help='ROS_DOMAIN_ID (default: one claimed, free)'
    )
    ap.add_argument(
        '--record',
        action='store_true',
        help='also run the recorder and print what it lost (pam_recording)',
    )
    ap.add_argument(
        '--fifo',
        type=int,
        default=0,
        metavar='PRIO',
        help='run both nodes under SCHED_FIFO at this priority (needs root; 0: off)',
    )
    ap.add_argument(
        '--hosted',
        action='store_true',
        help='the controller inside sim_node (controller:=hosted), no controller_node',
    )
    ap.add_argument(
        '--spin-wait',
        type=float,
        default=0.0,
        help='hosted real time: sim_node spin_wait [s] (0: sleep only)',
    )
    ap.add_argument(
        '--sim-arg',
        action='append',
        default=[],
        metavar='NAME:=VALUE',
        help='a further sim_node parameter (repeatable), e.g. live_rate:=20.0',
    )
    ap.add_argument(
        '--controller-arg',
        action='append',
        default=[],
        metavar='NAME:=VALUE',
        help='a further controller_node parameter (repeatable), e.g. cpu_affinity:=0',
    )
    ap.add_argument(
        '--load',
        type=int,
        default=0,
        metavar='N',
        help='N other processes busy on a core each for the whole run (a rig PC\'s '
        'recorder, GUI or build)',
    )
    args = ap.parse_args(argv)

    # the load first: the floors below are measured under it too
    busy = [subprocess.Popen([sys.executable, '-c', 'while True: pass']) for _ in range(args.load)]
    atexit.register(lambda: [p.kill() for p in busy])  # whatever fails below
    if args.mode == 'realtime':
        # the floors under every real-time figure: a bare loop at the same period,
        # with the default scheduling and with the loops' real-time configuration
        for line in floor_lines(1.0 / args.rate):
            print(line, flush=True)
    env = isolated_env(args.domain if args.domain is not None else claim_domain())
    os.environ.update(
        ROS_DOMAIN_ID=env['ROS_DOMAIN_ID'], ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST'
    )
    sim_time = 'true' if args.mode == 'lockstep' else 'false'
    rt = ['chrt', '-f', str(args.fifo)] if args.fifo > 0 else []
    logs = tempfile.mkdtemp(prefix='pam_bench_')
    graph = Graph(env, logs)
    hosted = (
        ['-p', 'controller:=hosted', '-p', f'spin_wait:={args.spin_wait}'] if args.hosted else []
    )
    hosted += param_words(args.sim_arg)
    graph.start(
        'sim',
        rt
        + [
            executable('pam_sim', 'sim_node'),
            '--ros-args',
            '-p',
            f'clock_mode:={args.mode}',
            '-p',
            f'rate:={args.rate}',
            *hosted,
        ],
    )
    if not args.hosted:
        graph.start(
            'controller',
            rt
            + [
                executable('pam_controller', 'controller_node'),
                '--ros-args',
                '-p',
                f'use_sim_time:={sim_time}',
                '-p',
                f'sample_rate:={args.rate}',
                *param_words(args.controller_arg),
            ],
        )
    bag = None
    if args.record:
        bag = os.path.join(logs, 'bag')
        graph.start(
            'recorder',
            [executable('pam_recording', 'recorder'), '--ros-args', '-p', f'bag:={bag}'],
        )
    rclpy.init(args=[sys.argv[0]])  # its own options are not ROS arguments (NAME:=VALUE)
    node = rclpy.create_node('bench_graph')
    last = {}

    def on_diag(msg):
        for s in msg.status:
            last[s.name] = {kv.key: kv.value for kv in s.values}

    node.create_subscription(DiagnosticArray, '/diagnostics', on_diag, 50)
    pub = node.create_publisher(PositionTarget, topics.TARGET, 10)
    try:
        deadline = time.monotonic() + 60
        while 'pam_sim: plant' not in last or pub.get_subscription_count() == 0:
            spin_once(node, 0.1)
            if time.monotonic() > deadline:
                sys.exit('bench_graph: the graph did not come up within 60 s')
        pub.publish(PositionTarget(position=0.5e-3))
        # warm-up over: measure from here on
        reset = node.create_client(Trigger, '/sim_node/reset_statistics')
        reset.wait_for_service(timeout_sec=10)
        done = reset.call_async(Trigger.Request())
        rclpy.spin_until_future_complete(node, done, timeout_sec=10)
        last.clear()
        while 'pam_sim: plant' not in last:
            spin_once(node, 0.1)
        first = last['pam_sim: plant']
        end = time.monotonic() + args.seconds
        while time.monotonic() < end:
            spin_once(node, 0.1)
        sim = last['pam_sim: plant']
        ctrl = last.get('pam_controller: loop', {})
    finally:
        for p in busy:
            p.kill()
            p.wait()
        graph.stop()
        node.destroy_node()
        rclpy.try_shutdown()

    samples = int(sim['samples']) - int(first['samples'])
    print(
        f'graph benchmark: {args.mode}, {args.rate:g} Hz, '
        f'controller {"hosted in sim_node" if args.hosted else "controller_node (external)"}, '
        f'{args.seconds:g} s wall, '
        f'{"SCHED_FIFO " + str(args.fifo) if args.fifo else "normal scheduling"}, '
        f'{samples} samples ({samples / args.seconds:.1f} per s)'
        + (f', hosted loop {sim.get("hosted_loop")}' if args.hosted else '')
        + (f', under load: {args.load} busy process(es)' if args.load else ', no other load')
    )
    rt = {k: v for k, v in sim.items() if k.startswith(('loop_', 'command_path_'))}
    if rt:
        print(
            '  sim_node threads: '
            + ', '.join(f'{k}={v}' for k, v in rt.items() if not k.endswith('warnings') or v)
        )
    print(
        f"  answered within the period: {float(sim['answered_within_period']) * 100:.3f} % "
        f"of {sim.get('latency_count')} answers"
    )
    what = 'due time -> command ready' if args.hosted else 'sample out -> command in'
    print(
        f"  command latency at the plant ({what}): median {sim.get('latency_p50_us')} us, "
        f"p99 {sim.get('latency_p99_us')} us, max {sim.get('latency_max_us')} us"
    )
    print(
        f"  CPU per sample in sim_node (plant{' + controller' if args.hosted else ''}): "
        f"median {sim.get('compute_p50_us')} us, p99 {sim.get('compute_p99_us')} us; "
        f"late samples {sim.get('late_samples')}"
    )
    if args.mode == 'realtime':
        print(
            f"  sample interval: median {sim.get('interval_p50_us')} us, "
            f"p99 {sim.get('interval_p99_us')}"
            f" us, max {sim.get('interval_max_us')} us; overruns {sim['overruns']}"
        )
    else:
        print(f"  lockstep timeouts {sim['timeouts']}, late answers {sim['late_answers']}")
    print(
        f"  controller: phase {ctrl.get('phase')}, stale samples {ctrl.get('stale_samples')}, "
        f"faults {ctrl.get('faults')}"
    )
    if bag:
        summary = json.loads(open(bag + '.summary.json').read())
        print(
            f"  recorder: {sum(summary['written'].values())} messages written; "
            "lost (sequence gaps): "
            + ', '.join(
                f'{t} {n} of {summary["published"][t]}' for t, n in summary['lost'].items()
            )
        )
    return 0


if __name__ == '__main__':
    sys.exit(main())
