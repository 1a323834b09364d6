"""sim_node and controller_node as separate processes, in lockstep."""

import math
import os
import re
import sys
import time

import numpy as np
import pytest
from conftest import (
    ROOT,
    collect_diagnostics,
    controller_probe,
    ros2run,
    spin_for,
    spin_until,
    stop_for,
    with_params,
)
from rclpy.action import ActionClient

from pam_msgs.action import MoveTo
from pam_msgs.msg import ControllerState, EncoderSample, PositionTarget, ValveCommand

CONTROLLER_ARGS = ['--ros-args', '-p', 'use_sim_time:=true']


def start_graph(processes, sim_args=(), controller_args=()):
    processes.start('sim', ros2run('pam_sim', 'sim_node', '--ros-args', *sim_args))
    processes.start(
        'controller',
        ros2run('pam_controller', 'controller_node', *CONTROLLER_ARGS, *controller_args),
    )


def collect_states(node):
    states = []
    node.create_subscription(ControllerState, '/pam/controller_state', states.append, 1000)
    return states


def test_a_target_over_the_topic_settles_within_1um(processes, ros_node):
    start_graph(processes)
    states, pub = controller_probe(ros_node, 'the graph to run')
    pub.publish(PositionTarget(position=0.5e-3))
    spin_until(ros_node, lambda: states and states[-1].target == 0.5e-3, 10, 'the target')
    start = states[-1].header.stamp.sec + states[-1].header.stamp.nanosec * 1e-9
    # 3 s of simulated time after the step, like the protocol's 3-5 s window
    spin_until(
        ros_node,
        lambda: states[-1].header.stamp.sec + states[-1].header.stamp.nanosec * 1e-9 > start + 3.0,
        60,
        '3 s of sim time',
    )
    window = [
        s for s in states if s.header.stamp.sec + s.header.stamp.nanosec * 1e-9 > start + 2.0
    ]
    errors = np.array([s.error for s in window])
    assert window[-1].phase == ControllerState.PHASE_FOLLOWING
    # 1 kHz through the graph (offline at 1 kHz, 0.5 mm: 0.63 um mean, 0.9 um worst of 20)
    assert np.abs(errors).max() < 1e-6, np.abs(errors).max()


def test_move_to_action_settles_and_reports_its_error(processes, ros_node):
    start_graph(processes)
    client = ActionClient(ros_node, MoveTo, 'move_to')
    spin_until(ros_node, lambda: client.server_is_ready(), 60, 'the move_to server')
    goal = MoveTo.Goal(target_position=-0.5e-3, tolerance=1.0e-6, settle_time=0.5, timeout=20.0)
    feedback = []
    send = client.send_goal_async(goal, feedback_callback=lambda f: feedback.append(f.feedback))
    spin_until(ros_node, send.done, 20, 'goal acceptance')
    handle = send.result()
    assert handle.accepted
    result = handle.get_result_async()
    spin_until(ros_node, result.done, 120, 'the result')
    r = result.result().result
    assert r.settled, r.message
    assert r.max_abs_error <= 1.0e-6 and abs(r.final_error) <= 1.0e-6
    assert feedback, 'no feedback was published'


def test_a_target_out_of_range_is_rejected_and_reported(processes, ros_node):
    start_graph(processes)
    states = collect_states(ros_node)
    pub = ros_node.create_publisher(PositionTarget, '/pam/target', 10)
    spin_until(ros_node, lambda: len(states) > 5 and pub.get_subscription_count() > 0, 60, 'graph')
    pub.publish(PositionTarget(position=5e-3))
    spin_until(ros_node, lambda: states[-1].rejected_targets == 1, 10, 'the rejection')
    assert 'outside the working range' in states[-1].message
    assert states[-1].phase == ControllerState.PHASE_IDLE
    pub.publish(PositionTarget(position=math.nan))
    spin_until(ros_node, lambda: states[-1].rejected_targets == 2, 10, 'the second rejection')
    assert 'not a finite number' in states[-1].message


