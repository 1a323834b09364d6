"""The compiled board link (pam_driver.compiled_link) against the Python path: the
same frames decoded with the same counts, the same conversions, the hosted law's
answer in a COMMAND frame the board protocol decodes, and the cases it must hand
to Python (a limit crossed, the port silent or gone).

Over a pipe in-process (the kernel reads and writes descriptors); no process
started, no clock in the figures."""

import os
import socket

import numpy as np
import pytest
import rclpy
from hypothesis import given, settings
from hypothesis import strategies as st
from rclpy.node import Node

from pam_common.blocks import RF_P1, RF_P2, RF_POSITION, RF_VOLTAGE, RI_COUNTS, SampleRing
from pam_common.graph import claim_domain, release_domain
from pam_controller.config import default_config_file
from pam_controller.hosted import PaperController
from pam_driver import board_protocol as proto
from pam_driver import compiled_link as cl
from pam_driver.conversions import Encoder, PressureSensor, ValveDac
from pam_driver.safety import Limits

RATE = 10000.0
ENCODER = Encoder(1e-7, -1, 1000)
SENSORS = (PressureSensor(2.5e5, -2.5e5), PressureSensor(2.4e5, -2.3e5))
DAC = ValveDac(centre=5.0, limit=2.0)
LIMITS = Limits(-1.3e-3, 1.3e-3, 5.5e5, 0.05)


class Pipes:
    """Pipes made on demand, all closed at the end."""

    def __init__(self):
        self.opened = []

    def __call__(self):
        r, w = os.pipe()
        self.opened.extend((r, w))
        return r, w

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        for fd in self.opened:
            try:
                os.close(fd)
            except OSError:
                pass


@pytest.fixture
def pipes():
    with Pipes() as made:
        yield made


@pytest.fixture(scope='module')
def law():
    ctx = rclpy.Context()
    domain = claim_domain()
    rclpy.init(context=ctx, domain_id=domain)
    node = Node('compiled_link_law', context=ctx)
    controller = PaperController(node, RATE, str(default_config_file(RATE)))
    yield controller.prepare_compiled()[0]
    node.destroy_node()
    rclpy.shutdown(context=ctx)
    release_domain(domain)


def new_link(size=256):
    return cl.CompiledLink(cl.conversions(ENCODER, SENSORS, DAC, LIMITS), SampleRing(size))


def drain(link, fd, law, answer=False, n_max=10_000):
    """Run the kernel until the port is silent; the samples it handed to Python."""
    handed = []
    while True:
        n, _ = link.run(fd, law, answer, 0, 0, 2**63 - 1, n_max, 1)
        if link.reason == cl.R_TIMEOUT:
            return handed
        assert link.reason == cl.R_SAMPLE, link.reason
        handed.append(link.sample_fields())


frames = st.lists(
    st.tuples(
        st.integers(0, 2**32 - 1),
        st.integers(-(2**31), 2**31 - 1),
        st.integers(0, 2**16 - 1),
        st.integers(0, 2**16 - 1),
        st.integers(0, 255),
        st.sampled_from(['good', 'garbage', 'flip', 'skip', 'command']),
        st.binary(min_size=1, max_size=12),
    ),
    max_size=30,
)


@settings(max_examples=60, deadline=None)
@given(frames=frames)
def test_the_kernel_decodes_a_stream_as_the_python_decoder_does(law, frames):
    """Any stream of SAMPLE frames with garbage, corrupted bytes, lost frames and
    frames of another type: the same samples in the same order, and the same
    counts of CRC errors, bad frames, skipped bytes and lost frames."""
    stream = bytearray()
    seq = 0
    for counter, enc, a1, a2, flags, kind, junk in frames:
        seq += 2 if kind == 'skip' else 1
        frame = bytearray(proto.encode(proto.SAMPLE, seq, counter, enc, a1, a2, flags))
        if kind == 'garbage':
            stream += junk
        elif kind == 'flip':
            frame[2 + junk[0] % (len(frame) - 2)] ^= 0x40
        elif kind == 'command':
            stream += proto.encode(proto.COMMAND, seq, a1, counter)
        stream += frame
    expected = proto.Decoder()
    samples = [f.fields for f in expected.feed(bytes(stream)) if f.type == proto.SAMPLE]
    with Pipes() as pipes:
        r, w = pipes()
        os.write(w, bytes(stream))
        link = new_link()
        assert drain(link, r, law) == samples
    counts = link.counts()
    for name in ('crc_errors', 'bad_frames', 'lost_frames', 'skipped_bytes'):
        assert counts[name] == getattr(expected, name), name


