"""Stamps and times: integer nanoseconds in, message stamps out, and back (no rclpy).

Integer nanoseconds, never float seconds, inside: a float rounds
10.9999999 s to 10 s and breaks the sample-exact schedules of lockstep.
"""

from __future__ import annotations

from builtin_interfaces.msg import Time as TimeMsg

NS = 1_000_000_000


def stamp_of(nanoseconds: int) -> TimeMsg:
    sec, nsec = divmod(int(nanoseconds), NS)
    return TimeMsg(sec=sec, nanosec=nsec)


def ns_of(stamp) -> int:
    """Integer nanoseconds of a builtin_interfaces/Time (or a header's stamp)."""
    return stamp.sec * NS + stamp.nanosec


def seconds_of(stamp) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


def ns_from_seconds(seconds: float) -> int:
    return int(round(seconds * NS))
