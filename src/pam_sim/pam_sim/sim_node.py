"""sim_node: the simulated rig, a drop-in replacement for pam_driver.

Publishes /pam/encoder, /pam/pressure_1, /pam/pressure_2 at ``rate`` and
executes /pam/valve_command, holding the last command between samples.

Controller (``controller``):
- external (default): controller_node answers over the topics. One source
  owns the valve (``command_source``, or the first that claims it); other
  publishers and stale answers are refused and counted (pam_common.arbiter).
- hosted: the controller (pam_common.hosting, found by name) runs inside
  this node's sample loop and answers every sample at once, up to 10 kHz;
  users see the same interface (/pam/target, move_to, /pam/controller_state,
  ~/clear_fault, hosted.* gains). Every sample goes to /pam/samples in
  blocks (pam_msgs/SampleBlock, every ``block_period``); the per-sample
  topics are decimated to ``live_rate`` for live viewers.

Clock modes (``clock_mode``):
- lockstep: publishes /clock (``clock_rate`` per second of sim time);
  external: sample k+1 is computed once the command answering sample k has
  arrived (or ``lockstep_timeout`` passed); hosted: as fast as
  ``lockstep_speed`` allows. Deterministic for a seed,
  never more than ``lockstep_max_lead`` samples ahead of a recorder that
  reports its progress on /pam/recorder/progress.
- realtime: paced by the wall clock in a loop thread that catches up sample
  by sample after a stall of the process, so a stall never changes the
  physics; timing and lateness on /diagnostics.
The physics is pam_sim.plant / pam_sim.model, the sample order pam_sim.loop;
this node only wires them.
"""

from __future__ import annotations

import math
import sys
import threading
import time

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import FluidPressure
from std_msgs.msg import Float64, String, UInt64
from std_srvs.srv import Trigger

from pam_common import hosting, topics
from pam_common.arbiter import CommandArbiter, hosted_owner
from pam_common.messages import encoder_sample, fluid_pressure
from pam_common.node import (
    LATCHED_QOS,
    PAM_QOS,
    declare,
    diagnostics,
    run_node,
)
from pam_common.realtime import ThreadConfig, ThreadReport
from pam_common.sample_path import command_path
from pam_common.stamps import ns_of, stamp_of
from pam_common.timing import Histogram
from pam_msgs.msg import EncoderSample, SampleBlock, ValveCommand
from pam_msgs.srv import ResetPlant