def test_the_law_answers_each_sample_with_a_command_frame(law):
    """Every sample within the limits: the hosted law's command (the same as the
    law stepped in Python on the same positions) goes back as a COMMAND frame
    with the DAC counts of ValveDac and the board's sample counter; the ring
    holds the sample with the conversions' position and pressures."""
    board, host = socket.socketpair()  # both ways on one descriptor, as a serial port
    raws = [ENCODER.raw(x) for x in np.linspace(0.0, 2e-5, 50)]
    stream = b''.join(
        proto.encode(proto.SAMPLE, k, 100 + k, raw, 2000 + k, 1500 - k, 0)
        for k, raw in enumerate(raws)
    )
    board.sendall(stream)
    reference = law.copy()
    mine = law.copy()
    link = new_link()
    n, tx_seq = link.run(host.fileno(), mine, True, 7, 0, 2**63 - 1, 1000, 1)
    assert (n, link.reason, tx_seq) == (50, cl.R_TIMEOUT, 57)
    ints, floats = link.ring.take()
    x = np.array([ENCODER.position(raw) for raw in raws])
    assert np.array_equal(floats[:, RF_POSITION], x)
    assert np.array_equal(ints[:, RI_COUNTS], [ENCODER.counts(raw) for raw in raws])
    assert np.allclose(floats[:, RF_P1], [SENSORS[0].pascal(2000 + k) for k in range(50)])
    assert np.allclose(floats[:, RF_P2], [SENSORS[1].pascal(1500 - k) for k in range(50)])
    expected = [reference.step(reference.cfg, reference.state, xi, *reference.tables) for xi in x]
    assert np.array_equal(floats[:, RF_VOLTAGE], [DAC.clamp(u)[0] for u in expected])
    commands = proto.Decoder().feed(board.recv(65536))
    assert [f.sequence for f in commands] == list(range(7, 57))
    assert [f.fields for f in commands] == [
        (DAC.counts(u), 100 + k) for k, u in enumerate(expected)
    ]
    board.close()
    host.close()


def test_a_sample_beyond_the_limits_goes_to_python_unanswered(law):
    """The supervisor's soft limit crossed: the kernel stops at that sample, writes no
    command for it, and hands its fields over (driver_node latches the fault)."""
    board, host = socket.socketpair()
    inside, outside = ENCODER.raw(1e-4), ENCODER.raw(1.4e-3)
    board.sendall(proto.encode(proto.SAMPLE, 0, 1, inside, 0, 0, 0))
    board.sendall(proto.encode(proto.SAMPLE, 1, 2, outside, 0, 0, 0))
    link = new_link()
    n, _ = link.run(host.fileno(), law.copy(), True, 0, 0, 2**63 - 1, 100, 1)
    assert (n, link.reason) == (1, cl.R_SAMPLE)
    assert link.sample_fields() == (2, outside, 0, 0, 0)
    answers = proto.Decoder().feed(board.recv(65536))
    assert [f.fields[1] for f in answers] == [1]  # the first sample's answer only
    board.close()
    host.close()


def test_a_target_due_stops_the_kernel_before_its_sample(pipes, law):
    """A sample stamped at or after the stop stamp (a target due there) is the Python
    path's: the kernel answers none at a stop stamp in the past."""
    r, w = pipes()
    os.write(w, proto.encode(proto.SAMPLE, 0, 1, ENCODER.raw(0.0), 0, 0, 0))
    link = new_link()
    assert link.run(r, law.copy(), True, 0, 0, 1, 100, 1)[0] == 0
    assert link.reason == cl.R_SAMPLE


def test_a_raised_flag_and_a_hung_up_port_return_at_once(pipes, law):
    r, w = pipes()
    link = new_link()
    link.flags[cl.ATTENTION] = 1
    assert link.run(r, law, True, 0, 0, 2**63 - 1, 100, 1000)[0] == 0
    assert link.reason == cl.R_FLAG
    link.flags[cl.ATTENTION] = 0
    os.close(w)
    link.run(r, law, True, 0, 0, 2**63 - 1, 100, 1000)
    assert link.reason == cl.R_LOST


def test_a_trajectory_is_answered_in_the_kernel_as_in_python():
    """A trajectory in flight: the kernel steps its reference and figures itself
    and answers every sample with the command the Python path gives (before, a
    trajectory sent every sample to the Python path); the run's count is the
    Python run's."""
    from pam_controller.trajectory import TrajectorySpec

    ctx = rclpy.Context()
    domain = claim_domain()
    rclpy.init(context=ctx, domain_id=domain)
    try:
        pair = []
        for name in ('link_tracking', 'python_tracking'):
            node = Node(name, context=ctx)
            c = PaperController(node, RATE, str(default_config_file(RATE)))
            spec = TrajectorySpec('sine', offset=0.0, amplitude=20e-6, frequency=5.0, cycles=1)
            c.loop.start_trajectory(c.loop.make_run(spec, 0.0))
            pair.append(c)
        kernel_side, python_side = pair
        board, host = socket.socketpair()
        raws = [ENCODER.raw(x) for x in np.linspace(0.0, 1e-5, 200)]
        board.sendall(
            b''.join(
                proto.encode(proto.SAMPLE, k, 100 + k, raw, 2000, 2000, 0)
                for k, raw in enumerate(raws)
            )
        )
        link = new_link(512)
        n, _ = link.run(
            host.fileno(), kernel_side.prepare_compiled()[0], True, 0, 0, 2**63 - 1, 1000, 1
        )
        assert (n, link.reason) == (200, cl.R_TIMEOUT)
        _, floats = link.ring.take()
        expected = [
            python_side.loop.on_sample((k + 1) * 100_000, ENCODER.position(raw))
            for k, raw in enumerate(raws)
        ]
        assert np.array_equal(floats[:, RF_VOLTAGE], [DAC.clamp(u)[0] for u in expected])
        assert kernel_side.loop.trajectory.k == python_side.loop.trajectory.k == 200
        assert kernel_side.loop.trajectory.rms == python_side.loop.trajectory.rms > 0
        board.close()
        host.close()
    finally:
        rclpy.shutdown(context=ctx)
        release_domain(domain)
