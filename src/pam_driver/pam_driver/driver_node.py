"""driver_node: the rig driver: the board's samples out, valve commands in, safety.

    ros2 run pam_driver driver_node --ros-args -p port:=/dev/ttyACM0

A lifecycle node (ros2/demos lifecycle_py): configure opens the port and
configures the board; activate starts publishing samples and forwarding
commands; deactivate, cleanup, shutdown and error put the valve safe (and
cleanup/shutdown close the port). Unconfigured or inactive it commands
nothing. ``autostart`` (default true) configures and activates at start, so
`ros2 run` alone drives the rig.

Publishes /pam/encoder, /pam/pressure_1, /pam/pressure_2 at the board's
rate; subscribes /pam/valve_command; reports rates, CRC errors, lost frames,
timeouts, limit hits and faults on /diagnostics. Safety
(pam_driver.safety): commands clamped to the limits, NaN/inf never reach the
DAC; a command watchdog; soft position limits and a pressure limit latch a
fault (cleared by ~/clear_fault); e-stop on /pam/estop (std_msgs/Bool) and
~/estop; the board's own watchdog keeps the valve safe if this node dies.
"""

from __future__ import annotations

import math
import sys
import threading
import time
import traceback

import numpy as np
import serial
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy.lifecycle import LifecycleNode, TransitionCallbackReturn
from sensor_msgs.msg import FluidPressure
from std_msgs.msg import Bool, Header, String
from std_srvs.srv import Trigger

from pam_common import hosting, topics
from pam_common.arbiter import CommandArbiter, holds_on_hold_voltage, hosted_owner
from pam_common.blocks import N_PARTS, SampleRing
from pam_common.messages import encoder_sample, fluid_pressure
from pam_common.node import (
    LATCHED_QOS,
    PAM_QOS,
    declare,
    diagnostics,
    run_node,
)
from pam_common.realtime import ThreadConfig, ThreadReport
from pam_common.sample_path import command_path, share_interpreter_quickly
from pam_common.stamps import stamp_of
from pam_common.timing import Histogram, RateLimit
from pam_msgs.msg import EncoderSample, SampleBlock, ValveCommand

from . import board_protocol as proto
from . import compiled_link as cl
from .backend import Backend, BoardSample, SerialBoard
from .conversions import Encoder, PressureSensor, ValveDac
from .safety import BoardRate, Limits, Supervisor
from .schema import DRIVER_SCHEMA


