"""sim_node: the simulated rig, a drop-in replacement for pam_driver.

Publishes /pam/encoder, /pam/pressure_1, /pam/pressure_2 at ``rate``,
subscribes /pam/valve_command and holds the last command between samples.
Clock modes:
- lockstep: publishes /clock; sample k+1 is computed only once the command
  answering sample k has arrived (or ``lockstep_timeout`` of wall time
  passed: counted, reported, the last command held). Deterministic for a
  seed, and as fast as the graph answers, but never more than
  ``lockstep_max_lead`` samples ahead of a recorder that reports its
  progress on /pam/recorder/progress (pam_experiments' recorder does).
- realtime: paced by the wall clock in a dedicated thread; achieved rate,
  jitter and overruns on /diagnostics.
The physics is pam_sim.plant / pam_sim.model; this node only wires it.
"""

from __future__ import annotations

import math
import sys
import threading
import time

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import FluidPressure
from std_msgs.msg import UInt64
from std_srvs.srv import Trigger

from pam_common import topics
from pam_common.messages import encoder_sample, fluid_pressure
from pam_common.node import PAM_QOS, declare, diagnostics, run_node
from pam_common.stamps import ns_of, stamp_of
from pam_common.timing import Histogram
from pam_msgs.msg import EncoderSample, ValveCommand
from pam_msgs.srv import ResetPlant

from .lockstep import LockstepPacer
from .params import SPECS, ParameterError, PlantParams
from .plant import Plant
from .schema import sim_schema


