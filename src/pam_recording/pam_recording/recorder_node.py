"""recorder: a rosbag2 recorder for the graph, for machines without `ros2 bag`.

    ros2 run pam_recording recorder --ros-args -p bag:=bags/run1 [-p storage:=sqlite3]

Subscribes raw (serialized CDR, as the bag stores it) to every /pam topic,
/diagnostics and the experiment's events and parameters, and writes them
with the receive time of the node's clock (sim time under use_sim_time).
On exit it says what it received and what is missing: for the encoder and
the controller state, the sequence numbers the publishers put in every
message give the count that was published, so a gap is a lost message;
samples with no recorded command are counted apart (see loss.py).
The same summary goes into the bag's custom data and beside it as JSON.

It publishes the last encoder sequence it has received on
/pam/recorder/progress (std_msgs/UInt64), so that a lockstep sim_node does
not run further ahead of it than its lockstep_max_lead: on 2 cores a
lockstep loop that runs flat out starves the recorder, which then loses
samples however deep its queue (a 23 min run lost 35 % of them). On
/pam/recorder/events_received (latched JSON) it says how many experiment
events it holds and its newest sample: a runner starts its runs once both
have come.
"""

from __future__ import annotations

import importlib
import json
import sys
import threading
from pathlib import Path

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from std_msgs.msg import String, UInt64

from pam_common import topics
from pam_common.node import declare, diagnostics, run_node
from pam_common.sample_path import TopicReader

from .bag import TOPICS, BagWriter, qos_record
from .loss import LossCounter
from .schema import RECORDER_SCHEMA

# 10 s of history at 1 kHz on the reading side: with 1000 the recorder lost
# 120-900 samples while a lockstep run outpaced it on 2 loaded cores (its
# queue stayed full and dropped the oldest); with 10000 it lost none.
RELIABLE = QoSProfile(
    depth=10000, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST
)
LATCHED = QoSProfile(
    depth=1000,
    reliability=ReliabilityPolicy.RELIABLE,
    history=HistoryPolicy.KEEP_LAST,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)


def ros_type(name: str):
    pkg, kind, cls = name.split('/')
    return getattr(importlib.import_module(f'{pkg}.{kind}'), cls)


