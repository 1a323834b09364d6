"""pam_msgs across processes: every type arrives field for field."""

import sys

from conftest import ROOT, spin_until
from helpers.msg_fill import TYPES, differences, fill
from rclpy.qos import QoSProfile, ReliabilityPolicy


def test_every_pam_msgs_type_crosses_processes_field_for_field(processes, ros_node):
    processes.start(
        'publisher', [sys.executable, str(ROOT / 'tests/helpers/publish_all_types.py')]
    )
    received = {}
    qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    for name, cls in TYPES.items():
        ros_node.create_subscription(
            cls, f'/test/{name}', lambda m, n=name: received.setdefault(n, m), qos
        )
    spin_until(
        ros_node,
        lambda: len(received) == len(TYPES),
        30,
        f'one message of each type; got {sorted(received)}',
    )
    for name, cls in TYPES.items():
        expected = fill(cls())
        assert differences(expected, received[name]) == [], name
        assert received[name] == expected
