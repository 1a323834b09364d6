"""The driver's safety supervisor (no rclpy).

Per board sample it decides what the valve gets: the last valid command,
clamped to the limits, or the safe state. The safe state is entered
- at once, while no valid command came for ``command_timeout`` (watchdog;
  it ends by itself when commands come again), or while the board sends no
  valid sample (``board_silent``: frames lost, corrupted, a stalled board);
- latched, when the position leaves the soft limits, a pressure exceeds
  its limit, the e-stop is pressed, or the board reports its own watchdog
  or safe state, or the board samples at another rate than the driver's
  (``BoardRate``); a latched fault is cleared only by ``clear()``, and only
  once its cause is gone.
"""

from __future__ import annotations

import collections
import math
from dataclasses import dataclass

from pam_common.timing import WindowsOff


@dataclass(frozen=True)
class Limits:
    position_min: float = -1.3e-3  # [m] soft limits
    position_max: float = 1.3e-3
    pressure_max: float = 5.5e5  # [Pa] absolute
    command_timeout: float = 0.05  # [s] watchdog

    def __post_init__(self):
        if not self.position_min < self.position_max:
            raise ValueError('position_min must be below position_max')
        if not (self.pressure_max > 0 and self.command_timeout > 0):
            raise ValueError('pressure_max and command_timeout must be positive')


class Supervisor:
    def __init__(self, limits: Limits):
        self.limits = limits
        self.latched = ''  # reason of a latched fault, '' when none
        self.rate_problem = ''  # the board samples at another rate (BoardRate): clear refuses
        self.watchdog = False  # the command watchdog holds the valve safe
        self.board_silent = False  # no valid sample from the board: hold safe
        self.command = 0.0  # last valid command [V]
        self.last_command_time = None
        self.counts = dict(watchdog_trips=0, faults=0, invalid_commands=0, clamped_commands=0)

    @property
    def safe(self) -> bool:
        return (
            bool(self.latched)
            or self.watchdog
            or self.board_silent
            or self.last_command_time is None
        )

    def on_command(self, volts: float, now: float, clamp) -> float | None:
        """A command from the topic; ``clamp`` is ValveDac.clamp. Returns the
        voltage to send to the valve now, or None (invalid, or a latched fault)."""
        if not math.isfinite(volts):
            self.counts['invalid_commands'] += 1
            return None  # never used, and it does not feed the watchdog
        value, changed = clamp(volts)
        if changed:
            self.counts['clamped_commands'] += 1
        self.command = value
        self.last_command_time = now
        self.watchdog = False  # a fresh, valid command ends the watchdog's hold
        return None if self.latched or self.board_silent else value

    def check(
        self,
        now: float,
        position: float,
        p1: float,
        p2: float,
        board_flags: int = 0,
        board_safe_mask: int = 0x03,
    ) -> float:
        """Run once per sample; returns the command to send (0 V when safe)."""
        lim = self.limits
        if not self.latched:
            if not lim.position_min <= position <= lim.position_max:
                self.fault(
                    f'position {position * 1e3:+.3f} mm outside the soft limits '
                    f'[{lim.position_min * 1e3:g}, {lim.position_max * 1e3:g}] mm'
                )
            elif max(p1, p2) > lim.pressure_max:
                self.fault(
                    f'pressure {max(p1, p2) / 1e6:.3f} MPa above {lim.pressure_max / 1e6:g} MPa'
                )
            elif (
                board_flags & board_safe_mask
                and self.last_command_time is not None
                and not self.watchdog
            ):
                self.fault(f'the board reports its safe state (flags {board_flags:#04x})')
        stale = (
            self.last_command_time is None or now - self.last_command_time > lim.command_timeout
        )
        if stale and not self.watchdog and self.last_command_time is not None:
            self.counts['watchdog_trips'] += 1
        self.watchdog = stale and self.last_command_time is not None
        return 0.0 if self.safe else self.command

    def fault(self, reason: str) -> None:
        if not self.latched:
            self.latched = reason
            self.counts['faults'] += 1

    def estop(self) -> None:
        self.fault('e-stop')

    def clear(self, position: float, p1: float, p2: float) -> str:
        """Clear a latched fault; '' on success, else why it is kept."""
        lim = self.limits
        if not lim.position_min <= position <= lim.position_max:
            return f'position {position * 1e3:+.3f} mm is still outside the soft limits'
        if max(p1, p2) > lim.pressure_max:
            return 'a pressure is still above its limit'
        if self.rate_problem:
            return self.rate_problem
        self.latched = ''
        self.last_command_time = None  # wait for a fresh command before leaving safe
        return ''


