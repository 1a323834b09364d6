"""pam_driver: protocol, conversions, safety, and the driver against the emulated board (pty)."""

import json
import math
import os
import signal
import socket
import subprocess
import time

import numpy as np
import pytest
from conftest import (
    call_trigger,
    collect_diagnostics,
    controller_probe,
    ros2run,
    spin_for,
    spin_until,
    stop_for,
)
from hypothesis import given, settings
from hypothesis import strategies as st

from pam_driver import board_protocol as proto
from pam_driver.conversions import Encoder, PressureSensor, ValveDac
from pam_driver.safety import Limits, Supervisor

u32 = st.integers(0, 2**32 - 1)
i32 = st.integers(-(2**31), 2**31 - 1)
u16 = st.integers(0, 2**16 - 1)
u8 = st.integers(0, 255)


def test_crc_is_ccitt_false():
    assert proto.crc16(b'123456789') == 0x29B1


@given(seq=u16, counter=u32, enc=i32, a1=u16, a2=u16, flags=u8)
def test_sample_frames_round_trip(seq, counter, enc, a1, a2, flags):
    frames = proto.Decoder().feed(proto.encode(proto.SAMPLE, seq, counter, enc, a1, a2, flags))
    assert frames == [proto.Frame(proto.SAMPLE, seq, (counter, enc, a1, a2, flags))]


@settings(max_examples=50)
@given(cuts=st.lists(st.integers(0, 200), max_size=6), dac=u16, answered=u32)
def test_a_stream_split_anywhere_decodes_the_same(cuts, dac, answered):
    stream = b''.join(proto.encode(proto.COMMAND, k, dac, answered) for k in range(10))
    d = proto.Decoder()
    out, last = [], 0
    for c in sorted(min(c, len(stream)) for c in cuts) + [len(stream)]:
        out += d.feed(stream[last:c])
        last = c
    assert [f.sequence for f in out] == list(range(10)) and d.crc_errors == 0


@settings(max_examples=50)
@given(garbage=st.binary(max_size=40), flip=st.integers(0, 15))
def test_garbage_and_corruption_are_counted_and_the_next_frame_is_found(garbage, flip):
    good = proto.encode(proto.SAMPLE, 1, 7, -3, 100, 200, 0)
    bad = bytearray(proto.encode(proto.SAMPLE, 2, 8, -3, 100, 200, 0))
    bad[2 + flip % (len(bad) - 2)] ^= 0x40
    d = proto.Decoder()
    frames = d.feed(garbage + bytes(bad) + good)
    assert frames[-1] == proto.Frame(proto.SAMPLE, 1, (7, -3, 100, 200, 0))
    assert d.crc_errors + d.bad_frames >= 1


def test_sequence_gaps_count_lost_frames():
    d = proto.Decoder()
    d.feed(b''.join(proto.encode(proto.SAMPLE, s, s, 0, 0, 0, 0) for s in (65534, 65535, 2, 3)))
    assert d.lost_frames == 2  # 0 and 1, across the wrap


def test_unknown_type_or_wrong_fields_are_refused():
    with pytest.raises(proto.ProtocolError, match='unknown frame type'):
        proto.encode(0x7F, 0)
    with pytest.raises(proto.ProtocolError, match='do not fit'):
        proto.encode(proto.COMMAND, 0, 70000, 1)


def test_conversions():
    enc = Encoder(resolution=1e-7, sign=-1, zero_offset=1000)
    assert enc.position(990) == pytest.approx(1e-6) and enc.raw(1e-6) == 990
    p = PressureSensor()  # 1-5 V for 0..1 MPa
    assert p.pascal(p.adc(5e5)) == pytest.approx(5e5, abs=p.resolution)
    assert p.pascal(round(p.full_scale / 5)) == pytest.approx(0.0, abs=p.resolution)
    dac = ValveDac(limit=2.0)
    assert dac.volts(dac.counts(0.0)) == pytest.approx(0.0, abs=2e-4)
    for bad, expected in ((math.nan, 0.0), (math.inf, 2.0), (-math.inf, -2.0), (50.0, 2.0)):
        assert dac.clamp(bad) == (expected, True)
        assert dac.volts(dac.counts(bad)) == pytest.approx(expected, abs=2e-4)
    with pytest.raises(ValueError, match='sign'):
        Encoder(sign=2)


