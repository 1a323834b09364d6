"""The sample messages that the sim and the driver publish alike (no rclpy).

Both sources build them here, so that no other node can tell the two apart
(design brief section 2).
"""

from __future__ import annotations

from sensor_msgs.msg import FluidPressure

from pam_msgs.msg import EncoderSample


def encoder_sample(
    stamp, frame_id: str, sequence: int, counts: int, resolution: float, applied: int = 0
) -> EncoderSample:
    msg = EncoderSample(
        sequence=sequence,
        counts=counts,
        position=counts * resolution,
        resolution=resolution,
        applied_sequence=applied,
    )
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    return msg


def fluid_pressure(header, pascal: float, variance: float) -> FluidPressure:
    msg = FluidPressure(fluid_pressure=pascal, variance=variance)
    msg.header = header
    return msg
