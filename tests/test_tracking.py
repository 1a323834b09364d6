"""Tracking (issue 14): trajectories, the tracking controller offline, the
follow_trajectory action on the sim graph, pre-emption."""

import math
import os

import numpy as np
import pytest
from action_msgs.msg import GoalStatus
from conftest import controller_probe, ros2run, spin_until
from rclpy.action import ActionClient

from pam_controller import core
from pam_controller.calibration.tuning import with_values
from pam_controller.config import default_config_file, load_config
from pam_controller.loop import ControllerLoop
from pam_controller.trajectory import (
    Limits,
    TrajectoryError,
    TrajectorySpec,
    build_reference,
    point_to_point,
)
from pam_experiments.cli import tracking
from pam_experiments.offline import tracking as tracking_offline
from pam_experiments.protocols.tracking import CASES, smooth_random
from pam_msgs.action import FollowTrajectory
from pam_msgs.msg import PositionTarget, Trajectory
from pam_sim.params import PlantParams

LIMITS = Limits(-1e-3, 1e-3, 0.01, 0.2, 10.0, 600.0)


def test_a_point_to_point_move_keeps_its_limits_and_ends():
    x = point_to_point(0.0, 0.8e-3, 2e-3, 0.02, 1.0, 1000.0)
    v = np.diff(x) * 1000.0
    a = np.diff(v) * 1000.0
    assert x[0] == 0.0 and x[-1] == pytest.approx(0.8e-3, abs=1e-12)
    assert np.abs(v).max() <= 2e-3 * 1.001
    assert np.abs(a).max() <= 0.02 * 1.01
    assert np.abs(np.diff(a) * 1000.0).max() <= 1.0 * 1.05  # jerk-limited by the average


def test_a_sine_away_from_the_mover_gets_a_lead_in():
    spec = TrajectorySpec('sine', offset=0.3e-3, amplitude=50e-6, frequency=1.0, cycles=2)
    ref = build_reference(spec, 1000.0, 0.0, LIMITS)
    assert ref.lead_in > 0 and ref.x[0] == 0.0
    assert ref.x[ref.lead_in] == pytest.approx(0.3e-3)
    assert ref.duration == pytest.approx(2.0 + ref.lead_in / 1000.0, abs=2e-3)
    # from the offset itself: none
    assert build_reference(spec, 1000.0, 0.3e-3, LIMITS).lead_in == 0


@pytest.mark.parametrize(
    'spec, start, message',
    [
        (TrajectorySpec('samples', times=(0.0, 1.0, 1.0), positions=(0, 1e-4, 2e-4)), 0.0,
         'times must increase strictly: times[2]'),
        (TrajectorySpec('samples', times=(0.0, 1.0), positions=(0.0, 2e-3)), 0.0,
         'positions[1] 0.002 m is outside the working range'),
        (TrajectorySpec('samples', times=(0.0, 0.01), positions=(0.0, 5e-4)), 0.0,
         'velocity is 0.05 m/s, beyond tracking.max_velocity'),
        (TrajectorySpec('samples', times=(0.0, 1.0), positions=(0.0, math.nan)), 0.0,
         'must be finite'),
        (TrajectorySpec('samples'), 0.0, 'an empty trajectory'),
        (TrajectorySpec('samples', times=(0.0, 700.0), positions=(0.0, 1e-4)), 0.0,
         'more than tracking.max_duration 600 s'),
        (TrajectorySpec('sine', amplitude=500e-6, frequency=5.0, cycles=1), 0.0,
         "the sine's peak velocity 0.01571 m/s (amplitude x (2 pi f)) exceeds "
         'tracking.max_velocity 0.01 m/s: at 5 Hz the amplitude may be up to 0.000318 m, '
         'or at this amplitude the frequency up to 3.18 Hz'),
        (TrajectorySpec('sine', amplitude=100e-6, frequency=8.0, cycles=1), 0.0,
         'exceeds tracking.max_acceleration 0.2 m/s^2: at 8 Hz the amplitude may be up to '
         '7.92e-05 m'),
        (TrajectorySpec('ramp', end_position=5e-4), 0.0, 'a ramp needs its speed'),
        (TrajectorySpec('point_to_point', end_position=5e-4, max_velocity=1.0), 0.0,
         "max_velocity 1 m/s exceeds the controller's limit"),
        (TrajectorySpec('spiral'), 0.0, "kind 'spiral' is not one of"),
        # a step sampled at the speed limit: the cubic between the samples is 1.5x faster
        (TrajectorySpec('samples', times=(0.0, 1.0, 1.01, 2.0), positions=(0, 0, 1e-4, 1e-4)),
         0.0, 'between the samples the interpolated velocity reaches 0.015 m/s'),
    ],
)  # fmt: skip
def test_bad_trajectories_are_refused_with_the_reason(spec, start, message):
    with pytest.raises(TrajectoryError) as info:
        build_reference(spec, 1000.0, start, LIMITS)
    assert message in str(info.value)