def test_supervisor_watchdog_limits_estop_and_clear():
    dac = ValveDac(limit=2.0)
    sup = Supervisor(Limits(command_timeout=0.05))
    assert sup.check(0.0, 0.0, 3e5, 3e5) == 0.0 and sup.safe  # no command yet
    assert sup.on_command(0.5, 0.0, dac.clamp) == 0.5
    assert sup.check(0.01, 0.0, 3e5, 3e5) == 0.5
    assert sup.check(0.2, 0.0, 3e5, 3e5) == 0.0 and sup.watchdog  # watchdog
    sup.on_command(0.4, 0.21, dac.clamp)
    assert sup.check(0.22, 0.0, 3e5, 3e5) == 0.4  # recovers by itself
    assert (
        sup.on_command(math.nan, 0.23, dac.clamp) is None and sup.counts['invalid_commands'] == 1
    )
    sup.check(0.24, 2e-3, 3e5, 3e5)  # beyond the soft limit
    assert 'soft limits' in sup.latched and sup.on_command(0.3, 0.25, dac.clamp) is None
    assert 'still outside' in sup.clear(2e-3, 3e5, 3e5)
    assert sup.clear(0.0, 3e5, 3e5) == '' and sup.safe  # until a fresh command
    sup.estop()
    assert sup.latched == 'e-stop'


def test_a_board_at_another_rate_latches_the_fault_and_stalls_do_not():
    """BoardRate reads the board's rate from its own sample counter: a 10 kHz
    board beside a driver at 1 kHz is named within 2 s, with both rates and
    what to set, and clear() refuses while it lasts; lost frames, a host that
    reads a backlog late, a board that stalls for 1.5 s and a reader that
    stalls and catches up are not a rate."""
    from pam_driver.safety import BoardRate

    def feed(check, counters, times):
        return [check.add(c, t) for c, t in zip(counters, times, strict=True)]

    fast = BoardRate(1000.0)
    k = np.arange(0, 40_000, 50)  # a kernel's return every 50 samples of a 10 kHz board
    confirmed = feed(fast, k, k / 10_000.0)
    assert any(confirmed) and confirmed.index(True) * 50 / 10_000.0 <= 2.1
    assert 'board samples at 10000 Hz (10000 Hz measured)' in fast.reason()
    assert 'driver_node runs at rate 1000 Hz' in fast.reason()
    assert '-p rate:=10000' in fast.reason()
    sup = Supervisor(Limits())
    sup.rate_problem = fast.reason()
    sup.fault(sup.rate_problem)
    assert sup.clear(0.0, 3e5, 3e5) == fast.reason() and sup.latched
    sup.rate_problem = ''
    assert sup.clear(0.0, 3e5, 3e5) == '' and not sup.latched

    right = BoardRate(1000.0)
    counters = np.arange(10_000)
    times = counters / 1000.0
    lost = counters[counters % 7 != 3]  # every 7th frame lost
    assert not any(feed(right, lost, lost / 1000.0))
    # the host stalled 0.4 s twice, then read the board's backlog at once
    late = times.copy()
    for t0 in (2.0, 2.6):
        held = (times >= t0) & (times < t0 + 0.4)
        late[held] = t0 + 0.4
    right.restart()
    assert not any(feed(right, counters, late))
    # the board itself silent for 1.5 s (its counter on hold), then on again
    stalled = np.where(times < 3.0, times, times + 1.5)
    right.restart()
    assert not any(feed(right, counters, stalled))
    # a reader that stalls 0.3 s every 1.2 s and then catches up at 1.5 samples a
    # period (a Python path on a busy machine): the mean over a window read this
    # 1 kHz board as 1.5 kHz
    read, free = np.empty(times.size), 0.0
    for i, t in enumerate(times):
        if t % 1.2 < 1e-9:
            free = max(free, t + 0.3)
        free = read[i] = max(t, free + (1.0 / 1500.0 if free > t else 0.0))
    right.restart()
    assert not any(feed(right, counters, read))


# --- the driver against the emulated board, over a pty -------------------------
class Board:
    def __init__(self, processes, tmp_path, *extra):
        self.link, self.ctl = str(tmp_path / 'board'), str(tmp_path / 'board.ctl')
        self.proc = processes.start(
            'board',
            ros2run(
                'pam_emulator',
                'board_emulator',
                '--link',
                self.link,
                '--control',
                self.ctl,
                *extra,
            ),
        )
        deadline = time.monotonic() + 30
        while not os.path.exists(self.ctl):
            assert self.proc.poll() is None and time.monotonic() < deadline, processes.output(
                'board'
            )
            time.sleep(0.05)

    def ask(self, line):
        with socket.socket(socket.AF_UNIX) as c:
            c.connect(self.ctl)
            c.sendall(line.encode() + b'\n')
            return json.loads(c.makefile().readline())


def driver_diagnostics(ros_node):
    return collect_diagnostics(ros_node, 'pam_driver: board')