def test_every_sample_is_answered_with_its_stamp(processes, ros_node):
    start_graph(processes)
    samples, commands = {}, {}
    ros_node.create_subscription(
        EncoderSample,
        '/pam/encoder',
        lambda m: samples.setdefault(m.sequence, m.header.stamp),
        1000,
    )
    ros_node.create_subscription(
        ValveCommand,
        '/pam/valve_command',
        lambda m: commands.setdefault(m.answered_sequence, m.answered_stamp),
        1000,
    )
    # the two subscriptions may match seconds apart (a participant whose first
    # announcement was missed is found at its next): wait for 500 seen by both
    spin_until(
        ros_node,
        lambda: len(set(samples) & set(commands)) > 500,
        60,
        '500 samples seen with their commands',
    )
    common = sorted(set(samples) & set(commands))
    assert len(common) > 400
    assert all(samples[k] == commands[k] for k in common)


def test_the_state_comes_at_state_rate_and_every_command_carries_its_target(processes, ros_node):
    """A state a sample cost a third of controller_node's sample path and a fifth of a
    recorder's intake at 2 kHz: the state comes at state_rate (100 Hz) and at every
    change of phase, numbered so that a recorder counts a lost one, while every
    command carries the x_r it answers, so each sample's error stays in the record."""
    start_graph(processes)
    states, commands = [], []
    ros_node.create_subscription(ControllerState, '/pam/controller_state', states.append, 1000)
    ros_node.create_subscription(ValveCommand, '/pam/valve_command', commands.append, 10000)
    pub = ros_node.create_publisher(PositionTarget, '/pam/target', 10)
    spin_until(
        ros_node, lambda: len(states) > 5 and pub.get_subscription_count() > 0, 60, 'the graph'
    )
    pub.publish(PositionTarget(position=0.3e-3))
    spin_until(
        ros_node,
        lambda: states[-1].phase == ControllerState.PHASE_FOLLOWING and len(states) > 100,
        60,
        'the following phase and 100 states',
    )
    assert len(states) * 5 < len(commands), (len(states), len(commands))
    numbers = [s.sequence for s in states]
    assert numbers == list(range(numbers[0], numbers[0] + len(numbers)))
    phases = [s.phase for s in states]
    assert ControllerState.PHASE_REACHING in phases
    # the first state of each phase is the sample where it began, not up to 10 ms later
    first_following = states[phases.index(ControllerState.PHASE_FOLLOWING)]
    answering = [c for c in commands if c.answered_stamp == first_following.header.stamp]
    assert answering and answering[0].voltage == first_following.voltage
    assert all(c.has_target for c in commands)

    def at(t):
        return (t.sec, t.nanosec)

    moved = [c for c in commands if at(c.answered_stamp) >= at(first_following.header.stamp)]
    assert moved and all(c.target == 0.3e-3 for c in moved)


def test_a_bad_parameter_file_stops_the_node_at_start_up(processes, tmp_path):
    bad = tmp_path / 'plant.yaml'
    bad.write_text((ROOT / 'config/plant.yaml').read_text().replace('mass: 1.75', 'mass: -1.75'))
    proc = processes.start(
        'sim', ros2run('pam_sim', 'sim_node', '--ros-args', '-p', f'plant_file:={bad}')
    )
    assert proc.wait(timeout=60) == 2
    out = processes.output('sim')
    assert "refusing to start" in out and "'mass'" in out and 'physical range' in out


def test_a_bad_controller_file_stops_the_node_at_start_up(processes, tmp_path):
    bad = tmp_path / 'controller.yaml'
    bad.write_text(
        (ROOT / 'config/controller.yaml')
        .read_text()
        .replace('voltage_limit: 2.0', 'voltage_limit: 20.0')
    )
    proc = processes.start(
        'controller',
        ros2run('pam_controller', 'controller_node', '--ros-args', '--params-file', str(bad)),
    )
    assert proc.wait(timeout=60) == 2
    assert 'voltage_limit = 20.0 V is outside [0.01, 10] V' in processes.output('controller')


