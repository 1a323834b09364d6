"""Publish one filled message of every pam_msgs type, repeatedly, until stopped."""

import sys

import rclpy
from rclpy.qos import QoSProfile, ReliabilityPolicy

sys.path.insert(0, __file__.rsplit('/', 1)[0])
from msg_fill import TYPES, fill  # noqa: E402


def main():
    rclpy.init()
    node = rclpy.create_node('all_types_publisher')
    qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    pubs = {
        name: (node.create_publisher(cls, f'/test/{name}', qos), fill(cls()))
        for name, cls in TYPES.items()
    }

    def tick():
        for pub, msg in pubs.values():
            pub.publish(msg)

    node.create_timer(0.05, tick)
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    rclpy.try_shutdown()


if __name__ == '__main__':
    main()