def wait_board(board, predicate, timeout, what, node=None):
    """Poll the emulated board until ``predicate`` holds; ``node``: spin it meanwhile,
    so that its timers (a test's live host publishing commands) keep running."""
    deadline = time.monotonic() + timeout
    while True:
        status = board.ask('status')
        if predicate(status):
            return status, time.monotonic()
        if time.monotonic() > deadline:
            pytest.fail(f'timed out waiting for the board: {what}; status {status}')
        if node is None:
            time.sleep(0.01)
        else:
            node.executor_for_test.spin_once(timeout_sec=0.01)


def test_closed_loop_through_driver_and_emulated_board_reaches_the_target(
    processes, ros_node, tmp_path
):
    from pam_msgs.msg import ControllerState, PositionTarget

    # 250 Hz and the PID baseline: the proposed gains need under ~1 ms of command
    # latency, and this machine's Python, pty and DDS chain takes ~1.2 ms with
    # stalls of tens of ms in real time (see the closing notes)
    board = Board(processes, tmp_path, '--rate', '250')
    processes.start(
        'driver',
        ros2run(
            'pam_driver',
            'driver_node',
            '--ros-args',
            '-p',
            f'port:={board.link}',
            '-p',
            'rate:=250.0',
            '-p',
            'command_timeout:=0.1',
        ),
    )
    controller = processes.start(
        'controller',
        ros2run(
            'pam_controller',
            'controller_node',
            '--ros-args',
            '-p',
            'variant:=pid',
            '-p',
            'sample_rate:=250.0',
            '-p',
            'state_rate:=250.0',  # a state a sample: the windows below count samples
            '-p',
            'encoder_timeout_periods:=100',
            # the filters below the 125 Hz Nyquist frequency (300 Hz is refused at 250 Hz)
            '-p',
            'derivative_cutoff:=60.0',
            '-p',
            'acceleration_cutoff:=60.0',
        ),
    )
    states = []
    ros_node.create_subscription(ControllerState, '/pam/controller_state', states.append, 1000)
    pub = ros_node.create_publisher(PositionTarget, '/pam/target', 10)
    spin_until(
        ros_node, lambda: len(states) > 10 and pub.get_subscription_count() > 0, 60, 'the loop'
    )
    pub.publish(PositionTarget(position=0.3e-3))
    start = len(states)
    spin_until(ros_node, lambda: len(states) > start + 1500, 60, '6 s of samples')
    errors = np.abs([s.error for s in states[-500:]])
    # In real time this machine stalls processes for tens of ms; about one run
    # in three then sees a 0.1 mm excursion (the valve held or centred through
    # the stall) that the PID takes a second or two to remove. The median over
    # the last 2 s says the loop holds the target all the same.
    assert states[-1].target == 0.3e-3
    assert np.median(errors) < 3e-6, (np.median(errors), errors.max())

    # the controller stopped for 60 ms (15 samples): from the third unanswered one
    # the board holds the last command's hold voltage (command_hold_after)

    diag = driver_diagnostics(ros_node)
    spin_until(ros_node, lambda: 'held_samples' in diag, 10, 'the driver diagnostics')
    held = int(diag['held_samples'])
    stop_for(controller, 0.06)
    spin_until(
        ros_node, lambda: int(diag['held_samples']) >= held + 5, 10, 'the hold voltage held'
    )


FAULTS = [
    ('corrupt', 'crc_errors'),
    ('drop', 'timeouts'),
    ('stall', 'timeouts'),
    ('disconnect', 'disconnects'),
]


@pytest.mark.parametrize('rate', [1000.0, 10000.0])
@pytest.mark.parametrize('fault, counter', FAULTS)
def test_each_fault_is_counted_puts_the_valve_safe_and_is_recovered(
    processes, ros_node, tmp_path, fault, counter, rate
):
    from pam_common.node import PAM_QOS
    from pam_msgs.msg import ValveCommand

    board = Board(processes, tmp_path, '--rate', str(rate))
    processes.start(
        'driver',
        ros2run(
            'pam_driver', 'driver_node', '--ros-args', '-p', f'port:={board.link}',
            '-p', f'rate:={rate}', '-p', 'baud:=3000000',
            # the faults here are the board's; a 200 Hz test publisher starved by a stall
            # of this machine must not be what trips the driver's own command watchdog
            '-p', 'command_timeout:=0.3',
        ),
    )  # fmt: skip
    diag = driver_diagnostics(ros_node)
    pub = ros_node.create_publisher(ValveCommand, '/pam/valve_command', PAM_QOS)
    ros_node.create_timer(0.005, lambda: pub.publish(ValveCommand(voltage=0.1)))  # a live host
    spin_until(ros_node, lambda: diag.get('safe') == 'False', 60, 'the driver to drive the valve')
    wait_board(
        board,
        lambda s: not s['safe'] and abs(s['valve_voltage'] - 0.1) < 1e-3,
        10,
        'commanded',
        node=ros_node,
    )
    before = int(diag[counter])
    t0 = time.monotonic()
    board.ask(f'{fault} 0.6')
    # safe within the watchdog time (0.1 s) plus the detection of the fault
    status, t_safe = wait_board(board, lambda s: s['safe'], 2.0, 'the safe state', ros_node)
    assert status['valve_voltage'] == 0.0
    detected_after = t_safe - t0
    spin_until(
        ros_node, lambda: int(diag.get(counter, 0)) > before, 10, f'{counter} to count the fault'
    )
    # recovery: the fault ends after 0.6 s, the board is commanded again
    wait_board(
        board,
        lambda s: not s['safe'] and abs(s['valve_voltage'] - 0.1) < 1e-3,
        10,
        'recovery',
        node=ros_node,  # the live host goes on publishing while the board recovers
    )
    print(
        f'fault table at {rate:g} Hz: {fault}: safe after {detected_after * 1e3:.0f} ms, '
        f'{counter} counted, recovered'
    )
    assert detected_after < 1.0


