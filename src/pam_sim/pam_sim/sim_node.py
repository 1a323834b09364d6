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
from builtin_interfaces.msg import Time as TimeMsg
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import FluidPressure
from std_msgs.msg import UInt64
from std_srvs.srv import Trigger

from pam_msgs.msg import EncoderSample, ValveCommand
from pam_msgs.srv import ResetPlant

from .node_tools import PAM_QOS, diagnostics, run_node
from .timing import Histogram
from .params import SPECS, ParameterError, PlantParams
from .plant import Plant



def stamp_of(nanoseconds: int) -> TimeMsg:
    """A stamp from integer nanoseconds (floats would round 10.9999999 s to 10 s)."""
    sec, nsec = divmod(int(nanoseconds), 1_000_000_000)
    return TimeMsg(sec=sec, nanosec=nsec)


class SimNode(Node):
    def __init__(self):
        super().__init__('sim_node')
        ro = dict(read_only=True)
        self.declare_parameter('rate', 1000.0, ParameterDescriptor(
            description='sample rate [Hz]', floating_point_range=[FloatingPointRange(
                from_value=1.0, to_value=20000.0)], **ro))
        self.declare_parameter('clock_mode', 'lockstep', ParameterDescriptor(
            description='"lockstep" or "realtime"', **ro))
        self.declare_parameter('lockstep_timeout', 0.5, ParameterDescriptor(
            description='wall time to wait for the answer to a sample [s]',
            floating_point_range=[FloatingPointRange(from_value=0.001, to_value=60.0)]))
        # below the publishers' history (PAM_QOS, 1000): a reliable writer keeps
        # only that many samples for a reader that has not taken them yet
        self.declare_parameter('lockstep_max_lead', 500, ParameterDescriptor(
            description='lockstep: samples the sim may run ahead of a recorder that reports its '
                        'progress on /pam/recorder/progress (0: never wait for it); keep it '
                        'below the topics\' history depth (1000)',
            integer_range=[IntegerRange(from_value=0, to_value=1000000)], **ro))
        self.declare_parameter('recorder_timeout', 5.0, ParameterDescriptor(
            description='lockstep: wall time to wait for the recorder before stepping on [s]',
            floating_point_range=[FloatingPointRange(from_value=0.01, to_value=600.0)], **ro))
        self.declare_parameter('seed', 1, ParameterDescriptor(
            description='noise seed', integer_range=[IntegerRange(from_value=0, to_value=2**62)], **ro))
        self.declare_parameter('initial_position', 1.0e-6, ParameterDescriptor(
            description='mover position at start [m]', **ro))
        self.declare_parameter('frame_id', 'pam_encoder', ParameterDescriptor(**ro))
        self.declare_parameter('plant_file', '', ParameterDescriptor(
            description='YAML file with the plant parameters; empty: the plant.* parameters', **ro))
        defaults = PlantParams.default().as_dict()
        for spec in SPECS:
            self.declare_parameter(f'plant.{spec.name}', defaults[spec.name], ParameterDescriptor(
                description=f'{spec.description} [{spec.unit}]', read_only=True,
                floating_point_range=[FloatingPointRange(from_value=spec.low, to_value=spec.high)]))

        # Validate as a whole; refuse to start on a bad file.
        mode = self.get_parameter('clock_mode').value
        if mode not in ('lockstep', 'realtime'):
            raise ParameterError(f'clock_mode {mode!r} must be "lockstep" or "realtime"')
        plant_file = self.get_parameter('plant_file').value
        if plant_file:
            params = PlantParams.from_yaml(plant_file)
        else:
            params = PlantParams({s.name: self.get_parameter(f'plant.{s.name}').value for s in SPECS})
        self.rate = float(self.get_parameter('rate').value)
        self.period = 1.0 / self.rate
        self.plant = Plant(params, self.period, seed=int(self.get_parameter('seed').value),
                           position=float(self.get_parameter('initial_position').value))
        self.mode = mode
        self.frame_id = self.get_parameter('frame_id').value
        # read once: they are read-only, and the lockstep path runs per sample
        self.max_lead = int(self.get_parameter('lockstep_max_lead').value)
        self.recorder_timeout = float(self.get_parameter('recorder_timeout').value)

        self.pub_encoder = self.create_publisher(EncoderSample, '/pam/encoder', PAM_QOS)
        self.pub_p1 = self.create_publisher(FluidPressure, '/pam/pressure_1', PAM_QOS)
        self.pub_p2 = self.create_publisher(FluidPressure, '/pam/pressure_2', PAM_QOS)
        self.pub_diag = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.pub_clock = self.create_publisher(Clock, '/clock', 10) if mode == 'lockstep' else None
        self.create_subscription(ValveCommand, '/pam/valve_command', self.on_command, PAM_QOS)
        if mode == 'lockstep':
            self.create_subscription(UInt64, '/pam/recorder/progress', self.on_recorder_progress, 10)
        self.create_service(ResetPlant, '~/reset', self.on_reset)
        self.create_service(Trigger, '~/reset_statistics', self.on_reset_statistics)

        self.lock = threading.Lock()
        self.command = 0.0
        self.sequence = 0          # sequence of the last published sample
        self.sim_time_ns = 0       # lockstep: time of the last published sample [ns]
        self.pending_reset = None  # (stamp [ns], position, seed) of a reset at a sample
        self.period_ns = round(self.period * 1e9)
        self.published_at = 0.0    # wall time the last sample went out
        self.started = False
        self.stats = dict(samples=0, commands=0, answered=0, late_answers=0, timeouts=0,
                          invalid_commands=0, overruns=0, recorder_waits=0, recorder_timeouts=0)
        self.recorder_sequence = None   # last encoder sequence a recorder reported
        self.waiting_since = None       # lockstep: wall time we began to wait for the recorder
        # wall time each recent sample went out, to time the answers
        self.sent_at = [(0, 0.0)] * 4096
        self.latency = Histogram()          # sample out -> its command in, whole run
        self.latency_window = Histogram()   # the same since the last diagnostics
        self.intervals = Histogram()        # realtime: sample-to-sample wall time
        self.window_start = (time.monotonic(), 0)
        self.create_timer(1.0, self.publish_diagnostics)
        self.running = True
        if mode == 'lockstep':
            self.create_timer(0.01, self.lockstep_watchdog)
        else:
            self.thread = threading.Thread(target=self.realtime_loop, daemon=True)
            self.thread.start()
        self.get_logger().info(f'sim_node: {mode} at {self.rate:g} Hz, seed '
                               f'{self.plant.seed}, plant {plant_file or "from parameters"}')

    # --- samples ---
    def publish_sample(self, stamp: TimeMsg):
        self.sequence += 1
        counts = self.plant.encoder_counts()
        res = self.plant.params.encoder_resolution
        msg = EncoderSample()
        msg.header.stamp = stamp
        msg.header.frame_id = self.frame_id
        msg.sequence = self.sequence
        msg.counts = counts
        msg.position = counts * res
        msg.resolution = res
        p1, p2 = self.plant.measured_pressures()
        self.pub_encoder.publish(msg)
        for pub, value in ((self.pub_p1, p1), (self.pub_p2, p2)):
            fp = FluidPressure()
            fp.header = msg.header
            fp.fluid_pressure = value
            fp.variance = self.plant.params.pressure_noise ** 2
            pub.publish(fp)
        self.published_at = time.monotonic()
        self.sent_at[self.sequence % len(self.sent_at)] = (self.sequence, self.published_at)
        self.stats['samples'] += 1

    def on_command(self, msg: ValveCommand):
        u = msg.voltage
        if not math.isfinite(u) or abs(u) > self.plant.params.valve_voltage_limit:
            self.stats['invalid_commands'] += 1
            self.get_logger().warn(f'valve command {u!r} V outside +/-'
                                   f'{self.plant.params.valve_voltage_limit} V: clamped '
                                   '(NaN -> 0 V)', throttle_duration_sec=1.0)
        with self.lock:
            self.command = u
            self.stats['commands'] += 1
        seq, sent = self.sent_at[msg.answered_sequence % len(self.sent_at)]
        if msg.answered_sequence and seq == msg.answered_sequence:
            delay = time.monotonic() - sent
            self.latency.add(delay)
            self.latency_window.add(delay)
        if self.mode == 'lockstep' and self.started and msg.answered_sequence == self.sequence:
            self.stats['answered'] += 1
            if self.recorder_behind(self.max_lead):
                self.stats['recorder_waits'] += 1
                self.waiting_since = time.monotonic()   # on_recorder_progress steps on
            else:
                self.lockstep_advance()
        elif self.mode == 'lockstep' and msg.answered_sequence and msg.answered_sequence < self.sequence:
            self.stats['late_answers'] += 1

    # --- lockstep ---
    def recorder_behind(self, lead: int) -> bool:
        """A recorder reports its progress and lags more than ``lead`` samples."""
        return (lead > 0 and self.recorder_sequence is not None
                and self.sequence - self.recorder_sequence > lead)

    def on_recorder_progress(self, msg: UInt64):
        self.recorder_sequence = int(msg.data)
        # hysteresis: step on once the recorder is within half the lead
        if self.waiting_since is not None and not self.recorder_behind(self.max_lead // 2):
            self.waiting_since = None
            self.lockstep_advance()

    def lockstep_advance(self):
        if self.sequence > 0:
            self.plant.step(self.command)   # the model clamps and counts bad commands
            self.sim_time_ns += self.period_ns
        self.apply_pending_reset(self.sim_time_ns)
        stamp = stamp_of(self.sim_time_ns)
        self.pub_clock.publish(Clock(clock=stamp))
        self.publish_sample(stamp)

    def lockstep_watchdog(self):
        if not self.started:
            # Start once somebody listens to the samples and commands the valve,
            # so that the first samples are not stepped over by timeouts.
            if (self.count_subscribers('/pam/encoder') > 0
                    and self.count_publishers('/pam/valve_command') > 0):
                self.started = True
                self.lockstep_advance()
            return
        if self.waiting_since is not None:
            # a recorder that stopped reporting (gone, or stalled) must not hang the graph
            if time.monotonic() - self.waiting_since > self.recorder_timeout:
                self.stats['recorder_timeouts'] += 1
                self.recorder_sequence = None      # until it reports again
                self.waiting_since = None
                self.lockstep_advance()
            return
        silent = time.monotonic() - self.published_at
        if self.stats['answered'] == 0:
            # Until the first answer the controller's writer may not have matched
            # our reader yet: keep offering samples, not counted as timeouts.
            if silent > 0.05:
                self.lockstep_advance()
        elif silent > self.get_parameter('lockstep_timeout').value:
            self.stats['timeouts'] += 1
            self.lockstep_advance()

    # --- realtime ---
    def realtime_loop(self):
        self.started = True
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
                if late > 10 * self.period:   # far behind: re-sync instead of bursting
                    next_t = time.monotonic() + self.period

    # --- service ---
    def on_reset(self, request, response):
        at_ns = request.at.sec * 1_000_000_000 + request.at.nanosec
        now_ns = self.sim_time_ns if self.mode == 'lockstep' else self.get_clock().now().nanoseconds
        if 0 < at_ns <= now_ns:
            # refused, not applied late: a run that starts from a late reset
            # would not repeat; the caller schedules it again
            response.success, response.late = False, True
            response.message = (f'late: the reset for {at_ns * 1e-9:.6f} s came at '
                                 f'{now_ns * 1e-9:.6f} s; not applied')
            self.get_logger().warn(response.message)
            return response
        if at_ns > 0:
            if not (math.isfinite(request.position) and abs(request.position) < self.plant.params.end_stop):
                response.success = False
                response.message = f'reset position {request.position!r} m is outside the end stops'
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
        response.first_sequence = self.sequence + 1   # the next sample is the reset state's
        response.message = f'plant at rest at {request_position:g} m, seed {self.plant.seed}'
        return response

    def on_reset_statistics(self, request, response):
        """Start the timing statistics afresh (e.g. after start-up, before a benchmark)."""
        self.latency = Histogram()
        self.latency_window = Histogram()
        self.intervals = Histogram()
        for key in ('overruns', 'timeouts', 'late_answers'):
            self.stats[key] = 0
        response.success, response.message = True, 'timing statistics reset'
        return response

    # --- diagnostics ---
    def publish_diagnostics(self):
        values = dict(self.stats)
        values['clamped_commands'] = self.plant.clamped_commands
        now = time.monotonic()
        t0, n0 = self.window_start
        self.window_start = (now, self.stats['samples'])
        values['achieved_rate_hz'] = round((self.stats['samples'] - n0) / (now - t0), 1)
        # an answer is in time when it arrives before the next sample is due
        values['answered_within_period'] = round(self.latency.fraction_within(self.period), 5)
        values['answered_within_period_window'] = round(
            self.latency_window.fraction_within(self.period), 5)
        values.update(self.latency.summary('latency'))
        values.update(self.latency_window.summary('latency_window'))
        self.latency_window = Histogram()
        if self.mode == 'realtime':
            values.update(self.intervals.summary('interval'))
        level, message = DiagnosticStatus.OK, f'{self.mode} {self.rate:g} Hz'
        if self.stats['timeouts'] or self.stats['overruns'] or self.stats['invalid_commands']:
            level = DiagnosticStatus.WARN
            message += ': timeouts, overruns or invalid commands (see values)'
        self.pub_diag.publish(diagnostics(self, 'pam_sim: plant', level, message, values))


def main(args=None):
    def stop(node):
        node.running = False
    return run_node('sim_node', SimNode, (ParameterError, ValueError), args, on_shutdown=stop)


if __name__ == '__main__':
    sys.exit(main())
