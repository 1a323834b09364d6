"""controller_node: the paper's positioning controller on the topic contract.

Answers each /pam/encoder sample with exactly one /pam/valve_command that
carries the sample's stamp and sequence; targets come from /pam/target and
the ``move_to`` action; state on /pam/controller_state; health on
/diagnostics. The control law is pam_controller.controller / core; this node
only wires it.

Safety: a refused target (out of range, not finite) is logged, counted and
shown; an encoder silent for ``encoder_timeout_periods`` periods (wall time)
latches FAULT with the safe valve command until ``~/clear_fault``; a sample
not newer than the last one is ignored and counted.
"""
from __future__ import annotations

import sys
import time

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, SetParametersResult
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.task import Future
from rclpy.node import Node
from std_srvs.srv import Trigger
import yaml

from pam_msgs.action import MoveTo
from pam_msgs.msg import ControllerState, EncoderSample, PositionTarget, ValveCommand
from pam_sim.node_tools import PAM_QOS, diagnostics, run_node

from . import core
from .config import ConfigError, default_config_file, flatten, load_config_dict, unflatten
from .controller import Controller, TargetError
from .settle import SettleWindow

DYNAMIC_PREFIXES = ('pid.', 'proposed.', 'tables.')


class GoalTracker:
    """One MoveTo goal: its settle window and its outcome (deterministic in lockstep)."""

    def __init__(self, handle, target, tolerance, settle_samples, timeout_samples):
        self.handle = handle
        self.target = target
        self.tolerance = tolerance
        self.window = SettleWindow(settle_samples)
        self.timeout_samples = timeout_samples
        self.done = Future()
        self.outcome = None
        self.result = MoveTo.Result()
        self.started = time.monotonic()

    def finish(self, outcome: str, error: float, message: str = ''):
        if self.done.done():
            return
        r = self.result
        r.max_abs_error = self.window.max_abs_error
        r.final_error = error
        r.settled = outcome == 'settled'
        r.elapsed = time.monotonic() - self.started
        r.message = message or outcome
        self.outcome = outcome
        self.done.set_result(outcome)


