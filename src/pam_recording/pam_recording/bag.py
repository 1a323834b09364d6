"""rosbag2 bags of the graph: writing raw CDR messages, reading them back (no rclpy).

Built on ``rosbags`` (pure Python). The bags are ordinary rosbag2 bags
(metadata.yaml version 9, mcap by default or sqlite3) that ``ros2 bag info``
and ``ros2 bag play`` on a full ROS 2 install read: each connection carries
the message definition and the RIHS01 type hash, which for pam_msgs are
computed from the installed interface files and equal those ROS generates.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from rosbags.interfaces import (
    Qos,
    QosDurability,
    QosHistory,
    QosLiveliness,
    QosReliability,
    QosTime,
)
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.enums import CompressionFormat, CompressionMode
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

# What the recorder records by default: every /pam topic of the contract, the
# experiment's events and parameters, and /diagnostics.
TOPICS = {
    '/pam/encoder': 'pam_msgs/msg/EncoderSample',
    '/pam/pressure_1': 'sensor_msgs/msg/FluidPressure',
    '/pam/pressure_2': 'sensor_msgs/msg/FluidPressure',
    '/pam/valve_command': 'pam_msgs/msg/ValveCommand',
    '/pam/target': 'pam_msgs/msg/PositionTarget',
    '/pam/controller_state': 'pam_msgs/msg/ControllerState',
    '/pam/experiment/events': 'std_msgs/msg/String',
    '/pam/experiment/parameters': 'std_msgs/msg/String',
    '/diagnostics': 'diagnostic_msgs/msg/DiagnosticArray',
    '/pam/samples': 'pam_msgs/msg/SampleBlock',
}
STORAGE = {'mcap': StoragePlugin.MCAP, 'sqlite3': StoragePlugin.SQLITE3}


def pam_msgs_dir() -> Path:
    """Folder of the installed pam_msgs .msg files."""
    env = os.environ.get('PAM_MSGS_DIR')
    if env:
        return Path(env)
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('pam_msgs')) / 'msg'


def typestore(msg_dir: Path | None = None):
    """The ROS 2 Jazzy types plus pam_msgs."""
    store = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for f in sorted((msg_dir or pam_msgs_dir()).glob('*.msg')):
        types.update(get_types_from_msg(f.read_text(), f'pam_msgs/msg/{f.stem}'))
    store.register(types)
    return store


NEVER = QosTime(sec=0x7FFFFFFF, nsec=0xFFFFFFFF)  # rosbag2's "infinite"


def qos(reliable: bool = True, depth: int = 100, transient_local: bool = False) -> Qos:
    """A rosbag2 offered-QoS record (for tools that write bags without a publisher)."""
    return Qos(
        history=QosHistory.KEEP_LAST,
        depth=depth,
        reliability=QosReliability.RELIABLE if reliable else QosReliability.BEST_EFFORT,
        durability=QosDurability.TRANSIENT_LOCAL if transient_local else QosDurability.VOLATILE,
        deadline=NEVER,
        lifespan=NEVER,
        liveliness=QosLiveliness.AUTOMATIC,
        liveliness_lease_duration=NEVER,
        avoid_ros_namespace_conventions=False,
    )


def qos_record(
    history: int,
    depth: int,
    reliability: int,
    durability: int,
    liveliness: int,
    deadline_ns: int = 0,
    lifespan_ns: int = 0,
    lease_ns: int = 0,
    avoid_ros_namespace_conventions: bool = False,
) -> Qos:
    """A publisher's QoS (policy values as in rmw) as rosbag2 stores it; 0 durations are
    the rmw default, which rosbag2 writes as infinite."""

    def t(ns):
        return NEVER if ns <= 0 else QosTime(sec=ns // 1_000_000_000, nsec=ns % 1_000_000_000)

    return Qos(
        history=QosHistory(history),
        depth=depth,
        reliability=QosReliability(reliability),
        durability=QosDurability(durability),
        deadline=t(deadline_ns),
        lifespan=t(lifespan_ns),
        liveliness=QosLiveliness(liveliness),
        liveliness_lease_duration=t(lease_ns),
        avoid_ros_namespace_conventions=avoid_ros_namespace_conventions,
    )


class BagWriter:
    """Writes raw (CDR) messages to a new rosbag2 bag."""

    def __init__(
        self,
        path: str | os.PathLike,
        topics: dict[str, str] | None = None,
        storage: str = 'mcap',
        store=None,
        compression: str = 'zstd',
        open_now: bool = True,
    ):
        """``open_now`` False: ``open()`` later, in the thread that writes (sqlite3
        connections belong to the thread that made them)."""
        if storage not in STORAGE:
            raise ValueError(f'storage {storage!r} is not one of {sorted(STORAGE)}')
        self.path = Path(path)
        if self.path.exists():
            raise FileExistsError(f'bag {self.path} exists already; choose a new path')
        self.store = store or typestore()
        self.topics = dict(topics or TOPICS)
        if compression not in ('zstd', 'none'):
            raise ValueError(f"compression {compression!r} is not one of ['zstd', 'none']")
        self._writer = Writer(self.path, version=9, storage_plugin=STORAGE[storage])
        if compression == 'zstd' and storage == 'mcap':
            # mcap's own chunk compression: what ros2 bag record's
            # storage_preset_profile=zstd_fast writes, read by every mcap tool
            self._writer.set_compression(CompressionMode.STORAGE, CompressionFormat.ZSTD)
        self._open = False
        if open_now:
            self.open()
        # a topic's connection is made with its first message, so that it can
        # carry the QoS its publishers offer (ros2 bag play replays with it)
        self._connections = {}
        self.written = {topic: 0 for topic in self.topics}

    def open(self) -> None:
        if not self._open:
            self._writer.open()
            self._open = True

    def write(self, topic: str, timestamp_ns: int, data: bytes, offered_qos=None) -> None:
        """``offered_qos``: a callable giving the publishers' [Qos], asked once, at
        the topic's first message (default: reliable, volatile, keep last 100)."""
        conn = self._connections.get(topic)
        if conn is None:
            profiles = list(offered_qos()) if offered_qos else []
            conn = self._connections[topic] = self._writer.add_connection(
                topic,
                self.topics[topic],
                typestore=self.store,
                offered_qos_profiles=profiles or [qos()],
            )
        self._writer.write(conn, int(timestamp_ns), data)
        self.written[topic] += 1

    def write_message(self, topic: str, timestamp_ns: int, message) -> None:
        """Serialise a rosbags message object (for events written by tools)."""
        self.write(topic, timestamp_ns, self.store.serialize_cdr(message, self.topics[topic]))

    def set_custom_data(self, key: str, value: str) -> None:
        self._writer.set_custom_data(key, value)

    def close(self) -> None:
        if self._writer is not None:
            self._writer.close()
            self._writer = None