def test_a_sampled_trajectory_is_smooth_between_its_samples():
    """A sine given as samples at 50 Hz: the 10 kHz reference's velocity and
    acceleration follow the sine's own (straight lines between the samples asked
    the feed-forward for an acceleration spike at every sample)."""
    t = np.arange(0.0, 2.0 + 1e-9, 0.02)
    w, amp = 2 * np.pi * 2.0, 100e-6
    spec = TrajectorySpec('samples', times=tuple(t), positions=tuple(amp * np.sin(w * t)))
    ref = build_reference(spec, 10000.0, 0.0, LIMITS)
    tt = np.arange(ref.x.size) / 10000.0
    assert np.abs(ref.v - amp * w * np.cos(w * tt)).max() < 0.1 * amp * w
    # straight lines: spikes of 100x the sine's peak acceleration; PCHIP: within 3x
    assert np.abs(ref.a).max() < 3.0 * amp * w * w
    assert np.abs(ref.x).max() <= amp * (1 + 1e-12)  # never beyond the samples


def test_a_trajectory_preempts_a_target_and_a_target_preempts_a_trajectory():
    cfg = load_config(default_config_file())
    loop = ControllerLoop(cfg, 1e-3)
    loop.apply_target(0.2e-3)
    run = loop.make_run(TrajectorySpec('ramp', end_position=0.5e-3, max_velocity=1e-3), 0.2e-3)
    loop.start_trajectory(run)
    for k in range(100):
        loop.on_sample((k + 1) * 1_000_000, 0.2e-3)
    assert loop.ctrl.target > 0.2e-3  # it moves with the reference
    loop.apply_target(-0.3e-3)
    assert loop.trajectory is None and run.result.outcome == 'preempted'
    assert loop.ctrl.target == -0.3e-3
    second = loop.make_run(TrajectorySpec('ramp', end_position=0.0, max_velocity=1e-3), 0.0)
    third = loop.make_run(TrajectorySpec('ramp', end_position=0.1e-3, max_velocity=1e-3), 0.0)
    loop.start_trajectory(second)
    loop.start_trajectory(third)
    assert second.result.outcome == 'preempted' and loop.trajectory is third


def test_trajectory_feedback_waits_for_the_interface_that_looks_on_a_timer():
    """The action's feedback is due every feedback_every samples and stays due
    until sent: the interface looks 100 times a second, not at every sample (a
    flag that lasted one sample was seen by chance, and a 4 s sine in lockstep
    sent no feedback at all)."""
    cfg = load_config(default_config_file())
    loop = ControllerLoop(cfg, 1e-3)
    run = loop.make_run(TrajectorySpec('ramp', end_position=0.5e-3, max_velocity=1e-3), 0.0)
    loop.start_trajectory(run)
    for k in range(105):
        loop.on_sample((k + 1) * 1_000_000, 0.0)
    assert run.feedback_due  # due at the 100th sample, still due five samples on
    run.feedback_due = False  # the interface sent it
    for k in range(105, 150):
        loop.on_sample((k + 1) * 1_000_000, 0.0)
    assert not run.feedback_due


@pytest.fixture(scope='module')
def protocol():
    return tracking_offline.run_protocol(
        PlantParams.default(),
        10000.0,
        cases=['ramp_1mm/s', 'sine_500um_0.5Hz', 'p2p_0.5mm', 'sine_100um_5Hz', 'multisine_4.7Hz'],
    )


