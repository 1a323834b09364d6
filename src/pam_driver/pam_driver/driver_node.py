"""driver_node: the rig driver. Publishes the board's samples, executes valve commands, owns safety.

    ros2 run pam_driver driver_node --ros-args -p port:=/dev/ttyACM0

Publishes /pam/encoder, /pam/pressure_1, /pam/pressure_2 at the board's
rate; subscribes /pam/valve_command; reports rates, CRC errors, lost frames,
timeouts, limit hits and faults on /diagnostics. Safety
(pam_driver.safety): commands clamped to the limits, NaN/inf never reach the
DAC; a command watchdog; soft position limits and a pressure limit latch a
fault (cleared by ~/clear_fault); e-stop on /pam/estop (std_msgs/Bool) and
~/estop; the board's own watchdog keeps the valve safe if this node dies.
"""
from __future__ import annotations

import sys
import threading
import time

import serial

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node
from sensor_msgs.msg import FluidPressure
from std_msgs.msg import Bool
from std_srvs.srv import Trigger

from pam_msgs.msg import EncoderSample, ValveCommand
from pam_sim.node_tools import PAM_QOS, diagnostics, run_node

from . import protocol as proto
from .backend import SerialBoard
from .conversions import Encoder, PressureSensor, ValveDac
from .safety import Limits, Supervisor


