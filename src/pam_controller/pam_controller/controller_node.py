"""controller_node: the paper's positioning controller on the topic contract.

Answers each /pam/encoder sample with exactly one /pam/valve_command that
carries the sample's stamp and sequence; targets come from /pam/target and
the ``move_to`` action; state on /pam/controller_state; health on
/diagnostics. The per-sample work is pam_controller.loop (targets, control
law, goals); the user interface is pam_controller.interface; this node
adds the encoder subscription, the command and the encoder watchdog.

Safety: a refused target (out of range, not finite) is logged, counted and
shown; an encoder silent for ``encoder_timeout_periods`` periods (wall time)
is a gap, reported and counted; while moving, one that lasts
``encoder_fault_time`` latches FAULT with the safe valve command until
``~/clear_fault``; a sample not newer than the last one is ignored and counted.
"""

from __future__ import annotations

import sys
import threading
import time

from diagnostic_msgs.msg import DiagnosticArray
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from std_msgs.msg import Header, String

from pam_common import topics
from pam_common.arbiter import HOSTED_OWNER_SUFFIX
from pam_common.node import LATCHED_QOS, NEWEST_QOS, PAM_QOS, declare, run_node
from pam_common.realtime import ThreadConfig, ThreadReport
from pam_common.sample_path import SamplePath
from pam_common.schema import read_parameter_file
from pam_common.stamps import ns_of
from pam_common.timing import LateArrivals, RateLimit
from pam_msgs.msg import EncoderSample, ValveCommand

from . import core
from .applied import AnswerDelay, AppliedWatch, SourceRate
from .config import (
    ConfigError,
    check_design_rate,
    default_config_file,
    installed_design_rates,
    load_config_dict,
)
from .interface import ControllerInterface, controller_values
from .loop import FAULT_SUFFIX, ControllerLoop
from .schema import CONTROLLER_SCHEMA, NODE_ONLY