@pytest.mark.parametrize(
    'setting, said',
    [
        ('sample_rate:=abc', "sample_rate must be a number [Hz], got 'abc'"),
        ('config_file:=123', 'config_file must be a string (the path of a file), got 123'),
    ],
)
def test_a_value_of_the_wrong_type_is_refused_by_name(processes, setting, said):
    """sample_rate and config_file pick the controller file before the parameters
    are checked: a number for the path or a word for the rate once ended on a
    TypeError."""
    proc = processes.start('controller', with_params('pam_controller', 'controller_node', setting))
    assert proc.wait(timeout=60) == 2
    out = processes.output('controller')
    assert 'refusing to start: ' + said in out, out
    assert 'Traceback' not in out


def test_sim_stamps_never_round_back_a_second():
    """Regression: 10.9999999 s was stamped 10.000 s, a sample 'older' than the last."""
    from pam_common.stamps import stamp_of

    ns = 0
    last = -1
    for _ in range(12000):
        ns += 1_000_000
        s = stamp_of(ns)
        t = s.sec * 1_000_000_000 + s.nanosec
        assert t > last and t == ns
        last = t


def test_lockstep_with_a_stamped_target_repeats_exactly(
    processes, ros_node, domain_id, tmp_path, request
):
    """Same seed, same stamped target: the same run, sample for sample."""
    import os

    # [s] sim time of the step; the runs are compared 11-13 s. The probe may find the
    # controller seconds late (a participant whose first announcement was missed is
    # found at its next): its first state came at 0-3 s of sim time in 4 runs here,
    # and a later one fails the run below rather than compare a partial window. (The
    # two runs one after the other: at once, the probe's Python callbacks could not
    # keep up with two lockstep graphs, and windows came out with holes.)
    STEP_AT = 12
    from pam_common.graph import claim_domain, release_domain

    runs = []
    for k in range(2):
        # a domain of its own for each run, claimed as the fixture's is
        run_domain = claim_domain(domain_id + 1 + k)
        request.addfinalizer(lambda d=run_domain: release_domain(d))
        env = {**processes.env, 'ROS_DOMAIN_ID': str(run_domain)}
        # a node of the test in each run's domain
        import rclpy

        ctx = rclpy.Context()
        rclpy.init(context=ctx, domain_id=int(env['ROS_DOMAIN_ID']))
        node = rclpy.create_node('probe', context=ctx)
        ex = rclpy.executors.SingleThreadedExecutor(context=ctx)
        ex.add_node(node)
        node.executor_for_test = ex
        states, commands, positions = [], [], {}
        node.create_subscription(ControllerState, '/pam/controller_state', states.append, 1000)
        # every sample's record: the command (u and the x_r it answers) and the position
        node.create_subscription(ValveCommand, '/pam/valve_command', commands.append, 10000)
        node.create_subscription(
            EncoderSample,
            '/pam/encoder',
            lambda m, p=positions: p.__setitem__((m.header.stamp.sec, m.header.stamp.nanosec), m),
            10000,
        )
        pub = node.create_publisher(PositionTarget, '/pam/target', 10)
        sim = processes.start(
            f'sim{k}', ros2run('pam_sim', 'sim_node', '--ros-args', '-p', 'seed:=7'), env=env
        )
        ctl = processes.start(
            f'ctl{k}', ros2run('pam_controller', 'controller_node', *CONTROLLER_ARGS), env=env
        )
        # the probe must see states before the window opens (discovery takes
        # seconds on a loaded machine, and lockstep does not wait for it)
        spin_until(
            node,
            lambda p=pub, s=states: p.get_subscription_count() > 0 and s,
            60,
            'the controller',
        )
        assert states[0].header.stamp.sec < STEP_AT - 1, 'the probe joined after the window opened'
        target = PositionTarget(position=0.4e-3)
        target.header.stamp.sec = STEP_AT  # applied at that sample, whenever it arrives
        pub.publish(target)
        spin_until(node, lambda s=states: s[-1].header.stamp.sec >= STEP_AT + 1, 120, 'the window')
        spin_until(
            node,
            lambda c=commands: c and c[-1].answered_stamp.sec >= STEP_AT + 1,
            30,
            'the window\'s commands',
        )
        runs.append(
            {
                key: (positions[key].position, c.voltage, c.target)
                for c in commands
                if STEP_AT - 1 <= c.answered_stamp.sec < STEP_AT + 1
                and (key := (c.answered_stamp.sec, c.answered_stamp.nanosec)) in positions
            }
        )
        for p in (sim, ctl):
            os.killpg(p.pid, 2)
            p.wait(timeout=20)
        ex.shutdown()
        node.destroy_node()
        rclpy.shutdown(context=ctx)
    common = sorted(set(runs[0]) & set(runs[1]))
    assert len(common) > 1500
    moved = [k for k in common if abs(runs[0][k][0]) > 0.3e-3]
    assert moved, 'the stamped target never took effect'
    assert all(runs[0][k] == runs[1][k] for k in common)