class DriverNode(LifecycleNode):
    def __init__(self, backend: Backend | None = None, **node_kwargs):
        """``backend``: the board (a Backend); None: SerialBoard on ``port``. Tests and
        tools pass their own; ``node_kwargs`` go to the LifecycleNode (a context,
        parameter overrides)."""
        super().__init__('driver_node', **node_kwargs)
        p = declare(self, DRIVER_SCHEMA)  # validated as a whole; refuses a bad value
        if p['encoder.sign'] not in (1, -1):
            raise ValueError(f"encoder.sign {p['encoder.sign']} must be +1 or -1")
        self.safe_mode = proto.SAFE_VENT if p['safe_mode'] == 'vent' else proto.SAFE_HOLD
        self.encoder = Encoder(
            p['encoder.resolution'], p['encoder.sign'], p['encoder.zero_offset']
        )
        self.sensors = [
            PressureSensor(p[f'pressure_{k}.gain'], p[f'pressure_{k}.offset']) for k in (1, 2)
        ]
        self.dac = ValveDac(centre=p['valve.centre'], limit=p['voltage_limit'])
        self.supervisor = Supervisor(
            Limits(p['position_min'], p['position_max'], p['pressure_max'], p['command_timeout'])
        )
        self.rate, self.board_watchdog = p['rate'], p['board_watchdog']
        self.board_rate = BoardRate(self.rate)  # the board's own rate, from its counter
        self.board_silence = max(p['board_silence'], 5.0 / self.rate)
        self.board_fault_time = max(p['board_fault_time'], self.board_silence)
        self.silent_from = None  # since when no valid sample came (None: they come)
        self.silent_states = RateLimit(0.1)  # hosted states while silent, 10 per second
        self.frame_id = p['frame_id']
        self.params = p
        self.board = backend if backend is not None else SerialBoard(p['port'], p['baud'])
        # a SAMPLE frame up and a COMMAND frame down every period, 10 bits a byte
        # on a UART (a USB CDC port or a pty ignores the baud rate)
        need = self.rate * (proto.frame_size(proto.SAMPLE)) * 10
        if p['baud'] < need:
            self.get_logger().warn(
                f'baud {p["baud"]} is below the {need:.0f} that a {proto.frame_size(proto.SAMPLE)}'
                f'-byte sample frame at {self.rate:g} Hz needs on a UART (fine on USB CDC or a '
                'pty, which ignore it)'
            )
        self.controller = None
        if p['controller'] == 'hosted':
            self.controller, self.block, self.live_every = hosting.start_hosted(
                self, self.rate, p, self.frame_id
            )
        self.arbiter = CommandArbiter.from_params(p, self.rate, self.controller is not None)
        self.compute = Histogram()

        # the rig's topics are lifecycle publishers: silent unless the node is active
        self.pub_enc = self.create_lifecycle_publisher(EncoderSample, topics.ENCODER, PAM_QOS)
        self.pub_p = [
            self.create_lifecycle_publisher(FluidPressure, t, PAM_QOS) for t in topics.PRESSURES
        ]
        # the newest command only (a queue of them is a backlog of answers to samples
        # long gone: a reliable 1000-deep input ran 1000 samples behind here), taken
        # in a real-time thread of its own, straight to the board (the executor
        # cost 270 us a message)
        self.rt = ThreadConfig.from_params(p)
        self.rt_report = ThreadReport(self.get_logger())
        self.command_path = command_path(self, self.on_command, p, self.rt_report)
        self.create_subscription(Bool, topics.ESTOP, lambda m: m.data and self.estop('topic'), 10)
        self.create_service(Trigger, '~/estop', self.on_estop)
        if self.controller is None:
            self.create_service(Trigger, '~/clear_fault', self.on_clear)
        else:  # one ~/clear_fault, the hosted controller's, clears both latches
            self.controller.set_host_clear_fault(self.clear_supervisor)
        self.pub_diag = self.create_publisher(DiagnosticArray, topics.DIAGNOSTICS, 10)
        self.pub_owner = self.create_publisher(String, topics.VALVE_OWNER, LATCHED_QOS)
        if self.controller is not None:  # a controller_node beside it is told it is not heard
            self.pub_owner.publish(String(data=hosted_owner(self.get_fully_qualified_name())))
        self.pub_block = self.create_lifecycle_publisher(SampleBlock, topics.SAMPLES, PAM_QOS)
        if self.controller is not None:
            self.outlet = hosting.HostedOutlet(
                self.controller, self.block, self.live_every, self.pub_block, self.publish_live
            )
        self.create_timer(1.0, self.publish_diagnostics)
        self.link = None  # the compiled board link (hosted on a serial port)
        if self.controller is not None and p['hosted_loop'] == 'compiled':
            self.link = self.make_compiled_link()
        self.lock = threading.Lock()  # the supervisor and the sample state
        self.write_lock = threading.Lock()  # the serial port, written by two threads
        self.board_counter = [(0, 0)] * 1024  # our sample sequence -> the board's counter
        self.last = (0.0, 0.0, 0.0)  # position, p1, p2 of the last sample
        self.sequence = 0
        self.applied_sequence = 0  # the sample the last command sent to the board answers
        # external: the last command's hold voltage, sent to the board once
        # command_hold_after samples have gone unanswered (ValveCommand.hold_voltage)
        self.hold_after = 0 if self.controller is not None else p['command_hold_after']
        self.hold = None
        self.hold_sent = False
        self.stats = dict(samples=0, timeouts=0, disconnects=0, limit_hits=0, held_samples=0)
        self.window = (time.monotonic(), 0)
        self.state_name = 'unconfigured'
        self.active = False  # forwarding commands to the valve (the board safe otherwise)
        self.running = False  # the I/O thread (configured)
        self.thread = None
        self.io_failure = ''  # why the I/O thread stopped on an error ('' while it runs)
        self.autostart_timer = None
        self.get_logger().info(
            f'driver_node: {p["port"]} at {self.rate:g} Hz, safe mode '
            f'{p["safe_mode"]}, autostart {p["autostart"]}'
        )
        self.command_path.start()
        if p['autostart']:
            self.autostart_timer = self.create_timer(1.0, self.autostart)
            self.autostart()

    def autostart(self):
        if self.state_name == 'unconfigured':
            self.trigger_configure()
        if self.state_name == 'inactive':
            self.trigger_activate()
        if self.state_name == 'active' and self.autostart_timer is not None:
            self.autostart_timer.cancel()
            self.autostart_timer = None

    # --- lifecycle ---
    def on_configure(self, state):
        if not self.connect():
            return TransitionCallbackReturn.FAILURE
        with self.lock:
            if self.io_failure and self.supervisor.latched == self.io_failure:
                self.supervisor.latched = ''  # a new I/O thread: the latch was its own
                self.supervisor.last_command_time = None
            self.io_failure = ''
        self.running = True
        self.thread = threading.Thread(target=self.io_loop, args=(True,), daemon=True)
        self.thread.start()
        if self.link is not None and self.outlet.thread is None:
            self.outlet.start_ring(
                self.publish_ring, 1.0 / self.rate, lambda: self.running and self.context.ok()
            )
        self.state_name = 'inactive'
        self.get_logger().info('configured: board open, valve safe until activated')
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state):
        with self.lock:
            self.supervisor.last_command_time = None  # wait for a fresh command
        self.active = True
        self.attention()
        self.state_name = 'active'
        self.get_logger().info('active: forwarding valve commands')
        return super().on_activate(state)

    def on_deactivate(self, state):
        self.make_safe()
        self.state_name = 'inactive'
        self.get_logger().info('inactive: valve safe')
        return super().on_deactivate(state)

    def on_cleanup(self, state):
        self.close_board()
        self.state_name = 'unconfigured'
        return TransitionCallbackReturn.SUCCESS

    def on_shutdown(self, state):
        self.close_board()
        self.state_name = 'finalized'
        return TransitionCallbackReturn.SUCCESS

    def on_error(self, state):
        self.close_board()
        self.state_name = 'unconfigured'
        return TransitionCallbackReturn.SUCCESS

    def make_safe(self):
        """Stop forwarding commands and put the valve safe now."""
        self.active = False
        self.attention()
        try:
            with self.write_lock:
                self.board.safe()
        except (ConnectionError, OSError, serial.SerialException):
            pass

    def close_board(self):
        self.make_safe()
        self.running = False
        if self.link is not None:
            self.link.flags[cl.STOP] = 1
        if self.thread is not None and self.thread is not threading.current_thread():
            self.thread.join(timeout=1.0)
        self.thread = None
        self.board.close()

    # --- the board ---
    def connect(self) -> bool:
        try:
            self.board.open()
            self.board.configure(self.rate, self.board_watchdog, self.safe_mode)
            self.board_rate.restart()  # a new stream: its counter may start afresh
            return True
        except (OSError, ConnectionError, serial.SerialException) as exc:
            self.get_logger().warn(f'board not reachable: {exc}', throttle_duration_sec=2.0)
            return False

    def io_loop(self, connected=False):
        share_interpreter_quickly()
        self.rt_report.configured('I/O loop', self.rt.apply())
        try:
            if self.link is not None:
                self.link.flags[cl.STOP] = 0
                self._io_loop_compiled(connected)
            else:
                self._io_loop(connected)
        except Exception as exc:
            # the context went down under us at shutdown: not an error to print
            if self.running and self.context.ok():
                self.io_loop_failed(exc)

    def io_loop_failed(self, exc: Exception) -> None:
        """The I/O thread met an error it has no rule for (a bug, a backend's
        surprise): no sample is read or answered from here, so the fault latches,
        the board gets the safe frame now (not after its watchdog) and the node says
        so on /diagnostics; ~/clear_fault refuses until a new I/O thread runs
        (deactivate, cleanup, configure, activate)."""
        reason = (
            f'I/O loop stopped: {type(exc).__name__}: {exc}; the valve is safe until the '
            'node is cleaned up and configured again'
        )
        self.get_logger().error(reason + '\n' + ''.join(traceback.format_exception(exc)).rstrip())
        with self.lock:
            self.io_failure = reason
            self.supervisor.fault(reason)
        self.make_safe()

    def _io_loop(self, connected):
        silent_since = None
        lost = False
        while self.running:
            if not connected:
                connected = self.reconnect(lost)
                lost = lost and not connected
                continue
            try:
                samples = self.board.read(timeout=2.0 / self.rate)
            except ConnectionError as exc:
                self.link_lost(str(exc))
                connected, lost = False, True
                continue
            now = time.monotonic()
            if not samples:
                silent_since = self.silence(silent_since, now)
                continue
            silent_since = self.heard()
            for s in samples:
                self.on_board_sample(s, now)

    # --- hosted, compiled (pam_driver.compiled_link) ---
    def make_compiled_link(self):
        """The board link in a numba kernel off the interpreter lock, or None (a
        backend without a descriptor, a controller without a compiled law)."""
        if not isinstance(self.board, SerialBoard):
            return None  # a test's board in memory: the Python path
        law = hosting.compiled_law_or_warn(self.controller, self.get_logger())
        if law is None:
            return None
        link = cl.CompiledLink(
            cl.conversions(self.encoder, self.sensors, self.dac, self.supervisor.limits),
            SampleRing(max(4096, int(2 * self.rate))),  # 2 s for the publishing thread
        )
        cl.warm_up(link, law)
        self.controller.set_attention(self.attention)
        return link

    def attention(self):
        """A request for the I/O thread (a target, a goal, a parameter, a state change):
        the kernel returns at its next sample so that Python applies it."""
        if self.link is not None:
            self.link.flags[cl.ATTENTION] = 1

    def _io_loop_compiled(self, connected):
        """The board link in the kernel: every sample answered there while the hosted
        law alone needs it; the Python path takes the sample the kernel stops at."""
        link, flags = self.link, self.link.flags
        silent_since = None
        lost = False
        timeout_ms = max(1, math.ceil(2000.0 / self.rate))  # two periods, poll's resolution
        n_max = max(1, int(self.rate / 20))  # back to Python every 50 ms: counts, diagnostics
        if connected:
            link.new_stream()
        while self.running:
            if not connected:
                connected = self.reconnect(lost)
                lost = lost and not connected
                if connected:
                    link.new_stream()
                continue
            flags[cl.ATTENTION] = 0  # before prepare: a request after it stops the kernel
            law, stop = None, 0
            if self.active and not self.supervisor.safe:
                prepared = self.controller.prepare_compiled()
                if prepared is not None:
                    law, stop = prepared
            fd = self.board.fileno()
            if fd is None:
                connected = False
                continue
            n, self.board.seq = link.run(
                fd, law, law is not None, self.board.seq, self.sequence, stop, n_max, timeout_ms
            )
            now = time.monotonic()
            if n:
                self.after_link(n, now)
                silent_since = None
            reason = link.reason
            if reason == cl.R_SAMPLE or reason == cl.R_SEND:
                silent_since = self.heard()
                u = float(link.outf[0]) if reason == cl.R_SEND else None
                self.on_board_sample(BoardSample(*link.sample_fields()), now, answered=u)
            elif reason == cl.R_TIMEOUT:
                silent_since = self.silence(silent_since, now)
            elif reason == cl.R_LOST:
                self.link_lost(f'{self.params["port"]} hung up')
                self.board.close()
                connected, lost = False, True

    def after_link(self, n, now):
        """The bookkeeping of ``n`` samples the kernel answered (the last in the ring)."""
        self.silent_from = None
        self.check_board_rate(int(self.link.out[cl.O_COUNTER]), self.link.out[cl.O_WAKE_NS] * 1e-9)
        ring = self.link.ring
        row = (int(ring.head[0]) - 1) % ring.ints.shape[0]
        last_i, last_f = ring.ints[row], ring.floats[row]
        with self.lock:
            self.sequence += n
            self.last = (
                float(last_f[cl.RF_POSITION]),
                float(last_f[cl.RF_P1]),
                float(last_f[cl.RF_P2]),
            )
            sup = self.supervisor
            sup.command, sup.last_command_time, sup.watchdog = (
                float(last_f[cl.RF_VOLTAGE]),
                now,
                False,
            )
        self.stats['samples'] += n
        self.controller.after_compiled(
            n,
            int(last_i[cl.RI_STAMP]),
            self.link.phase_before if self.link.reason == cl.R_CHANGED else None,
            int(self.link.out[cl.O_SATURATED]),
        )

    def publish_ring(self):
        """The publishing thread: the kernel's samples as SampleBlocks and live topics."""
        ints, floats = self.link.ring.take()
        if len(ints) == 0:
            return
        compute = (ints[:, cl.RI_READY] - ints[:, cl.RI_WAKE]) * 1e-9
        self.compute.add_many(compute)
        self.outlet.rows(ints, floats, compute)

    # --- the link's state, one set of rules for both I/O loops ---
    def reconnect(self, lost: bool) -> bool:
        """Open the port again; False (after the retry period) while it is absent."""
        if not self.connect():
            self.hosted_silence(time.monotonic())
            time.sleep(0.2)  # retry period while the port is absent
            return False
        if lost:
            self.get_logger().info(f'board link back on {self.params["port"]}')
        return True

    def link_lost(self, why: str) -> None:
        self.stats['disconnects'] += 1
        if self.silent_from is None:
            self.silent_from = time.monotonic()
        with self.lock:
            self.supervisor.board_silent = True
        self.get_logger().error(f'board link lost: {why}; reconnecting')

    def silence(self, since, now):
        """No valid sample now; the start of the silence (the valve safe after
        board_silence of it)."""
        if since is None:
            if self.silent_from is None:
                self.silent_from = now
            return now
        if now - since > self.board_silence and not self.supervisor.board_silent:
            self.board_went_silent()
        self.hosted_silence(now)
        return since

    def hosted_silence(self, now):
        """Hosted, in the I/O thread while no sample comes: the law is not stepped,
        so its state goes out from here (at most 10 per second: `pam state` sees
        it), and a silence beyond board_fault_time while moving latches its FAULT,
        as controller_node's encoder watchdog does: the mover has been dropped
        (the valve held safe), and a rig does not start moving again on its own
        when the board comes back."""
        if self.controller is None or self.silent_from is None:
            return
        silent = now - self.silent_from
        if silent > self.board_fault_time and self.controller.moving:
            if not self.controller.faulted:
                self.controller.fault(
                    f'FAULT: no valid sample from the board for {silent * 1e3:.0f} ms while '
                    f'moving (limit {self.board_fault_time * 1e3:.0f} ms, board_fault_time); '
                    'the valve held safe'
                )
                self.get_logger().error(
                    f'hosted controller: FAULT (the board silent for {silent * 1e3:.0f} ms)'
                )
        if silent > self.board_silence and self.silent_states.ready(now):
            header = Header(stamp=self.get_clock().now().to_msg(), frame_id=self.frame_id)
            self.controller.publish_state(header, self.last[0])

    def heard(self):
        """A valid sample: the silence (if any) is over; returns the new start (None)."""
        self.silent_from = None
        if self.supervisor.board_silent:
            with self.lock:
                self.supervisor.board_silent = False
        return None

    def board_went_silent(self):
        """board_silence without a valid sample: hold the valve safe."""
        self.stats['timeouts'] += 1
        with self.lock:
            self.supervisor.board_silent = True
        self.get_logger().warn(
            f'no valid sample from the board for {self.board_silence * 1e3:g} ms: valve safe'
        )
        try:
            with self.write_lock:
                self.board.safe()
        except ConnectionError:
            pass

    def check_board_rate(self, counter: int, now: float) -> None:
        """The board's sample counter against ``rate`` (safety.BoardRate): a board at
        another rate latches the fault with both rates and what to set; clear_fault
        refuses while it lasts."""
        if self.board_rate.add(counter, now):
            reason = self.board_rate.reason()
            with self.lock:
                new = not self.supervisor.latched
                self.supervisor.rate_problem = reason
                self.supervisor.fault(reason)
            if new:
                self.get_logger().error(f'FAULT: {reason}; valve safe until cleared')
        elif self.supervisor.rate_problem:
            with self.lock:
                self.supervisor.rate_problem = ''

    def on_board_sample(self, s, now, answered=None):
        self.check_board_rate(s.counter, now)
        x = self.encoder.position(s.encoder)
        p1, p2 = self.sensors[0].pascal(s.adc1), self.sensors[1].pascal(s.adc2)
        with self.lock:
            was = self.supervisor.latched
            self.supervisor.check(now, x, p1, p2, s.flags, board_safe_mask=0)
            if self.supervisor.latched and not was:
                self.stats['limit_hits'] += 'e-stop' not in self.supervisor.latched
                self.get_logger().error(
                    f'FAULT: {self.supervisor.latched}; valve safe until cleared'
                )
            self.last = (x, p1, p2)
            self.sequence += 1
            seq = self.sequence
            safe = self.supervisor.safe
            latched = self.supervisor.latched
        if safe or not self.active:
            # commands go to the board as they arrive (on_command); while safe
            # or inactive, the board is told so every sample
            try:
                with self.write_lock:
                    self.board.safe()
            except ConnectionError:
                return
        self.board_counter[seq % len(self.board_counter)] = (seq, s.counter)
        self.stats['samples'] += 1
        if not self.active:
            return
        stamp = self.get_clock().now()
        if self.controller is not None:
            if latched and not self.controller.faulted:
                # the hosted law must not run on against a valve held safe: its
                # integrator would wind up and act the moment the latch is cleared
                self.controller.fault(
                    f'FAULT: the driver holds the valve safe ({latched}); '
                    '~/clear_fault clears both'
                )
                self.get_logger().error(f'hosted controller: FAULT ({latched})')
            self.hosted_sample(seq, stamp, s, x, p1, p2, safe, answered)
            return
        if self.hold_after and self.hold is not None and not safe:
            self.hold_if_unanswered(seq)
        self.publish_sample(stamp.to_msg(), seq, self.encoder.counts(s.encoder), p1, p2)

    def hold_if_unanswered(self, seq):
        """The answers stopped coming (the controller stalled): from this sample on the
        board holds the last command's hold voltage instead of its one answer."""
        with self.write_lock:  # a command arriving now wins: checked under its lock
            if self.hold is None or not holds_on_hold_voltage(
                seq, self.applied_sequence, self.hold_after
            ):
                return
            self.stats['held_samples'] += 1
            if self.hold_sent:
                return
            # not a command: it must not feed the supervisor's command watchdog, which
            # puts the valve safe when the controller stays silent (command_timeout)
            u, _ = self.dac.clamp(self.hold)
            try:
                self.board.command(self.dac.counts(u), 0)
                self.hold_sent = True
            except ConnectionError:
                pass  # the I/O loop notices and reconnects

    def publish_live(self, stamp_ns, seq, counts, p1, p2):
        """Hosted: one sample on the live topics (pam_common.hosting.HostedOutlet)."""
        return self.publish_sample(stamp_of(stamp_ns), seq, counts, p1, p2)

    def publish_sample(self, stamp, seq, counts, p1, p2):
        msg = encoder_sample(
            stamp,
            self.frame_id,
            seq,
            counts,
            self.encoder.resolution,
            self.applied_sequence,
        )
        self.pub_enc.publish(msg)
        for pub, p, sensor in zip(self.pub_p, (p1, p2), self.sensors, strict=True):
            pub.publish(fluid_pressure(msg.header, p, sensor.resolution**2 / 12.0))
        return msg

    def hosted_sample(self, seq, stamp, s, x, p1, p2, safe, answered=None):
        """The hosted controller answers the sample at once, in this I/O thread
        (``answered``: the law's answer the compiled link already computed)."""
        t0 = time.perf_counter()
        wake_ns = time.monotonic_ns()
        stamp_ns = stamp.nanoseconds
        u = self.controller.on_sample(stamp_ns, x) if answered is None else answered
        if u is not None:  # the supervisor refuses it while a fault is latched
            with self.lock:
                v = self.supervisor.on_command(u, time.monotonic(), self.dac.clamp)
            if v is not None:
                try:
                    with self.write_lock:
                        self.board.command(self.dac.counts(v), s.counter)
                except ConnectionError:
                    pass  # the I/O loop notices and reconnects
        voltage = self.controller.safe_voltage if u is None or safe else u
        counts = self.encoder.counts(s.encoder)
        if self.link is not None:
            # into the ring with the kernel's samples: one publishing thread, in order
            parts = np.zeros(N_PARTS)
            self.controller.parts(parts)
            self.link.ring.write(
                (seq, stamp_ns, counts, wake_ns, wake_ns, time.monotonic_ns()),
                (x, p1, p2, voltage, *parts),
            )
            return
        self.compute.add(time.perf_counter() - t0)
        self.outlet.sample(seq, stamp_ns, counts, x, p1, p2, voltage, time.perf_counter() - t0)

    # --- commands and safety ---
    def on_command(self, msg: ValveCommand):
        # straight to the board: waiting for the next sample would add a period
        # of delay, which the controller's loop does not have margin for
        if not self.active:
            return
        reason = self.arbiter.accept(
            msg.source, msg.answered_sequence, self.sequence, time.monotonic()
        )
        owner = self.arbiter.owner_change()
        if owner is not None:
            self.pub_owner.publish(String(data=owner))
        if reason:
            self.get_logger().warn(
                f'valve command refused: {self.arbiter.last_refused}', throttle_duration_sec=2.0
            )
            return
        with self.lock:
            u = self.supervisor.on_command(msg.voltage, time.monotonic(), self.dac.clamp)
        if u is None:
            return
        seq, counter = self.board_counter[msg.answered_sequence % len(self.board_counter)]
        try:
            with self.write_lock:
                self.board.command(
                    self.dac.counts(u), counter if seq == msg.answered_sequence else 0
                )
                self.applied_sequence = msg.answered_sequence
                hold = msg.hold_voltage if msg.has_hold_voltage else None
                self.hold = hold if hold is not None and math.isfinite(hold) else None
                self.hold_sent = False
        except ConnectionError:
            pass  # the I/O loop notices and reconnects

    def estop(self, source):
        with self.lock:
            self.supervisor.estop()
        self.attention()  # the compiled link returns at its next sample: safe from there
        self.get_logger().error(f'E-STOP ({source}): valve safe until ~/clear_fault')
        return True

    def on_estop(self, request, response):
        self.estop('service')
        response.success, response.message = True, 'e-stop: valve in the safe state'
        return response

    def clear_supervisor(self) -> tuple[bool, str]:
        """(cleared, message) of the driver's own latch; (True, '') when none is latched."""
        with self.lock:
            if self.io_failure:
                return False, f'driver: {self.io_failure}'
            if not self.supervisor.latched:
                return True, ''
            reason = self.supervisor.clear(*self.last)
        return (False, f'driver: {reason}') if reason else (True, 'driver fault cleared')

    def on_clear(self, request, response):
        cleared, message = self.clear_supervisor()
        response.success = cleared
        response.message = (
            (message + '; waiting for a fresh command') if cleared and message else message
        ) or 'no fault'
        return response

    def publish_diagnostics(self):
        now = time.monotonic()
        t0, n0 = self.window
        self.window = (now, self.stats['samples'])
        with self.lock:
            sup = self.supervisor
            values = dict(
                self.stats,
                **sup.counts,
                rate_hz=round((self.stats['samples'] - n0) / (now - t0), 1),
                **self.board.link_counts(),
                safe=sup.safe,
                watchdog=sup.watchdog,
                board_silent=sup.board_silent,
                fault=sup.latched or 'none',
            )
            level = (
                DiagnosticStatus.ERROR
                if sup.latched
                else (DiagnosticStatus.WARN if sup.safe else DiagnosticStatus.OK)
            )
            values['lifecycle'] = self.state_name
            values.update({f'refused_{k}': n for k, n in self.arbiter.refused.items()})
            values['valve_owner'] = self.arbiter.owner or ''
            values.update(self.compute.summary('compute'))
            if self.controller is not None:
                values['hosted_loop'] = 'compiled' if self.link is not None else 'interpreted'
                if self.link is not None:
                    values['ring_lost_samples'] = self.link.ring.lost
                    values.update(self.link.counts())
            values.update(self.rt_report)
            message = sup.latched or (
                f'{self.state_name}: valve safe'
                if not self.active
                else 'safe (watchdog)'
                if sup.watchdog
                else 'safe (no command yet)'
                if sup.safe
                else 'running'
            )
        self.pub_diag.publish(diagnostics(self, 'pam_driver: board', level, message, values))
        if self.controller is not None:
            self.pub_diag.publish(self.controller.diagnostics())


def main(args=None):
    def stop(node):
        node.command_path.stop()
        node.close_board()  # leave the valve safe on the way out

    return run_node(
        'driver_node', DriverNode, (ValueError,), args, on_shutdown=stop, schema=DRIVER_SCHEMA
    )


if __name__ == '__main__':
    sys.exit(main())
