"""Does the valve act on this controller's commands? (no rclpy)

The executor of valve commands (sim_node, driver_node) puts into every
encoder sample the sequence of the sample that the last command it applied
answers (``EncoderSample.applied_sequence``). A controller over the topics
whose answers stop showing there for longer than ``limit`` samples while it
moves the mover is not controlling anything: its commands are refused (as
stale, or another source owns the valve), the valve is held safe, or they
are lost. It must say so and latch FAULT, not sit in FOLLOWING with a
constant error (the silent stall this replaces: the mover stood 290-300 um
short for a whole run).
"""

from __future__ import annotations

import collections
import statistics

from pam_common.timing import WindowsOff


class AppliedWatch:
    """Whether this controller's answers act: how many it has sent since the
    oldest that the valve has not applied (the executor reports the sample its
    command in force answers), one a sample while it answers every sample.
    Counted in answers, not in sample numbers: through a stall of the transport
    (Fast DDS's shared-memory health check holds a process's traffic 333 ms when
    a participant joins, docs/realtime.md) nothing is answered, and the one
    answer caught in it, refused as stale when it lands, is one answer, not the
    stall's length in samples.

    ``start_limit``: the limit until a first command of ours shows applied (a
    source that commands from its first sample, as calibrate does, waits for
    discovery to match its publisher with the valve's reader); default ``limit``."""

    def __init__(self, limit_samples: int, start_limit: int | None = None):
        self.limit = int(limit_samples)
        self.start_limit = self.limit if start_limit is None else int(start_limit)
        self.first = None  # the first sample answered since the start or a reset
        self.acked = False  # a command of ours showed applied since then
        self.pending = collections.deque()  # answered samples not yet shown applied
        # no more are needed: the first count beyond a limit is what is reported
        self.max_pending = max(self.limit, self.start_limit) + 1

    def reset(self) -> None:
        self.first = None
        self.acked = False
        self.pending.clear()

    def check(self, sequence: int, applied: int, moving: bool) -> int:
        """The answers sent since the oldest that has not acted, when beyond the
        limit while moving; else 0. Call it for each sample answered
        (``sequence``), with the sample the valve's command in force answers
        (``applied``)."""
        if self.first is None:
            self.first = sequence
        self.acked = self.acked or applied >= self.first
        pending = self.pending
        while pending and pending[0] <= applied:
            pending.popleft()
        lag = len(pending)
        if lag < self.max_pending:
            pending.append(sequence)
        limit = self.limit if self.acked else self.start_limit
        if limit <= 0 or not moving:
            return 0
        return lag if lag > limit else 0


class LateAnswers:
    """Answers that reached the valve more than ``limit`` periods after their
    sample (calibrate's open-loop plan: a stalled host spoils the experiment).
    A stall is reported once: after a report only answers to samples from then
    on count."""

    def __init__(self, limit: int):
        self.limit = int(limit)
        self.since = 0

    def check(self, sequence: int, applied: int) -> int:
        """The lag [periods] when it is beyond the limit (reported), else 0."""
        if applied <= 0 or applied < self.since:
            return 0
        lag = sequence - 1 - applied
        if lag <= self.limit:
            return 0
        self.since = sequence
        return lag


class SampleStream:
    """One stream of encoder samples followed (calibrate): a sample is taken when
    it is the first, or newer than the last taken by at most ``max_gap``; any
    other is not the next of that source (a second sim or driver publishing in
    the same ROS domain, or one that restarted), and is refused and counted."""

    def __init__(self, max_gap: int):
        self.max_gap = int(max_gap)
        self.last = None
        self.refused = 0
        self.last_refused = ''

    def take(self, sequence: int) -> bool:
        last = self.last
        if last is None or last < sequence <= last + self.max_gap:
            self.last = sequence
            return True
        self.refused += 1
        self.last_refused = (
            f'sample {sequence} after {last} (not the next of one source: a second sim or '
            'driver on /pam/encoder in this ROS domain, or a restarted one)'
        )
        return False