def test_lockstep_waits_for_a_recorder_that_falls_behind(processes, ros_node):
    """A recorder that reports its progress holds the lockstep sim within
    lockstep_max_lead samples of it; when it catches up, the sim steps on."""
    from std_msgs.msg import UInt64

    from pam_msgs.msg import EncoderSample

    start_graph(
        processes, sim_args=('-p', 'lockstep_max_lead:=200', '-p', 'recorder_timeout:=60.0')
    )
    diag = collect_diagnostics(ros_node, 'pam_sim: plant')
    samples = []
    ros_node.create_subscription(
        EncoderSample, '/pam/encoder', lambda m: samples.append(m.sequence), 1000
    )
    progress = ros_node.create_publisher(UInt64, '/pam/recorder/progress', 10)
    spin_until(
        ros_node,
        lambda: len(samples) > 50 and progress.get_subscription_count() > 0,
        60,
        'the graph to run',
    )
    stuck_at = samples[-1]
    progress.publish(UInt64(data=stuck_at))  # the "recorder" got this far and stalls

    def quiet_for(seconds):
        # the sim holds: no new sample for `seconds` (our view of the stream
        # may lag the sim on a loaded machine, so we wait for it to go quiet)
        last, since = samples[-1], time.monotonic()
        deadline = since + 30
        while time.monotonic() - since < seconds:
            assert time.monotonic() < deadline, 'the sim never held'
            spin_for(ros_node, 0.05)
            if samples[-1] != last:
                last, since = samples[-1], time.monotonic()
        return last

    # it stops at the first answer more than 200 samples past the report
    held = quiet_for(1.0)
    assert held >= stuck_at + 201, (stuck_at, held, diag)
    progress.publish(UInt64(data=held))  # caught up: the sim steps on,
    assert quiet_for(1.0) == held + 201, diag  # exactly 201 samples past the new report


def test_a_scheduled_reset_applies_at_its_sample_and_a_late_one_is_refused(processes, ros_node):
    from pam_msgs.msg import EncoderSample
    from pam_msgs.srv import ResetPlant

    start_graph(processes)
    samples = []
    ros_node.create_subscription(EncoderSample, '/pam/encoder', samples.append, 1000)
    client = ros_node.create_client(ResetPlant, '/sim_node/reset')
    spin_until(ros_node, lambda: client.service_is_ready() and len(samples) > 500, 60, 'the sim')

    def call(position, at_s):
        req = ResetPlant.Request(position=position, seed=3)
        req.at.sec, req.at.nanosec = divmod(int(round(at_s * 1e9)), 1_000_000_000)
        future = client.call_async(req)
        spin_until(ros_node, future.done, 20, 'the reset answer')
        return future.result()

    def stamp(m):
        return m.header.stamp.sec + m.header.stamp.nanosec * 1e-9

    now = stamp(samples[-1])
    late = call(0.2e-3, now - 0.1)  # its sample is past: refused, nothing moves
    assert not late.success and late.late and late.message.startswith('late'), late.message
    at = round(stamp(samples[-1]) + 2.0, 3)  # 2 s of sample time ahead
    ok = call(0.2e-3, at)
    assert ok.success, ok.message
    spin_until(ros_node, lambda: stamp(samples[-1]) >= at, 60, 'the reset sample')
    first = next(m for m in samples if stamp(m) >= at - 1e-9)
    before = [m for m in samples if stamp(m) < at - 1e-9]
    assert abs(first.position - 0.2e-3) < 1e-9 and abs(stamp(first) - at) < 1e-6
    assert all(abs(m.position) < 0.1e-3 for m in before[-200:])  # no earlier jump