def test_offline_tracking_beats_pid_on_a_ramp_and_a_sine_and_ends_below_1um(protocol):
    by = {(r.case, r.variant): r for r in protocol}
    for case in ('ramp_1mm/s', 'sine_500um_0.5Hz'):
        track, pid = by[case, 'tracking'], by[case, 'pid']
        assert track.rms_um * 2.0 < pid.rms_um, (case, track.rms_um, pid.rms_um)
        assert not track.faulted
        # the positioning controller fed targets cannot follow at all
        assert by[case, 'positioning'].rms_um > 5.0 * track.rms_um
    for case in ('ramp_1mm/s', 'sine_500um_0.5Hz', 'p2p_0.5mm'):
        assert by[case, 'tracking'].final_um < 1.0, case
    assert set(protocol[0].record()) >= {'case', 'variant', 'rms_um', 'max_um', 'final_um'}


def test_the_action_follows_a_sine_on_the_sim_graph_and_reports_its_errors(processes, ros_node):
    processes.start('sim', ros2run('pam_sim', 'sim_node'))
    processes.start(
        'controller',
        ros2run('pam_controller', 'controller_node', '--ros-args', '-p', 'use_sim_time:=true'),
    )
    states, _ = controller_probe(ros_node, 'the graph to run')
    client = ActionClient(ros_node, FollowTrajectory, 'follow_trajectory')
    spin_until(ros_node, client.server_is_ready, 60, 'the follow_trajectory server')
    bad = Trajectory(kind='sine', amplitude=500e-6, frequency=5.0, cycles=1.0)
    send = client.send_goal_async(FollowTrajectory.Goal(trajectory=bad))
    spin_until(ros_node, send.done, 20, 'the refusal')
    refused = send.result().get_result_async()
    spin_until(ros_node, refused.done, 20, 'the refusal\'s result')
    # the client is told why, in the result (a rejected goal could carry no reason)
    assert refused.result().status == GoalStatus.STATUS_ABORTED
    r = refused.result().result
    assert not r.success and r.message.startswith('refused: ') and "peak velocity" in r.message
    spin_until(ros_node, lambda: "sine's peak velocity" in states[-1].message, 10, 'the reason')

    sine = Trajectory(kind='sine', amplitude=100e-6, frequency=1.0, cycles=2.0, hold_time=2.0)
    feedback = []
    send = client.send_goal_async(
        FollowTrajectory.Goal(trajectory=sine), feedback_callback=lambda f: feedback.append(f)
    )
    spin_until(ros_node, send.done, 20, 'goal acceptance')
    assert send.result().accepted
    result = send.result().get_result_async()
    spin_until(ros_node, result.done, 180, 'the result')
    r = result.result().result
    assert r.success, r.message
    # 1 kHz through the graph, lockstep: offline the same sine at 1 kHz tracks to a few um
    assert 0.0 < r.rms_error < 20e-6 and r.max_error < 60e-6
    assert abs(r.final_error) < 2e-6
    assert r.duration == pytest.approx(2.0, abs=0.1)
    assert feedback and feedback[-1].feedback.progress > 0.5

    # pre-emption: a target during a trajectory ends it, with the reason
    ramp = Trajectory(kind='ramp', end_position=0.5e-3, max_velocity=0.5e-3)
    send = client.send_goal_async(FollowTrajectory.Goal(trajectory=ramp))
    spin_until(ros_node, send.done, 20, 'the ramp')
    result = send.result().get_result_async()
    pub = ros_node.create_publisher(PositionTarget, '/pam/target', 10)
    spin_until(ros_node, lambda: states[-1].target > 0.05e-3, 30, 'the ramp to move')
    pub.publish(PositionTarget(position=-0.2e-3))
    spin_until(ros_node, result.done, 30, 'the pre-empted result')
    r = result.result().result
    assert not r.success and 'preempted by /pam/target' in r.message


