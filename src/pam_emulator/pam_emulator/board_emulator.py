"""board_emulator: the rig's I/O board on a pseudo-terminal, backed by the pam_sim model.

    ros2 run pam_emulator board_emulator --link /tmp/pam_board --control /tmp/pam_board.ctl

Speaks the board protocol (pam_driver.protocol) on a pty whose path is
kept at --link (a symlink, stable across reconnects), at the board's rate in
real time: a SAMPLE frame every period, COMMAND frames drive the valve DAC.
Like the firmware, it keeps its own watchdog: no valid command for the
configured time puts the valve in the safe state (hold: centred; vent: the
vent valve opens), so a crashed or killed driver leaves the rig safe.

Fault injection over the control socket (newline commands, JSON answers):
    corrupt SECONDS | drop SECONDS | stall SECONDS | disconnect SECONDS | status
corrupt flips a byte of every frame sent; drop sends no frames; stall freezes
the firmware (no frames, no commands taken, the valve keeps its last output);
disconnect closes the port and opens a new one (the link follows).
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import socket
import sys
import time
import tty

import numpy as np

from pam_common.realtime import ThreadConfig
from pam_driver import board_protocol as proto
from pam_driver.conversions import Encoder, PressureSensor, ValveDac
from pam_sim import model
from pam_sim.params import PlantParams
from pam_sim.plant import Plant


class Board:
    def __init__(
        self,
        plant: Plant,
        rate: float,
        watchdog: float,
        safe_mode: int,
        encoder: Encoder | None = None,
        sensor: PressureSensor | None = None,
        dac: ValveDac | None = None,
    ):
        encoder, sensor, dac = encoder or Encoder(), sensor or PressureSensor(), dac or ValveDac()
        self.plant, self.rate, self.watchdog, self.safe_mode = plant, rate, watchdog, safe_mode
        self.encoder, self.sensor, self.dac = encoder, sensor, dac
        self.counter = 0
        self.seq = 0
        self.decoder = proto.Decoder()
        self.dac_counts = dac.counts(0.0)
        self.last_command = None  # time of the last valid COMMAND
        self.safe = True  # until the host commands
        self.watchdog_tripped = False
        self.vent = False
        self.faults = {}  # kind -> end time
        self.disconnected_until = None
        self.lags = []  # recent command latencies [periods]
        self.slice = 0
        self.stats = dict(
            frames_sent=0,
            commands=0,
            configs=0,
            safe_frames=0,
            watchdog_trips=0,
            corrupted=0,
            dropped=0,
        )
        self._supply = plant._p[model.P_SUPPLY]

    def fault_active(self, kind, now):
        return self.faults.get(kind, 0.0) > now

    def take(self, data: bytes, now: float):
        for f in self.decoder.feed(data):
            if f.type == proto.COMMAND:
                self.dac_counts = min(max(f.fields[0], 0), self.dac.full_scale)
                if f.fields[1]:
                    # command latency in board periods: sample out -> its answer in
                    lag = self.counter - f.fields[1] + self.slice / self.slices
                    self.lags.append(lag)
                self.last_command = now
                self.stats['commands'] += 1
                self.safe = self.watchdog_tripped = False
            elif f.type == proto.CONFIG:
                rate, wd_ms, mode = f.fields
                self.watchdog, self.safe_mode = wd_ms / 1000.0, mode
                self.stats['configs'] += 1
            elif f.type == proto.SAFE:
                self.safe = True
                self.stats['safe_frames'] += 1

    SLICES = 4  # the plant is integrated in slices; commands apply between them
    slices = SLICES

    def advance(self, now: float) -> None:
        """One slice of a period: watchdog, vent valve, and the plant under the DAC's output."""
        if (
            self.last_command is not None
            and now - self.last_command > self.watchdog
            and not self.safe
        ):
            self.safe = self.watchdog_tripped = True
            self.stats['watchdog_trips'] += 1
        vent = self.safe and self.safe_mode == proto.SAFE_VENT
        if vent != self.vent:
            self.vent = vent
            # the vent valve cuts the supply and opens both muscles to atmosphere
            self.plant._p[model.P_SUPPLY] = self.plant._p[model.P_ATM] if vent else self._supply
        self.plant.step(0.0 if self.safe else self.dac.volts(self.dac_counts))

    def sample_frame(self, now: float) -> bytes | None:
        """The SAMPLE frame at the end of a period (None while frames are dropped)."""
        self.counter += 1
        p1, p2 = self.plant.measured_pressures()
        flags = (
            (proto.FLAG_SAFE if self.safe else 0)
            | (proto.FLAG_WATCHDOG if self.watchdog_tripped else 0)
            | (proto.FLAG_VENT if self.vent else 0)
        )
        frame = proto.encode(
            proto.SAMPLE,
            self.seq,
            self.counter & 0xFFFFFFFF,
            self.encoder.raw(self.plant.position),
            self.sensor.adc(p1),
            self.sensor.adc(p2),
            flags,
        )
        self.seq = (self.seq + 1) & 0xFFFF
        if self.fault_active('drop', now):
            self.stats['dropped'] += 1
            return None
        if self.fault_active('corrupt', now):
            b = bytearray(frame)
            b[len(b) // 2] ^= 0xFF
            frame = bytes(b)
            self.stats['corrupted'] += 1
        self.stats['frames_sent'] += 1
        return frame

    def status(self):
        lags, self.lags = np.array(self.lags[-5000:]), []
        latency = (
            dict(
                latency_p50_periods=float(np.median(lags)),
                latency_p99_periods=float(np.percentile(lags, 99)),
            )
            if lags.size
            else {}
        )
        return dict(
            self.stats,
            **latency,
            safe=self.safe,
            vent=self.vent,
            watchdog_tripped=self.watchdog_tripped,
            valve_voltage=0.0 if self.safe else self.dac.volts(self.dac_counts),
            position=self.plant.position,
            counter=self.counter,
            crc_errors=self.decoder.crc_errors,
        )


class Port:
    """The pty, re-creatable (disconnect), published at a stable symlink."""

    def __init__(self, link: str | None):
        self.link = link
        self.master = None
        self.open()

    def open(self):
        self.master, slave = os.openpty()
        tty.setraw(slave)
        self.path = os.ttyname(slave)
        self._slave = slave  # kept open so the port survives between opens
        os.set_blocking(self.master, False)
        if self.link:
            tmp = self.link + '.tmp'
            if os.path.lexists(tmp):
                os.unlink(tmp)
            os.symlink(self.path, tmp)
            os.replace(tmp, self.link)

    def close(self):
        for fd in (self.master, self._slave):
            try:
                os.close(fd)
            except OSError:
                pass
        self.master = None

    def read(self) -> bytes:
        try:
            return os.read(self.master, 4096)
        except (BlockingIOError, OSError):
            return b''

    def write(self, data: bytes):
        try:
            os.write(self.master, data)
        except (BlockingIOError, OSError):
            pass  # nobody listening, or the buffer is full: a real UART drops too


def serve(args):
    params = PlantParams.from_yaml(args.plant) if args.plant else PlantParams.default()
    period = 1.0 / args.rate
    # slices per period: commands apply between them (sub-period latency). Python
    # cannot wake 40 000 times a second: at 10 kHz a command applies from the
    # next period on (one slice), the latency a faster board would not add.
    slices = args.slices or (Board.SLICES if args.rate <= 2000.0 else 1)
    board = Board(
        Plant(params, period / slices, seed=args.seed, position=args.position),
        args.rate,
        args.watchdog,
        proto.SAFE_VENT if args.safe_mode == 'vent' else proto.SAFE_HOLD,
    )
    board.slices = slices
    port = Port(args.link)
    ctl = None
    if args.control:
        if os.path.exists(args.control):
            os.unlink(args.control)
        ctl = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        ctl.bind(args.control)
        ctl.listen(4)
        ctl.setblocking(False)
    clients = []
    print(
        f'board_emulator: {port.path} (link {args.link}) at {args.rate:g} Hz, watchdog '
        f'{args.watchdog * 1e3:.0f} ms, safe mode {args.safe_mode}',
        flush=True,
    )
    # the firmware's loop: SCHED_FIFO, 1 ns timer slack, memory locked (a warning
    # where refused), as the driver's and the controller's loop threads
    rt = ThreadConfig(args.priority, args.cpu, not args.no_lock_memory).apply()
    for w in rt.warnings:
        print(f'board_emulator: {w}', flush=True)
    print(f'board_emulator: loop thread {rt.summary()}', flush=True)
    slice_dt = period / slices
    next_t = time.monotonic()
    next_control = next_t
    k = 0
    while True:
        now = time.monotonic()
        if now < next_t:
            time.sleep(next_t - now)
            now = time.monotonic()
        next_t += slice_dt
        if now - next_t > 0.1:
            next_t = now + slice_dt  # far behind (the machine stalled): re-sync
        k = (k + 1) % slices
        board.slice = k
        if now >= next_control:  # the control socket every millisecond
            next_control = now + 1e-3
            serve_control(ctl, clients, board, port, now)
        if board.disconnected_until is not None:
            if now < board.disconnected_until:
                board.advance(now)  # the rig goes on; nobody hears it
                continue
            port.open()
            board.disconnected_until = None
        if board.fault_active('stall', now):
            # firmware hung: no frames, no commands taken; the MCU's hardware
            # watchdog resets it after the watchdog time, outputs safe
            if (
                board.last_command is not None
                and now - board.last_command > board.watchdog
                and not board.safe
            ):
                board.safe = board.watchdog_tripped = True
                board.stats['watchdog_trips'] += 1
            board.plant.step(0.0 if board.safe else board.dac.volts(board.dac_counts))
            continue
        board.take(port.read(), now)  # a command applies from this slice on
        board.advance(now)
        if k == 0:
            frame = board.sample_frame(now)
            if frame:
                port.write(frame)


def serve_control(ctl, clients, board, port, now):
    """Fault injection and status on the control socket."""
    if ctl is None:
        return
    try:
        c, _ = ctl.accept()
        c.setblocking(False)
        clients.append(c)
    except BlockingIOError:
        pass
    for c in list(clients):
        try:
            line = c.recv(256).decode().strip()
        except BlockingIOError:
            continue
        if not line:
            clients.remove(c)
            c.close()
            continue
        words = line.split()
        if words[0] in ('corrupt', 'drop', 'stall', 'disconnect') and len(words) == 2:
            board.faults[words[0]] = now + float(words[1])
            if words[0] == 'disconnect':
                port.close()
                board.disconnected_until = now + float(words[1])
            c.sendall(json.dumps({'ok': True, 'fault': words[0]}).encode() + b'\n')
        elif words[0] in ('corrupt', 'drop', 'stall', 'disconnect'):
            c.sendall(
                json.dumps(
                    {'ok': False, 'error': f'{words[0]} needs SECONDS, e.g. "{words[0]} 0.5"'}
                ).encode()
                + b'\n'
            )
        elif words[0] == 'status':
            c.sendall(json.dumps(board.status()).encode() + b'\n')
        else:
            c.sendall(
                json.dumps(
                    {
                        'ok': False,
                        'error': f'unknown command {line!r}; accepted: corrupt SECONDS, drop '
                        'SECONDS, stall SECONDS, disconnect SECONDS, status',
                    }
                ).encode()
                + b'\n'
            )


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument(
        '--link', default='/tmp/pam_board', help='symlink to the pty (the driver\'s port)'
    )
    ap.add_argument('--control', default=None, help='Unix socket for fault injection and status')
    ap.add_argument('--rate', type=float, default=1000.0, help='board sample rate [Hz]')
    ap.add_argument('--watchdog', type=float, default=0.1, help='board watchdog [s]')
    ap.add_argument(
        '--slices',
        type=int,
        default=0,
        help='plant slices per period, commands apply between them '
        '(default 4 up to 2 kHz, else 1)',
    )
    ap.add_argument('--safe-mode', choices=('hold', 'vent'), default='hold')
    ap.add_argument('--plant', default=None, help='plant YAML (default config/plant.yaml)')
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument(
        '--priority', type=int, default=50, help='SCHED_FIFO priority of the loop (0: normal)'
    )
    ap.add_argument('--cpu', type=int, default=-1, help='CPU to pin the loop to (-1: any)')
    ap.add_argument('--no-lock-memory', action='store_true', help='do not mlockall')
    ap.add_argument('--position', type=float, default=1e-6, help='start position [m]')
    argv = sys.argv[1:] if argv is None else list(argv)
    if any(a.startswith('--describe-parameters') for a in argv):
        # not a ROS node: its settings are these options
        print(ap.format_help())
        return 0
    args, _ = ap.parse_known_args(argv)  # ignore --ros-args from ros2 run
    # Ctrl-C and SIGTERM end it cleanly, also when started with SIGINT ignored (a
    # background job of a non-interactive shell inherits that)
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
    try:
        serve(args)
    except KeyboardInterrupt:
        pass
    finally:
        # the link and the socket name a board that is gone
        for path in (args.link, args.control):
            if path and os.path.lexists(path):
                os.unlink(path)
    return 0


if __name__ == '__main__':
    sys.exit(main())
