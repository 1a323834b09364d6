"""When a lockstep sim computes its next sample (no rclpy).

Lockstep time waits for the graph: sample k+1 is computed once the command
answering sample k has arrived, or once ``answer_timeout`` of wall time has
passed (counted); and never more than ``max_lead`` samples ahead of a
recorder that reports its progress, so that a long run on a loaded machine
loses no message (with ``recorder_timeout`` if the recorder goes quiet).
Each method returns True when the node should compute and publish the next
sample now. Wall times are passed in, so tests drive it without processes.
"""

from __future__ import annotations


class LockstepPacer:
    def __init__(
        self,
        answer_timeout: float,
        max_lead: int,
        recorder_timeout: float,
        first_answer_retry: float = 0.05,
    ):
        self.answer_timeout = answer_timeout
        self.max_lead = max_lead
        self.recorder_timeout = recorder_timeout
        self.first_answer_retry = first_answer_retry
        self.sequence = 0  # the last published sample
        self.published_at = 0.0  # wall time it went out
        self.started = False
        self.recorder_sequence = None  # last encoder sequence a recorder reported
        self.waiting_since = None  # wall time we began to wait for the recorder
        self.counts = dict(
            answered=0, timeouts=0, late_answers=0, recorder_waits=0, recorder_timeouts=0
        )

    def published(self, sequence: int, now: float) -> None:
        self.sequence, self.published_at = sequence, now

    def recorder_behind(self, lead: int) -> bool:
        """A recorder reports its progress and lags more than ``lead`` samples."""
        return (
            lead > 0
            and self.recorder_sequence is not None
            and self.sequence - self.recorder_sequence > lead
        )

    def start(self, graph_ready: bool) -> bool:
        """Start once somebody listens to the samples and commands the valve, so
        that the first samples are not stepped over by timeouts."""
        if not self.started and graph_ready:
            self.started = True
            return True
        return False

    def on_answer(self, answered_sequence: int, now: float) -> bool:
        if not self.started or not answered_sequence:
            return False
        if answered_sequence < self.sequence:
            self.counts['late_answers'] += 1
            return False
        if answered_sequence != self.sequence:
            return False
        self.counts['answered'] += 1
        if self.recorder_behind(self.max_lead):
            self.counts['recorder_waits'] += 1
            self.waiting_since = now  # on_recorder_progress steps on
            return False
        return True

    def on_recorder_progress(self, sequence: int) -> bool:
        self.recorder_sequence = int(sequence)
        # hysteresis: step on once the recorder is within half the lead
        if self.waiting_since is not None and not self.recorder_behind(self.max_lead // 2):
            self.waiting_since = None
            return True
        return False

    def on_tick(self, now: float, graph_ready: bool = True) -> bool:
        """Called periodically (every ~10 ms of wall time)."""
        if not self.started:
            return self.start(graph_ready)
        if self.waiting_since is not None:
            # a recorder that stopped reporting (gone, or stalled) must not hang the graph
            if now - self.waiting_since > self.recorder_timeout:
                self.counts['recorder_timeouts'] += 1
                self.recorder_sequence = None  # until it reports again
                self.waiting_since = None
                return True
            return False
        silent = now - self.published_at
        if self.counts['answered'] == 0:
            # until the first answer the controller's writer may not have matched
            # our reader yet: keep offering samples, not counted as timeouts
            return silent > self.first_answer_retry
        if silent > self.answer_timeout:
            self.counts['timeouts'] += 1
            return True
        return False


class ClockThrottle:
    """Which lockstep samples also go out on /clock: at most one per
    ``period_ns`` of sim time (0: every sample), as a simulator's clock plugin
    publishes at its own rate (gazebo_ros: ``publish_rate``). Every node with
    ``use_sim_time`` wakes its executor for each /clock message (about 0.3 ms of
    Python here); the samples and commands carry their exact stamps anyway, so
    /clock only ticks the other nodes' timers and their log times."""

    def __init__(self, period_ns: int):
        self.period_ns = int(period_ns)
        self.next_ns = None  # the first stamp at which the next /clock is due

    def due(self, stamp_ns: int) -> bool:
        p = self.period_ns
        if p > 0 and self.next_ns is not None and self.next_ns - p <= stamp_ns < self.next_ns:
            return False
        self.next_ns = (stamp_ns // p + 1) * p if p > 0 else None
        return True
