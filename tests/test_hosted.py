"""The controller hosted inside sim_node (controller:=hosted), and one owner of the valve."""

import subprocess
import sys

import numpy as np
import pytest
from conftest import collect_diagnostics, controller_probe, ros2run, spin_until, with_params

from pam_common.node import PAM_QOS
from pam_msgs.msg import ControllerState, PositionTarget, ValveCommand

pytestmark = pytest.mark.graph


def stamp_s(msg):
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9


def start_sim(processes, *params):
    """sim_node with these parameters (name:=value)."""
    args = [w for p in params for w in ('-p', p)]
    return processes.start('sim', ros2run('pam_sim', 'sim_node', '--ros-args', *args))


def settle_on_target(node, target, seconds=3.0, timeout=60):
    """Command a target once the loop runs; return (states, sample time it took)."""
    states, pub = controller_probe(node, 'the hosted loop')
    pub.publish(PositionTarget(position=target))
    spin_until(node, lambda: states[-1].target == target, 10, 'the target')
    start = stamp_s(states[-1])
    spin_until(
        node, lambda: stamp_s(states[-1]) > start + seconds, timeout, f'{seconds} s of sample time'
    )
    return states, start


def test_a_target_settles_below_1um_on_the_hosted_sim_in_real_time_at_10khz(processes, ros_node):
    """The issue's done-when: real time, 10 kHz, the controller hosted. A stall of
    this machine delays samples, never changes the physics (the loop catches up),
    so the figure is judged over the last second of three after the target."""
    start_sim(processes, 'clock_mode:=realtime', 'rate:=10000.0', 'controller:=hosted')
    diag = collect_diagnostics(ros_node, 'pam_sim: plant')
    states, start = settle_on_target(ros_node, 0.3e-3)
    window = [s for s in states if s.target == 0.3e-3 and stamp_s(s) > start + 2.0]
    errors = np.abs([s.error for s in window])
    assert window[-1].phase == ControllerState.PHASE_FOLLOWING
    assert len(window) > 50  # 100 Hz live state
    assert errors.max() < 1e-6, errors.max()
    # the default loop is the compiled one, and the ring lost nothing on the way out
    spin_until(ros_node, lambda: 'hosted_loop' in diag, 10, 'the diagnostics')
    assert diag['hosted_loop'] == 'compiled' and diag['ring_lost_samples'] == '0'