PAUSE_S = 0.2  # [s] a receive gap this long with few counts: the board paused


class BoardRate:
    """Does the board sample at driver_node's ``rate``? A board that keeps its own
    rate (firmware with a fixed one, an emulator started with ``--rate``) while
    the driver sends its own in CONFIG would feed a design made for one rate
    with samples at another: a 1 kHz design on a 10 kHz board positioned
    poorly and a trajectory, played ten times too fast, tripped.

    Read from the board's own sample counter against the driver's receive time
    (monotonic). A sample can arrive late (a host stall, a backlog read at
    once, a Python path that lags and catches up), never early: each window of
    ``window_s`` keeps its least delayed sample (the smallest receive time less
    counter / rate), and the rate is the counter step over the time step from
    the oldest such sample of the last ``baseline_s`` to the newest, at least
    ``min_baseline_s`` apart, so that what one sample's delay can bias shrinks
    with the baseline. Lost frames bias nothing; a board that pauses (no sample
    for ``PAUSE_S`` or longer, its counter held) starts the baseline afresh. Two
    windows in a row off by
    more than ``tolerance``, the same way, confirm a mismatch: designs are made
    per rate (500 Hz, 1, 2, 5, 10 kHz), at least a factor 2 apart. The mean
    over one window (counter span over time span) read a 1 kHz board as 1.5
    kHz on a busy machine, twice in a row."""

    def __init__(
        self,
        rate: float,
        window_s: float = 0.5,
        tolerance: float = 0.35,
        min_baseline_s: float = 1.0,
        baseline_s: float = 10.0,
    ):
        self.rate = float(rate)
        self.window_s = float(window_s)
        self.min_baseline_s = float(min_baseline_s)
        self.points = collections.deque(maxlen=max(2, int(baseline_s / window_s) + 1))
        self.off = WindowsOff(tolerance)  # windows in a row off the rate
        self.measured = 0.0  # [Hz] the last estimate
        self.restart()

    def restart(self) -> None:
        """A new stream (the port opened again): windows afresh."""
        self.window_start = None  # receive time of the window's first sample
        self.last_counter = self.last_time = None
        self.best = None  # (lead, counter, time): the window's least delayed sample
        self.points.clear()  # (counter, time) of each window's least delayed sample
        self.off.reset()

    @property
    def mismatched(self) -> bool:
        return self.off.count >= 2

    def add(self, counter: int, now: float) -> bool:
        """The board's sample ``counter`` received at ``now`` [s]; True while a
        mismatch is confirmed (from the second window in a row off the rate)."""
        counter = int(counter)
        if self.last_counter is not None:
            gap = now - self.last_time
            if counter < self.last_counter or (
                gap > PAUSE_S and counter - self.last_counter < 0.2 * gap * self.rate
            ):
                # a board that restarted its counter, or one that paused (its counter
                # held while the time ran: a new time base, not a rate)
                self.restart()
        self.last_counter, self.last_time = counter, now
        lead = now - counter / self.rate
        if self.window_start is None:
            self.window_start, self.best = now, (lead, counter, now)
            return self.mismatched
        if lead < self.best[0]:
            self.best = (lead, counter, now)
        if now - self.window_start < self.window_s:
            return self.mismatched
        self.points.append(self.best[1:])
        self.window_start, self.best = now, (lead, counter, now)
        (c0, t0), (c1, t1) = self.points[0], self.points[-1]
        if t1 - t0 < self.min_baseline_s or c1 <= c0:
            return self.mismatched
        self.measured = (c1 - c0) / (t1 - t0)
        self.off.judge(self.measured / self.rate)
        return self.mismatched

    def reason(self) -> str:
        """What is wrong and what to set, while the mismatch lasts ('' if none)."""
        if not self.mismatched:
            return ''
        likely = float(f'{self.measured:.2g}')  # 10001 Hz measured: a 10 kHz board
        return (
            f'the board samples at {likely:g} Hz ({self.measured:.0f} Hz measured) and '
            'driver_node runs at rate '
            f'{self.rate:g} Hz (the board keeps its own rate, not the one CONFIG sent): '
            f'start driver_node with -p rate:={likely:g} (hosted, with the controller file '
            'for that rate), or the board at the driver\'s rate'
        )