def compiled_link_at_10khz(processes, ros_node, tmp_path):
    """The emulated board at 10 kHz and driver_node hosting the PID in its compiled
    link, driving the valve; (board, the driver's diagnostics)."""
    board = Board(processes, tmp_path, '--rate', '10000')
    processes.start(
        'driver',
        ros2run(
            'pam_driver', 'driver_node', '--ros-args', '-p', f'port:={board.link}',
            '-p', 'rate:=10000.0', '-p', 'baud:=3000000', '-p', 'controller:=hosted',
            '-p', 'variant:=pid',
        ),
    )  # fmt: skip
    diag = driver_diagnostics(ros_node)
    spin_until(ros_node, lambda: diag.get('safe') == 'False', 60, 'the driver to drive the valve')
    assert diag['hosted_loop'] == 'compiled'
    wait_board(board, lambda s: not s['safe'], 10, 'commanded', node=ros_node)
    return board, diag


# drop is left out here: to the driver it is the same silence as a stall
@pytest.mark.parametrize('fault, counter', [f for f in FAULTS if f[0] != 'drop'])
def test_each_fault_through_the_compiled_link_is_counted_safe_and_recovered(
    processes, ros_node, tmp_path, fault, counter
):
    """The hosted driver at 10 kHz answers in its compiled board link; the board's
    faults reach the Python path there: counted, the valve safe, and the link
    answers again once the fault is over."""
    board, diag = compiled_link_at_10khz(processes, ros_node, tmp_path)
    before, answered = int(diag[counter]), board.ask('status')['commands']
    t0 = time.monotonic()
    board.ask(f'{fault} 0.6')
    status, t_safe = wait_board(board, lambda s: s['safe'], 2.0, 'the safe state', ros_node)
    assert status['valve_voltage'] == 0.0
    spin_until(
        ros_node, lambda: int(diag.get(counter, 0)) > before, 10, f'{counter} to count the fault'
    )
    wait_board(
        board,
        lambda s: not s['safe'] and s['commands'] > answered + 10000,
        10,
        'recovery: the link answering again',
        node=ros_node,
    )
    print(f'compiled link at 10 kHz: {fault}: safe after {(t_safe - t0) * 1e3:.0f} ms, recovered')


def test_an_estop_reaches_the_valve_through_the_compiled_link(processes, ros_node, tmp_path):
    """~/estop while the compiled link answers at 10 kHz: the kernel hands over at
    its next sample, the board goes safe and stays safe until ~/clear_fault. The
    hosted law does not run on against the held valve (its integrator would act
    at the clear): it latches FAULT with the driver's reason, refuses a target,
    and is IDLE after the clear, waiting for a new one."""
    from pam_msgs.msg import ControllerState, PositionTarget

    board, diag = compiled_link_at_10khz(processes, ros_node, tmp_path)
    states, pub = controller_probe(ros_node, 'the hosted controller')
    reply = call_trigger(ros_node, '/driver_node/estop')
    assert reply.success, reply.message
    status, _ = wait_board(board, lambda s: s['safe'], 2.0, 'the safe state', ros_node)
    assert status['valve_voltage'] == 0.0
    spin_until(
        ros_node, lambda: states[-1].phase == ControllerState.PHASE_FAULT, 5, 'the law in FAULT'
    )
    assert 'driver holds the valve safe' in states[-1].message, states[-1].message
    assert 'e-stop' in states[-1].message, states[-1].message
    rejected = states[-1].rejected_targets
    pub.publish(PositionTarget(position=0.2e-3))
    spin_until(ros_node, lambda: states[-1].rejected_targets > rejected, 5, 'the target refused')
    assert board.ask('status')['safe'], 'the valve left the safe state before ~/clear_fault'
    reply = call_trigger(ros_node, '/driver_node/clear_fault')
    assert reply.success, reply.message
    wait_board(board, lambda s: not s['safe'], 10, 'driving again after the clear', ros_node)
    spin_until(
        ros_node, lambda: states[-1].phase == ControllerState.PHASE_IDLE, 5, 'IDLE after the clear'
    )


