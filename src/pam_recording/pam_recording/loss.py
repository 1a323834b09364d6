"""Counting lost messages from the sequence numbers the graph's messages carry (no rclpy).

EncoderSample.sequence counts the samples a source published, and
ControllerState.sequence the states a controller published: between the
first and the last number seen, a missing one is a message that was
published and not recorded. A ValveCommand
carries the sequence of the sample it answers; encoder samples with no
recorded command are reported apart, as unanswered: a sample the controller
never answered (e.g. while it started) is not a lost message.
"""

from __future__ import annotations

from .bag import TOPICS, typestore

SEQUENCE_FIELDS = {
    '/pam/encoder': 'sequence',
    '/pam/valve_command': 'answered_sequence',
    '/pam/controller_state': 'sequence',
}


class LossCounter:
    def __init__(self, store=None):
        self.store = store or typestore()
        self.seen = {t: set() for t in SEQUENCE_FIELDS}
        self.blocks = []  # (first sequence, samples) of each SampleBlock

    def observe(self, topic: str, raw: bytes) -> int:
        """Note the message's sequence number; returns it (0 if it has none; for a
        block, the sequence of its last sample)."""
        if topic == '/pam/samples':
            msg = self.store.deserialize_cdr(bytes(raw), TOPICS[topic])
            n = len(msg.stamp_ns)
            self.blocks.append((int(msg.first_sequence), n))
            return int(msg.first_sequence) + n - 1
        name = SEQUENCE_FIELDS.get(topic)
        if name is None:
            return 0
        number = int(getattr(self.store.deserialize_cdr(bytes(raw), TOPICS[topic]), name))
        if number:
            self.seen[topic].add(number)
        return number

    def block_summary(self):
        """(samples the blocks should hold, samples missing from them)."""
        if not self.blocks:
            return 0, 0
        spans = sorted(self.blocks)
        covered, end = 0, None
        for first, n in spans:
            last = first + n - 1
            if end is None or first > end:
                covered += n
            elif last > end:
                covered += last - end
            end = last if end is None else max(end, last)
        expected = end - spans[0][0] + 1
        return expected, expected - covered

    def summary(self) -> dict:
        published, lost = {}, {}
        for topic, numbers in self.seen.items():
            if topic == '/pam/valve_command':
                continue
            if numbers:
                expected = max(numbers) - min(numbers) + 1
                published[topic] = expected
                lost[topic] = expected - len(numbers)
            else:
                published[topic] = 0
                lost[topic] = 0
        if self.blocks:
            # hosted: every sample is in the blocks; the per-sample topics are
            # decimated for live viewers, so their gaps are by design
            expected, missing = self.block_summary()
            return dict(
                published={'/pam/samples': expected},
                lost={'/pam/samples': missing},
                unanswered_samples=0,
                samples_before_first_answer=0,
            )
        samples, answers = self.seen['/pam/encoder'], self.seen['/pam/valve_command']
        unanswered, before = len(samples), 0
        if answers:
            # counted from the first recorded answer on: before it, the recorder may
            # not have matched the controller's publishers yet (discovery on a busy
            # machine), which says nothing about the controller
            first = min(answers)
            unanswered = sum(1 for s in samples - answers if s > first)
            before = sum(1 for s in samples if s < first)
        return dict(
            published=published,
            lost=lost,
            unanswered_samples=unanswered,
            samples_before_first_answer=before,
        )
