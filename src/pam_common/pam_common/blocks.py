"""Blocks of loop samples for recording (pam_msgs/SampleBlock), no rclpy.

The loop writes one row per sample into preallocated arrays (no allocation
in the loop); ``take`` turns the filled rows into a message every block. At
10 kHz that is 100 messages a second instead of 50 000 (five topics).
"""

from __future__ import annotations

from array import array

import numpy as np

from pam_msgs.msg import SampleBlock

from .stamps import stamp_of

# the parts of the loop recorded per sample, in a hosted controller's parts() order
PARTS = (
    'phase',
    'target',
    'error',
    'voltage_feedforward',
    'voltage_feedback',
    'pressure_pd',
    'pressure_integral',
    'pressure_acceleration',
)
FLOAT_FIELDS = ('position', 'pressure_1', 'pressure_2', 'voltage', *PARTS[1:], 'latency')

# a hosted loop's samples as rows of a ring (SampleRing): integer columns (the
# times on CLOCK_MONOTONIC [ns]) and float columns (the parts in PARTS order)
RI_SEQ, RI_STAMP, RI_COUNTS, RI_DUE, RI_WAKE, RI_READY = range(6)
N_RI = 6
RF_POSITION, RF_P1, RF_P2, RF_VOLTAGE, RF_PARTS = range(5)
N_PARTS = len(PARTS)
N_RF = RF_PARTS + N_PARTS


class BlockBuilder:
    def __init__(self, samples: int, sample_period: float, frame_id: str = ''):
        if samples < 1:
            raise ValueError(f'a block holds at least 1 sample, got {samples}')
        self.size, self.period, self.frame_id = int(samples), float(sample_period), frame_id
        self.stamp_ns = np.zeros(self.size, dtype=np.int64)
        self.counts = np.zeros(self.size, dtype=np.int32)
        self.phase = np.zeros(self.size, dtype=np.uint8)
        self.values = {name: np.zeros(self.size) for name in FLOAT_FIELDS}
        self.parts = np.zeros(len(PARTS))
        self.n = 0
        self.first_sequence = 0
        self.variant = ''

    @property
    def full(self) -> bool:
        return self.n >= self.size

    def add(
        self,
        sequence: int,
        stamp_ns: int,
        counts: int,
        position: float,
        p1: float,
        p2: float,
        voltage: float,
        latency: float,
    ) -> None:
        """One sample; ``self.parts`` holds the controller's parts of it (PARTS order)."""
        i = self.n
        if i == 0:
            self.first_sequence = sequence
        self.stamp_ns[i] = stamp_ns
        self.counts[i] = counts
        v = self.values
        v['position'][i] = position
        v['pressure_1'][i] = p1
        v['pressure_2'][i] = p2
        v['voltage'][i] = voltage
        v['latency'][i] = latency
        parts = self.parts
        self.phase[i] = int(parts[0])
        for k in range(1, len(PARTS)):
            v[PARTS[k]][i] = parts[k]
        self.n = i + 1

    def record(
        self,
        controller,
        sequence: int,
        stamp_ns: int,
        counts: int,
        position: float,
        p1: float,
        p2: float,
        voltage: float,
        latency: float,
    ) -> SampleBlock | None:
        """One hosted sample with the controller's parts of it; the block to publish
        once it is full, else None."""
        controller.parts(self.parts)
        self.add(sequence, stamp_ns, counts, position, p1, p2, voltage, latency)
        return self.take() if self.full else None

    def add_rows(
        self, sequence, stamp_ns, counts, position, p1, p2, voltage, parts, latency
    ) -> list[SampleBlock]:
        """Consecutive samples at once (arrays; ``parts``: one row of PARTS per
        sample); the blocks that filled up, in order."""
        out = []
        total, i = len(sequence), 0
        if total and self.n and int(sequence[0]) != self.first_sequence + self.n:
            out.append(self.take())  # a gap: a block holds consecutive samples only
        while i < total:
            k = min(self.size - self.n, total - i)
            rows, dst = slice(i, i + k), slice(self.n, self.n + k)
            if self.n == 0:
                self.first_sequence = int(sequence[i])
            self.stamp_ns[dst] = stamp_ns[rows]
            self.counts[dst] = counts[rows]
            v = self.values
            v['position'][dst] = position[rows]
            v['pressure_1'][dst] = p1[rows]
            v['pressure_2'][dst] = p2[rows]
            v['voltage'][dst] = voltage[rows]
            v['latency'][dst] = latency[rows]
            self.phase[dst] = parts[rows, 0]
            for j in range(1, len(PARTS)):
                v[PARTS[j]][dst] = parts[rows, j]
            self.n += k
            i += k
            if self.full:
                out.append(self.take())
        return out

    def take(self) -> SampleBlock | None:
        """The filled rows as a message (None when empty); the builder starts afresh."""
        n = self.n
        if n == 0:
            return None
        msg = SampleBlock(
            first_sequence=self.first_sequence, sample_period=self.period, variant=self.variant
        )
        msg.header.stamp = stamp_of(int(self.stamp_ns[0]))
        msg.header.frame_id = self.frame_id
        msg.stamp_ns = array('q', self.stamp_ns[:n].tobytes())
        msg.counts = array('i', self.counts[:n].tobytes())
        msg.phase = array('B', self.phase[:n].tobytes())
        for name, arr in self.values.items():
            setattr(msg, name, array('d', arr[:n].tobytes()))
        self.n = 0
        return msg


class SampleRing:
    """The samples the kernel computed, for one reader thread: the kernel writes
    row ``head % size`` then moves ``head``; ``take`` hands out the rows since
    the last take (lost ones counted when the reader fell a whole ring behind)."""

    def __init__(self, size: int):
        self.ints = np.zeros((size, N_RI), dtype=np.int64)
        self.floats = np.zeros((size, N_RF))
        self.head = np.zeros(1, dtype=np.int64)
        self.tail = 0
        self.lost = 0

    def write(self, ints, floats) -> None:
        """One row from Python (a sample the interpreted path computed)."""
        row = int(self.head[0]) % self.ints.shape[0]
        self.ints[row] = ints
        self.floats[row] = floats
        self.head[0] += 1

    def take(self):
        """(ints, floats) of the rows written since the last take, copies in order."""
        head = int(self.head[0])
        size = self.ints.shape[0]
        if head - self.tail > size:
            self.lost += head - self.tail - size
            self.tail = head - size
        rows = np.arange(self.tail, head) % size
        self.tail = head
        return self.ints[rows], self.floats[rows]