from . import compiled_loop as cl
from .lockstep import ClockThrottle, LockstepPacer
from .loop import SimLoop
from .params import SPECS, ParameterError, PlantParams
from .plant import Plant
from .realtime_pacing import RealtimePacer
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
        self.period_ns = round(self.period * 1e9)
        self.mode = mode
        self.hosted = p['controller'] == 'hosted'
        self.frame_id = p['frame_id']
        plant = Plant(params, self.period, seed=p['seed'], position=p['initial_position'])
        self.controller = None
        if self.hosted:
            self.controller, self.block, self.live_every = hosting.start_hosted(
                self, self.rate, p, self.frame_id
            )
        self.sim = SimLoop(
            plant, self.period_ns, self.controller, 0 if self.hosted else p['command_hold_after']
        )
        self.plant = plant
        self.pacer = LockstepPacer(
            p['lockstep_timeout'], p['lockstep_max_lead'], p['recorder_timeout']
        )
        self.lockstep_speed = p['lockstep_speed']
        self.spin_wait = p['spin_wait']
        self.arbiter = CommandArbiter.from_params(p, self.rate, self.hosted)

        self.pub_encoder = self.create_publisher(EncoderSample, topics.ENCODER, PAM_QOS)
        self.pub_p1 = self.create_publisher(FluidPressure, topics.PRESSURE_1, PAM_QOS)
        self.pub_p2 = self.create_publisher(FluidPressure, topics.PRESSURE_2, PAM_QOS)
        self.pub_diag = self.create_publisher(DiagnosticArray, topics.DIAGNOSTICS, 10)
        self.pub_owner = self.create_publisher(String, topics.VALVE_OWNER, LATCHED_QOS)
        if self.hosted:  # a controller_node beside it is told at once that it is not heard
            self.pub_owner.publish(String(data=hosted_owner(self.get_fully_qualified_name())))
        self.pub_clock = (
            self.create_publisher(Clock, topics.CLOCK, 10) if mode == 'lockstep' else None
        )
        rate = p['clock_rate']
        self.clock = ClockThrottle(round(1e9 / rate) if rate > 0 else 0)
        # The answers in a thread of their own that waits on them alone
        # (pam_common.sample_path), not the executor (about 0.3 ms a message here,
        # a third of a lockstep sample's round trip). Lockstep: every answer in
        # order (one is in flight at a time); real time: the newest only (a queue of
        # answers to samples long gone is a backlog, not a command), in a thread
        # configured as ros2_control configures its update thread.
        self.rt = ThreadConfig.from_params(p)
        self.rt_report = ThreadReport(self.get_logger())
        self.command_path = command_path(
            self, self.on_command, p, self.rt_report, lockstep=mode == 'lockstep'
        )
        # lockstep: the answer (command path), the recorder and the watchdog
        # (executor) may each step the sim on; one at a time
        self.advance_lock = threading.Lock()
        if mode == 'lockstep':
            self.create_subscription(
                UInt64, topics.RECORDER_PROGRESS, self.on_recorder_progress, 10
            )
        self.create_subscription(Float64, topics.DISTURBANCE, self.on_disturbance, 10)
        self.create_service(ResetPlant, '~/reset', self.on_reset)
        self.create_service(Trigger, '~/reset_statistics', self.on_reset_statistics)
        self.add_on_set_parameters_callback(self.on_set_parameters)

        self.lock = threading.Lock()  # external: the command, between two threads
        self.period_start_wall = None  # external real time: when the current period began
        self.applied_sequence = 0  # the sample the last applied command answers
        self.stats = dict(
            samples=0,
            commands=0,
            invalid_commands=0,
            overruns=0,
            late_samples=0,
            caught_up=0,
            resyncs=0,
        )
        # wall time each recent sample went out, to time the answers
        self.sent_at = [(0, 0.0)] * 4096
        self.latency = Histogram()  # external: sample out -> its command in, whole run
        self.latency_window = Histogram()  # the same since the last diagnostics
        self.intervals = Histogram()  # realtime: sample-to-sample wall time
        self.lateness = Histogram()  # realtime: due time -> the sample's command ready
        self.compute = Histogram()  # CPU time of one sample (plant + controller)
        self.window_start = (time.monotonic(), 0)
        if self.hosted:
            self.pub_block = self.create_publisher(SampleBlock, topics.SAMPLES, PAM_QOS)
            self.outlet = hosting.HostedOutlet(
                self.controller, self.block, self.live_every, self.pub_block, self.publish_live
            )
        self.compiled = None
        self.publisher_thread = None
        if self.hosted and mode == 'realtime' and p['hosted_loop'] == 'compiled':
            self.compiled = self.make_compiled_loop()
        self.create_timer(1.0, self.publish_diagnostics)
        self.running = True
        self.thread = None
        if mode == 'lockstep' and not self.hosted:
            self.create_timer(0.01, self.lockstep_watchdog)
        else:
            if mode == 'realtime':
                # hand the GIL over every 0.2 ms, not 5 ms: the executor thread must
                # not keep the loop thread waiting for a whole 10 kHz period
                sys.setswitchinterval(min(sys.getswitchinterval(), 2e-4))
            target = self.realtime_loop if mode == 'realtime' else self.hosted_lockstep_loop
            if self.compiled is not None:
                target = self.compiled_realtime_loop
                # rclpy.ok() too: on Ctrl-C rclpy takes the context down before
                # stop() clears running, and a publish in between must end quietly
                self.outlet.start_ring(
                    self.publish_ring, self.period, lambda: self.running and rclpy.ok()
                )
                self.publisher_thread = self.outlet.thread
            self.thread = threading.Thread(target=target, name='sim_loop', daemon=True)
            self.thread.start()
        if self.command_path is not None:
            self.command_path.start()
        self.get_logger().info(
            f'sim_node: {mode} at {self.rate:g} Hz, controller '
            f'{"hosted (" + self.controller.variant + ")" if self.hosted else "external"}'
            f'{", compiled loop" if self.compiled is not None else ""}, seed {self.plant.seed}, '
            f'plant {plant_file or "from parameters"}'
        )

    def on_set_parameters(self, params):
        for param in params:
            if param.name == 'lockstep_timeout':
                try:
                    self.pacer.answer_timeout = sim_schema()['lockstep_timeout'].check(param.value)
                except ValueError as exc:
                    return SetParametersResult(successful=False, reason=str(exc))
        return SetParametersResult(successful=True)

    # --- one sample ---
    def step_sample(self, stamp_ns: int, due: float | None = None) -> None:
        """Compute and publish the sample stamped stamp_ns (``due``: its wall time)."""
        t0 = time.perf_counter()
        sim = self.sim
        if not self.hosted:
            with self.lock:  # a command may come in from the executor's thread meanwhile
                sim.sample(stamp_ns)
                self.period_start_wall = due
            self.compute.add(time.perf_counter() - t0)
            self.stats['samples'] += 1
            self.publish_sample(stamp_of(stamp_ns), sim.sequence)
            return
        u = sim.sample(stamp_ns)
        self.compute.add(time.perf_counter() - t0)
        seq = sim.sequence
        self.stats['samples'] += 1
        now = time.monotonic()
        late = now - due if due is not None else 0.0
        if due is not None:
            self.lateness.add(max(0.0, late))
            if late > self.period:
                self.stats['late_samples'] += 1
        self.outlet.sample(
            seq,
            stamp_ns,
            sim.counts,
            sim.counts * self.plant.params.encoder_resolution,
            sim.p1,
            sim.p2,
            sim.command if u is None else u,
            late,
        )

    def publish_sample(self, stamp, seq: int) -> EncoderSample:
        """External: the sample on the topics, with the sequence the command in force answers."""
        sim = self.sim
        msg = encoder_sample(
            stamp,
            self.frame_id,
            seq,
            sim.counts,
            self.plant.params.encoder_resolution,
            self.applied_sequence,
        )
        self.pub_encoder.publish(msg)
        variance = self.plant.params.pressure_noise**2
        self.pub_p1.publish(fluid_pressure(msg.header, sim.p1, variance))
        self.pub_p2.publish(fluid_pressure(msg.header, sim.p2, variance))
        now = time.monotonic()
        self.pacer.published(seq, now)
        self.sent_at[seq % len(self.sent_at)] = (seq, now)
        return msg

    # --- commands (external) ---
    def on_command(self, msg: ValveCommand):
        reason = self.arbiter.accept(
            msg.source, msg.answered_sequence, self.sim.sequence, time.monotonic()
        )
        owner = self.arbiter.owner_change()
        if owner is not None:
            self.pub_owner.publish(String(data=owner))
        if reason:
            self.get_logger().warn(
                f'valve command refused: {self.arbiter.last_refused}', throttle_duration_sec=2.0
            )
            return
        u = msg.voltage
        if not math.isfinite(u) or abs(u) > self.plant.params.valve_voltage_limit:
            self.stats['invalid_commands'] += 1
            self.get_logger().warn(
                f'valve command {u!r} V outside +/-{self.plant.params.valve_voltage_limit} V: '
                'clamped (NaN -> 0 V)',
                throttle_duration_sec=1.0,
            )
        with self.lock:
            # real time: in force from when it came, as at a valve (the previous command
            # until then); lockstep: from the sample on (the answer within the sample)
            start = self.period_start_wall
            late = 0.0 if start is None else (time.monotonic() - start) / self.period
            hold = msg.hold_voltage if msg.has_hold_voltage else None
            if hold is not None and not math.isfinite(hold):
                hold = None  # (the plant clamps a finite one, as it does the command)
            self.sim.take_command(u, late, hold, msg.answered_sequence)
            self.applied_sequence = msg.answered_sequence
            self.stats['commands'] += 1
        seq, sent = self.sent_at[msg.answered_sequence % len(self.sent_at)]
        if msg.answered_sequence and seq == msg.answered_sequence:
            delay = time.monotonic() - sent
            self.latency.add(delay)
            self.latency_window.add(delay)
        if self.mode == 'lockstep':
            with self.advance_lock:
                if self.pacer.on_answer(msg.answered_sequence, time.monotonic()):
                    self.lockstep_advance()

    # --- lockstep ---
    def on_recorder_progress(self, msg: UInt64):
        if self.hosted:
            self.pacer.on_recorder_progress(msg.data)
            return
        with self.advance_lock:
            if self.pacer.on_recorder_progress(msg.data):
                self.lockstep_advance()

    def lockstep_advance(self):
        stamp_ns = self.sim.time_ns + self.period_ns if self.sim.sequence > 0 else 0
        self.step_sample(stamp_ns)
        if self.clock.due(stamp_ns):
            self.pub_clock.publish(Clock(clock=stamp_of(stamp_ns)))

    def lockstep_watchdog(self):
        ready = (
            self.count_subscribers(topics.ENCODER) > 0
            and self.count_publishers(topics.VALVE_COMMAND) > 0
            if not self.pacer.started
            else True
        )
        with self.advance_lock:
            if self.pacer.on_tick(time.monotonic(), ready):
                self.lockstep_advance()

    def hosted_lockstep_loop(self):
        """Hosted lockstep: nobody to wait for but the recorder; at most
        lockstep_speed x real time, so that the runner's stamped messages come first."""
        chunk = max(1, self.live_every)
        # start once somebody listens (a recorder, a viewer), so that it sees the
        # first samples; pacing by the recorder's progress takes over from there
        while self.running and not any(
            self.count_subscribers(t)
            for t in (topics.SAMPLES, topics.ENCODER, topics.CONTROLLER_STATE)
        ):
            time.sleep(0.01)
        start = time.monotonic()
        self.step_sample(0)
        while self.running:
            try:
                if self.pacer.recorder_behind(self.pacer.max_lead):
                    time.sleep(0.001)
                    continue
                for _ in range(chunk):
                    self.step_sample(self.sim.time_ns + self.period_ns)
                self.pacer.published(self.sim.sequence, time.monotonic())
                if self.lockstep_speed > 0:
                    ahead = self.sim.time_ns * 1e-9 / self.lockstep_speed - (
                        time.monotonic() - start
                    )
                    if ahead > 0:
                        time.sleep(ahead)
            except Exception:  # the context went down under us at shutdown
                if self.running and rclpy.ok():
                    raise
                return

    # --- realtime, hosted, compiled (pam_sim.compiled_loop) ---
    def make_compiled_loop(self):
        law = hosting.compiled_law_or_warn(self.controller, self.get_logger())
        if law is None:
            return None
        ring = cl.SampleRing(max(4096, int(2 * self.rate)))  # 2 s for the publisher thread
        loop = cl.CompiledHostedLoop(self.sim, ring, realtime=True)
        cl.warm_up(self.sim, law)
        self.controller.set_attention(lambda: loop.flags.__setitem__(cl.ATTENTION, 1))
        self.last_wake_ns = 0
        return loop

    def compiled_realtime_loop(self):
        """Samples in the kernel, off the interpreter lock; one in Python only where
        the controller or a reset needs it (a target due at a stamp)."""
        self.rt_report.configured('loop', self.rt.apply())
        self.pacer.started = True
        epoch_ns = self.get_clock().now().nanoseconds
        try:
            self.compiled.serve(
                self.controller, epoch_ns, time.monotonic_ns(), lambda: self.running
            )
        except Exception:  # the context went down under us at shutdown
            if self.running and rclpy.ok():
                raise

    def publish_ring(self):
        ints, floats = self.compiled.ring.take()
        if len(ints) == 0:
            return
        due, wake, ready = ints[:, cl.RI_DUE], ints[:, cl.RI_WAKE], ints[:, cl.RI_READY]
        late = (ready - due) * 1e-9
        self.stats['samples'] += len(ints)
        self.lateness.add_many(np.maximum(late, 0.0))
        self.stats['late_samples'] += int(np.count_nonzero(late > self.period))
        self.stats['caught_up'] += int(np.count_nonzero(wake - due > self.period_ns))
        self.compute.add_many((ready - wake) * 1e-9)
        waking = np.concatenate(([self.last_wake_ns], wake)) if self.last_wake_ns else wake
        self.intervals.add_many(np.diff(waking) * 1e-9)
        self.last_wake_ns = int(wake[-1])
        self.outlet.rows(ints, floats, late)

    def publish_live(self, stamp_ns: int, seq: int, counts: int, p1: float, p2: float):
        """Hosted: one sample on the live topics (and /clock in lockstep)."""
        stamp = stamp_of(stamp_ns)
        msg = encoder_sample(
            stamp, self.frame_id, seq, counts, self.plant.params.encoder_resolution, seq
        )
        self.pub_encoder.publish(msg)
        variance = self.plant.params.pressure_noise**2
        self.pub_p1.publish(fluid_pressure(msg.header, p1, variance))
        self.pub_p2.publish(fluid_pressure(msg.header, p2, variance))
        self.pacer.published(seq, time.monotonic())
        if self.pub_clock is not None:
            self.pub_clock.publish(Clock(clock=stamp))
        return msg

    # --- realtime ---
    def realtime_loop(self):
        self.rt_report.configured('loop', self.rt.apply())
        self.pacer.started = True
        pacing = RealtimePacer(self.period, self.hosted, self.spin_wait, counts=self.stats)
        epoch_ns = self.get_clock().now().nanoseconds
        pacing.start()
        try:
            while self.running:
                wake, interval = pacing.wait()
                if interval is not None:
                    self.intervals.add(interval)
                for _k, index, due in pacing.samples(wake):
                    if not self.running:
                        break
                    self.step_sample(epoch_ns + index * self.period_ns, due)
        except Exception:  # the context went down under us at shutdown
            if self.running and rclpy.ok():
                raise

    def on_disturbance(self, msg: Float64):
        """An external force on the mover [N] from the next sample on (0 removes it)."""
        try:
            self.plant.set_external_force(msg.data)  # one float: safe beside the loop thread
        except ParameterError as exc:
            self.get_logger().warn(f'disturbance refused: {exc}')
            return
        self.get_logger().info(f'disturbance: {msg.data:g} N on the mover')

    # --- service ---
    def on_reset(self, request, response):
        at_ns = ns_of(request.at)
        now_ns = (
            self.sim.time_ns if self.mode == 'lockstep' else self.get_clock().now().nanoseconds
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
        try:
            if at_ns > 0 or self.thread is not None:
                # at a given sample: exact in lockstep, whatever the service's timing;
                # with a loop thread, at its next sample (never under its feet)
                at_ns = at_ns or self.sim.time_ns + 1
                self.sim.schedule_reset(at_ns, request.position, request.seed)
                if self.compiled is not None:
                    self.compiled.flags[cl.ATTENTION] = 1  # the kernel stops before it
                response.message = f'reset scheduled at {at_ns * 1e-9:.6f} s'
            else:
                with self.lock:
                    self.sim.reset_now(request.position, request.seed)
                response.message = (
                    f'plant at rest at {request.position:g} m, seed {self.plant.seed}'
                )
        except ParameterError as exc:
            response.success, response.message = False, str(exc)
            return response
        response.success = True
        response.first_sequence = self.sim.sequence + 1  # the next sample is the reset state's
        return response

    def on_reset_statistics(self, request, response):
        """Start the timing statistics afresh (e.g. after start-up, before a benchmark)."""
        for name in ('latency', 'latency_window', 'intervals', 'lateness', 'compute'):
            setattr(self, name, Histogram())
        self.stats['overruns'] = self.stats['late_samples'] = self.stats['caught_up'] = 0
        self.pacer.counts['timeouts'] = self.pacer.counts['late_answers'] = 0
        self.window_start = (time.monotonic(), self.stats['samples'])
        response.success, response.message = True, 'timing statistics reset'
        return response

    # --- diagnostics ---
    def publish_diagnostics(self):
        values = dict(self.stats, **self.pacer.counts)
        values.update({f'refused_{k}': n for k, n in self.arbiter.refused.items()})
        values['valve_owner'] = self.arbiter.owner or ''
        values['clamped_commands'] = self.plant.clamped_commands
        if not self.hosted:
            values['held_periods'] = self.sim.held_periods  # on the hold voltage
        now = time.monotonic()
        t0, n0 = self.window_start
        self.window_start = (now, self.stats['samples'])
        values['achieved_rate_hz'] = round((self.stats['samples'] - n0) / (now - t0), 1)
        if self.hosted:
            # a sample is in time when its command is ready before the next is due
            values['answered_within_period'] = round(self.lateness.fraction_within(self.period), 5)
            values['hosted_loop'] = 'compiled' if self.compiled is not None else 'interpreted'
            if self.compiled is not None:
                values['ring_lost_samples'] = self.compiled.ring.lost
            values.update(self.lateness.summary('latency'))
        else:
            values['answered_within_period'] = round(self.latency.fraction_within(self.period), 5)
            values['answered_within_period_window'] = round(
                self.latency_window.fraction_within(self.period), 5
            )
            values.update(self.latency.summary('latency'))
            values.update(self.latency_window.summary('latency_window'))
            self.latency_window = Histogram()
        values.update(self.compute.summary('compute'))
        values.update(self.rt_report)
        if self.mode == 'realtime':
            values.update(self.intervals.summary('interval'))
        level, message = DiagnosticStatus.OK, f'{self.mode} {self.rate:g} Hz'
        if (
            self.pacer.counts['timeouts']
            or self.stats['overruns']
            or self.stats['invalid_commands']
            or any(self.arbiter.refused.values())
        ):
            level = DiagnosticStatus.WARN
            message += ': timeouts, overruns, invalid or refused commands (see values)'
            if self.arbiter.last_refused:
                message += f'; last refused {self.arbiter.last_refused}'
        self.pub_diag.publish(diagnostics(self, 'pam_sim: plant', level, message, values))
        if self.hosted:
            self.pub_diag.publish(self.controller.diagnostics())

    def stop(self):
        self.running = False
        if self.compiled is not None:
            self.compiled.flags[cl.STOP] = 1
        if self.command_path is not None:
            self.command_path.stop()
        if self.thread is not None:
            self.thread.join(timeout=2.0)
        if self.publisher_thread is not None:
            self.publisher_thread.join(timeout=2.0)
            if rclpy.ok():
                self.publish_ring()
        if self.hosted and rclpy.ok():
            self.outlet.flush()


def main(args=None):
    return run_node(
        'sim_node',
        SimNode,
        (ParameterError, ValueError, OSError),
        args,
        on_shutdown=lambda node: node.stop(),
        schema=sim_schema(),
    )


if __name__ == '__main__':
    sys.exit(main())