def test_the_hosted_controller_follows_a_ramp_through_the_same_action(processes, ros_node):
    """controller:=hosted on sim_node (lockstep): the same action, served beside the
    plant's loop."""
    processes.start(
        'sim', ros2run('pam_sim', 'sim_node', '--ros-args', '-p', 'controller:=hosted')
    )
    controller_probe(ros_node, 'the hosted loop')
    client = ActionClient(ros_node, FollowTrajectory, 'follow_trajectory')
    spin_until(ros_node, client.server_is_ready, 60, 'the follow_trajectory server')
    ramp = Trajectory(kind='ramp', end_position=0.4e-3, max_velocity=1e-3, hold_time=2.0)
    send = client.send_goal_async(FollowTrajectory.Goal(trajectory=ramp))
    spin_until(ros_node, send.done, 20, 'goal acceptance')
    assert send.result().accepted
    result = send.result().get_result_async()
    spin_until(ros_node, result.done, 120, 'the result')
    r = result.result().result
    assert r.success, r.message
    assert r.rms_error < 10e-6 and abs(r.final_error) < 1e-6


def test_a_5hz_sine_and_a_multisine_are_tracked_within_5_percent_by_the_dynamic_feed_forward(
    protocol,
):
    """Beyond 1 Hz the valve and pressure dynamics decide: with the inverse
    identified open loop (0.25-20 Hz) the 100 um 5 Hz sine is followed within 5 %
    of its amplitude (RMS) at 10 kHz, the multisine to 4.7 Hz within 5 % of its
    peak, both 3x or more below the PID."""
    by = {(r.case, r.variant): r for r in protocol}
    sine, multi = by['sine_100um_5Hz', 'tracking'], by['multisine_4.7Hz', 'tracking']
    assert sine.rms_um < 0.05 * 100.0, sine.rms_um
    peak = max(abs(p) for p in CASES['multisine_4.7Hz'].positions) * 1e6
    assert multi.rms_um < 0.05 * peak, (multi.rms_um, peak)
    for r in (sine, multi):
        assert not r.faulted and r.final_um < 1.0
        assert 3.0 * r.rms_um < by[r.case, 'pid'].rms_um, (r.case, r.rms_um)


@pytest.mark.parametrize('seed', range(6))
def test_random_smooth_trajectories_within_the_limits_are_tracked(seed):
    """A property over drawn trajectories (seeded; 0.2-5 Hz content, up to 0.5 mm
    and half the velocity and acceleration limits, from rest back to rest),
    offline at 10 kHz: no trip, within 5 % of the path's reach (RMS), 3x below the
    PID, and the hold ends below 1 um."""
    spec = smooth_random(1000 + seed, reach=0.5e-3, top_frequency=5.0)
    track, pid = (
        tracking_offline.run_case(
            PlantParams.default(),
            load_config(default_config_file(1e4), variant),
            f'random_{seed}',
            spec,
            1e4,
            'track',
        )
        for variant in ('proposed', 'pid')
    )
    reach = max(abs(p) for p in spec.positions) * 1e6
    assert not track.faulted and track.final_um < 1.0, track.record()
    assert track.rms_um < 0.05 * reach, (track.rms_um, reach)
    assert 3.0 * track.rms_um < pid.rms_um, (track.rms_um, pid.rms_um)


def test_the_tracking_trials_pick_the_shares_that_do_not_trip_with_the_delay_margin():
    """The look with the lowest worst RMS among those that never trip wins, if it
    also holds one sample more of delay; a winner that trips there gives the
    fallback (no Ka, half Kd), and the lines say so."""
    from pam_controller.calibration.tuning import TRACKING_LOOKS, tune_tracking

    base = load_config(default_config_file())

    def runner(margin_trips):
        def run(config, rate, extra_delay=0.0):  # full Kd trips; half of it, less Ka best
            ka, kd = config.tracking.ka_scale, config.tracking.kd_scale
            tripped = kd > 0.75 or (extra_delay > 0 and margin_trips)
            return [('ramp', 1e-6 * (3.0 + abs(ka - 0.25) * 4), tripped)]

        return run

    quiet = dict(progress=lambda _: None, margin_delay=1.0)
    values, lines = tune_tracking(base, runner(False), [1000.0], **quiet)
    # the RMS does not depend on the Ki share here: one raised share looked at, kept at 1
    assert values == {
        'tracking.ka_scale': 0.25,
        'tracking.kd_scale': 0.5,
        'tracking.ki_scale': 1.0,
    }
    assert 'trips' in lines[0] and len(lines) == len(TRACKING_LOOKS) + 2
    assert 'tracking margin (+1 sample of delay)' in lines[-1]
    values, lines = tune_tracking(base, runner(True), [1000.0], **quiet)
    assert values == {
        'tracking.ka_scale': 0.0,
        'tracking.kd_scale': 0.5,
        'tracking.ki_scale': 1.0,
    }
    assert 'the fallback' in lines[-1]