class Recorder(Node):
    def __init__(self):
        super().__init__('recorder')
        p = declare(self, RECORDER_SCHEMA)
        path, storage = p['bag'], p['storage']
        compression = p['compression']
        if not path:
            raise ValueError('parameter "bag" (the path of the new bag) is required')
        # opened and closed in the intake's thread (sqlite3 binds to its thread)
        self.writer = BagWriter(
            path, TOPICS, storage=storage, compression=compression, open_now=False
        )
        self.loss = LossCounter()
        self.received = {t: 0 for t in TOPICS}
        # every topic read on a wait set of its own thread, not the executor (whose
        # 270 us a message lost most samples of a real-time graph at 1 kHz)
        self.lock = threading.Lock()  # the counters, between the intake and the timers
        self.summary = None
        self.reader = TopicReader(self, 'intake', on_start=self.writer.open, on_stop=self.finish)
        for topic, type_name in TOPICS.items():
            qos = LATCHED if topic.startswith('/pam/experiment/') else RELIABLE
            self.reader.add(
                ros_type(type_name),
                topics.subscription_name(topic),  # relative: the graph's namespace
                qos,
                lambda data, t=topic: self.on_message(t, data),
                raw=True,
            )
        self.pub_diag = self.create_publisher(DiagnosticArray, '/diagnostics', 10)
        self.pub_progress = self.create_publisher(UInt64, topics.RECORDER_PROGRESS, 10)
        # how many experiment events this recorder holds: the runner waits on
        # it before its first run and before it exits, so that no event is lost
        # to discovery (a subscription seen by the runner is not yet a match
        # on the recorder's side)
        self.pub_events_received = self.create_publisher(
            String, topics.RECORDER_EVENTS_RECEIVED, LATCHED
        )
        self.last_encoder = 0
        self.held_samples = 0  # the newest sample last reported on events_received
        self.create_timer(0.5, self.publish_diagnostics)
        self.create_timer(0.1, self.report)
        self.reader.start()
        self.get_logger().info(f'recording {len(TOPICS)} topics to {path} ({storage})')

    def publish_diagnostics(self):
        with self.lock:
            values = {f'received {t}': n for t, n in self.received.items()}
            lost = self.loss.summary()['lost']
        values.update({f'lost {t}': n for t, n in lost.items()})
        level = DiagnosticStatus.WARN if any(lost.values()) else DiagnosticStatus.OK
        self.pub_diag.publish(
            diagnostics(self, 'pam_recording: recorder', level, str(self.writer.path), values)
        )

    def on_message(self, topic: str, data: bytes):
        with self.lock:
            self._on_message(topic, data)

    def _on_message(self, topic: str, data: bytes):
        self.received[topic] += 1
        if topic == '/pam/experiment/events':
            self.publish_held()
        self.writer.write(
            topic, self.get_clock().now().nanoseconds, data, lambda: self.offered_qos(topic)
        )
        number = self.loss.observe(topic, data)
        if topic in ('/pam/encoder', '/pam/samples') and number > self.last_encoder:
            self.last_encoder = number
            if number % 100 == 0 or topic == '/pam/samples':
                self.publish_progress()

    def offered_qos(self, topic: str) -> list:
        """The distinct QoS profiles the topic's publishers offer, as rosbag2 records them."""
        out = []
        try:
            infos = self.get_publishers_info_by_topic(topic)
        except Exception:  # at shutdown: the writer's default profile
            return out
        for info in infos:
            q = info.qos_profile
            rec = qos_record(
                q.history.value,
                q.depth,
                q.reliability.value,
                q.durability.value,
                q.liveliness.value,
                q.deadline.nanoseconds,
                q.lifespan.nanoseconds,
                q.liveliness_lease_duration.nanoseconds,
                q.avoid_ros_namespace_conventions,
            )
            if rec not in out:
                out.append(rec)
        return out

    def publish_progress(self):
        if self.last_encoder:
            self.pub_progress.publish(UInt64(data=self.last_encoder))

    def publish_held(self):
        """What this recorder holds: the events, and the newest sample (a runner
        starts its runs once the recorders receive the samples, not only the events:
        the sim's publisher and the runner's are matched separately)."""
        held = {
            'recorder': self.get_fully_qualified_name(),
            'events': self.received['/pam/experiment/events'],
            'samples': self.last_encoder,
        }
        self.pub_events_received.publish(String(data=json.dumps(held)))

    def report(self):
        with self.lock:
            self.publish_progress()
            if self.last_encoder != self.held_samples:
                self.held_samples = self.last_encoder
                self.publish_held()

    def finish(self):
        """In the intake's thread, after its last wake-up: what is still waiting,
        then the summary into the bag, and the bag closed."""
        try:
            self.reader.drain()
        except Exception:  # the context is down: nothing more can be taken
            pass
        summary = dict(
            received=self.received, written=dict(self.writer.written), **self.loss.summary()
        )
        self.writer.set_custom_data('pam_recording_summary', json.dumps(summary))
        self.writer.close()
        Path(str(self.writer.path) + '.summary.json').write_text(json.dumps(summary, indent=2))
        self.summary = summary

    def close(self):
        self.reader.stop()
        summary = self.summary
        if summary is None:
            return
        lost = summary['lost']
        print(
            f"recorder: {self.writer.path}: received {sum(self.received.values())} messages, "
            f"wrote {sum(self.writer.written.values())}; lost (sequence gaps): "
            + ', '.join(f'{t} {n} of {summary["published"][t]}' for t, n in lost.items())
            + f"; encoder samples without a recorded answer: {summary['unanswered_samples']}"
            + (
                f" ({summary['samples_before_first_answer']} recorded before the first answer)"
                if summary['samples_before_first_answer']
                else ''
            ),
            file=sys.stderr,
        )


def main(args=None):
    return run_node(
        'recorder',
        Recorder,
        (ValueError, FileExistsError),
        args,
        on_shutdown=lambda node: node.close(),
        schema=RECORDER_SCHEMA,
    )


if __name__ == '__main__':
    sys.exit(main())