@pytest.mark.parametrize('rate', [1000.0, 10000.0])
def test_a_killed_driver_leaves_the_emulated_valve_safe(processes, ros_node, tmp_path, rate):
    from pam_common.node import PAM_QOS
    from pam_msgs.msg import ValveCommand

    board = Board(processes, tmp_path, '--rate', str(rate))
    driver = processes.start(
        'driver',
        ros2run(
            'pam_driver', 'driver_node', '--ros-args', '-p', f'port:={board.link}',
            '-p', f'rate:={rate}', '-p', 'baud:=3000000',
        ),
    )  # fmt: skip
    pub = ros_node.create_publisher(ValveCommand, '/pam/valve_command', PAM_QOS)
    ros_node.create_timer(0.005, lambda: pub.publish(ValveCommand(voltage=0.3)))
    deadline = time.monotonic() + 60
    while not (lambda s: not s['safe'] and s['valve_voltage'] > 0.29)(board.ask('status')):
        ros_node.executor_for_test.spin_once(timeout_sec=0.01)
        assert time.monotonic() < deadline, 'the valve was never driven'
    os.killpg(driver.pid, signal.SIGKILL)
    t0 = time.monotonic()
    status, t = wait_board(
        board, lambda s: s['safe'] and s['watchdog_tripped'], 2.0, 'the board watchdog'
    )
    assert status['valve_voltage'] == 0.0 and t - t0 < 0.5


def test_the_lifecycle_drives_the_valve_only_while_active(processes, ros_node, tmp_path):
    """configure opens the port, activate forwards commands, deactivate (while the
    valve is driven) and cleanup put it safe; unconfigured or inactive: nothing."""
    from lifecycle_msgs.msg import Transition
    from lifecycle_msgs.srv import ChangeState

    from pam_common.node import PAM_QOS
    from pam_msgs.msg import EncoderSample, ValveCommand

    board = Board(processes, tmp_path)
    processes.start(
        'driver',
        ros2run(
            'pam_driver',
            'driver_node',
            '--ros-args',
            '-p',
            f'port:={board.link}',
            '-p',
            'autostart:=false',
        ),
    )
    samples = []
    ros_node.create_subscription(EncoderSample, '/pam/encoder', samples.append, PAM_QOS)
    pub = ros_node.create_publisher(ValveCommand, '/pam/valve_command', PAM_QOS)
    ros_node.create_timer(0.005, lambda: pub.publish(ValveCommand(voltage=0.3)))
    change = ros_node.create_client(ChangeState, '/driver_node/change_state')
    spin_until(ros_node, lambda: change.service_is_ready(), 60, 'the lifecycle services')

    def transition(tid):
        future = change.call_async(ChangeState.Request(transition=Transition(id=tid)))
        spin_until(ros_node, future.done, 20, f'transition {tid}')
        assert future.result().success, tid

    def driven(status):
        return not status['safe'] and status['valve_voltage'] > 0.29

    def spin_board(predicate, what, timeout=20.0):
        deadline = time.monotonic() + timeout
        while not predicate(board.ask('status')):
            ros_node.executor_for_test.spin_once(timeout_sec=0.01)
            assert time.monotonic() < deadline, what

    spin_until(ros_node, lambda: pub.get_subscription_count() > 0, 30, 'the driver')
    for _ in range(20):  # unconfigured: commands reach nothing
        ros_node.executor_for_test.spin_once(timeout_sec=0.01)
    assert not driven(board.ask('status')) and board.ask('status')['commands'] == 0
    transition(Transition.TRANSITION_CONFIGURE)
    first = board.ask('status')['commands']
    for _ in range(30):  # inactive: the port is open, the valve safe
        ros_node.executor_for_test.spin_once(timeout_sec=0.01)
    status = board.ask('status')
    assert status['safe'] and status['commands'] == first and not samples
    transition(Transition.TRANSITION_ACTIVATE)
    spin_board(driven, 'the valve was never driven while active')
    spin_until(ros_node, lambda: len(samples) > 10, 10, 'samples while active')
    transition(Transition.TRANSITION_DEACTIVATE)  # while the valve is driven
    spin_board(lambda s: s['safe'] and s['valve_voltage'] == 0.0, 'safe after deactivate', 2.0)
    transition(Transition.TRANSITION_ACTIVATE)
    spin_board(driven, 'driven again after a second activate')
    transition(Transition.TRANSITION_DEACTIVATE)
    transition(Transition.TRANSITION_CLEANUP)
    spin_board(lambda s: s['safe'] and s['valve_voltage'] == 0.0, 'safe after cleanup', 2.0)