@pytest.mark.graph
def test_the_tracking_protocol_through_the_hosted_graph_is_recorded_and_judged(tmp_path):
    """`make tracking ARGS="--graph --hosted"` (lockstep, 1 kHz, two cases): every
    sample in the bags, the runs judged from them as the action judged them, the
    tracking controller ahead of the PID following the same reference, and the
    positioning controller fed the reference as stamped targets far behind both."""
    import json
    import subprocess
    import sys

    out = tmp_path / 'graph'
    proc = subprocess.run(
        [
            sys.executable, '-m', 'pam_experiments.cli.tracking', '--graph', '--hosted',
            '--rate', '1000', '--cases', 'sine_100um_1Hz,ramp_0.5mm/s',
            '--variants', 'tracking,pid,positioning', '--out', str(out),
            '--json', str(tmp_path / 'r.json'),
        ],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.count('lost (sequence gaps): /pam/samples 0 of') == 3, proc.stdout
    records = json.loads((tmp_path / 'r.json').read_text())
    by = {(r['case'], r['variant']): r for r in records}
    cases = ('sine_100um_1Hz', 'ramp_0.5mm/s')
    assert set(by) == {(c, v) for c in cases for v in ('tracking', 'pid', 'positioning')}
    for r in records:
        if r['variant'] != 'positioning':
            # the bag's judgement is the controller's own, sample for sample
            assert r['action_rms_um'] == pytest.approx(r['rms_um'], rel=0.02, abs=0.02), r
    for case in cases:
        # the positioning controller fed the reference as targets: judged from its
        # bag against the reference, and far behind the tracking controller
        assert by[case, 'positioning']['rms_um'] > 5.0 * by[case, 'tracking']['rms_um']
    for case in ('sine_100um_1Hz', 'ramp_0.5mm/s'):
        assert 3.0 * by[case, 'tracking']['rms_um'] <= by[case, 'pid']['rms_um'], case
        assert by[case, 'tracking']['final_um'] < 1.0, case
    assert by['sine_100um_1Hz', 'tracking']['phase_lag_deg'] is not None
    assert len(list((out / 'figures').glob('*.png'))) == 2
    # the same bags judged again later (as a rig's would be): the same records
    again = tmp_path / 'again.json'
    bags = [str(b) for b in (out / 'bags').iterdir() if b.is_dir()]
    assert (
        tracking.main(['--analyze', *bags, '--out', str(tmp_path / 'a'), '--json', str(again)])
        == 0
    )
    assert json.loads(again.read_text()) == records


def test_the_tracking_runner_refuses_an_unknown_case_at_start_up(processes):
    proc = processes.start(
        'runner',
        ros2run('pam_experiments', 'tracking_runner', '--ros-args', '-p', "cases:=['sine_1m']"),
    )
    assert proc.wait(timeout=60) == 2
    out = processes.output('runner')
    assert 'refusing to start' in out and "'sine_1m'" in out and 'sine_100um_1Hz' in out


def test_an_answer_delay_reaches_the_tracking_runs_offline():
    """The tracking case runs through positioning's kernel, so its delay probe
    applies: a 1 kHz loop whose answers come 0.75 sample late (the external graph
    here) tracks the same sine worse than one answering at once."""
    from pam_controller.config import default_config_file, load_config
    from pam_experiments.protocols.tracking import CASES

    cfg = load_config(default_config_file(1000.0), 'proposed')
    plant = PlantParams.default()
    spec = CASES['sine_100um_1Hz']
    at_once = tracking_offline.run_case(plant, cfg, 'sine_100um_1Hz', spec, 1000.0, 'track')
    late = tracking_offline.run_case(
        plant, cfg, 'sine_100um_1Hz', spec, 1000.0, 'track', extra_delay=0.75
    )
    assert at_once.rms_um < late.rms_um < 10 * at_once.rms_um


def test_a_run_that_tripped_at_the_end_of_the_bag_is_judged_not_dropped():
    """The last case trips and the runner stops the bag with it, before the
    reference's length: the analysis judges it (FAULT, what there is of the
    reference, no final error, never settled) instead of leaving it out."""
    from types import SimpleNamespace

    from pam_experiments.protocols.tracking import runs_from_bag, spec_record

    rate, start = 1000.0, 0.0
    spec = TrajectorySpec('ramp', end_position=0.5e-3, max_velocity=1e-3)
    ref = build_reference(spec, rate, start, LIMITS)
    n_pre, n_run = 1000, 300  # tripped 0.3 s into a 0.5 s reference
    x_loop = np.concatenate([np.full(n_pre, start), ref.x[:n_run]])
    t = np.arange(x_loop.size) / rate
    label = dict(case='ramp_0.5mm', run=0, variant='tracking')
    data = SimpleNamespace(
        target_t=t,
        target_x=x_loop,
        encoder_t=t,
        encoder_x=x_loop - 2e-6,  # 2 um behind throughout
        events=[
            dict(event='trajectory_start', t=t[n_pre], spec=spec_record(spec), start=start,
                 limits=LIMITS.__dict__, mode='trajectory', **label),
            dict(event='case_end', t=t[-1], message='fault: FAULT: following error', **label),
        ],
    )  # fmt: skip
    (run,) = runs_from_bag(data)
    assert run.faulted and run.settle_s == -1.0
    assert run.rms_um == pytest.approx(2.0, abs=0.01)
    assert math.isnan(run.final_um)


def test_a_run_that_tripped_in_the_approach_is_counted_as_faulted():
    """A trip on the way to a case's start: no reference was followed, but the
    run stays in the table as FAULT (not dropped, not a figure) and its JSON
    record has no figures, while the other runs are judged as usual."""
    from types import SimpleNamespace

    from pam_experiments.protocols.tracking import runs_from_bag, spec_record, table

    rate, start = 1000.0, 0.0
    spec = TrajectorySpec('ramp', end_position=0.5e-3, max_velocity=1e-3)
    ref = build_reference(spec, rate, start, LIMITS)
    x_loop = np.concatenate([np.full(1000, start), ref.x, np.full(1000, ref.x[-1])])
    t = np.arange(x_loop.size) / rate
    ok = dict(case='ramp_0.5mm', run=0, variant='tracking')
    tripped = dict(case='p2p_1mm', run=0, variant='tracking')
    data = SimpleNamespace(
        target_t=t,
        target_x=x_loop,
        encoder_t=t,
        encoder_x=x_loop,
        events=[
            dict(event='trajectory_start', t=t[1000], spec=spec_record(spec), start=start,
                 limits=LIMITS.__dict__, mode='trajectory', **ok),
            dict(event='case_end', t=t[-1], message='done', **ok),
            dict(event='case_end', t=t[-1], approach=True,
                 message='fault: FAULT: following error (in the approach)', **tripped),
        ],
    )  # fmt: skip
    runs = {r.case: r for r in runs_from_bag(data)}
    assert not runs['ramp_0.5mm'].faulted and runs['ramp_0.5mm'].rms_um < 0.01
    assert runs['p2p_1mm'].faulted and runs['p2p_1mm'].record()['rms_um'] is None
    text = table(list(runs.values()), 'tracking')
    assert 'tripped before the reference' in text and 'FAULT' in text


def test_half_kd_while_tracking_keeps_a_delayed_loop_from_oscillating():
    """The half-sample 1 kHz design, its answers 1.5 samples late (its own half
    sample and the delay margin's one): with full Kd while the mover slides the
    move oscillates and trips; with the Kd share calibrate chooses it tracks to
    a few um. Holding (no trajectory), the share does not act."""
    base = load_config(
        os.path.join(os.path.dirname(default_config_file()), 'controller_1000hz_half_sample.yaml')
    )
    plant, spec = PlantParams.default(), CASES['p2p_0.5mm']
    results = {}
    for kd_scale in (1.0, 0.5):
        cfg = with_values(base, {'tracking.kd_scale': kd_scale})
        results[kd_scale] = tracking_offline.run_case(
            plant, cfg, 'p2p_0.5mm', spec, 1000.0, 'track', extra_delay=1.5
        )
        assert cfg.vector(1e-3)[core.C_KD_TRACK] == kd_scale
    assert results[1.0].faulted
    assert not results[0.5].faulted and results[0.5].rms_um < 5.0