class SimNode(Node):
    def __init__(self):
        super().__init__('sim_node')
        p = declare(self, sim_schema())  # validated as a whole; refuses a bad value
        mode = p['clock_mode']
        plant_file = p['plant_file']
        if plant_file:
            params = PlantParams.from_yaml(plant_file)
        else:
            params = PlantParams({s.name: p[f'plant.{s.name}'] for s in SPECS})
        self.rate = p['rate']
        self.period = 1.0 / self.rate
        self.plant = Plant(params, self.period, seed=p['seed'], position=p['initial_position'])
        self.mode = mode
        self.frame_id = p['frame_id']
        self.pacer = LockstepPacer(
            p['lockstep_timeout'], p['lockstep_max_lead'], p['recorder_timeout']
        )

        self.pub_encoder = self.create_publisher(EncoderSample, topics.ENCODER, PAM_QOS)
        self.pub_p1 = self.create_publisher(FluidPressure, topics.PRESSURE_1, PAM_QOS)
        self.pub_p2 = self.create_publisher(FluidPressure, topics.PRESSURE_2, PAM_QOS)
        self.pub_diag = self.create_publisher(DiagnosticArray, topics.DIAGNOSTICS, 10)
        self.pub_clock = (
            self.create_publisher(Clock, topics.CLOCK, 10) if mode == 'lockstep' else None
        )
        self.create_subscription(ValveCommand, topics.VALVE_COMMAND, self.on_command, PAM_QOS)
        if mode == 'lockstep':
            self.create_subscription(
                UInt64, topics.RECORDER_PROGRESS, self.on_recorder_progress, 10
            )
        self.create_service(ResetPlant, '~/reset', self.on_reset)
        self.create_service(Trigger, '~/reset_statistics', self.on_reset_statistics)
        self.add_on_set_parameters_callback(self.on_set_parameters)

        self.lock = threading.Lock()
        self.command = 0.0
        self.sequence = 0  # sequence of the last published sample
        self.sim_time_ns = 0  # lockstep: time of the last published sample [ns]
        self.pending_reset = None  # (stamp [ns], position, seed) of a reset at a sample
        self.period_ns = round(self.period * 1e9)
        self.stats = dict(samples=0, commands=0, invalid_commands=0, overruns=0)
        # wall time each recent sample went out, to time the answers
        self.sent_at = [(0, 0.0)] * 4096
        self.latency = Histogram()  # sample out -> its command in, whole run
        self.latency_window = Histogram()  # the same since the last diagnostics
        self.intervals = Histogram()  # realtime: sample-to-sample wall time
        self.window_start = (time.monotonic(), 0)
        self.create_timer(1.0, self.publish_diagnostics)
        self.running = True
        if mode == 'lockstep':
            self.create_timer(0.01, self.lockstep_watchdog)
        else:
            self.thread = threading.Thread(target=self.realtime_loop, daemon=True)
            self.thread.start()
        self.get_logger().info(
            f'sim_node: {mode} at {self.rate:g} Hz, seed '
            f'{self.plant.seed}, plant {plant_file or "from parameters"}'
        )

    def on_set_parameters(self, params):
        for param in params:
            if param.name == 'lockstep_timeout':
                try:
                    self.pacer.answer_timeout = sim_schema()['lockstep_timeout'].check(param.value)
                except ValueError as exc:
                    return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    # --- samples ---
    def publish_sample(self, stamp):
        self.sequence += 1
        msg = encoder_sample(
            stamp,
            self.frame_id,
            self.sequence,
            self.plant.encoder_counts(),
            self.plant.params.encoder_resolution,
        )
        p1, p2 = self.plant.measured_pressures()
        self.pub_encoder.publish(msg)
        variance = self.plant.params.pressure_noise**2
        self.pub_p1.publish(fluid_pressure(msg.header, p1, variance))
        self.pub_p2.publish(fluid_pressure(msg.header, p2, variance))
        now = time.monotonic()
        self.pacer.published(self.sequence, now)
        self.sent_at[self.sequence % len(self.sent_at)] = (self.sequence, now)
        self.stats['samples'] += 1

    def on_command(self, msg: ValveCommand):
        u = msg.voltage
        if not math.isfinite(u) or abs(u) > self.plant.params.valve_voltage_limit:
            self.stats['invalid_commands'] += 1
            self.get_logger().warn(
                f'valve command {u!r} V outside +/-'
                f'{self.plant.params.valve_voltage_limit} V: clamped '
                '(NaN -> 0 V)',
                throttle_duration_sec=1.0,
            )
        with self.lock:
            self.command = u
            self.stats['commands'] += 1
        seq, sent = self.sent_at[msg.answered_sequence % len(self.sent_at)]
        if msg.answered_sequence and seq == msg.answered_sequence:
            delay = time.monotonic() - sent
            self.latency.add(delay)
            self.latency_window.add(delay)
        if self.mode == 'lockstep' and self.pacer.on_answer(
            msg.answered_sequence, time.monotonic()
        ):
            self.lockstep_advance()

    # --- lockstep ---
    def on_recorder_progress(self, msg: UInt64):
        if self.pacer.on_recorder_progress(msg.data):
            self.lockstep_advance()

    def lockstep_advance(self):
        if self.sequence > 0:
            self.plant.step(self.command)  # the model clamps and counts bad commands
            self.sim_time_ns += self.period_ns
        self.apply_pending_reset(self.sim_time_ns)
        stamp = stamp_of(self.sim_time_ns)
        self.pub_clock.publish(Clock(clock=stamp))
        self.publish_sample(stamp)

    def lockstep_watchdog(self):
        ready = (
            (
                self.count_subscribers(topics.ENCODER) > 0
                and self.count_publishers(topics.VALVE_COMMAND) > 0
            )
            if not self.pacer.started
            else True
        )
        if self.pacer.on_tick(time.monotonic(), ready):
            self.lockstep_advance()

    # --- realtime ---
    def realtime_loop(self):
        self.pacer.started = True
        next_t = time.monotonic()
        last = None
        while self.running and rclpy.ok():
            # sleep, never spin: a busy wait would hold the GIL and delay the
            # executor thread that receives the commands
            now = time.monotonic()
            if now < next_t:
                time.sleep(next_t - now)
                now = time.monotonic()
            if last is not None:
                self.intervals.add(now - last)
            last = now
            with self.lock:
                u = self.command
            if self.sequence > 0:
                self.plant.step(u)
            stamp = self.get_clock().now()
            self.apply_pending_reset(stamp.nanoseconds)
            self.publish_sample(stamp.to_msg())
            next_t += self.period
            late = time.monotonic() - next_t
            if late > 0.0:
                self.stats['overruns'] += 1
                if late > 10 * self.period:  # far behind: re-sync instead of bursting
                    next_t = time.monotonic() + self.period

    # --- service ---
    def on_reset(self, request, response):
        at_ns = ns_of(request.at)
        now_ns = (
            self.sim_time_ns if self.mode == 'lockstep' else self.get_clock().now().nanoseconds
        )
        if 0 < at_ns <= now_ns:
            # refused, not applied late: a run that starts from a late reset
            # would not repeat; the caller schedules it again
            response.success, response.late = False, True
            response.message = (
                f'late: the reset for {at_ns * 1e-9:.6f} s came at '
                f'{now_ns * 1e-9:.6f} s; not applied'
            )
            self.get_logger().warn(response.message)
            return response
        if at_ns > 0:
            if not (
                math.isfinite(request.position)
                and abs(request.position) < self.plant.params.end_stop
            ):
                response.success = False
                response.message = (
                    f'reset position {request.position!r} m is outside the end stops'
                )
                return response
            # at a given sample: exact in lockstep, whatever the service's timing
            self.pending_reset = (at_ns, request.position, request.seed)
            response.success = True
            response.message = f'reset scheduled at {at_ns * 1e-9:.6f} s'
            return response
        return self.reset_now(request.position, request.seed, response)

    def apply_pending_reset(self, stamp_ns: int):
        if self.pending_reset is not None and stamp_ns >= self.pending_reset[0]:
            _, position, seed = self.pending_reset
            self.pending_reset = None
            self.reset_now(position, seed, ResetPlant.Response())

    def reset_now(self, position, seed_value, response):
        request_position = position
        seed = None if seed_value < 0 else int(seed_value)
        try:
            with self.lock:
                self.plant.reset(position=request_position, seed=seed)
                self.command = 0.0
        except ParameterError as exc:
            response.success = False
            response.message = str(exc)
            return response
        response.success = True
        response.first_sequence = self.sequence + 1  # the next sample is the reset state's
        response.message = f'plant at rest at {request_position:g} m, seed {self.plant.seed}'
        return response

    def on_reset_statistics(self, request, response):
        """Start the timing statistics afresh (e.g. after start-up, before a benchmark)."""
        self.latency = Histogram()
        self.latency_window = Histogram()
        self.intervals = Histogram()
        self.stats['overruns'] = 0
        self.pacer.counts['timeouts'] = self.pacer.counts['late_answers'] = 0
        response.success, response.message = True, 'timing statistics reset'
        return response

    # --- diagnostics ---
    def publish_diagnostics(self):
        values = dict(self.stats, **self.pacer.counts)
        values['clamped_commands'] = self.plant.clamped_commands
        now = time.monotonic()
        t0, n0 = self.window_start
        self.window_start = (now, self.stats['samples'])
        values['achieved_rate_hz'] = round((self.stats['samples'] - n0) / (now - t0), 1)
        # an answer is in time when it arrives before the next sample is due
        values['answered_within_period'] = round(self.latency.fraction_within(self.period), 5)
        values['answered_within_period_window'] = round(
            self.latency_window.fraction_within(self.period), 5
        )
        values.update(self.latency.summary('latency'))
        values.update(self.latency_window.summary('latency_window'))
        self.latency_window = Histogram()
        if self.mode == 'realtime':
            values.update(self.intervals.summary('interval'))
        level, message = DiagnosticStatus.OK, f'{self.mode} {self.rate:g} Hz'
        if (
            self.pacer.counts['timeouts']
            or self.stats['overruns']
            or self.stats['invalid_commands']
        ):
            level = DiagnosticStatus.WARN
            message += ': timeouts, overruns or invalid commands (see values)'
        self.pub_diag.publish(diagnostics(self, 'pam_sim: plant', level, message, values))


def main(args=None):
    def stop(node):
        node.running = False

    return run_node(
        'sim_node',
        SimNode,
        (ParameterError, ValueError),
        args,
        on_shutdown=stop,
        schema=sim_schema(),
    )


if __name__ == '__main__':
    sys.exit(main())
