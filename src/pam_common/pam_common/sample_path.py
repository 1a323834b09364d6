"""A hot-path subscription served by a real-time thread of its own, not the executor.

rclpy's executor costs about 270 us a message on this machine (it rebuilds
its wait set from every entity of the node, actions and services included,
on every wake-up), a quarter of a 1 kHz period per hop; controller_node
answering a driver took 1.25 periods at the median and the proposed 1 kHz
design went unstable. Here one subscription lives on a small node of its
own (no parameter services, no rosout) that no executor spins; a thread
configured as ros2_control configures its update thread
(pam_common.realtime) waits on a wait set holding that subscription alone
and calls the callback with each message (``newest_only``: with the newest
of those waiting, so a thread that fell behind answers the present).
rclpy's own ``wait_for_message`` waits the same way.
"""

from __future__ import annotations

import os
import sys
import threading

import rclpy
from rclpy.guard_condition import GuardCondition
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy

from .realtime import ThreadConfig

SWITCH_INTERVAL = float(os.environ.get('PAM_SWITCH_INTERVAL', '5e-5'))


def share_interpreter_quickly() -> None:
    """A hot path shares the interpreter with the executor's thread, which holds it
    through its Python wait-set rebuilds (about 270 us here): hand it over every
    SWITCH_INTERVAL (50 us) instead of CPython's 5 ms, so that a sample waits for
    the interpreter at most about that long."""
    sys.setswitchinterval(min(sys.getswitchinterval(), SWITCH_INTERVAL))


def side_node(owner, suffix: str):
    """A small node beside ``owner`` (same namespace and context) that no executor
    spins: no parameter services, no rosout."""
    return rclpy.create_node(
        f'{owner.get_name()}_{suffix}',
        namespace=owner.get_namespace(),
        context=owner.context,
        start_parameter_services=False,
        enable_rosout=False,
    )


def close_side_node(path) -> None:
    """A stopped path's node and guard, destroyed: a node left alive keeps the
    process's DDS participant past the interpreter's end, where Fast DDS deletes
    it in a static destructor that a discovery callback can deadlock (a process
    that spins a core for ever after SIGTERM; pam_common.node.release). rclpy
    defers the destruction while the path's thread still holds the handles."""
    if path.closed or (path.thread is not None and path.thread.is_alive()):
        return  # closed before, or still in its wait (destroyed with the context at exit)
    path.closed = True
    path.node.destroy_node()
    path.wake.destroy()


def command_path(owner, callback, params: dict, report, lockstep: bool = False) -> 'SamplePath':
    """The valve commands of an executor (driver_node, sim_node): in real time the
    newest only, in a configured thread (``params``: its real-time parameters;
    ``report``: a realtime.ThreadReport); in ``lockstep`` every command in order
    (one sample is in flight at a time), normal scheduling."""
    from pam_msgs.msg import ValveCommand

    from . import topics
    from .node import COMMAND_QOS_REALTIME, PAM_QOS

    if lockstep:
        return SamplePath(
            owner, 'command_path', ValveCommand, topics.VALVE_COMMAND, PAM_QOS, callback,
            newest_only=False,
        )  # fmt: skip
    return SamplePath(
        owner,
        'command_path',
        ValveCommand,
        topics.VALVE_COMMAND,
        COMMAND_QOS_REALTIME,
        callback,
        ThreadConfig.from_params(params),
        on_configured=lambda rt: report.configured('command path', rt),
    )