def test_hosted_lockstep_gives_the_librarys_numbers_sample_for_sample(tmp_path):
    """The main job hosted in lockstep against the offline batch (the library):
    the same seed gives the same encoder samples, every one of the run."""
    from pam_controller.config import default_config_file, load_config
    from pam_experiments.offline.closed_loop import run_positioning
    from pam_recording.bag import read_bag
    from pam_sim.params import PlantParams

    out = tmp_path / 'job'
    proc = subprocess.run(
        [
            sys.executable,
            '-m',
            'pam_experiments.cli.positioning',
            '--hosted',
            '--variants',
            'proposed',
            '--targets',
            '0.3',
            '--runs',
            '1',
            '--out',
            str(out),
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert 'lost (sequence gaps): /pam/samples 0 of' in proc.stdout
    data = read_bag(out / 'bags' / 'proposed')
    # the runs begin once the recorder holds the first event and receives the
    # samples (a sim at 10x real time ran a whole run before a late recorder matched)
    assert [e['event'] for e in data.events][:2] == ['ready', 'run_start']
    t0 = next(e['t'] for e in data.events if e['event'] == 'run_start')
    assert data.encoder_t[0] < t0
    k0 = int(np.searchsorted(data.encoder_t, t0 - 1e-7))
    graph = data.encoder_x[k0 : k0 + 5000]
    assert np.all(np.diff(data.encoder_seq) == 1)  # no sample lost
    lib = run_positioning(
        PlantParams.default(),
        load_config(default_config_file()),
        [0.3e-3],
        [0],
        sample_rate=1000.0,
        trace_decimate=1,
    )
    assert np.array_equal(graph, lib.traces[0][:5000, 1])


def test_an_unstable_hosted_gain_trips_and_holds_the_valve_safe(processes, ros_node, tmp_path):
    from conftest import without_chatter_recovery

    # the chatter recovery off: it would take the unstable loop back to reaching
    config = without_chatter_recovery(tmp_path)
    start_sim(
        processes,
        'controller:=hosted',
        'hosted.proposed.kd:=0.6',
        f'controller_config:={config}',
    )
    states, pub = controller_probe(ros_node, 'the hosted loop')
    pub.publish(PositionTarget(position=0.3e-3))
    spin_until(ros_node, lambda: states[-1].phase == ControllerState.PHASE_FAULT, 60, 'the trip')
    assert 'following error' in states[-1].message or 'not decaying' in states[-1].message
    assert states[-1].voltage == 0.0
    # and the node's terminal says so, with the reason
    spin_until(
        ros_node,
        lambda: states[-1].message in processes.output('sim'),
        10,
        'the trip in the node\'s log',
    )
    # a target is refused until the fault is cleared
    pub.publish(PositionTarget(position=0.1e-3))
    spin_until(
        ros_node,
        lambda: 'FAULT' in states[-1].message and states[-1].rejected_targets,
        10,
        'the refusal',
    )


def test_a_second_controller_is_refused_and_told_why(processes, ros_node):
    """One owner of the valve: the first controller claims it; a second one's
    commands are refused, counted on /diagnostics, and its state says why."""
    processes.start('sim', ros2run('pam_sim', 'sim_node'))
    processes.start(
        'first',
        ros2run('pam_controller', 'controller_node', '--ros-args', '-p', 'use_sim_time:=true'),
    )
    diag = collect_diagnostics(ros_node, 'pam_sim: plant')
    spin_until(
        ros_node,
        lambda: diag.get('valve_owner') == '/controller_node',
        60,
        'the first controller to claim the valve',
    )
    processes.start(
        'second',
        ros2run(
            'pam_controller',
            'controller_node',
            '--ros-args',
            '-p',
            'use_sim_time:=true',
            '-r',
            '__node:=second_controller',
        ),
    )
    states = []
    ros_node.create_subscription(
        ControllerState,
        '/pam/controller_state',
        lambda m: states.append(m) if m.message.startswith('ignored') else None,
        PAM_QOS,
    )
    spin_until(ros_node, lambda: states, 60, "the second controller's state")
    assert "'/controller_node'" in states[-1].message
    spin_until(ros_node, lambda: int(diag.get('refused_foreign', 0)) > 0, 30, 'the count')
    # a stray publisher with another source is refused as well
    stray = ros_node.create_publisher(ValveCommand, '/pam/valve_command', PAM_QOS)
    n = int(diag['refused_foreign'])
    ros_node.create_timer(0.01, lambda: stray.publish(ValveCommand(voltage=1.0, source='stray')))
    spin_until(ros_node, lambda: int(diag['refused_foreign']) > n + 5, 30, 'stray refusals')
    assert diag['valve_owner'] == '/controller_node'


@pytest.mark.parametrize('signal_name', ['SIGINT', 'SIGTERM'])
def test_a_signal_at_any_moment_ends_the_nodes_cleanly(processes, ros_node, signal_name):
    """Ctrl-C or SIGTERM while a real-time hosted loop and an external controller
    run: every node exits 0, with no traceback."""
    import os
    import signal

    sim = start_sim(processes, 'clock_mode:=realtime', 'controller:=hosted')
    ctl = processes.start('controller', ros2run('pam_controller', 'controller_node'))
    settle_on_target(ros_node, 0.2e-3, seconds=0.5)
    for name, proc in (('sim', sim), ('controller', ctl)):
        os.killpg(proc.pid, getattr(signal, signal_name))
        assert proc.wait(timeout=20) == 0, processes.output(name)
        assert 'Traceback' not in processes.output(name), processes.output(name)


def test_a_disturbance_force_on_the_sim_pushes_the_mover(processes, ros_node):
    """/pam/disturbance (std_msgs/Float64, N) on sim_node: a 200 N push while idle
    at the valve's centre moves the mover by more than 10 um."""
    from std_msgs.msg import Float64

    from pam_msgs.msg import EncoderSample

    processes.start(
        'sim', ros2run('pam_sim', 'sim_node', '--ros-args', '-p', 'clock_mode:=realtime')
    )
    samples = []
    ros_node.create_subscription(EncoderSample, '/pam/encoder', samples.append, PAM_QOS)
    pub = ros_node.create_publisher(Float64, '/pam/disturbance', 10)
    spin_until(
        ros_node, lambda: len(samples) > 100 and pub.get_subscription_count() > 0, 60, 'samples'
    )
    x0 = samples[-1].position
    pub.publish(Float64(data=200.0))
    spin_until(ros_node, lambda: abs(samples[-1].position - x0) > 10e-6, 20, 'the push')


def test_a_knock_on_the_hosted_loop_in_real_time_is_recovered(processes, ros_node):
    """The knock recovery on the graph, in real time: the hosted 1 kHz design
    holds 0.3 mm, a 10 N push on the mover of some 20-80 ms (/pam/disturbance
    on and off) moves it beyond recovery_band, and the loop re-reaches and
    holds the target again, with no FAULT; the state says it recovered."""
    import time

    from std_msgs.msg import Float64

    from pam_msgs.msg import ControllerState, PositionTarget

    processes.start(
        'sim',
        with_params(
            'pam_sim',
            'sim_node',
            'clock_mode:=realtime',
            'controller:=hosted',
            'live_rate:=1000.0',
        ),
    )
    states, target = controller_probe(ros_node, 'the hosted loop', min_states=10)
    push = ros_node.create_publisher(Float64, '/pam/disturbance', 10)
    spin_until(ros_node, lambda: push.get_subscription_count() > 0, 30, 'the disturbance input')
    target.publish(PositionTarget(position=0.3e-3))
    spin_until(ros_node, lambda: states[-1].target == 0.3e-3, 10, 'the target')
    start = len(states)
    spin_until(ros_node, lambda: len(states) > start + 3000, 60, '3 s of holding')
    assert states[-1].phase == ControllerState.PHASE_FOLLOWING, states[-1].message
    # a knock: 10 N on, then off; how long it acts depends on how the machine
    # schedules the two messages, so it is made longer until it moved the
    # mover beyond the 20 um recovery_band (the loop rejects a short one)
    for pause in (0.02, 0.04, 0.08):
        knocked = len(states)
        push.publish(Float64(data=10.0))
        time.sleep(pause)  # the push's length (the wall clock is the point here)
        push.publish(Float64(data=0.0))
        spin_until(ros_node, lambda n=knocked: len(states) > n + 300, 30, 'the knock')
        if max(abs(s.error) for s in states[knocked:]) > 25e-6:
            break
        spin_until(ros_node, lambda n=knocked: len(states) > n + 1000, 30, 'settling again')
    assert max(abs(s.error) for s in states[knocked:]) > 25e-6, 'no knock moved the mover'
    spin_until(ros_node, lambda n=knocked: len(states) > n + 3000, 60, '3 s after the knock')
    after = states[knocked:]
    assert any(s.message.startswith('recovered:') for s in after), states[-1].message
    assert all(s.phase != ControllerState.PHASE_FAULT for s in after), states[-1].message
    errors = np.abs([s.error for s in after[-500:]])
    assert np.median(errors) < 1e-6, (np.median(errors), errors.max())