def test_a_restarted_source_is_followed_and_a_motion_it_cut_latches_fault(processes, ros_node):
    """The lockstep sim restarted under a controller holding a target: the new sim's
    stamps start again from 0, which the controller took as stale for ever (it
    never answered again, and the sim crawled at one sample per lockstep timeout).
    Now the cut motion latches FAULT with the reason, and once cleared a target
    runs on the new sim."""
    from std_srvs.srv import Trigger

    start_graph(processes)
    states, pub = controller_probe(ros_node, 'the graph to run')
    pub.publish(PositionTarget(position=0.3e-3))
    following = ControllerState.PHASE_FOLLOWING
    spin_until(ros_node, lambda: states[-1].phase == following, 30, 'the following phase')
    processes.stop('sim')
    processes.start('sim_again', ros2run('pam_sim', 'sim_node', '--ros-args'))
    spin_until(ros_node, lambda: states[-1].phase == ControllerState.PHASE_FAULT, 60, 'the FAULT')
    message = states[-1].message
    assert 'the encoder source restarted (sample 1 after' in message, message
    assert 'while moving' in message
    client = ros_node.create_client(Trigger, '/controller_node/clear_fault')
    spin_until(ros_node, client.service_is_ready, 20, 'the clear_fault service')
    done = client.call_async(Trigger.Request())
    spin_until(ros_node, done.done, 20, 'the clear_fault answer')
    assert done.result().success, done.result().message
    pub.publish(PositionTarget(position=0.2e-3))
    spin_until(
        ros_node,
        lambda: states[-1].target == 0.2e-3 and states[-1].phase == following,
        60,
        'the new target followed on the new sim',
    )


def test_commands_the_valve_refuses_latch_fault_with_the_reason(processes, ros_node):
    """No silent stall: the sim takes commands from another source only (as after a
    second controller claimed the valve, or with every answer refused as stale),
    so this controller's answers never show in EncoderSample.applied_sequence;
    moving, it latches FAULT with the reason within command_ack_timeout instead
    of sitting in FOLLOWING with a constant error."""
    processes.start(
        'sim',
        with_params(
            'pam_sim', 'sim_node', 'clock_mode:=realtime', 'command_source:=/another_controller'
        ),
    )
    processes.start('controller', ros2run('pam_controller', 'controller_node'))
    samples = []
    ros_node.create_subscription(EncoderSample, '/pam/encoder', samples.append, 10)
    states, pub = controller_probe(ros_node, 'the loop')
    # the FAULT comes about 0.1 s after the target: the encoder subscription must
    # have matched before, or it sees no sample of the run
    spin_until(ros_node, lambda: samples, 30, 'encoder samples')
    pub.publish(PositionTarget(position=0.3e-3))
    spin_until(ros_node, lambda: states[-1].phase == ControllerState.PHASE_FAULT, 20, 'the FAULT')
    message = states[-1].message
    assert "applied none of this controller's commands" in message, message
    assert 'refused as stale or as not the owner' in message
    after_fault = len(samples)
    spin_until(ros_node, lambda: len(samples) > after_fault, 10, 'a sample after the FAULT')
    assert samples[-1].applied_sequence == 0