class SamplePath:
    def __init__(
        self,
        owner,
        suffix: str,
        msg_type,
        topic: str,
        qos,
        callback,
        rt: ThreadConfig | None = None,
        newest_only: bool = True,
        on_configured=None,
    ):
        self.owner, self.msg_type, self.callback = owner, msg_type, callback
        self.rt, self.newest_only, self.on_configured = rt, newest_only, on_configured
        self.node = side_node(owner, suffix)
        self.sub = self.node.create_subscription(msg_type, topic, lambda _: None, qos)
        self.wake = GuardCondition(None, None, context=owner.context)
        self.running = False
        self.thread = None
        self.closed = False

    def create_publisher(self, *args, **kwargs):
        """A publisher on the path's node (published from the path's thread)."""
        return self.node.create_publisher(*args, **kwargs)

    def start(self) -> None:
        self.running = True
        share_interpreter_quickly()
        self.thread = threading.Thread(
            target=self._run, name=f'{self.node.get_name()}', daemon=True
        )
        self.thread.start()

    def stop(self) -> None:
        self.running = False
        try:
            self.wake.trigger()
        except Exception:  # the context is already down
            pass
        if self.thread is not None and self.thread is not threading.current_thread():
            self.thread.join(timeout=2.0)
        close_side_node(self)

    def _run(self) -> None:
        if self.rt is not None:
            self.rt.apply()
            if self.on_configured is not None:
                self.on_configured(self.rt)
        context = self.owner.context
        wait_set = _rclpy.WaitSet(1, 1, 0, 0, 0, 0, context.handle)
        handle, msg_type = self.sub.handle, self.msg_type
        try:
            while self.running and context.ok():
                wait_set.clear_entities()
                wait_set.add_subscription(handle)
                wait_set.add_guard_condition(self.wake.handle)
                wait_set.wait(100_000_000)  # 0.1 s: shutdown is noticed by the guard
                if not self.running:
                    break
                if handle.pointer not in wait_set.get_ready_entities('subscription'):
                    continue
                newest = None
                while True:
                    taken = handle.take_message(msg_type, False)
                    if taken is None:
                        break
                    if self.newest_only:
                        newest = taken[0]
                    else:
                        self.callback(taken[0])
                if newest is not None:
                    self.callback(newest)
        except Exception:
            if self.running and context.ok():
                raise


class TopicReader:
    """Many subscriptions read in a thread of their own, every message in order,
    on one wait set (not the executor): a recorder's intake. Through rclpy's
    executor each message cost about 270 us here, so a recorder of five topics
    at 1 kHz in real time lost most of them (61 140 of 73 385 encoder samples
    in a 2-minute run); taken here, a wake-up takes every message waiting."""

    def __init__(
        self, owner, suffix: str, rt: ThreadConfig | None = None, on_start=None, on_stop=None
    ):
        """``on_start`` and ``on_stop`` run in the reader's thread, before its first
        wait and after its last message (a writer bound to its thread opens and
        closes there)."""
        self.owner, self.rt = owner, rt
        self.on_start, self.on_stop = on_start, on_stop
        self.node = side_node(owner, suffix)
        self.entries = []  # (subscription, msg_type, raw, callback)
        self.wake = GuardCondition(None, None, context=owner.context)
        self.running = False
        self.thread = None
        self.closed = False

    def add(self, msg_type, topic: str, qos, callback, raw: bool = False):
        sub = self.node.create_subscription(msg_type, topic, lambda _: None, qos, raw=raw)
        self.entries.append((sub, msg_type, raw, callback))
        return sub

    def start(self) -> None:
        self.running = True
        self.thread = threading.Thread(target=self._run, name=self.node.get_name(), daemon=True)
        self.thread.start()

    def stop(self) -> None:
        self.running = False
        try:
            self.wake.trigger()
        except Exception:
            pass
        if self.thread is not None and self.thread is not threading.current_thread():
            self.thread.join()  # on_stop may close a large bag: let it finish
        close_side_node(self)

    def drain(self) -> int:
        """Take every message waiting now (the caller's thread); how many."""
        n = 0
        for sub, msg_type, raw, callback in self.entries:
            while True:
                taken = sub.handle.take_message(msg_type, raw)
                if taken is None:
                    break
                n += 1
                callback(taken[0])
        return n

    def _run(self) -> None:
        if self.rt is not None:
            self.rt.apply()
        if self.on_start is not None:
            self.on_start()
        context = self.owner.context
        wait_set = _rclpy.WaitSet(len(self.entries), 1, 0, 0, 0, 0, context.handle)
        try:
            self._serve(context, wait_set)
        finally:
            if self.on_stop is not None:
                self.on_stop()

    def _serve(self, context, wait_set) -> None:
        try:
            while self.running and context.ok():
                wait_set.clear_entities()
                for sub, *_ in self.entries:
                    wait_set.add_subscription(sub.handle)
                wait_set.add_guard_condition(self.wake.handle)
                wait_set.wait(100_000_000)
                if not self.running:
                    break
                self.drain()
        except Exception:
            if self.running and context.ok():
                raise