class ControllerNode(Node):
    def __init__(self):
        super().__init__('controller_node')
        self.declare_parameter('config_file', '', ParameterDescriptor(
            description='controller YAML to take defaults from (empty: the installed config/controller.yaml)',
            read_only=True))
        self.declare_parameter('lockstep_encoder_timeout', 2.0, ParameterDescriptor(
            description='with use_sim_time (lockstep): wall time without a sample before FAULT [s]',
            read_only=True, floating_point_range=[FloatingPointRange(from_value=0.01, to_value=60.0)]))
        self.declare_parameter('sample_rate', 1000.0, ParameterDescriptor(
            description='encoder sample rate the controller is discretised for [Hz]', read_only=True,
            floating_point_range=[FloatingPointRange(from_value=1.0, to_value=20000.0)]))
        source = self.get_parameter('config_file').value or str(default_config_file())
        defaults = flatten(yaml.safe_load(open(source))['controller_node']['ros__parameters'])
        self._names = []
        for name, value in defaults.items():
            if name.startswith('provenance.') or name == 'sample_rate':
                continue
            dynamic = name.startswith(DYNAMIC_PREFIXES)
            desc = ParameterDescriptor(read_only=not dynamic, description=(
                'may change at run time' if dynamic else 'fixed at start-up'))
            if isinstance(value, list):
                value = [float(v) for v in value]
            elif isinstance(value, int) and not isinstance(value, bool) and name.startswith(DYNAMIC_PREFIXES):
                value = float(value)
            self.declare_parameter(name, value, desc)
            self._names.append(name)

        self.sample_rate = float(self.get_parameter('sample_rate').value)
        self.period = 1.0 / self.sample_rate
        config = load_config_dict(self._current_parameters())   # refuses a bad file
        self.ctrl = Controller(config, self.period)
        # The watchdog runs on wall time. In lockstep (use_sim_time) samples come
        # at the pace of the graph, so only a long silence means the source died.
        if self.get_parameter('use_sim_time').value:
            self.encoder_timeout = float(self.get_parameter('lockstep_encoder_timeout').value)
        else:
            self.encoder_timeout = config.encoder_timeout_periods * self.period
        self.add_on_set_parameters_callback(self.on_set_parameters)

        self.pub_cmd = self.create_publisher(ValveCommand, '/pam/valve_command', PAM_QOS)
        self.pub_state = self.create_publisher(ControllerState, '/pam/controller_state', PAM_QOS)
        self.pub_diag = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.create_subscription(EncoderSample, '/pam/encoder', self.on_sample, PAM_QOS)
        self.create_subscription(PositionTarget, '/pam/target', self.on_target, 10)
        self.create_service(Trigger, '~/clear_fault', self.on_clear_fault)
        self.action = ActionServer(
            self, MoveTo, 'move_to', execute_callback=self.execute_goal,
            goal_callback=self.on_goal, cancel_callback=lambda _: CancelResponse.ACCEPT,
            handle_accepted_callback=self.on_goal_accepted)

        self.last_sequence = 0
        self.last_stamp_ns = -1
        self.last_sample_wall = None
        self.goal: GoalTracker | None = None
        self.pending_targets = []      # (stamp [ns], position) of targets stamped ahead
        self.message = ''
        self.stats = dict(samples_answered=0, stale_samples=0, rejected_targets=0, faults=0,
                          saturated_samples=0)
        self.create_timer(max(self.encoder_timeout / 4.0, 0.005), self.encoder_watchdog)
        self.create_timer(1.0, self.publish_diagnostics)
        self.get_logger().info(f'controller_node: variant {config.variant}, '
                               f'{self.sample_rate:g} Hz, config {source}')

    # --- parameters ---
    def _current_parameters(self, changes=None) -> dict:
        flat = {n: self.get_parameter(n).value for n in self._names}
        for p in changes or []:
            flat[p.name] = p.value
        return unflatten(flat)

    def on_set_parameters(self, params):
        if not any(p.name.startswith(DYNAMIC_PREFIXES) for p in params):
            return SetParametersResult(successful=True)
        try:
            config = load_config_dict(self._current_parameters(params))
            self.ctrl.configure(config)
        except ConfigError as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    # --- the loop ---
    def on_sample(self, msg: EncoderSample):
        stamp_ns = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        if stamp_ns <= self.last_stamp_ns:
            self.stats['stale_samples'] += 1
            return
        self.last_sequence = msg.sequence
        self.last_stamp_ns = stamp_ns
        self.last_sample_wall = time.monotonic()
        while self.pending_targets and self.pending_targets[0][0] <= stamp_ns:
            _, position, restart = self.pending_targets.pop(0)
            self.apply_target(position, restart)
        u = self.ctrl.step(msg.position)
        parts = self.ctrl.parts()
        self.stats['samples_answered'] += 1
        self.stats['saturated_samples'] += int(parts['saturated'])
        cmd = ValveCommand()
        cmd.header.stamp = self.get_clock().now().to_msg()
        cmd.header.frame_id = msg.header.frame_id
        cmd.voltage = u
        cmd.answered_stamp = msg.header.stamp
        cmd.answered_sequence = msg.sequence
        self.pub_cmd.publish(cmd)
        self.publish_state(msg, parts)
        self.track_goal(parts['error'])

    def publish_state(self, sample: EncoderSample, parts: dict):
        s = ControllerState()
        s.header = sample.header
        s.phase = parts['phase']
        s.variant = self.ctrl.config.variant
        s.target = parts['target']
        s.position = sample.position
        s.error = parts['error']
        s.pressure_pd = parts['pressure_pd']
        s.pressure_integral = parts['pressure_integral']
        s.pressure_acceleration = parts['pressure_acceleration']
        s.voltage_feedforward = parts['voltage_feedforward']
        s.voltage_feedback = parts['voltage_feedback']
        s.voltage = parts['voltage']
        s.saturated = parts['saturated']
        s.samples_answered = self.stats['samples_answered']
        s.stale_samples = self.stats['stale_samples']
        s.rejected_targets = self.stats['rejected_targets']
        s.message = self.message
        self.pub_state.publish(s)

    def encoder_watchdog(self):
        if self.last_sample_wall is None or self.ctrl.phase == core.PHASE_FAULT:
            return
        silent = time.monotonic() - self.last_sample_wall
        limit = self.encoder_timeout
        if silent > limit:
            self.ctrl.fault()
            self.stats['faults'] += 1
            self.message = (f'FAULT: no encoder sample for {silent * 1e3:.1f} ms '
                            f'(limit {limit * 1e3:.1f} ms); safe valve command')
            self.get_logger().error(self.message)
            cmd = ValveCommand()
            cmd.header.stamp = self.get_clock().now().to_msg()
            cmd.voltage = self.ctrl.config.safe_voltage
            self.pub_cmd.publish(cmd)
            if self.goal:
                self.goal.finish('fault', self.ctrl.parts()['error'], 'fault: ' + self.message)

    def on_clear_fault(self, request, response):
        if self.ctrl.phase != core.PHASE_FAULT:
            response.success, response.message = True, 'no fault'
            return response
        if self.last_sample_wall is None or \
                time.monotonic() - self.last_sample_wall > self.encoder_timeout:
            response.success = False
            response.message = 'encoder samples are still missing; fault kept'
            return response
        self.ctrl.clear_fault()
        self.message = ''
        response.success, response.message = True, 'fault cleared; idle, waiting for a target'
        return response

    # --- targets ---
    def _accept_target(self, target: float) -> str | None:
        try:
            self.ctrl.set_target(target)
        except TargetError as exc:
            self.stats['rejected_targets'] += 1
            self.message = f'rejected target: {exc}'
            self.get_logger().warn(self.message)
            return str(exc)
        self.message = ''
        return None

    def on_target(self, msg: PositionTarget):
        stamp_ns = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        if stamp_ns > self.last_stamp_ns and stamp_ns > 0:
            # stamped ahead of the samples: take effect exactly at that sample
            # time (deterministic in lockstep); refused at once if invalid
            reason = self.ctrl.config.check_target(msg.position)
            if reason:
                self._accept_target(msg.position)       # logs, counts and reports it
                return
            self.pending_targets.append((stamp_ns, msg.position, msg.restart))
            self.pending_targets.sort()
            return
        if stamp_ns > 0 and stamp_ns <= self.last_stamp_ns - 1_000_000:
            self.get_logger().warn(f'target stamped {stamp_ns * 1e-9:.6f} s came after the sample of '
                                   f'{self.last_stamp_ns * 1e-9:.6f} s: applied late')
        self.apply_target(msg.position, msg.restart)

    def apply_target(self, position: float, restart: bool = False):
        if restart and self.ctrl.phase != core.PHASE_FAULT \
                and self.ctrl.config.check_target(position) is None:
            self.ctrl.restart()       # a new run: filters and integrator start afresh
        if self._accept_target(position) is None and self.goal:
            self.goal.finish('preempted', self.ctrl.parts()['error'], 'preempted by /pam/target')

    # --- action ---
    def on_goal(self, goal):
        reason = self.ctrl.config.check_target(goal.target_position)
        if reason is None and self.ctrl.phase == core.PHASE_FAULT:
            reason = 'controller is in FAULT'
        if reason:
            self.stats['rejected_targets'] += 1
            self.message = f'rejected goal: {reason}'
            self.get_logger().warn(self.message)
            return GoalResponse.REJECT
        return GoalResponse.ACCEPT

    def on_goal_accepted(self, handle):
        if self.goal:
            self.goal.finish('preempted', self.ctrl.parts()['error'], 'preempted by a new goal')
        handle.execute()

    async def execute_goal(self, handle):
        g = handle.request
        tolerance = g.tolerance if g.tolerance > 0 else 1e-6
        settle = g.settle_time if g.settle_time > 0 else 2.0
        timeout = g.timeout if g.timeout > 0 else 10.0
        tracker = GoalTracker(handle, g.target_position, tolerance,
                              max(1, round(settle * self.sample_rate)),
                              max(1, round(timeout * self.sample_rate)))
        self.goal = tracker
        reason = self._accept_target(g.target_position)
        if reason:
            tracker.finish('rejected', float('nan'), reason)
        await tracker.done
        if self.goal is tracker:
            self.goal = None
        if tracker.outcome == 'settled':
            handle.succeed()
        elif tracker.outcome == 'canceled':
            handle.canceled()
        else:
            handle.abort()
        return tracker.result

    def track_goal(self, error: float):
        t = self.goal
        if t is None:
            return
        if t.handle.is_cancel_requested:
            t.finish('canceled', error)
            return
        window_max = t.window.add(error)
        if t.window.count % 100 == 0:
            fb = MoveTo.Feedback(error=error, window_max_abs_error=window_max,
                                 phase=self.ctrl.phase, elapsed=t.window.count * self.period)
            t.handle.publish_feedback(fb)
        if self.ctrl.phase == core.PHASE_FOLLOWING and t.window.settled(t.tolerance):
            t.finish('settled', error)
        elif t.window.count >= t.timeout_samples:
            t.finish('timeout', error, f'timeout: max |error| {window_max:.3g} m over the last '
                                       f'{t.window.samples} samples > tolerance {t.tolerance:g} m')

    # --- diagnostics ---
    def publish_diagnostics(self):
        values = dict(self.stats, phase=self.ctrl.phase_name, variant=self.ctrl.config.variant,
                      target_m=self.ctrl.target)
        level = DiagnosticStatus.OK
        if self.ctrl.phase == core.PHASE_FAULT:
            level = DiagnosticStatus.ERROR
        elif self.message:
            level = DiagnosticStatus.WARN
        self.pub_diag.publish(diagnostics(self, 'pam_controller: loop', level,
                                          self.message or self.ctrl.phase_name, values))


def main(args=None):
    return run_node('controller_node', ControllerNode, (ConfigError, ValueError, OSError, KeyError), args)


if __name__ == '__main__':
    sys.exit(main())