def hosted_driver(processes, ros_node, tmp_path, *params):
    """The emulated board and driver_node hosting the controller; (board, states,
    target publisher) once the hosted loop publishes its state."""
    board = Board(processes, tmp_path)
    args = [w for p in ('controller:=hosted', *params) for w in ('-p', p)]
    processes.start(
        'driver',
        ros2run('pam_driver', 'driver_node', '--ros-args', '-p', f'port:={board.link}', *args),
    )
    states, pub = controller_probe(ros_node, 'the hosted loop', min_states=10)
    return board, states, pub


@pytest.mark.parametrize('hosted_loop', ['compiled', 'interpreted'])
def test_the_controller_hosted_in_the_driver_holds_the_target_at_1khz(
    processes, ros_node, tmp_path, hosted_loop
):
    """controller:=hosted: the controller answers each board sample inside the
    driver's I/O thread (no topic between), at 1 kHz over the pty, in the
    compiled board link and in the Python path alike: the PID baseline holds
    (the proposed design: the README's rig quick start)."""
    # A stall of this machine holds the emulated valve for tens of ms while the
    # board runs on in real time: a 0.1 mm excursion, which the following-error
    # trip rightly calls a fault (on a rig it is one), and a mover held still
    # for 0.3 s by such a stall looks stuck. Here the trip is widened to 1 mm and
    # the stuck/oscillation check is off, so that the loop's hold is judged.
    from conftest import ROOT

    from pam_msgs.msg import ControllerState, PositionTarget

    config = tmp_path / 'controller.yaml'
    config.write_text(
        (ROOT / 'config/controller.yaml')
        .read_text()
        .replace(
            'ros__parameters:\n',
            'ros__parameters:\n    following_error_limit: 1.0e-3\n    oscillation_windows: 0\n',
            1,
        )
    )
    board, states, pub = hosted_driver(
        processes,
        ros_node,
        tmp_path,
        'variant:=pid',
        'live_rate:=1000.0',
        f'controller_config:={config}',
        f'hosted_loop:={hosted_loop}',
    )
    diagnostics = collect_diagnostics(ros_node, 'pam_driver: board')
    # A stall of the driver holds the valve on its last command (beyond the board's
    # watchdog, 100 ms, centred) while the mover runs on, up to a millimetre, and the
    # trip latches: right on a rig, not the loop's doing. Such a run counts only as
    # the board shows it: one command held for 20 periods or more, or its watchdog
    # tripped; the fault is cleared through the one ~/clear_fault and the target
    # sent again, up to three times.
    for attempt in range(3):
        board.ask('status')  # the longest held command counts from here
        target = 0.3e-3 + attempt * 1e-7  # a new target each time
        pub.publish(PositionTarget(position=target))
        spin_until(ros_node, lambda t=target: states[-1].target == t, 10, 'the target')
        start = len(states)
        spin_until(ros_node, lambda n=start: len(states) > n + 4000, 60, '4 s of samples')
        if states[-1].phase != ControllerState.PHASE_FAULT:
            break
        held_ms = board.ask('status')['max_command_gap_ms']
        assert held_ms >= 20.0, (
            f'a FAULT with no stall of the driver (the valve held one command for '
            f'{held_ms} ms at most): {states[-1].message}'
        )
        print(f'attempt {attempt}: the driver stalled, one command held {held_ms} ms')
        reply = call_trigger(ros_node, '/driver_node/clear_fault')
        assert reply.success and 'fault cleared' in reply.message, reply.message
    errors = np.abs([s.error for s in states[-1000:]])
    assert states[-1].phase == ControllerState.PHASE_FOLLOWING, states[-1].message
    # judged by the median: the emulated board runs in real time, and a stall of
    # this machine holds its valve (the board's own watchdog) for tens of ms
    assert np.median(errors) < 3e-6, (np.median(errors), errors.max())
    status = board.ask('status')
    assert status['commands'] > 3000
    # one command a sample: the valve held each for a period (1 ms) at least
    assert status['max_command_gap_ms'] >= 0.9, status
    spin_until(ros_node, lambda: 'hosted_loop' in diagnostics, 10, "the driver's diagnostics")
    assert diagnostics['hosted_loop'] == hosted_loop