def test_a_loop_slower_than_the_design_tolerates_is_reported(processes, ros_node):
    """controller_node measures how late its answers act (applied_sequence) and
    says so when the p90 reaches the design's answer_delay_tolerance: here 0
    samples, which any loop over the topics reaches (a design that tolerates no
    delay at all), so the warning must come, with the figures in /diagnostics."""
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus

    processes.start(
        'sim', ros2run('pam_sim', 'sim_node', '--ros-args', '-p', 'clock_mode:=realtime')
    )
    processes.start(
        'controller',
        ros2run(
            'pam_controller',
            'controller_node',
            '--ros-args',
            '-p',
            'answer_delay_tolerance:=0.0',
        ),
    )
    seen = []

    def on_diag(msg):
        seen.extend(s for s in msg.status if s.name == 'pam_controller: loop')

    ros_node.create_subscription(DiagnosticArray, '/diagnostics', on_diag, 10)
    spin_until(
        ros_node,
        lambda: any('answers later than this design tolerates' in s.message for s in seen),
        30,
        'the slow-loop warning',
    )
    status = next(s for s in seen if 'answers later' in s.message)
    values = {kv.key: kv.value for kv in status.values}
    assert status.level == DiagnosticStatus.WARN
    assert int(values['answer_delay_p90_samples']) >= 0
    assert 'answer_delay_tolerance' in status.message and 'controller:=hosted' in status.message
    assert 'answers later' in processes.output('controller')


def states_in(seconds):
    """How many of controller_node's states cover ``seconds`` at its default state_rate."""
    return round(100 * seconds)


def settled_realtime_graph(
    processes, ros_node, diagnostics_of, long_timeouts=True, relay_encoder=False, rate=1000
):
    """sim_node in real time and controller_node (``long_timeouts``: encoder_fault_time
    and command_ack_timeout 1 s: the stall tests' stimulus is this process's sleep,
    which on a loaded CI machine once overslept 60 ms by 250 ms), holding 0.3 mm
    within 5 um for 0.2 s, its states at the default 100 Hz (and at every change of
    phase, so a FAULT is never missed): a state a sample put 1000 messages a second
    into this Python process, on a 2-core CI machine the load that once held the
    controller's transport 114 ms behind before the stimulus. ``relay_encoder``: the
    samples reach the controller through tests/helpers/lag_relay.py; ``rate``: the
    sim's and the controller's (its installed design). Returns (sim,
    controller, states, the diagnostics of ``diagnostics_of``)."""
    remap = ['-r', '/pam/encoder:=/pam/encoder_raw'] if relay_encoder else []
    sim = processes.start(
        'sim',
        with_params('pam_sim', 'sim_node', 'clock_mode:=realtime', f'rate:={rate:.1f}') + remap,
    )
    if relay_encoder:
        processes.start('relay', [sys.executable, str(ROOT / 'tests/helpers/lag_relay.py')])
    timeouts = ['encoder_fault_time:=1.0', 'command_ack_timeout:=1.0'] if long_timeouts else []
    timeouts.append(f'sample_rate:={rate:.1f}')
    ctl = processes.start(
        'controller',
        with_params('pam_controller', 'controller_node', *timeouts),
    )
    diag = collect_diagnostics(ros_node, diagnostics_of)
    states, pub = controller_probe(ros_node, 'the loop')
    if relay_encoder:
        # the samples and the answers take different paths: the sim may find the
        # controller's publisher after the samples reach it through the relay
        sim_diag = collect_diagnostics(ros_node, 'pam_sim: plant')
        spin_until(ros_node, lambda: int(sim_diag.get('commands', 0)) > 0, 30, 'answers taken')
    pub.publish(PositionTarget(position=0.3e-3))
    # held, not passing: 0.2 s of samples within 5 um. One state within 2 um was
    # once the first overshoot's zero crossing, 70 ms after the switch: a stall
    # then held a transient command (0.36 V, the hold needs 0.14 V) for 60 ms and
    # the mover left by 107 um (FAULT), which is not the stall under test
    spin_until(
        ros_node,
        lambda: (
            len(states) > states_in(0.2)
            and all(
                s.phase == ControllerState.PHASE_FOLLOWING and abs(s.error) < 5e-6
                for s in states[-states_in(0.2) :]
            )
            and diag
        ),
        30,
        'the settled target',
    )
    return sim, ctl, states, diag