class ControllerNode(Node):
    def __init__(self):
        super().__init__('controller_node')
        # the controller file gives the values; -p / --params-file override them
        overrides = getattr(self, '_parameter_overrides', {})
        source = overrides['config_file'].value if 'config_file' in overrides else ''
        if not isinstance(source, str):
            raise ConfigError(f'config_file must be a string (the path of a file), got {source!r}')
        if not source:
            # the installed design for the rate asked for (-p sample_rate), else the nearest
            rate = overrides['sample_rate'].value if 'sample_rate' in overrides else None
            source = str(default_config_file(rate))
        file_values = controller_values(read_parameter_file(source, 'controller_node'), source)
        file_values.pop('config_file', None)
        values = declare(self, CONTROLLER_SCHEMA, file_values)
        self.values = values
        self.sample_rate = values['sample_rate']
        self.period = 1.0 / self.sample_rate
        config = load_config_dict(
            {k: v for k, v in values.items() if v is not None and k not in NODE_ONLY}
            | {k: v for k, v in file_values.items() if k.startswith('provenance.')}
        )
        check_design_rate(self, config, self.sample_rate, values['allow_other_rate'])
        self.loop = ControllerLoop(config, self.period)
        lockstep = self.get_parameter('use_sim_time').value
        self.realtime = not lockstep
        # The samples are answered in a thread of their own (SamplePath), so what
        # users send is queued to it as to a hosted loop and applied at the next
        # sample (a stamped target at its own sample: a lockstep run repeats exactly).
        self.ui = ControllerInterface(self, self.loop, self.sample_rate, values, hosted=True)
        self.ui.clear_fault_check = self.fault_stays
        # The watchdog runs on wall time. In lockstep (use_sim_time) samples come
        # at the pace of the graph, so only a long silence means the source died.
        if self.get_parameter('use_sim_time').value:
            self.encoder_timeout = values['lockstep_encoder_timeout']
            self.encoder_fault_time = self.encoder_timeout
        else:
            # a gap is reported at encoder_timeout_periods and latched only at
            # encoder_fault_time: a 2-core PC stalls a process for tens of ms now and
            # then, and a servo that drops its load on every stall is no servo
            self.encoder_timeout = config.encoder_timeout_periods * self.period
            self.encoder_fault_time = max(self.encoder_timeout, values['encoder_fault_time'])

        self.pub_diag = self.create_publisher(DiagnosticArray, topics.DIAGNOSTICS, 10)
        self.rt_report = ThreadReport(self.get_logger())
        # On a wait set of its own, not the executor: the executor's 270 us a message
        # made the answers 1.25 periods late in real time, and halved lockstep's pace.
        if lockstep:
            # every sample in order, one in flight at a time: normal scheduling
            self.path = SamplePath(
                self,
                'sample_path',
                EncoderSample,
                topics.ENCODER,
                PAM_QOS,
                self.on_sample,
                newest_only=False,
            )
        else:
            # Real time: the newest sample only (a controller that fell behind answers
            # what is now, not a backlog: a deep queue kept it a constant 1 s behind
            # at 1 kHz here), in a SCHED_FIFO thread.
            self.path = SamplePath(
                self,
                'sample_path',
                EncoderSample,
                topics.ENCODER,
                NEWEST_QOS,
                self.on_sample,
                ThreadConfig.from_params(values),
                on_configured=lambda rt: self.rt_report.configured('sample path', rt),
            )
        self.pub_cmd = self.path.create_publisher(ValveCommand, topics.VALVE_COMMAND, PAM_QOS)
        self.cmd = ValveCommand(source='', has_hold_voltage=True, has_target=True)
        self.state_every = max(1, round(self.sample_rate / values['state_rate']))
        self.answers_since_state = 0
        self.state_phase = None
        # who the valve takes commands from: a second controller is told it is ignored
        self.name = self.get_fully_qualified_name()
        self.cmd.source = self.name
        self.owner = ''
        self.create_subscription(String, topics.VALVE_OWNER, self.on_owner, LATCHED_QOS)
        self.applied = AppliedWatch(round(values['command_ack_timeout'] * self.sample_rate))
        self.encoder_gaps = 0
        # real time: samples behind a transport backlog are stepped, not answered
        self.late = LateArrivals(round(values['late_sample_limit'] * 1e9))
        # judged only beside a source on the wall clock: a lockstep sim's stamps run at
        # the graph's pace, and a controller on the wall clock beside it (use_sim_time
        # false) would find its samples ever later. Armed at a check that finds no
        # /clock publisher once samples have come for a while (the source's publishers,
        # /clock among them if it has one, are known by then).
        self.late_armed = False
        self.first_sample_wall = None
        self.clock_free_checks = 0
        self.told_clock = False
        if lockstep:
            # on the steady clock: with use_sim_time and no /clock, ROS timers never fire
            steady = Clock(clock_type=ClockType.STEADY_TIME)
            self.create_timer(1.0, self.watch_for_a_clock, clock=steady)
        # (real time: at each diagnostics period, no executor wake-up of its own)
        self.late_samples = 0  # in all
        self.late_in_gap = 0  # since the last sample answered
        self.latest_late_ns = 0  # the latest of those
        self.gap_at = None
        self.gap_lock = threading.Lock()
        self.last_sample_wall = None
        self.silent_states = RateLimit(0.1)  # the watchdog's states, 10 per second
        self.last_sequence = None  # of the last sample answered
        # The watchdog only acts on a silence that is still going on (the state while
        # silent, the FAULT at encoder_fault_time); a gap is counted exactly by the
        # sample that ends it. Every wake-up of this executor costs about 0.7 ms of a
        # core (its action servers' wait set): at 200 Hz, 15 % of a core at every rate.
        self.create_timer(
            min(max(self.encoder_fault_time / 10.0, 0.005), 0.05), self.encoder_watchdog
        )
        # real time: how late the answers act, against what the design tolerates
        self.answer_delay = AnswerDelay(values['answer_delay_tolerance'], round(self.sample_rate))
        # the source's own rate, from the stamps: a design runs at the rate it was made for
        self.source_rate = SourceRate(round(1e9 * self.period))
        self.installed_rates = installed_design_rates()
        self.delay_warning = ''
        self.create_timer(1.0, self.publish_diagnostics)
        self.path.start()
        self.get_logger().info(
            f'controller_node: variant {config.variant}, {self.sample_rate:g} Hz, config {source}'
        )

    def stop(self):
        self.path.stop()

    # --- the loop ---
    def on_sample(self, msg: EncoderSample):
        self.ui.drain()  # what users sent since the last sample, in this thread
        if self.last_sequence is not None and msg.sequence < self.last_sequence:
            # a restarted sim or driver (in lockstep its stamps start again from 0,
            # which the loop would otherwise ignore as stale for ever)
            reason = (
                f'the encoder source restarted (sample {msg.sequence} after {self.last_sequence})'
            )
            was_moving = self.loop.ctrl.moving
            self.loop.source_restarted(reason)
            if was_moving:
                self.get_logger().error(self.loop.message)
            else:
                self.get_logger().warn(f'{reason}: following it from this sample')
            self.last_sequence = None
            self.applied.reset()
            self.late.reset()
            self.first_sample_wall = None
        late = False
        if self.late_armed:
            lateness_ns = self.late.late_ns(ns_of(msg.header.stamp), time.monotonic_ns())
            late = 0 < self.late.limit_ns < lateness_ns
        if self.realtime and self.last_sample_wall is not None and not late:
            self.note_gap(time.monotonic() - self.last_sample_wall, ended=True)
        # real time reads the newest sample only: the ones it never saw since the last
        # are stepped first (ControllerLoop.on_sample), so the law keeps the source's clock
        missed = 0
        if self.realtime and self.last_sequence is not None:
            missed = max(0, msg.sequence - self.last_sequence - 1)
        u = self.loop.on_sample(ns_of(msg.header.stamp), msg.position, missed)
        if u is None:
            return
        if late:
            # stepped (the law keeps the source's clock) but not answered: the answer
            # would reach the valve older than it takes. The valve holds its hold
            # voltage meanwhile, and the watchdog counts this as no sample.
            self.last_sequence = msg.sequence
            self.late_samples += 1
            self.late_in_gap += 1
            self.latest_late_ns = max(self.latest_late_ns, lateness_ns)
            return
        if self.late_in_gap:
            self.get_logger().warn(
                f'{self.late_in_gap} encoder samples came up to {self.latest_late_ns * 1e-6:.0f} '
                f'ms later than the transport brings them (a backlog; the limit '
                f'{self.late.limit_ns * 1e-6:g} ms, late_sample_limit): stepped, not answered',
                throttle_duration_sec=5.0,
            )
            self.late_in_gap = self.latest_late_ns = 0
        if self.loop.ctrl.phase == core.PHASE_FAULT:
            self.applied.reset()  # counted afresh once the fault is cleared
        lag = self.applied.check(msg.sequence, msg.applied_sequence, self.loop.ctrl.moving)
        if self.realtime:
            self.answer_delay.add(msg.sequence, msg.applied_sequence)
        wrong_rate = self.source_rate.add(msg.sequence, ns_of(msg.header.stamp))
        if wrong_rate and self.loop.ctrl.phase != core.PHASE_FAULT:
            # (a fault latched first keeps its reason; ~/clear_fault then gives this one)
            self.loop.fault(f'FAULT: {self.wrong_rate()}{FAULT_SUFFIX}')
            self.get_logger().error(self.loop.message)
            u = self.loop.ctrl.config.safe_voltage
        elif lag:
            self.loop.fault(
                f'FAULT: the valve has applied none of this controller\'s commands for {lag} '
                f'samples ({lag * self.period * 1e3:.0f} ms, limit '
                f'{self.applied.limit * self.period * 1e3:.0f} ms; the last applied answers '
                f'sample {msg.applied_sequence}, this is {msg.sequence}): refused as stale or '
                'as not the owner, held safe, or lost; see the executor\'s /diagnostics '
                '(refused_*, last refused)' + FAULT_SUFFIX
            )
            self.get_logger().error(self.loop.message)
            u = self.loop.ctrl.config.safe_voltage
        self.last_sample_wall = time.monotonic()
        if self.first_sample_wall is None:
            self.first_sample_wall = self.last_sample_wall
        self.last_sequence = msg.sequence
        # what the valve holds if the next answers do not come (this process stalled):
        # the law's feed-forward and integral while following, else the command itself
        phase = self.loop.ctrl.phase
        cmd = self.cmd  # one message, refilled: publish() serialises it at once
        cmd.voltage = u
        cmd.answered_stamp = msg.header.stamp
        cmd.answered_sequence = msg.sequence
        cmd.hold_voltage = self.loop.ctrl.hold_voltage() if phase == core.PHASE_FOLLOWING else u
        cmd.target = self.loop.ctrl.target
        # lockstep: the answer is in force from its sample on (/clock ticks coarser)
        cmd.header.stamp = self.get_clock().now().to_msg() if self.realtime else msg.header.stamp
        cmd.header.frame_id = msg.header.frame_id
        self.pub_cmd.publish(cmd)
        self.ui.position, self.ui.frame_id = msg.position, msg.header.frame_id
        # the state at state_rate and at every change of phase (counted in answers,
        # so a lockstep run repeats its states exactly)
        self.answers_since_state += 1
        if self.answers_since_state >= self.state_every or phase != self.state_phase:
            self.answers_since_state = 0
            self.state_phase = phase
            self.ui.publish_state(msg.header, msg.position)

    def watch_for_a_clock(self) -> None:
        """Real time: arm the late-sample judgement while no node publishes /clock;
        beside one (a lockstep sim_node, a bag played with --clock) disarm it and say
        once how to run in lockstep instead. Lockstep beside a source on the wall
        clock: say once how to run in real time instead."""
        clocks = self.count_publishers(topics.CLOCK)
        if not self.realtime:
            # lockstep beside a source on the wall clock: every sample in order, and a
            # loop that fell behind stays behind (its answers refused as stale)
            self.clock_free_checks = self.clock_free_checks + 1 if clocks == 0 else 0
            if self.clock_free_checks >= 2 and self.last_sequence and not self.told_clock:
                self.told_clock = True
                self.get_logger().warn(
                    'encoder samples come but no node publishes /clock: the source runs on '
                    'the wall clock (sim_node clock_mode:=realtime, or driver_node) and this '
                    'controller in lockstep (use_sim_time true) answers every sample in '
                    'order, so that a stall leaves it behind for good; start it without '
                    'use_sim_time'
                )
            return
        if clocks == 0:
            coming = self.first_sample_wall is not None
            if coming and time.monotonic() - self.first_sample_wall > 0.3 and not self.late_armed:
                self.late.reset()
                self.late_armed = True
            return
        self.late_armed = False
        if not self.told_clock:
            self.told_clock = True
            self.get_logger().warn(
                'a node publishes /clock (a lockstep sim_node, or a bag played with --clock) '
                'and this controller runs on the wall clock (use_sim_time false): it answers '
                'every sample as it comes, without judging how late; to run in lockstep, '
                'start it with -p use_sim_time:=true'
            )

    def publish_diagnostics(self):
        if self.realtime:
            self.watch_for_a_clock()
        extra = {
            'encoder_gaps': self.encoder_gaps,
            'late_samples_unanswered': self.late_samples,
            'late_samples_judged': str(self.late_armed).lower(),
            'valve_owner': self.owner,
        }
        if self.source_rate.measured_rate:
            extra['source_rate_hz'] = f'{self.source_rate.measured_rate:.1f}'
        delay = self.answer_delay.summary()
        if delay is not None:
            self.delay_warning = ''
            # (on a source at another rate the samples are not the design's periods:
            # the rate's FAULT says what is wrong)
            if delay['slower_than_design'] and not self.source_rate.mismatched:
                self.delay_warning = (
                    f'the loop answers later than this design tolerates: p90 answer delay '
                    f'>= {delay["p90"]} sample(s) ({delay["p90"] * self.period * 1e3:g} ms '
                    f'beyond the sample\'s own period) over the last {delay["samples"]} '
                    f'samples; the design was checked stable up to '
                    f'{self.answer_delay.tolerated:g} (answer_delay_tolerance): expect '
                    'trips. Host the controller in the driver or sim (controller:=hosted), '
                    'or make a design for this loop (calibrate through the topics, or '
                    'offline with --loop-delay)'
                )
                self.get_logger().warn(self.delay_warning, throttle_duration_sec=30.0)
        last = self.answer_delay.last
        if last is not None:
            extra |= {f'answer_delay_{k}_samples': last[k] for k in ('p50', 'p90', 'p99', 'max')}
        self.pub_diag.publish(self.ui.diagnostics(extra | self.rt_report, self.delay_warning))

    def on_owner(self, msg: String):
        self.owner = msg.data
        self.loop.not_heard = ''
        if self.owner.endswith(HOSTED_OWNER_SUFFIX):
            host = self.owner.removesuffix(HOSTED_OWNER_SUFFIX)
            self.loop.not_heard = (
                f'{host} hosts its own controller (controller:=hosted) and takes no command '
                'from /pam/valve_command: its controller takes the targets; stop this node, or '
                'start the executor with controller:=external'
            )
            self.loop.message = f'ignored: {self.loop.not_heard}'
            self.get_logger().error(self.loop.message)
        elif self.owner and self.owner != self.name:
            self.loop.message = (
                f'ignored: the valve takes commands from {self.owner!r}, not '
                f'from {self.name!r} (stop the other controller, or name this '
                'one in the executor\'s command_source)'
            )
            self.get_logger().error(self.loop.message)
        elif self.loop.message.startswith('ignored:'):
            self.loop.message = ''

    def wrong_rate(self) -> str:
        installed = ', '.join(f'{r:g}' for r in self.installed_rates)
        return self.source_rate.reason(
            f'this design is for {self.sample_rate:g} Hz (its gains, filters and trips are '
            'per sample)',
            f'start controller_node with -p sample_rate:={self.source_rate.measured_rate:.0f} '
            '(where a design for that rate is installed, or one made with calibrate --rate '
            f'{self.source_rate.measured_rate:.0f}), or the source at {self.sample_rate:g} Hz; '
            f'installed designs: {installed} Hz',
        )

    def fault_stays(self) -> str:
        """~/clear_fault: why the fault must stay, or ''."""
        return self.encoder_missing() or self.wrong_rate()

    def encoder_missing(self) -> str:
        if (
            self.last_sample_wall is None
            or time.monotonic() - self.last_sample_wall > self.encoder_timeout
        ):
            return 'encoder samples are still missing'
        return ''

    def encoder_watchdog(self):
        if self.last_sample_wall is None:
            return
        silent = time.monotonic() - self.last_sample_wall
        faulted = self.loop.ctrl.phase == core.PHASE_FAULT
        if silent > self.encoder_timeout and (self.realtime or faulted):
            self.publish_state_while_silent()
        if faulted:
            return
        if silent <= self.encoder_fault_time or not self.loop.ctrl.moving:
            self.note_gap(silent, ended=False)
            return
        self.loop.fault(
            f'FAULT: no encoder sample for {silent * 1e3:.1f} ms '
            f'(limit {self.encoder_fault_time * 1e3:.1f} ms, encoder_fault_time)'
            f'{self.late_note()}; safe valve command'
        )
        self.get_logger().error(self.loop.message)
        cmd = ValveCommand(voltage=self.loop.ctrl.config.safe_voltage, source=self.name)
        cmd.header.stamp = self.get_clock().now().to_msg()
        self.pub_cmd.publish(cmd)
        self.ui.resolve_goals()
        self.publish_state_while_silent()

    def note_gap(self, silent: float, ended: bool) -> None:
        """Count and report a gap beyond encoder_timeout once, whether the watchdog
        sees it while it lasts or the sample that ends it does (the watchdog wakes
        only every few tens of ms). Idle, the valve already safe: reported, not
        latched. Moving: ridden out (the host holds the valve; its own watchdog
        makes it safe); the samples that follow are answered as usual, and a mover
        pushed off a settled target meanwhile is re-reached (the knock recovery)."""
        if silent <= self.encoder_timeout:  # every sample asks: no lock for the usual answer
            return
        with self.gap_lock:  # the sample path's thread and the executor's
            if self.gap_at == self.last_sample_wall:
                return
            self.gap_at = self.last_sample_wall
            self.encoder_gaps += 1
        lasted = (
            f'{"a gap of" if ended else "no encoder sample for"} {silent * 1e3:.1f} ms'
            f'{self.late_note()}'
        )
        # two call sites, two throttles: a start-up gap does not silence a later one
        if self.loop.ctrl.moving:
            self.get_logger().warn(
                f'{lasted} while moving: ridden out (FAULT at '
                f'{self.encoder_fault_time * 1e3:.0f} ms, encoder_fault_time)',
                throttle_duration_sec=5.0,
            )
        else:
            self.get_logger().warn(
                f'{lasted} while idle (reported, not a fault)', throttle_duration_sec=5.0
            )

    def late_note(self) -> str:
        if not self.late_in_gap:
            return ''
        return (
            f' ({self.late_in_gap} samples came more than {self.late.limit_ns * 1e-6:g} ms later '
            'than the transport brings them, a backlog: stepped, not answered, late_sample_limit)'
        )

    def publish_state_while_silent(self):
        """The state is published with each answer; with no sample coming (the sim
        or the driver gone, the encoder silent) the watchdog publishes it instead,
        at most 10 per second, so that `pam state` and a GUI see the phase and the
        FAULT's reason rather than a controller that seems gone. (In lockstep only
        once faulted: there a silent source is a paused one.)"""
        if not self.silent_states.ready(time.monotonic()):
            return
        header = Header(stamp=self.get_clock().now().to_msg(), frame_id=self.ui.frame_id)
        self.ui.publish_state(header, self.ui.position)


def main(args=None):
    return run_node(
        'controller_node',
        ControllerNode,
        (ConfigError, ValueError, OSError),
        args,
        on_shutdown=lambda node: node.stop(),
        schema=CONTROLLER_SCHEMA,
    )


if __name__ == '__main__':
    sys.exit(main())