class AnswerDelay:
    """How late this controller's answers act, from the same field: at sample n
    the valve holds the answer to sample a, so the answer took at least
    lag = n - 1 - a whole periods beyond its sample's (0: in place by the next
    sample). A design is checked stable up to ``tolerated`` samples of constant
    answer delay (the design procedure's loop delay plus its margin); a loop
    whose p90 lag reaches it is slower than the design was made for. Not the
    p99: a rare late answer is not a constant delay (the valve holds the one
    before it), and over the topics at 1-2 kHz the p99 reached one period in
    runs that held the mover with no trip, while the p90 stayed at 0."""

    def __init__(self, tolerated: float, window: int):
        self.tolerated = float(tolerated)
        self.window = max(int(window), 100)
        self.counts = {}  # lag -> samples, since the last summary
        self.n = 0
        self.last = None  # the last summary

    def add(self, sequence: int, applied: int) -> None:
        if applied <= 0 or applied >= sequence:
            return  # nothing of ours applied yet (or a restarted source)
        lag = sequence - 1 - applied
        self.counts[lag] = self.counts.get(lag, 0) + 1
        self.n += 1

    def percentile(self, q: float) -> int:
        need, seen = q * self.n, 0
        for lag in sorted(self.counts):
            seen += self.counts[lag]
            if seen >= need:
                return lag
        return 0

    def summary(self) -> dict | None:
        """The lags since the last call (None below ``window`` samples, which are
        kept for the next): median, p90, p99, max [samples], and whether the loop
        is slower than the design (p90 at or beyond ``tolerated``)."""
        if self.n < self.window:
            return None
        p90 = self.percentile(0.9)
        self.last = dict(
            samples=self.n,
            p50=self.percentile(0.5),
            p90=p90,
            p99=self.percentile(0.99),
            max=max(self.counts),
            slower_than_design=p90 >= self.tolerated,
        )
        self.counts, self.n = {}, 0
        return self.last


class SourceRate:
    """Does the encoder sample at the rate the design was made for? The law's
    gains, filters and trips are per sample: a 1 kHz design on a 5 kHz source
    runs five times too fast a loop (and a controller over the topics that reads
    only the newest sample falls behind it). The source's period is read from the
    samples' stamps and sequences: each sample gives the stamp step over the
    sequence step from the sample before (a lost sample or one the controller
    skipped weighs nothing), and a window of at least ``window_s`` of source time
    takes the median of them. A wrong rate shows in every step; a stall shows in
    one: a sim in real time that skips ahead after a stall stretches its time
    over it (one step of the stall's length), a driver that reads a backlog at
    once stamps it when read (a burst of short steps, then one long). The mean
    over a window (the stamp span over the sequence span) read a 0.33 s stall
    as a 694 Hz source, and two such stalls a second apart latched FAULT.
    ``tolerance``: the relative difference that counts (designs are made per
    rate: 500 Hz, 1, 2, 10 kHz); two windows in a row must show it, the same
    way."""

    def __init__(
        self, period_ns: int, window_s: float = 1.0, tolerance: float = 0.25, min_samples: int = 20
    ):
        self.period_ns = int(period_ns)
        self.window_ns = int(window_s * 1e9)
        self.min_samples = int(min_samples)
        self.start = None  # (sequence, stamp) where the window began
        self.last = None  # (sequence, stamp) of the sample before
        self.steps: list[float] = []  # [ns] stamp step per sequence step, this window
        self.off = WindowsOff(tolerance)  # windows in a row off the design's period
        self.measured_ns = None  # the last window's period [ns]

    @property
    def mismatched(self) -> bool:
        return self.off.count >= 2

    def add(self, sequence: int, stamp_ns: int) -> bool:
        """One sample; True when this one confirms a mismatch (the second window
        in a row off the period; then every window while it lasts)."""
        last = self.last
        if last is None or sequence <= last[0] or stamp_ns < last[1]:
            # the first sample, or a source that restarted: a window afresh
            self.start = self.last = (sequence, stamp_ns)
            self.steps = []
            return False
        self.last = (sequence, stamp_ns)
        self.steps.append((stamp_ns - last[1]) / (sequence - last[0]))
        if stamp_ns - self.start[1] < self.window_ns or len(self.steps) < self.min_samples:
            return False
        self.measured_ns = float(statistics.median(self.steps))
        self.start, self.steps = self.last, []
        self.off.judge(self.measured_ns / self.period_ns)
        return self.mismatched

    @property
    def measured_rate(self) -> float:
        """[Hz] the source's rate as the last window measured it (0 before one)."""
        return 1e9 / self.measured_ns if self.measured_ns else 0.0

    def reason(self, expected: str, remedy: str) -> str:
        """What is wrong (``expected``: what runs at which rate), and ``remedy``,
        what is accepted, while the mismatch lasts ('' if none)."""
        if not self.mismatched:
            return ''
        return (
            f'the encoder samples come every {self.measured_ns / 1e6:.4g} ms '
            f'({self.measured_rate:.0f} Hz), and {expected}: {remedy}'
        )
