"""The hosted driver's board link compiled and off the interpreter lock (no rclpy).

Hosted, driver_node answers every board sample in its I/O thread. In Python
that thread waits for the interpreter lock, which the executor and the
publishing threads hold for up to the 0.2 ms switch interval: through the
emulated board at 10 kHz the answers reached the board 1-4 periods late
and a stall of 75 ms let the valve run on the last command (docs/rig.md).
Here the board link's whole sample path runs in one numba function that
releases the lock (``nogil``): poll and read the port, decode the frames
(board_protocol's format and CRC), convert the counts, check the
supervisor's limits, step the hosted control law, encode and write the
COMMAND frame, and put the sample into a ring that a normal thread
publishes (pam_common.hosting.HostedOutlet.rows).

The kernel handles the normal case only and hands everything else to the
Python path of driver_node, sample by sample, with the sample it stopped
at: a limit crossed (the supervisor latches with its message), a target
due at the sample's stamp, a phase change, a goal or a trajectory that
ended (after the sample, already answered), a request from another
thread (``flags[ATTENTION]``), the port silent for the poll timeout, or
the port gone. The decoder's state (the bytes of a
frame in flight, the last sequence number) lives in the arrays here, so the
kernel is the one reader of the port whichever path answers.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from pam_common import compiled_os as cos
from pam_common.blocks import (
    N_PARTS,
    RF_P1,
    RF_P2,
    RF_PARTS,
    RF_POSITION,
    RF_VOLTAGE,
    RI_COUNTS,
    RI_DUE,
    RI_READY,
    RI_SEQ,
    RI_STAMP,
    RI_WAKE,
)

from . import board_protocol as proto

ATTENTION, STOP = 0, 1  # flags the other threads raise

# why the kernel returned (out[O_REASON])
R_COUNT = 0  # n_max samples answered
R_FLAG = 1  # a flag was raised
R_TIMEOUT = 2  # no byte within the poll timeout
R_LOST = 3  # the port hung up or failed
R_SAMPLE = 4  # a sample for the Python path, not answered (fields in out)
R_SEND = 5  # the law answered a sample with a command the Python path must judge
R_CHANGED = 6  # after a sample that changed the phase, a watched count, or ended a goal

# out: int64 slots
O_REASON, O_PHASE_BEFORE, O_SATURATED = 0, 1, 2
O_COUNTER, O_ENCODER, O_ADC1, O_ADC2, O_FLAGS = 3, 4, 5, 6, 7
O_WAKE_NS = 8  # when the bytes of the sample in out were read [ns, CLOCK_MONOTONIC]
O_STAMP_NS = 9  # its stamp (R_SEND) [ns, CLOCK_REALTIME]
N_OUT = 10

# the decoder's and the link's state: int64 slots; the last sequence number of
# each frame type at L_LAST_SEQ + type (-1: none yet)
L_START, L_END, L_TX_SEQ = 0, 1, 2
L_CRC_ERRORS, L_BAD_FRAMES, L_SKIPPED, L_LOST_FRAMES, L_CLAMPED, L_WRITE_FAILS = 3, 4, 5, 6, 7, 8
L_LAST_SEQ = 9
N_LINK = L_LAST_SEQ + 1 + max(proto.PAYLOADS)

# conversions and limits (float64 slots), from driver_node's parameters; kept in
# the forms of pam_driver.conversions so that both paths give the same numbers
(
    C_ENC_SIGN,
    C_ENC_ZERO,
    C_ENC_RES,
    C_P1_OFFSET,
    C_P1_GAIN,
    C_P2_OFFSET,
    C_P2_GAIN,
    C_ADC_REF,
    C_ADC_FS,
    C_DAC_CENTRE,
    C_DAC_REF,
    C_DAC_FS,
    C_V_LIMIT,
    C_POS_MIN,
    C_POS_MAX,
    C_P_MAX,
) = range(16)
N_CONV = 16

HEADER = proto.HEADER.size  # 8
SAMPLE_PAYLOAD = proto.PAYLOADS[proto.SAMPLE].size  # 13
COMMAND_FRAME = proto.frame_size(proto.COMMAND)  # 16
RX_SIZE = 1 << 16


def _crc_table() -> np.ndarray:
    table = np.zeros(256, dtype=np.uint16)
    for i in range(256):
        crc = i << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else (crc << 1)
        table[i] = crc & 0xFFFF
    return table


CRC_TABLE = _crc_table()
_PAYLOAD_SIZES = np.full(256, -1, dtype=np.int64)
for _t, _s in proto.PAYLOADS.items():
    _PAYLOAD_SIZES[_t] = _s.size


@numba.njit(nogil=True, cache=True)
def crc16(buf, start, end):
    """CRC-16/CCITT-FALSE of buf[start:end] (board_protocol.crc16's)."""
    crc = 0xFFFF
    for i in range(start, end):
        crc = ((crc << 8) & 0xFFFF) ^ CRC_TABLE[((crc >> 8) ^ buf[i]) & 0xFF]
    return crc


@numba.njit(nogil=True, cache=True)
def _u16(b, i):
    return np.int64(b[i]) | (np.int64(b[i + 1]) << 8)


@numba.njit(nogil=True, cache=True)
def _u32(b, i):
    return _u16(b, i) | (_u16(b, i + 2) << 16)


@numba.njit(nogil=True, cache=True)
def next_frame(rx, link, fields):
    """The next whole frame in rx[start:end]: its type (the fields of a SAMPLE,
    COMMAND or CONFIG in ``fields``, in board_protocol's order), or 0 when more
    bytes are needed; board_protocol.Decoder's rules and counts (CRC errors, bad
    frames, skipped bytes, lost frames per type)."""
    while True:
        start, end = link[L_START], link[L_END]
        # sync word
        i = start
        while i + 1 < end and not (rx[i] == 0xA5 and rx[i + 1] == 0x5A):
            i += 1
        if i + 1 >= end:
            keep = 1 if end > start and rx[end - 1] == 0xA5 else 0
            link[L_SKIPPED] += end - start - keep
            link[L_START] = end - keep
            return 0
        link[L_SKIPPED] += i - start
        link[L_START] = start = i
        if end - start < HEADER:
            return 0
        version, ftype = rx[start + 2], rx[start + 3]
        seq, length = _u16(rx, start + 4), _u16(rx, start + 6)
        if (
            version != proto.VERSION
            or _PAYLOAD_SIZES[ftype] < 0
            or length != _PAYLOAD_SIZES[ftype]
        ):
            link[L_BAD_FRAMES] += 1
            link[L_SKIPPED] += 1
            link[L_START] = start + 1
            continue
        total = HEADER + length + 2
        if end - start < total:
            return 0
        crc = _u16(rx, start + HEADER + length)
        if crc != crc16(rx, start + 2, start + HEADER + length):
            link[L_CRC_ERRORS] += 1
            link[L_SKIPPED] += 1
            link[L_START] = start + 1
            continue
        link[L_START] = start + total
        if ftype == proto.SAMPLE:
            p = start + HEADER
            fields[0] = _u32(rx, p)  # counter
            enc = _u32(rx, p + 4)
            fields[1] = enc - (1 << 32) if enc >= (1 << 31) else enc  # int32
            fields[2] = _u16(rx, p + 8)
            fields[3] = _u16(rx, p + 10)
            fields[4] = rx[p + 12]
        elif ftype == proto.COMMAND:
            p = start + HEADER
            fields[0] = _u16(rx, p)  # dac
            fields[1] = _u32(rx, p + 2)  # the sample counter answered
        elif ftype == proto.CONFIG:
            p = start + HEADER
            fields[0] = _u16(rx, p)  # rate [Hz]
            fields[1] = _u16(rx, p + 2)  # watchdog [ms]
            fields[2] = rx[p + 4]  # safe mode
        last = link[L_LAST_SEQ + ftype]
        if last >= 0:
            link[L_LOST_FRAMES] += (seq - last - 1) & 0xFFFF
        link[L_LAST_SEQ + ftype] = seq
        return ftype


@numba.njit(nogil=True, cache=True)
def fill(fd, rx, link):
    """Read what the port holds into rx after the frame in flight (moved to the
    front first); the count read: 0 at end of file, negative when nothing came
    (EAGAIN) or on an error."""
    start, end = link[L_START], link[L_END]
    if start > 0:
        for k in range(end - start):
            rx[k] = rx[start + k]
        link[L_START], link[L_END] = 0, end - start
    got = cos.read_into(fd, rx, link[L_END], rx.shape[0] - link[L_END])
    if got > 0:
        link[L_END] += got
    return got


@numba.njit(nogil=True, cache=True)
def encode_command(tx, seq, dac, answered):
    """A COMMAND frame into tx[:16] (board_protocol.encode(COMMAND, seq, dac, answered))."""
    tx[0], tx[1], tx[2], tx[3] = 0xA5, 0x5A, proto.VERSION, proto.COMMAND
    tx[4], tx[5] = seq & 0xFF, (seq >> 8) & 0xFF
    tx[6], tx[7] = 6, 0
    tx[8], tx[9] = dac & 0xFF, (dac >> 8) & 0xFF
    for k in range(4):
        tx[10 + k] = (answered >> (8 * k)) & 0xFF
    crc = crc16(tx, 2, 14)
    tx[14], tx[15] = crc & 0xFF, (crc >> 8) & 0xFF


@numba.njit(nogil=True, cache=True)
def dac_counts(conv, u, link):
    """ValveDac.counts with ValveDac.clamp's rule (NaN: the centre; beyond: the limit)."""
    lim = conv[C_V_LIMIT]
    v = u
    if math.isnan(v):
        v = 0.0
        link[L_CLAMPED] += 1
    elif v > lim:
        v = lim
        link[L_CLAMPED] += 1
    elif v < -lim:
        v = -lim
        link[L_CLAMPED] += 1
    return int(np.round((conv[C_DAC_CENTRE] + v) / conv[C_DAC_REF] * conv[C_DAC_FS])), v


# Compiled afresh in every process (about 2 s at start-up), never cached: it takes the
# law's kernels as arguments, and numba keys a cached overload on the dispatcher
# objects, which differ in every process (numba/numba#2956). Cached, every start
# compiled again all the same and appended an overload to the index, whose next
# rewrite could fail (ReferenceError: underlying object has vanished) and end the node.
@numba.njit(nogil=True, cache=False)
def serve_link(
    fd,
    rx,
    tx,
    link,
    conv,
    answer,
    law,
    cfg,
    cs,
    t0,
    t1,
    t2,
    t3,
    t4,
    t5,
    part_index,
    phase_k,
    watch_k,
    saturated_k,
    monitor,
    m0,
    m1,
    m2,
    m3,
    before,
    after,
    r0,
    r1,
    r2,
    sequence,
    stop_stamp_ns,
    n_max,
    timeout_ms,
    flags,
    ring_i,
    ring_f,
    head,
    out,
    outf,
    fields,
    ts,
    pfd,
):
    """Answer board samples on ``fd`` until one of the R_* reasons (out[O_REASON]);
    ``answer`` False: every sample goes to the Python path (R_SAMPLE). The law
    answers a sample only while it is within the limits and stamped before
    ``stop_stamp_ns``. ``sequence``: the driver's last sample sequence. Returns
    the number of samples answered here (each one row of the ring)."""
    size = ring_i.shape[0]
    n = 0
    wake = cos.monotonic_ns(ts)
    while True:
        if flags[ATTENTION] != 0 or flags[STOP] != 0:
            out[O_REASON] = R_FLAG
            return n
        if n >= n_max:
            out[O_REASON] = R_COUNT
            return n
        ftype = next_frame(rx, link, fields)
        if ftype == 0:
            r = cos.poll_in(pfd, fd, timeout_ms)
            if r == 0:
                out[O_REASON] = R_TIMEOUT
                return n
            if r == -1:
                continue  # EINTR
            if r == -2:
                out[O_REASON] = R_LOST
                return n
            got = fill(fd, rx, link)
            if got == 0:
                out[O_REASON] = R_LOST
                return n
            if got > 0:
                wake = cos.monotonic_ns(ts)
            continue
        if ftype != proto.SAMPLE:
            continue  # HELLO and the like: nothing for the loop
        out[O_COUNTER], out[O_ENCODER] = fields[0], fields[1]
        out[O_ADC1], out[O_ADC2], out[O_FLAGS] = fields[2], fields[3], fields[4]
        out[O_WAKE_NS] = wake
        counts = np.int64(conv[C_ENC_SIGN]) * (fields[1] - np.int64(conv[C_ENC_ZERO]))
        x = counts * conv[C_ENC_RES]
        p1 = conv[C_P1_OFFSET] + conv[C_P1_GAIN] * (fields[2] * conv[C_ADC_REF] / conv[C_ADC_FS])
        p2 = conv[C_P2_OFFSET] + conv[C_P2_GAIN] * (fields[3] * conv[C_ADC_REF] / conv[C_ADC_FS])
        stamp = cos.realtime_ns(ts)
        if (
            not answer
            or stamp >= stop_stamp_ns
            or not (conv[C_POS_MIN] <= x <= conv[C_POS_MAX])
            or max(p1, p2) > conv[C_P_MAX]
        ):
            out[O_REASON] = R_SAMPLE
            return n
        before(r0, r1, r2, cfg, cs, t0, t1)  # a trajectory's reference for this sample
        was, watched = cs[phase_k], cs[watch_k]
        u = law(cfg, cs, x, t0, t1, t2, t3, t4, t5)
        if not math.isfinite(u):
            out[O_REASON] = R_SEND  # invalid: the supervisor counts and refuses it
            out[O_STAMP_NS] = stamp
            outf[0] = u
            return n
        sequence += 1
        dac, v = dac_counts(conv, u, link)
        encode_command(tx, link[L_TX_SEQ], dac, fields[0])
        if not cos.write_all(fd, tx, COMMAND_FRAME):
            link[L_WRITE_FAILS] += 1
        link[L_TX_SEQ] = (link[L_TX_SEQ] + 1) & 0xFFFF
        ready = cos.monotonic_ns(ts)
        row = head[0] % size
        ring_i[row, RI_SEQ] = sequence
        ring_i[row, RI_STAMP] = stamp
        ring_i[row, RI_COUNTS] = counts
        ring_i[row, RI_DUE] = wake
        ring_i[row, RI_WAKE] = wake
        ring_i[row, RI_READY] = ready
        ring_f[row, RF_POSITION] = x
        ring_f[row, RF_P1] = p1
        ring_f[row, RF_P2] = p2
        ring_f[row, RF_VOLTAGE] = v
        if cs[saturated_k] > 0.5:
            out[O_SATURATED] += 1
        ended = monitor(m0, m1, m2, m3, cs)
        ended |= after(r0, r1, r2, cfg, cs, t0, t1)
        # the parts as the Python path reports them: after the sample's bookkeeping
        for j in range(N_PARTS):
            ring_f[row, RF_PARTS + j] = cs[part_index[j]]
        head[0] += 1
        n += 1
        if cs[phase_k] != was or cs[watch_k] != watched or ended != 0:
            out[O_PHASE_BEFORE] = np.int64(was)
            out[O_REASON] = R_CHANGED
            return n


class CompiledLink:
    """The kernel's arrays for one board link; driver_node's I/O thread calls
    ``run``, the publishing thread takes the ring."""

    def __init__(self, conv: np.ndarray, ring):
        self.conv, self.ring = conv, ring
        self.rx = np.zeros(RX_SIZE, dtype=np.uint8)
        self.tx = np.zeros(COMMAND_FRAME, dtype=np.uint8)
        self.link = np.zeros(N_LINK, dtype=np.int64)
        self.flags = np.zeros(2, dtype=np.int64)
        self.out = np.zeros(N_OUT, dtype=np.int64)
        self.outf = np.zeros(1)
        self.fields = np.zeros(5, dtype=np.int64)
        self.ts = np.zeros(2, dtype=np.int64)
        self.pfd = np.zeros(2, dtype=np.int32)
        self.idle_law = None  # passed (not called) while the Python path answers
        self.new_stream()

    def new_stream(self) -> None:
        """A (re)opened port: no frame in flight, no sequence to count gaps from."""
        self.link[L_START] = self.link[L_END] = 0
        self.link[L_LAST_SEQ:] = -1

    @property
    def reason(self) -> int:
        return int(self.out[O_REASON])

    @property
    def phase_before(self) -> int:
        return int(self.out[O_PHASE_BEFORE])

    def sample_fields(self) -> tuple[int, int, int, int, int]:
        """The board sample the kernel stopped at (R_SAMPLE, R_SEND): counter,
        encoder, adc1, adc2, flags (pam_driver.backend.BoardSample's order)."""
        o = self.out
        return (
            int(o[O_COUNTER]),
            int(o[O_ENCODER]),
            int(o[O_ADC1]),
            int(o[O_ADC2]),
            int(o[O_FLAGS]),
        )

    def run(self, fd, law, answer, tx_seq, sequence, stop_stamp_ns, n_max, timeout_ms):
        """(samples answered, the transmit sequence after them)."""
        if law is None:
            law, answer = self.idle_law, False
        else:
            self.idle_law = law
        self.out[:] = 0
        self.link[L_TX_SEQ] = tx_seq
        ring = self.ring
        n = serve_link(
            fd,
            self.rx,
            self.tx,
            self.link,
            self.conv,
            answer,
            *law.kernel_args(),
            sequence,
            stop_stamp_ns,
            n_max,
            timeout_ms,
            self.flags,
            ring.ints,
            ring.floats,
            ring.head,
            self.out,
            self.outf,
            self.fields,
            self.ts,
            self.pfd,
        )
        return n, int(self.link[L_TX_SEQ])

    def counts(self) -> dict:
        """The decoder's counts (board_protocol.Decoder's names) and the link's own."""
        k = self.link
        return dict(
            crc_errors=int(k[L_CRC_ERRORS]),
            bad_frames=int(k[L_BAD_FRAMES]),
            lost_frames=int(k[L_LOST_FRAMES]),
            skipped_bytes=int(k[L_SKIPPED]),
            clamped_in_link=int(k[L_CLAMPED]),
            write_failures=int(k[L_WRITE_FAILS]),
        )


def conversions(encoder, sensors, dac, limits) -> np.ndarray:
    """The kernel's conversion and limit slots from driver_node's objects
    (pam_driver.conversions.Encoder, PressureSensor x2, ValveDac; safety.Limits)."""
    c = np.zeros(N_CONV)
    c[C_ENC_SIGN], c[C_ENC_ZERO], c[C_ENC_RES] = (
        encoder.sign,
        encoder.zero_offset,
        encoder.resolution,
    )
    one, two = sensors
    if (one.adc_reference, one.full_scale) != (two.adc_reference, two.full_scale):
        raise ValueError('the compiled link takes two pressure ADCs of one kind')
    c[C_P1_OFFSET], c[C_P1_GAIN] = one.offset, one.gain
    c[C_P2_OFFSET], c[C_P2_GAIN] = two.offset, two.gain
    c[C_ADC_REF], c[C_ADC_FS] = one.adc_reference, one.full_scale
    c[C_DAC_CENTRE], c[C_DAC_REF], c[C_DAC_FS] = dac.centre, dac.dac_reference, dac.full_scale
    c[C_V_LIMIT] = dac.limit
    c[C_POS_MIN], c[C_POS_MAX], c[C_P_MAX] = (
        limits.position_min,
        limits.position_max,
        limits.pressure_max,
    )
    return c


def warm_up(link: CompiledLink, law) -> None:
    """Load the kernel now (numba's cache), not in the I/O thread's first sample:
    one SAMPLE frame through a pipe, answered by a copy of the law. ``law`` is
    also what the kernel is passed (not called) while the Python path answers."""
    import os

    from pam_common.blocks import SampleRing

    link.idle_law = law
    scratch = CompiledLink(link.conv, SampleRing(4))
    r, w = os.pipe()
    try:
        mid = (scratch.conv[C_POS_MIN] + scratch.conv[C_POS_MAX]) / 2.0
        raw = int(
            round(
                (mid / scratch.conv[C_ENC_RES]) * scratch.conv[C_ENC_SIGN]
                + scratch.conv[C_ENC_ZERO]
            )
        )
        os.write(w, proto.encode(proto.SAMPLE, 0, 1, raw, 0, 0, 0))
        scratch.run(r, law.copy(), True, 0, 0, 2**63 - 1, 1, 1)
    finally:
        os.close(r)
        os.close(w)
