"""What every node of the graph shares: the /pam QoS, its /diagnostics message, its main().

Used by sim_node and controller_node (and the driver), so that start-up
refusal, shutdown and diagnostics look the same for every node.
"""
from __future__ import annotations

import gc
import sys
from typing import Callable, Mapping

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

# QoS of the /pam topics on every node: reliable, so that lockstep never waits
# for a lost sample and the recorder sees every message; keep last 1000 (1 s at
# 1 kHz). The recorder reads with a deeper history of its own (recorder_node);
# 10000 here cost the real-time loop about 10 % of its in-period answers.
PAM_QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                     history=HistoryPolicy.KEEP_LAST)


def diagnostics(node, name: str, level: int, message: str, values: Mapping) -> DiagnosticArray:
    """One DiagnosticArray with one status, stamped with the node's clock."""
    status = DiagnosticStatus(level=level, name=name, hardware_id=node.get_name(),
                              message=message,
                              values=[KeyValue(key=k, value=str(v)) for k, v in values.items()])
    arr = DiagnosticArray(status=[status])
    arr.header.stamp = node.get_clock().now().to_msg()
    return arr


def run_node(name: str, factory: Callable, refused: tuple, args=None,
             on_shutdown: Callable | None = None) -> int:
    """rclpy.init, build the node (exit 2 with the reason if it refuses), spin, clean up."""
    rclpy.init(args=args)
    try:
        node = factory()
    except refused as exc:
        print(f'{name}: refusing to start: {exc}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    # Everything built at start-up is permanent: move it out of the collector's
    # reach, so that a full collection cannot stall the loop for tens of ms.
    gc.collect()
    gc.freeze()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    finally:
        if on_shutdown:
            on_shutdown(node)
        node.destroy_node()
        rclpy.try_shutdown()
    return 0