def test_a_stalled_controller_leaves_the_valve_on_its_hold_voltage(processes, ros_node):
    """Real time: controller_node stopped (SIGSTOP) for 60 ms while it holds a
    target: from the third unanswered sample sim_node steps the valve on the last
    command's hold voltage (held_periods in its diagnostics) and the loop goes on in
    FOLLOWING near the target. The timeouts are 1 s as in the stalled-host test
    below (the stimulus is this process's sleep)."""

    _, ctl, states, sim_diag = settled_realtime_graph(processes, ros_node, 'pam_sim: plant')
    held_before = int(sim_diag['held_periods'])
    stop_for(ctl, 0.06)
    spin_until(
        ros_node,
        lambda: int(sim_diag['held_periods']) >= held_before + 30,
        10,
        'the valve held on the hold voltage',
    )
    before = len(states)
    spin_until(
        ros_node, lambda: len(states) > before + states_in(0.3), 10, '0.3 s of states after'
    )
    assert all(s.phase == ControllerState.PHASE_FOLLOWING for s in states[before:]), states[
        -1
    ].message
    assert abs(states[-1].error) < 20e-6, states[-1].error


def test_the_traffic_stall_of_a_joining_participant_is_ridden_out_with_the_defaults(
    processes, ros_node
):
    """A participant joining the graph (`pam state`, a recorder) holds a process's DDS
    traffic for 333 ms now and then (Fast DDS 2.14's shared-memory health check waits
    for the new port's idle listener, eProsima/Fast-DDS#6535): no sample and no
    command passes, and the one answer caught in it lands 333 samples late and is
    refused as stale. With the default timeouts the controller rides it out: before,
    `pam state` latched FAULT in 3 of 10 tries (no encoder sample for 200 ms, or none
    of its commands applied for 333 samples). The stimulus here: the sim's process
    stopped for 0.33 s; if this process oversleeps past encoder_fault_time (0.5 s),
    the FAULT is the right answer and is what is checked."""

    sim, _, states, _ = settled_realtime_graph(
        processes, ros_node, 'pam_controller: loop', long_timeouts=False
    )
    before = len(states)
    stood = stop_for(sim, 0.33)
    spin_until(
        ros_node, lambda: len(states) > before + states_in(0.6), 10, '0.6 s of states after'
    )
    window = states[before : before + states_in(0.6)]
    if stood > 0.45:
        assert any(s.phase == ControllerState.PHASE_FAULT for s in window), stood
        return
    assert all(s.phase != ControllerState.PHASE_FAULT for s in window), (
        f'{window[-1].message} (the sim stood still {stood * 1e3:.0f} ms)'
    )
    assert window[-1].phase == ControllerState.PHASE_FOLLOWING, window[-1].message
    assert abs(window[-1].error) < 20e-6, window[-1].error


def test_samples_behind_a_transport_backlog_are_not_answered_and_the_loop_rides_it_out(
    processes, ros_node
):
    """Real time, the default timeouts: the samples held 0.2 s on their way to the
    controller and then let out in order, two a sample (as a DDS reception does
    after a stall): answered, each answer would reach the valve older than
    command_max_age and be refused, and 100 refused answers latch FAULT (once on CI:
    "the valve has applied none of this controller's commands for 101 samples").
    Those samples are stepped but not answered, the valve holds its hold voltage
    meanwhile, and the loop goes on at the target."""
    from std_msgs.msg import Float64

    # at 500 Hz: the relay's extra hop (1-2 ms on a loaded CI machine) put the 1 kHz
    # design's answers 2 samples late, past what it tolerates, and it tripped before
    # the stimulus; at 500 Hz the same hop is within a sample
    _, _, states, diag = settled_realtime_graph(
        processes,
        ros_node,
        'pam_controller: loop',
        long_timeouts=False,
        relay_encoder=True,
        rate=500,
    )
    hold = ros_node.create_publisher(Float64, '/lag_relay/hold', 10)
    spin_until(ros_node, lambda: hold.get_subscription_count() > 0, 10, 'the relay')
    # (judged once samples have come for a while with no /clock in the graph)
    spin_until(ros_node, lambda: diag.get('late_samples_judged') == 'true', 10, 'judging')
    before = len(states)
    hold.publish(Float64(data=0.2))
    spin_until(
        ros_node, lambda: int(diag.get('late_samples_unanswered', 0)) > 30, 10, 'late samples'
    )
    # the valve on its hold voltage for ~0.4 s may let the mover drift past the
    # recovery band (then it is re-reached, as after a knock): settled again within 2 s
    spin_until(ros_node, lambda: len(states) > before + states_in(2.0), 10, '2 s of states after')
    window = states[before:]
    assert all(s.phase != ControllerState.PHASE_FAULT for s in window), window[-1].message
    assert window[-1].phase == ControllerState.PHASE_FOLLOWING, window[-1].message
    assert abs(window[-1].error) < 20e-6, window[-1].error
    log = processes.output('controller')
    said = r'\d+ encoder samples came up to \d+ ms later .* stepped, not answered'
    assert re.search(said, log), log