@dataclass
class BagData:
    """What the analysis needs from a bag, as arrays (SI, time in s)."""

    path: Path
    encoder_t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    encoder_x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    encoder_seq: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    command_t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    command_u: np.ndarray = field(default_factory=lambda: np.zeros(0))
    pressure_t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    pressure_1: np.ndarray = field(default_factory=lambda: np.zeros(0))
    pressure_2: np.ndarray = field(default_factory=lambda: np.zeros(0))
    # the loop's x_r per sample (read with targets=True): the target, or the
    # reference while tracking
    target_t: np.ndarray = field(default_factory=lambda: np.zeros(0))
    target_x: np.ndarray = field(default_factory=lambda: np.zeros(0))
    # hosted, real time: how late each sample's command was ready after its due
    # time [s] (the blocks' latency; zeros in lockstep)
    latency: np.ndarray = field(default_factory=lambda: np.zeros(0))
    sample_period: float = 0.0  # [s], from the blocks (0: not known)
    events: list = field(default_factory=list)
    parameters: dict = field(default_factory=dict)
    counts: dict = field(default_factory=dict)
    variant: str = ''


def _stamp(header) -> float:
    return header.stamp.sec + header.stamp.nanosec * 1e-9


def read_bag(path: str | os.PathLike, store=None, targets: bool = False) -> BagData:
    """Read one experiment bag into arrays (stamps are the messages' own).
    targets: also x_r per sample (hosted: from the blocks; external: from the
    commands, which carry the target they answer; a bag whose commands do not:
    from every /pam/controller_state)."""
    from rosbags.highlevel import AnyReader

    path = Path(path)
    store = store or typestore()
    data = BagData(path)
    enc, cmd, p1, p2, states, cmd_targets = [], [], {}, {}, [], []
    with AnyReader([path], default_typestore=store) as reader:
        data.counts = {c.topic: c.msgcount for c in reader.connections}
        blocked = any(c.topic == '/pam/samples' for c in reader.connections)
        # a hosted loop records every sample in blocks; its per-sample topics
        # are decimated for live viewers, so the blocks are read instead
        per_sample = (
            ()
            if blocked
            else ('/pam/encoder', '/pam/valve_command', '/pam/pressure_1', '/pam/pressure_2')
        )
        names = (
            *per_sample,
            '/pam/samples',
            '/pam/experiment/events',
            '/pam/experiment/parameters',
            '/pam/controller_state',
        )
        wanted = [c for c in reader.connections if c.topic in names]
        blocks = []
        seen_variant = False
        for conn, _, raw in reader.messages(connections=wanted):
            topic = conn.topic
            if topic == '/pam/controller_state':
                if targets and not blocked:
                    msg = reader.deserialize(raw, conn.msgtype)
                    states.append((_stamp(msg.header), msg.target))
                    data.variant = msg.variant
                elif not seen_variant:
                    data.variant = reader.deserialize(raw, conn.msgtype).variant
                    seen_variant = True
                continue
            msg = reader.deserialize(raw, conn.msgtype)
            if topic == '/pam/samples':
                blocks.append(msg)
                data.variant = data.variant or msg.variant
            elif topic == '/pam/encoder':
                enc.append((_stamp(msg.header), msg.position, msg.sequence))
            elif topic == '/pam/valve_command':
                answered = msg.answered_stamp.sec + msg.answered_stamp.nanosec * 1e-9
                cmd.append((answered, msg.voltage))
                if targets and getattr(msg, 'has_target', False):
                    cmd_targets.append((answered, msg.target))
            elif topic == '/pam/pressure_1':
                p1[_stamp(msg.header)] = msg.fluid_pressure
            elif topic == '/pam/pressure_2':
                p2[_stamp(msg.header)] = msg.fluid_pressure
            elif topic == '/pam/experiment/events':
                data.events.append(json.loads(msg.data))
            elif topic == '/pam/experiment/parameters':
                data.parameters.update(json.loads(msg.data))
    if blocks:
        blocks.sort(key=lambda b: b.first_sequence)
        t = np.concatenate([np.asarray(b.stamp_ns) for b in blocks]) * 1e-9
        data.encoder_t = data.command_t = data.pressure_t = t
        data.encoder_x = np.concatenate([np.asarray(b.position) for b in blocks])
        data.encoder_seq = np.concatenate(
            [b.first_sequence + np.arange(len(b.stamp_ns)) for b in blocks]
        ).astype(np.int64)
        data.command_u = np.concatenate([np.asarray(b.voltage) for b in blocks])
        data.pressure_1 = np.concatenate([np.asarray(b.pressure_1) for b in blocks])
        data.pressure_2 = np.concatenate([np.asarray(b.pressure_2) for b in blocks])
        data.latency = np.concatenate([np.asarray(b.latency) for b in blocks])
        data.sample_period = float(blocks[0].sample_period)
        if targets:
            data.target_t = t
            data.target_x = np.concatenate([np.asarray(b.target) for b in blocks])
        return data
    if cmd_targets or states:
        a = np.array(cmd_targets or states)
        order = np.argsort(a[:, 0], kind='stable')
        data.target_t, data.target_x = a[order, 0], a[order, 1]
    if enc:
        a = np.array(enc)
        order = np.argsort(a[:, 0], kind='stable')
        data.encoder_t, data.encoder_x = a[order, 0], a[order, 1]
        data.encoder_seq = a[order, 2].astype(np.int64)
    if cmd:
        # by the sample each answers: lockstep log times tick at /clock's rate, not per sample
        a = np.array(cmd)
        order = np.argsort(a[:, 0], kind='stable')
        data.command_t, data.command_u = a[order, 0], a[order, 1]
    common = sorted(set(p1) & set(p2))
    if common:
        data.pressure_t = np.array(common)
        data.pressure_1 = np.array([p1[t] for t in common])
        data.pressure_2 = np.array([p2[t] for t in common])
    return data
