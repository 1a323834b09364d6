"""What every experiment runner tells the recorder: events, parameters, a handshake.

A runner publishes its events (JSON on /pam/experiment/events) and, once,
the parameters of the experiment and of the graph's nodes (JSON on
/pam/experiment/parameters), both kept for late joiners. A recorder reports
on /pam/recorder/events_received how many events it holds; the runner waits
on that before its first run and before it exits, because a subscription the
runner sees is not yet a match on the recorder's side, and a bag without its
run events cannot be analysed. It reports there too the newest sample it
holds, and the runs start only once the recorders receive the samples: the
sim's or driver's publisher is matched with a recorder apart from the
runner's, and a lockstep sim runs ahead until the recorder paces it.
"""

from __future__ import annotations

import json
import time

import rclpy
from rcl_interfaces.srv import GetParameters, ListParameters
from rclpy.duration import Duration
from rclpy.parameter import parameter_value_to_python
from std_msgs.msg import String

from pam_common import topics
from pam_common.node import EVENTS_QOS, LATCHED_QOS, release, spin_once


class ExperimentRecord:
    def __init__(self, node, min_recorders: int):
        self.node = node
        self.min_recorders = int(min_recorders)
        self.pub_events = node.create_publisher(String, topics.EXPERIMENT_EVENTS, EVENTS_QOS)
        self.pub_params = node.create_publisher(String, topics.EXPERIMENT_PARAMETERS, LATCHED_QOS)
        self.recorded: dict[str, int] = {}  # each recorder's count of the events it holds
        self.sampled: dict[str, int] = {}  # each recorder's newest sample sequence
        self.published = 0
        node.create_subscription(
            String, topics.RECORDER_EVENTS_RECEIVED, self._on_recorded, LATCHED_QOS
        )

    def _on_recorded(self, msg: String):
        record = json.loads(msg.data)
        self.recorded[record['recorder']] = int(record['events'])
        self.sampled[record['recorder']] = int(record.get('samples', 0))

    def event(self, kind: str, t: float, **fields):
        self.pub_events.publish(String(data=json.dumps(dict(event=kind, t=t, **fields))))
        self.published += 1

    def wait_for_subscribers(self, timeout: float, *others) -> bool:
        """Spin until min_recorders listen to the events and every publisher in
        ``others`` has a subscriber."""
        deadline = time.monotonic() + timeout
        while self.pub_events.get_subscription_count() < self.min_recorders or any(
            p.get_subscription_count() < 1 for p in others
        ):
            if time.monotonic() > deadline:
                return False
            spin_once(self.node, 0.05)
        return True

    def wait_for_recorders(self, timeout: float, samples: bool = False) -> bool:
        """Spin until min_recorders recorders hold every event published so far
        (``samples``: and report receiving the encoder samples)."""
        deadline = time.monotonic() + timeout

        def held() -> int:
            return sum(
                n >= self.published and (not samples or self.sampled.get(name, 0) > 0)
                for name, n in self.recorded.items()
            )

        while held() < self.min_recorders:
            if time.monotonic() > deadline:
                return False
            spin_once(self.node, 0.05)
        return True

    def handshake(self):
        """The first event: the runs start once the recorders hold it and
        receive the samples."""
        if not self.min_recorders:
            return
        self.event('ready', 0.0)
        if not self.wait_for_recorders(30.0):
            raise RuntimeError(
                f'within 30 s, fewer than {self.min_recorders} recorder(s) reported the '
                'first event on /pam/recorder/events_received'
            )
        if not self.wait_for_recorders(30.0, samples=True):
            raise RuntimeError(
                f'within 30 s, fewer than {self.min_recorders} recorder(s) reported '
                'receiving encoder samples (/pam/recorder/events_received: '
                f'{self.sampled}); is the sim or driver publishing /pam/encoder?'
            )

    def finish(self) -> bool:
        """Before the runner exits: False when a recorder misses events."""
        self.pub_events.wait_for_all_acked(Duration(seconds=5.0))
        if self.min_recorders and not self.wait_for_recorders(10.0):
            self.node.get_logger().error(
                f'the recorders hold {self.recorded} of {self.published} events '
                'after 10 s: the bag misses some'
            )
            return False
        return True

    def describe(self, record: dict, nodes) -> dict:
        """The experiment's own parameters and those of the named nodes, once;
        returns what was published."""
        record = dict(record)
        for name in nodes:
            record[name] = self.node_parameters(name)
        self.pub_params.publish(String(data=json.dumps(record)))
        return record

    def node_parameters(self, name: str) -> dict:
        node = self.node
        lister = node.create_client(ListParameters, f'/{name}/list_parameters')
        getter = node.create_client(GetParameters, f'/{name}/get_parameters')
        if not (
            lister.wait_for_service(timeout_sec=5.0) and getter.wait_for_service(timeout_sec=5.0)
        ):
            return {'error': f'node {name} did not answer'}
        listed = self._call(lister, ListParameters.Request())
        got = listed and self._call(getter, GetParameters.Request(names=listed.result.names))
        if not got:
            return {'error': f'node {name} did not answer its parameter services within 30 s'}
        names = list(listed.result.names)
        if len(got.values) == len(names):
            values = zip(names, got.values, strict=True)
            return {n: parameter_value_to_python(v) for n, v in values}
        # rclpy answers a request naming any declared parameter that holds no value
        # (an optional table left unset) with no values at all: ask one by one, and
        # record those as None, so that the record is never silently empty
        out = {}
        for name_ in names:
            one = self._call(getter, GetParameters.Request(names=[name_]))
            out[name_] = parameter_value_to_python(one.values[0]) if one and one.values else None
        return out

    def _call(self, client, request):
        """The response, or None. A node answers once its executor spins: one that
        compiles its kernels at start (a cold numba cache) takes some seconds."""
        future = client.call_async(request)
        rclpy.spin_until_future_complete(self.node, future, timeout_sec=30.0)
        return future.result()


def run_runner(name: str, schema, make, body, args=None) -> int:
    """main() of an experiment runner: --describe-parameters, then make() the
    node and node.start() (refused: exit 2 with the reason), then body(node)
    -> ok, and before exiting the recorders must hold every event. Exit 0 when
    ok, 1 when not (or interrupted)."""
    import sys

    from pam_common.node import ros_init
    from pam_common.schema import SchemaError

    argv = sys.argv[1:] if args is None else args
    if any(a.startswith('--describe-parameters') for a in argv):
        print(schema.listing())
        return 0
    if not ros_init(name, args):
        return 2
    try:
        node = make()
        node.start()
    except (ValueError, RuntimeError, SchemaError) as exc:
        print(f'{name}: refusing to start: {exc}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    ok = False
    try:
        ok = bool(body(node))
        # the last events must reach the recorders before this process goes
        ok = node.record.finish() and ok
    except RuntimeError as exc:
        print(f'{name}: {exc}', file=sys.stderr)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    finally:
        release(node)  # its action clients too (pam_common.node.release)
        rclpy.try_shutdown()
    return 0 if ok else 1