def test_a_stalled_host_is_ridden_out_and_a_dead_one_latches_fault(processes, ros_node):
    """Real time: the sim's process stopped (SIGSTOP) for 60 ms while the loop
    holds a target, as a loaded 2-core PC stalls a process now and then: the
    controller reports the gap and goes on (no FAULT, the mover still at the
    target); stopped for longer than encoder_fault_time: FAULT with the reason.
    encoder_fault_time is 1 s here, not the default 0.2 s, because the stimulus
    is this test process's own sleep, which on a loaded CI machine once
    overslept 60 ms by 250 ms: the behaviour under test is the threshold, not
    its default. command_ack_timeout is 1 s for the same reason: a 120 ms stall
    of the controller's own process on CI tripped that watchdog (tested on its
    own elsewhere) before the stimulus."""
    import signal

    sim, _, states, diag = settled_realtime_graph(processes, ros_node, 'pam_controller: loop')

    gaps_before = int(diag.get('encoder_gaps', 0))  # gaps while reaching count too
    before = len(states)
    stood = stop_for(sim, 0.06)  # the stimulus: how long the host stands still
    spin_until(
        ros_node, lambda: int(diag.get('encoder_gaps', 0)) > gaps_before, 10, 'the gap counted'
    )
    # the 0.6 s after the gap, not whatever came later: the 1 Hz diagnostics take up
    # to a second to count the gap
    spin_until(
        ros_node, lambda: len(states) > before + states_in(0.6), 10, '0.6 s of states after'
    )
    window = states[before : before + states_in(0.6)]
    assert all(s.phase != ControllerState.PHASE_FAULT for s in window), (
        f'{window[-1].message} (the sim stood still {stood * 1e3:.0f} ms)'
    )
    assert window[-1].phase == ControllerState.PHASE_FOLLOWING, window[-1].message
    assert abs(window[-1].error) < 20e-6, window[-1].error
    assert 'ridden out' in processes.output('controller')
    # the loop processes' DDS reception threads one priority below their loops (root on CI)
    for name in ('sim', 'controller'):
        reception = r'DDS reception threads \(dds\.shm\.\d+.*\): FIFO 49\n'
        assert os.geteuid() != 0 or re.search(reception, processes.output(name)), name
    # in real time as in lockstep controller_node takes the installed 1 kHz design
    assert '/config/controller.yaml' in processes.output('controller')

    # stopped for good, as a dead host: the FAULT and its reason are published while
    # the encoder is still silent (by the watchdog), not only once samples come back
    os.killpg(sim.pid, signal.SIGSTOP)
    try:
        spin_until(
            ros_node,
            lambda: states[-1].phase == ControllerState.PHASE_FAULT,
            10,
            'the FAULT published while the sim stands still',
        )
    finally:
        os.killpg(sim.pid, signal.SIGCONT)
    assert 'no encoder sample for' in states[-1].message
    assert 'encoder_fault_time' in states[-1].message
