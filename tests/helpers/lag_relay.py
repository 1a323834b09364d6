"""Relay encoder samples from /pam/encoder_raw to /pam/encoder, as the transport
does (on a SCHED_FIFO wait-set thread, pam_common.sample_path, so that the hop adds
tens of us, not the executor's 270); a Float64 on /lag_relay/hold [s] holds them
that long and then lets the backlog out two a sample, in order: what a stalled DDS
reception does after Fast DDS's 333 ms shared-memory health check (the samples come
behind, then catch up)."""

import collections
import time

import rclpy
from std_msgs.msg import Float64

from pam_common.node import PAM_QOS
from pam_common.realtime import ThreadConfig
from pam_common.sample_path import SamplePath
from pam_msgs.msg import EncoderSample


def main():
    rclpy.init()
    node = rclpy.create_node('lag_relay')
    backlog = collections.deque()
    hold_until = [0.0]

    def on_hold(msg):
        hold_until[0] = time.monotonic() + msg.data
        node.get_logger().info(f'holding the samples for {msg.data * 1e3:.0f} ms')

    def on_sample(msg):
        backlog.append(msg)
        if time.monotonic() < hold_until[0]:
            return
        for _ in range(2):  # the backlog drains at twice the pace it fills
            if backlog:
                pub.publish(backlog.popleft())

    path = SamplePath(
        node, 'path', EncoderSample, '/pam/encoder_raw', PAM_QOS, on_sample, ThreadConfig(),
        newest_only=False,
    )  # fmt: skip
    pub = path.create_publisher(EncoderSample, '/pam/encoder', PAM_QOS)
    node.create_subscription(Float64, '/lag_relay/hold', on_hold, 10)
    path.start()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    finally:
        path.stop()


if __name__ == '__main__':
    main()
