"""Quantities with units from the command line, to SI (REP 103), no rclpy.

People type mm and um; the wire carries m. A bare number is SI. Every
parser raises ``UnitError`` (a ValueError, which argparse turns into a usage
message) that says what was wrong and what is accepted.
"""

from __future__ import annotations

import csv
import math
import re

LENGTH = {'m': 1.0, 'mm': 1e-3, 'um': 1e-6, 'µm': 1e-6, 'nm': 1e-9}
VELOCITY = {f'{k}/s': v for k, v in LENGTH.items()}
ACCELERATION = {f'{k}/s^2': v for k, v in LENGTH.items()} | {
    f'{k}/s2': v for k, v in LENGTH.items()
}
JERK = {f'{k}/s^3': v for k, v in LENGTH.items()} | {f'{k}/s3': v for k, v in LENGTH.items()}
DURATION = {'s': 1.0, 'ms': 1e-3, 'us': 1e-6, 'min': 60.0}
FREQUENCY = {'hz': 1.0, 'khz': 1e3}
FORCE = {'N': 1.0, 'mN': 1e-3, 'kN': 1e3}

_NUMBER = re.compile(r'^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(\S*)\s*$')


class UnitError(ValueError):
    pass


def _parse(text: str, units: dict, what: str) -> float:
    m = _NUMBER.match(str(text))
    accepted = ', '.join(units)
    if not m:
        raise UnitError(f'{what} {text!r} is not a number with a unit (accepted: {accepted})')
    value, unit = float(m.group(1)), m.group(2)
    key = unit.lower() if units is FREQUENCY else unit
    if unit and key not in units:
        raise UnitError(f'{what} {text!r}: unknown unit {unit!r} (accepted: {accepted})')
    out = value * (units[key] if unit else 1.0)
    if not math.isfinite(out):
        raise UnitError(f'{what} {text!r} is not finite')
    return out


def length(text: str) -> float:
    """'0.3mm', '300um', '3e-4m', '3e-4' (m) -> metres."""
    return _parse(text, LENGTH, 'length')


def velocity(text: str) -> float:
    return _parse(text, VELOCITY, 'velocity')


def acceleration(text: str) -> float:
    return _parse(text, ACCELERATION, 'acceleration')


def jerk(text: str) -> float:
    return _parse(text, JERK, 'jerk')


def duration(text: str) -> float:
    return _parse(text, DURATION, 'duration')


def frequency(text: str) -> float:
    return _parse(text, FREQUENCY, 'frequency')


def force(text: str) -> float:
    """'10N', '-6N', '500mN', '10' (N) -> newtons."""
    return _parse(text, FORCE, 'force')


def read_samples(path: str, unit: str = 'm') -> tuple[tuple, tuple]:
    """(times [s], positions [m]) from a CSV of two columns, time and position
    (``unit`` for the positions: m, mm or um); a header row is skipped."""
    if unit not in LENGTH:
        raise UnitError(f'position unit {unit!r} unknown (accepted: {", ".join(LENGTH)})')
    times, positions = [], []
    try:
        with open(path, newline='') as f:
            for i, row in enumerate(csv.reader(f)):
                row = [c.strip() for c in row if c.strip()]
                if not row or row[0].startswith('#'):
                    continue
                try:
                    t, x = float(row[0]), float(row[1])
                except (ValueError, IndexError):
                    if i == 0 and not times:
                        continue  # a header
                    raise UnitError(
                        f'{path}:{i + 1}: expected two numbers, time [s] and position '
                        f'[{unit}], got {row}'
                    ) from None
                times.append(t)
                positions.append(x * LENGTH[unit])
    except OSError as exc:
        raise UnitError(f'cannot read {path}: {exc}') from None
    if not times:
        raise UnitError(f'{path}: no samples (two columns: time [s], position [{unit}])')
    return tuple(times), tuple(positions)
