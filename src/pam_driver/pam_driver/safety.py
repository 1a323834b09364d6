"""The driver's safety supervisor (no rclpy).

Per board sample it decides what the valve gets: the last valid command,
clamped to the limits, or the safe state. The safe state is entered
- at once, while no valid command came for ``command_timeout`` (watchdog;
  it ends by itself when commands come again), or while the board sends no
  valid sample (``board_silent``: frames lost, corrupted, a stalled board);
- latched, when the position leaves the soft limits, a pressure exceeds
  its limit, the e-stop is pressed, or the board reports its own watchdog
  or safe state; a latched fault is cleared only by ``clear()``, and only
  once its cause is gone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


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
        self.latched = ''
        self.last_command_time = None  # wait for a fresh command before leaving safe
        return ''
