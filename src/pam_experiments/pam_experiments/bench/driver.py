"""Benchmark: the driver's loop over the pty at 1 kHz (figures only, nothing asserted).

    python -m pam_experiments.bench.driver [--seconds 30] [--rate 1000]

Starts the board emulator, driver_node and an answering controller
(controller_node, PID baseline) in a domain of their own, and prints what
the board measured: samples sent, commands received, and the command
latency from a sample leaving the board to its answer arriving there, in
board periods; plus the driver's rate, CRC errors, lost frames and timeouts.
"""

from __future__ import annotations

import argparse
import atexit
import json
import os
import socket
import subprocess
import sys
import tempfile
import time

import rclpy
from diagnostic_msgs.msg import DiagnosticArray

from pam_common.graph import Graph, claim_domain, executable, isolated_env
from pam_common.node import spin_once
from pam_common.realtime import floor_lines
from pam_experiments.graph_run import board_emulator, driver_node, param_words


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--seconds', type=float, default=30.0)
    ap.add_argument('--rate', type=float, default=1000.0)
    ap.add_argument(
        '--hosted',
        action='store_true',
        help='the controller inside driver_node (controller:=hosted), no controller_node',
    )
    ap.add_argument(
        '--driver-arg',
        action='append',
        default=[],
        metavar='NAME:=VALUE',
        help='a further driver_node parameter (repeatable)',
    )
    ap.add_argument(
        '--load',
        type=int,
        default=0,
        metavar='N',
        help='N other processes busy on a core each for the whole run',
    )
    args = ap.parse_args(argv)
    # the load first: the floors are measured under it too
    busy = [subprocess.Popen([sys.executable, '-c', 'while True: pass']) for _ in range(args.load)]
    atexit.register(lambda: [p.kill() for p in busy])
    for line in floor_lines(1.0 / args.rate):
        print(line, flush=True)
    tmp = tempfile.mkdtemp(prefix='pam_bench_')
    link, ctl = os.path.join(tmp, 'board'), os.path.join(tmp, 'board.ctl')
    domain = claim_domain()  # held until this process ends
    env = isolated_env(domain)
    os.environ.update(ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    graph = Graph(env, tmp)
    graph.start('board', board_emulator(link, args.rate))
    while not os.path.exists(ctl):
        time.sleep(0.05)
    hosted = ['-p', 'controller:=hosted', '-p', 'variant:=pid'] if args.hosted else []
    hosted += param_words(args.driver_arg)
    graph.start('driver', driver_node(link, args.rate, *hosted))
    if not args.hosted:
        graph.start(
            'controller',
            [
                executable('pam_controller', 'controller_node'),
                '--ros-args',
                '-p',
                'variant:=pid',
                '-p',
                f'sample_rate:={args.rate}',
                '-p',
                'encoder_timeout_periods:=1000',
            ],
        )

    def status():
        with socket.socket(socket.AF_UNIX) as c:
            c.connect(ctl)
            c.sendall(b'status\n')
            return json.loads(c.makefile().readline())

    rclpy.init()
    node = rclpy.create_node('bench_driver')
    diag = {}
    node.create_subscription(
        DiagnosticArray,
        '/diagnostics',
        lambda m: [
            diag.__setitem__(s.name, {kv.key: kv.value for kv in s.values}) for s in m.status
        ],
        10,
    )
    try:
        deadline = time.monotonic() + 60
        while status()['commands'] < 100 or 'pam_driver: board' not in diag:
            spin_once(node, 0.1)
            if time.monotonic() > deadline:
                sys.exit('bench: the loop did not start within 60 s')
        first = status()  # also resets the board's latency window
        # the driver's counts over the same window (from the port's opening they
        # include the frames in flight from before it)
        d0 = dict(diag.get('pam_driver: board', {}))
        end = time.monotonic() + args.seconds
        while time.monotonic() < end:
            spin_once(node, 0.1)
        last = status()
    finally:
        graph.stop()
        node.destroy_node()
        rclpy.try_shutdown()
    d = diag.get('pam_driver: board', {})

    def since(key):
        try:
            return int(d[key]) - int(d0.get(key, 0))
        except (KeyError, ValueError):
            return None

    sent = last['frames_sent'] - first['frames_sent']
    answered = last['commands'] - first['commands']
    print(
        f'driver over the pty, {args.rate:g} Hz, '
        f'controller {"hosted" if args.hosted else "external"}'
        f'{f", {args.load} busy process(es)" if args.load else ""}, '
        f'{args.seconds:g} s: board sent {sent} samples '
        f'({sent / args.seconds:.1f}/s), received {answered} commands '
        f'({100 * answered / max(1, sent):.2f} %)'
    )
    print(
        f"  command latency at the board (sample out -> answer in): median "
        f"{last.get('latency_p50_periods', float('nan')) * 1e3 / args.rate:.2f} ms, p99 "
        f"{last.get('latency_p99_periods', float('nan')) * 1e3 / args.rate:.2f} ms; the "
        f"valve held one command for {last['max_command_gap_ms']:.2f} ms at most"
    )
    print(
        f"  board emulator's loop: {last['late_periods'] - first['late_periods']} iterations "
        f"woke more than a period late, the latest by {last['max_late_ms']:.2f} ms (a "
        "stall of this machine; a real board samples in hardware); frames the port did not "
        f"take {last['write_failures'] - first['write_failures']}"
    )
    print(
        f"  driver: rate {d.get('rate_hz')} Hz; over the window: crc errors "
        f"{since('crc_errors')}, lost frames {since('lost_frames')}, timeouts "
        f"{since('timeouts')}, watchdog trips {since('watchdog_trips')}"
    )
    return 0


if __name__ == '__main__':
    sys.exit(main())