class DriverNode(Node):
    def __init__(self):
        super().__init__('driver_node')
        ro = dict(read_only=True)
        decl = lambda n, v, d: self.declare_parameter(n, v, ParameterDescriptor(description=d, **ro))  # noqa: E731
        decl('port', '/tmp/pam_board', 'serial port of the I/O board')
        decl('baud', 1000000, 'baud rate')
        decl('rate', 1000.0, 'board sample rate [Hz]')
        decl('board_watchdog', 0.1, "the board's own watchdog [s]")
        decl('command_timeout', 0.05, 'no valid command for this long -> safe state [s]')
        decl('safe_mode', 'hold', '"hold" (valve centred) or "vent" (vent valve open)')
        decl('voltage_limit', 2.0, 'command limit, relative to the valve centre [V]')
        decl('position_min', -1.3e-3, 'soft limit [m]')
        decl('position_max', 1.3e-3, 'soft limit [m]')
        decl('pressure_max', 5.5e5, 'pressure limit [Pa abs]')
        decl('encoder.resolution', 1.0e-7, '[m/count]')
        decl('encoder.sign', 1, '+1 or -1')
        decl('encoder.zero_offset', 0, '[counts]')
        for k in (1, 2):
            decl(f'pressure_{k}.gain', 2.5e5, '[Pa/V]')
            decl(f'pressure_{k}.offset', -2.5e5, '[Pa] at 0 V')
        decl('valve.centre', 5.0, '[V] absolute')
        decl('frame_id', 'pam_encoder', 'frame of the encoder samples')
        g = lambda n: self.get_parameter(n).value   # noqa: E731
        mode = g('safe_mode')
        if mode not in ('hold', 'vent'):
            raise ValueError(f'safe_mode {mode!r} must be "hold" or "vent"')
        self.safe_mode = proto.SAFE_VENT if mode == 'vent' else proto.SAFE_HOLD
        self.encoder = Encoder(g('encoder.resolution'), int(g('encoder.sign')), int(g('encoder.zero_offset')))
        self.sensors = [PressureSensor(g(f'pressure_{k}.gain'), g(f'pressure_{k}.offset')) for k in (1, 2)]
        self.dac = ValveDac(centre=g('valve.centre'), limit=g('voltage_limit'))
        self.supervisor = Supervisor(Limits(g('position_min'), g('position_max'), g('pressure_max'),
                                            g('command_timeout')))
        self.rate, self.board_watchdog = float(g('rate')), float(g('board_watchdog'))
        self.frame_id = g('frame_id')
        self.board = SerialBoard(g('port'), int(g('baud')))

        self.pub_enc = self.create_publisher(EncoderSample, '/pam/encoder', PAM_QOS)
        self.pub_p = [self.create_publisher(FluidPressure, f'/pam/pressure_{k}', PAM_QOS) for k in (1, 2)]
        self.create_subscription(ValveCommand, '/pam/valve_command', self.on_command, PAM_QOS)
        self.create_subscription(Bool, '/pam/estop', lambda m: m.data and self.estop('topic'), 10)
        self.create_service(Trigger, '~/estop', self.on_estop)
        self.create_service(Trigger, '~/clear_fault', self.on_clear)
        self.pub_diag = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.create_timer(1.0, self.publish_diagnostics)
        self.lock = threading.Lock()          # the supervisor and the sample state
        self.write_lock = threading.Lock()    # the serial port, written by two threads
        self.board_counter = [(0, 0)] * 1024  # our sample sequence -> the board's counter
        self.last = (0.0, 0.0, 0.0)       # position, p1, p2 of the last sample
        self.sequence = 0
        self.stats = dict(samples=0, timeouts=0, disconnects=0, limit_hits=0)
        self.window = (time.monotonic(), 0)
        self.running = True
        self.thread = threading.Thread(target=self.io_loop, daemon=True)
        self.thread.start()
        self.get_logger().info(f'driver_node: {g("port")} at {self.rate:g} Hz, safe mode {mode}')

    # --- the board ---
    def connect(self) -> bool:
        try:
            self.board.open()
            self.board.configure(self.rate, self.board_watchdog, self.safe_mode)
            return True
        except (OSError, ConnectionError, serial.SerialException) as exc:
            self.get_logger().warn(f'board not reachable: {exc}', throttle_duration_sec=2.0)
            return False

    def io_loop(self):
        connected = False
        silent_since = None
        while self.running:
            if not connected:
                connected = self.connect()
                if not connected:
                    time.sleep(0.2)       # retry period while the port is absent
                    continue
            try:
                samples = self.board.read(timeout=2.0 / self.rate)
            except ConnectionError as exc:
                self.stats['disconnects'] += 1
                with self.lock:
                    self.supervisor.board_silent = True
                self.get_logger().error(f'board link lost: {exc}; reconnecting')
                connected = False
                continue
            now = time.monotonic()
            if not samples:
                if silent_since is None:
                    silent_since = now
                elif now - silent_since > 5.0 / self.rate and not self.supervisor.board_silent:
                    # five periods without a valid sample: hold the valve safe
                    self.stats['timeouts'] += 1
                    with self.lock:
                        self.supervisor.board_silent = True
                    self.get_logger().warn('no valid sample from the board for 5 periods: valve safe')
                    try:
                        with self.write_lock:
                            self.board.safe()
                    except ConnectionError:
                        pass
                continue
            silent_since = None
            if self.supervisor.board_silent:
                with self.lock:
                    self.supervisor.board_silent = False
            for s in samples:
                self.on_board_sample(s, now)

    def on_board_sample(self, s, now):
        x = self.encoder.position(s.encoder)
        p1, p2 = self.sensors[0].pascal(s.adc1), self.sensors[1].pascal(s.adc2)
        with self.lock:
            was = self.supervisor.latched
            self.supervisor.check(now, x, p1, p2, s.flags, board_safe_mask=0)
            if self.supervisor.latched and not was:
                self.stats['limit_hits'] += 'e-stop' not in self.supervisor.latched
                self.get_logger().error(f'FAULT: {self.supervisor.latched}; valve safe until cleared')
            self.last = (x, p1, p2)
            self.sequence += 1
            seq = self.sequence
            safe = self.supervisor.safe
        if safe:
            # commands go to the board as they arrive (on_command); while safe,
            # the board is told so every sample
            try:
                with self.write_lock:
                    self.board.safe()
            except ConnectionError:
                return
        self.board_counter[seq % len(self.board_counter)] = (seq, s.counter)
        stamp = self.get_clock().now().to_msg()
        msg = EncoderSample(sequence=seq, counts=self.encoder.counts(s.encoder), position=x,
                            resolution=self.encoder.resolution)
        msg.header.stamp, msg.header.frame_id = stamp, self.frame_id
        self.pub_enc.publish(msg)
        for pub, p, sensor in zip(self.pub_p, (p1, p2), self.sensors):
            fp = FluidPressure(fluid_pressure=p, variance=sensor.resolution ** 2 / 12.0)
            fp.header = msg.header
            pub.publish(fp)
        self.stats['samples'] += 1

    # --- commands and safety ---
    def on_command(self, msg: ValveCommand):
        # straight to the board: waiting for the next sample would add a period
        # of delay, which the controller's loop does not have margin for
        with self.lock:
            u = self.supervisor.on_command(msg.voltage, time.monotonic(), self.dac.clamp)
        if u is None:
            return
        seq, counter = self.board_counter[msg.answered_sequence % len(self.board_counter)]
        try:
            with self.write_lock:
                self.board.command(self.dac.counts(u), counter if seq == msg.answered_sequence else 0)
        except ConnectionError:
            pass      # the I/O loop notices and reconnects

    def estop(self, source):
        with self.lock:
            self.supervisor.estop()
        self.get_logger().error(f'E-STOP ({source}): valve safe until ~/clear_fault')
        return True

    def on_estop(self, request, response):
        self.estop('service')
        response.success, response.message = True, 'e-stop: valve in the safe state'
        return response

    def on_clear(self, request, response):
        with self.lock:
            if not self.supervisor.latched:
                response.success, response.message = True, 'no fault'
                return response
            reason = self.supervisor.clear(*self.last)
        response.success = not reason
        response.message = reason or 'fault cleared; waiting for a fresh command'
        return response

    def publish_diagnostics(self):
        now = time.monotonic()
        t0, n0 = self.window
        self.window = (now, self.stats['samples'])
        d = self.board.decoder
        with self.lock:
            sup = self.supervisor
            values = dict(self.stats, **sup.counts, rate_hz=round((self.stats['samples'] - n0) / (now - t0), 1),
                          crc_errors=d.crc_errors, bad_frames=d.bad_frames, lost_frames=d.lost_frames,
                          skipped_bytes=d.skipped_bytes, safe=sup.safe, watchdog=sup.watchdog,
                          board_silent=sup.board_silent,
                          fault=sup.latched or 'none')
            level = DiagnosticStatus.ERROR if sup.latched else (
                DiagnosticStatus.WARN if sup.safe else DiagnosticStatus.OK)
            message = sup.latched or ('safe (watchdog)' if sup.watchdog else 'safe (no command yet)'
                                      if sup.safe else 'running')
        self.pub_diag.publish(diagnostics(self, 'pam_driver: board', level, message, values))


def main(args=None):
    def stop(node):
        node.running = False
        try:
            node.board.safe()         # leave the valve safe on the way out
        except Exception:
            pass
        node.thread.join(timeout=1.0)
        node.board.close()
    return run_node('driver_node', DriverNode, (ValueError,), args, on_shutdown=stop)


if __name__ == '__main__':
    sys.exit(main())