def test_a_silent_board_latches_the_hosted_controllers_fault_while_it_lasts(
    processes, ros_node, tmp_path
):
    """Hosted in the driver, holding a target, the board stalls for 1.5 s: the
    valve goes safe (the driver), and beyond board_fault_time (0.2 s) the law
    latches FAULT with the reason, published while the board is still silent (no
    sample steps the law then: the driver publishes its state). When the board
    is back the mover is not driven again until ~/clear_fault and a new target."""
    from pam_msgs.msg import ControllerState, PositionTarget

    board, states, pub = hosted_driver(processes, ros_node, tmp_path, 'variant:=pid')
    pub.publish(PositionTarget(position=0.3e-3))
    spin_until(
        ros_node,
        lambda: states[-1].phase == ControllerState.PHASE_FOLLOWING,
        20,
        'the target reached',
    )
    board.ask('stall 1.5')
    t0 = time.monotonic()
    spin_until(ros_node, lambda: states[-1].phase == ControllerState.PHASE_FAULT, 5, 'the FAULT')
    assert time.monotonic() - t0 < 1.5, 'the FAULT came only with the samples after the stall'
    assert 'no valid sample from the board' in states[-1].message, states[-1].message
    assert 'board_fault_time' in states[-1].message, states[-1].message
    # the board back (sending again): the valve stays at the safe command, the law
    # in FAULT, for a second of samples
    sent = board.ask('status')['frames_sent']
    wait_board(board, lambda s: s['frames_sent'] > sent + 1000, 10, 'the board back', ros_node)
    spin_for(ros_node, 1.0)
    assert states[-1].phase == ControllerState.PHASE_FAULT, states[-1].message
    assert abs(board.ask('status')['valve_voltage']) < 1e-3
    reply = call_trigger(ros_node, '/driver_node/clear_fault')
    assert reply.success, reply.message
    spin_until(
        ros_node, lambda: states[-1].phase == ControllerState.PHASE_IDLE, 5, 'IDLE after the clear'
    )


def test_a_board_at_another_rate_latches_the_fault_with_both_rates(processes, ros_node, tmp_path):
    """The emulated board at 2 kHz (its --rate; it keeps it, whatever CONFIG says)
    beside driver_node at its default 1 kHz, hosting the 1 kHz design: the driver
    latches the fault with both rates and the parameter to set, the hosted law
    goes to FAULT with that reason, and the valve is held safe. Before, the 1 kHz
    law ran on the 2 kHz samples and nothing said so."""
    from pam_msgs.msg import ControllerState

    board = Board(processes, tmp_path, '--rate', '2000')
    processes.start(
        'driver',
        ros2run('pam_driver', 'driver_node', '--ros-args', '-p', f'port:={board.link}',
                '-p', 'controller:=hosted'),
    )  # fmt: skip
    states, _ = controller_probe(ros_node, 'the hosted loop', min_states=1)
    spin_until(ros_node, lambda: states[-1].phase == ControllerState.PHASE_FAULT, 10, 'the FAULT')
    message = states[-1].message
    assert 'the board samples at 2000 Hz' in message, message
    assert 'driver_node runs at rate 1000 Hz' in message, message
    assert '-p rate:=2000' in message, message
    assert abs(board.ask('status')['valve_voltage']) < 1e-3
    reply = call_trigger(ros_node, '/driver_node/clear_fault')
    assert not reply.success and 'the board samples at 2000 Hz' in reply.message, reply.message


def test_an_unstable_hosted_gain_trips_through_the_driver(processes, ros_node, tmp_path):
    from conftest import without_chatter_recovery

    from pam_msgs.msg import ControllerState, PositionTarget

    # the chatter recovery off: it would take the unstable loop back to reaching
    # (and on this plant it then sticks on the target) before the trip is seen
    config = without_chatter_recovery(tmp_path)
    board, states, pub = hosted_driver(
        processes, ros_node, tmp_path, 'hosted.proposed.kd:=0.6', f'controller_config:={config}'
    )
    pub.publish(PositionTarget(position=0.3e-3))
    spin_until(ros_node, lambda: states[-1].phase == ControllerState.PHASE_FAULT, 60, 'the trip')
    assert 'FAULT' in states[-1].message
    status, _ = wait_board(board, lambda s: abs(s['valve_voltage']) < 1e-3, 2.0, 'a safe valve')
    assert abs(status['position'] - 0.3e-3) < 0.5e-3  # it did not run off to a stop
    # the node's one ~/clear_fault clears the hosted controller's latch (a second
    # service of the same name, the driver's, would answer some calls instead)
    for _ in range(3):
        reply = call_trigger(ros_node, '/driver_node/clear_fault')
        assert reply.success and 'fault cleared' in reply.message, reply.message
        spin_until(ros_node, lambda: states[-1].phase == ControllerState.PHASE_IDLE, 10, 'idle')
        pub.publish(PositionTarget(position=0.3e-3))
        spin_until(ros_node, lambda: states[-1].phase == ControllerState.PHASE_FAULT, 60, 'trip')


