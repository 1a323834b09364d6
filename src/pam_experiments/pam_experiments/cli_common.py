"""What the command lines share (no CLI imports another), no rclpy."""

from __future__ import annotations


def parse_overrides(items) -> dict:
    """['mass=2.0', ...] -> {'mass': 2.0}; the plant validates names and ranges."""
    out = {}
    for item in items or []:
        key, sep, value = item.partition('=')
        if not sep:
            raise ValueError(f'override {item!r} must be KEY=VALUE (e.g. mass=2.0)')
        try:
            out[key.strip()] = float(value)
        except ValueError:
            raise ValueError(f'override {item!r}: {value!r} is not a number') from None
    return out
