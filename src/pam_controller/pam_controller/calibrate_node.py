"""The calibrate node: plays the calibration plan on the topics (see calibrate.py)."""
from __future__ import annotations

import math
import sys
import time

import rclpy
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node
from sensor_msgs.msg import FluidPressure

from pam_msgs.msg import EncoderSample, ValveCommand
from pam_sim.node_tools import PAM_QOS

from .calibrate import QUICK, finish, save_measurements
from .calibration import CalibrationPlan, PlanPlayer


class CalibrateNode(Node):
    def __init__(self):
        super().__init__('calibrate')
        ro = dict(read_only=True)
        self.declare_parameter('output', 'results/calibration/controller.yaml', ParameterDescriptor(**ro))
        self.declare_parameter('report', 'results/calibration', ParameterDescriptor(**ro))
        self.declare_parameter('sample_rate', 1000.0, ParameterDescriptor(
            description='rate of /pam/encoder [Hz]', **ro))
        self.declare_parameter('quick', False, ParameterDescriptor(description='a shorter plan', **ro))
        self.declare_parameter('voltage_limit', 2.0, ParameterDescriptor(description='[V]', **ro))
        self.declare_parameter('position_limit', 2.0e-3, ParameterDescriptor(description='[m]', **ro))
        self.declare_parameter('source', 'graph', ParameterDescriptor(
            description='what was calibrated, for the provenance (e.g. "rig 2" or "sim")', **ro))
        g = lambda n: self.get_parameter(n).value   # noqa: E731
        kw = dict(QUICK) if g('quick') else {}
        self.plan = CalibrationPlan(voltage_limit=float(g('voltage_limit')),
                                    position_limit=float(g('position_limit')), **kw)
        self.rate = float(g('sample_rate'))
        self.player = PlanPlayer(self.plan, self.rate)
        self.pressures = {}
        self.resolution = None
        self.pub = self.create_publisher(ValveCommand, '/pam/valve_command', PAM_QOS)
        self.create_subscription(EncoderSample, '/pam/encoder', self.on_sample, PAM_QOS)
        self.create_subscription(FluidPressure, '/pam/pressure_1', lambda m: self.on_p(1, m), PAM_QOS)
        self.create_subscription(FluidPressure, '/pam/pressure_2', lambda m: self.on_p(2, m), PAM_QOS)
        self.last_report = -1
        self.last_sample_wall = None
        self.declare_parameter('encoder_timeout', 1.0, ParameterDescriptor(
            description='[s] wall time without a sample (after the first) that stops the procedure', **ro))
        self.create_timer(0.1, self.watch_encoder)
        self.done = rclpy.task.Future()
        self.get_logger().info(f'calibrate: {len(self.player.experiments)} experiments, '
                               f'{self.plan.duration():.0f} s of rig time at {self.rate:g} Hz')

    def on_p(self, which, msg):
        key = (msg.header.stamp.sec, msg.header.stamp.nanosec)
        self.pressures.setdefault(key, [math.nan, math.nan])[which - 1] = msg.fluid_pressure

    def watch_encoder(self):
        limit = self.get_parameter('encoder_timeout').value
        if self.last_sample_wall is not None and not self.player.finished \
                and time.monotonic() - self.last_sample_wall > limit:
            self.player.stop(f'no encoder sample for {limit:g} s (fault)')
            self.pub.publish(ValveCommand(voltage=0.0))
            if not self.done.done():
                self.done.set_result(False)

    def on_sample(self, msg: EncoderSample):
        self.last_sample_wall = time.monotonic()
        self.resolution = msg.resolution
        u = self.player.command(msg.position, (msg.header.stamp.sec, msg.header.stamp.nanosec))
        cmd = ValveCommand(voltage=u, answered_stamp=msg.header.stamp, answered_sequence=msg.sequence)
        cmd.header.stamp = msg.header.stamp
        self.pub.publish(cmd)
        pct = int(100 * self.player.progress())
        if pct // 10 != self.last_report // 10:
            self.last_report = pct
            self.get_logger().info(f'calibrate: {pct} % ({self.player.k}/{len(self.player.experiments)} experiments)')
        if self.player.finished and not self.done.done():
            self.done.set_result(True)


def run(argv):
    rclpy.init(args=argv)
    node = CalibrateNode()
    interrupted = ''
    try:
        rclpy.spin_until_future_complete(node, node.done)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        interrupted = 'interrupted'
    # safe valve state, whatever happened
    if rclpy.ok():
        node.pub.publish(ValveCommand(voltage=0.0))
    player = node.player
    stopped = player.stopped or interrupted
    # let the last pressure samples arrive before joining them
    end = time.monotonic() + 0.5
    while rclpy.ok() and time.monotonic() < end:
        rclpy.spin_once(node, timeout_sec=0.05)
    recs = player.recordings({k: tuple(v) for k, v in node.pressures.items()})
    out = node.get_parameter('output').value
    report = node.get_parameter('report').value
    source = node.get_parameter('source').value
    resolution = node.resolution or 1e-7
    node.destroy_node()
    rclpy.try_shutdown()
    from pathlib import Path
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    save_measurements(str(Path(out).with_suffix('.measurements.npz')), recs)
    if stopped:
        print(f'calibrate: stopped ({stopped}); {len(recs)} complete experiments kept in '
              f'{Path(out).with_suffix(".measurements.npz")}', file=sys.stderr)
    code = finish(recs, player.plan, player.rate, resolution, source, out, report, stopped)
    return code if not stopped or code else 4


if __name__ == '__main__':
    sys.exit(run(sys.argv[1:]))