def without_simulator(env: dict, tmp_path) -> dict:
    """``env`` with pam_sim and pam_experiments shadowed by packages that refuse
    to import, first on PYTHONPATH."""
    shadow = tmp_path / 'no_simulator'
    for name in ('pam_sim', 'pam_experiments'):
        (shadow / name).mkdir(parents=True)
        (shadow / name / '__init__.py').write_text(
            f'raise ImportError("{name} is not part of a rig install")\n'
        )
    return dict(env, PYTHONPATH=f'{shadow}{os.pathsep}{env.get("PYTHONPATH", "")}')


def test_the_readme_rig_quick_start_reaches_the_target_at_1khz(
    processes, ros_env, ros_node, tmp_path
):
    """The README's rig quick start, in real time: board_emulator, driver_node
    hosting the controller (the proposed 1 kHz design, all defaults), then
    `pam target 0.3mm` and `pam clear-fault` (nothing latched: the one service
    answers). The controller answers each board sample in the driver's I/O
    thread, as ros2_control runs a controller beside its hardware: over the
    topics two rclpy hops alone take about 0.3 ms here (bench_transport), more
    answer delay than the 1 kHz design tolerates (its warning has a test)."""
    from pam_msgs.msg import ControllerState

    board = Board(processes, tmp_path)
    # a rig install has no simulator: the rig's processes run with pam_sim and
    # pam_experiments unimportable (only the emulator, the board's stand-in, has them)
    rig_env = without_simulator(ros_env, tmp_path)
    processes.start(
        'driver',
        ros2run(
            'pam_driver',
            'driver_node',
            '--ros-args',
            '-p',
            f'port:={board.link}',
            '-p',
            'controller:=hosted',
        ),
        env=rig_env,
    )
    # and the rig's recorder (pam_recording), also without the simulator
    bag = tmp_path / 'rig_bag'
    recorder = processes.start(
        'recorder',
        ros2run('pam_recording', 'recorder', '--ros-args', '-p', f'bag:={bag}'),
        env=rig_env,
    )
    states = []
    ros_node.create_subscription(ControllerState, '/pam/controller_state', states.append, 1000)
    out = subprocess.run(
        ros2run('pam_cli', 'pam', '--wait', '60s', 'target', '0.3mm', '--watch', '4s'),
        capture_output=True,
        text=True,
        env=rig_env,
        timeout=120,
    )
    assert out.returncode == 0, out.stdout + out.stderr
    assert 'applied' in out.stdout and 'max |error| over the last second' in out.stdout
    # the states of the second after pam returned (the test node did not spin
    # meanwhile: what it receives first is the queue of the move)
    done = time.time()

    def stamp(m):
        return m.header.stamp.sec + 1e-9 * m.header.stamp.nanosec

    spin_until(ros_node, lambda: states and stamp(states[-1]) > done + 1.0, 30, 'a second')
    errors = np.abs([s.error for s in states if stamp(s) > done])
    assert states[-1].phase == ControllerState.PHASE_FOLLOWING, states[-1].message
    assert states[-1].target == 0.3e-3
    # judged by the median: a stall of this machine can hold the emulated valve
    assert np.median(errors) < 1e-6, (np.median(errors), errors.max())
    out = subprocess.run(
        ros2run('pam_cli', 'pam', 'clear-fault'),
        capture_output=True,
        text=True,
        env=rig_env,
        timeout=60,
    )
    spin_for(ros_node, 0.5)
    faults = [m.message for m in states if m.phase == ControllerState.PHASE_FAULT][:1]
    assert out.returncode == 0 and 'driver_node: no fault' in out.stdout, (out.stdout, faults)
    processes.stop('recorder')
    assert recorder.returncode == 0, processes.output('recorder')
    from pam_recording.bag import read_bag

    data = read_bag(bag)
    # hosted: every sample of the run in the blocks, the target reached in them
    assert data.counts.get('/pam/samples', 0) > 400, data.counts
    assert abs(data.encoder_x[-1] - 0.3e-3) < 2e-6


def test_the_emulator_names_the_fault_form_and_cleans_up_its_files(processes, tmp_path):
    board = Board(processes, tmp_path)
    assert board.ask('stall') == {'ok': False, 'error': 'stall needs SECONDS, e.g. "stall 0.5"'}
    assert 'accepted: corrupt SECONDS' in board.ask('freeze 1')['error']
    assert board.ask('stall 0.01')['ok']
    processes.stop('board')  # SIGINT, as Ctrl-C
    assert board.proc.returncode == 0
    assert not os.path.lexists(board.link) and not os.path.lexists(board.ctl)
