"""The design procedure (section 3.2): fits, the plan, offline and through the graph."""

import numpy as np
import pytest
import yaml
from conftest import ros2run, spin_until

from pam_controller.calibration.design import analyse, base_parameters, controller_yaml
from pam_controller.calibration.fitting import (
    FitError,
    fit_compensator,
    fit_cpv,
    fit_feedforward,
    fit_motion_feedforward,
    isotonic_increasing,
)
from pam_controller.calibration.plan import QUICK, CalibrationPlan, PlanPlayer
from pam_controller.config import load_config
from pam_experiments.cli.calibrate import run_offline
from pam_experiments.offline.closed_loop import run_positioning
from pam_sim.params import PlantParams

TARGETS = np.array([-1.0, -0.5, 0.0, 0.3, 0.5, 0.7, 1.0]) * 1e-3


def test_isotonic_fit_is_monotone_and_keeps_a_monotone_input():
    y = np.array([0.0, 2.0, 1.0, 3.0, 2.5, 4.0])
    fit = isotonic_increasing(y)
    assert np.all(np.diff(fit) >= 0) and fit.sum() == pytest.approx(y.sum())
    assert np.array_equal(isotonic_increasing(np.arange(5.0)), np.arange(5.0))


def test_feedforward_drops_saturated_ends_and_refuses_a_flat_map():
    u = np.linspace(-1.5, 1.5, 31)
    x = 1e-3 * np.tanh(2 * u)  # saturating both ways
    fit = fit_feedforward(u, x, x, 1e-7)
    assert fit.voltage.min() > -1.5 and fit.voltage.max() < 1.5
    assert np.all(np.diff(fit.position) > 0)
    with pytest.raises(FitError, match='saturated'):
        fit_feedforward(u, np.sign(u) * 1e-3, np.sign(u) * 1e-3, 1e-7)
    with pytest.raises(FitError, match='at least'):
        fit_feedforward(u[:3], x[:3], x[:3], 1e-7)


def test_feedforward_warns_when_the_map_is_not_monotone():
    u = np.linspace(-1.0, 1.0, 21)
    x = 1e-3 * u
    x[10] = x[9] - 5e-6  # 50 counts below the stair before
    fit = fit_feedforward(u, x, x, 1e-7)
    assert any('not monotone' in w for w in fit.warnings)


def test_cpv_refuses_crossed_valves():
    u = np.linspace(-1, 1, 11)
    with pytest.raises(FitError, match='crossed'):
        fit_cpv(u, -4e5 * u, (-1, 1))
    g = fit_cpv(u, 4e5 * u, (-1, 1))
    assert g.gain == pytest.approx(2.5e-6) and g.residual_rms == pytest.approx(0.0, abs=1e-6)


def test_compensator_refuses_sinusoids_that_never_moved_the_mover():
    with pytest.raises(FitError, match='larger amplitudes'):
        fit_compensator([0.0, 0.0, 1e-7, 0.0], [500.0, 900.0, 1500.0, 1900.0], 1e-7)
    x = np.array([0.0, 5e-6, 10e-6, 20e-6, 40e-6])
    d = fit_compensator(x, 4e8 * x + 2000.0, 1e-7)
    assert d.slope == pytest.approx(4e8) and d.dead_zone == pytest.approx(2000.0)


def test_the_motion_fit_recovers_a_known_valve_to_position_inverse():
    """A rig whose voltage beyond S is 300 V/m of creep deflection (0.3 s), 30 V/(m/s)
    and 0.15 V/(m/s^2), measured with a 0.1 um encoder at 10 kHz over the plan's
    sinusoids: the fit gives those back, and the creep time from its grid."""
    rate, kc, tau, kv, ka = 1e4, 300.0, 0.3, 30.0, 0.15
    plan = CalibrationPlan()
    pole = np.exp(-1.0 / (rate * tau))
    recordings = []
    for e in plan.experiments(rate):
        if e.kind != 'motion':
            continue
        w = 2 * np.pi * e.frequency
        t = np.arange(e.u.size) / rate
        amp = 0.4 / abs(463.0 + kc * 1j * w * tau / (1 + 1j * w * tau) + kv * 1j * w - ka * w**2)
        x = amp * np.sin(w * t)
        slow = np.empty_like(x)
        acc_slow = 0.0
        for i, xi in enumerate(x):  # the controller's own low-pass, from rest at 0
            acc_slow = pole * acc_slow + (1 - pole) * xi
            slow[i] = acc_slow
        u = 463.0 * x + kc * (x - slow) + kv * amp * w * np.cos(w * t) - ka * w**2 * x
        recordings.append((rate, u, np.round(x / 1e-7) * 1e-7, e.frequency))
    fit = fit_motion_feedforward(recordings, lambda x: 463.0 * x)
    assert fit.creep_time == tau
    assert fit.creep_gain == pytest.approx(kc, rel=0.05)
    assert fit.velocity_gain == pytest.approx(kv, rel=0.05)
    assert fit.acceleration_gain == pytest.approx(ka, rel=0.05)
    assert fit.r2 > 0.99 and not fit.warnings
    assert fit.frequencies == tuple(f for f, _ in plan.motion_sines)
    with pytest.raises(FitError, match='no motion sinusoid'):
        fit_motion_feedforward([], lambda x: x)


def test_a_plan_beyond_its_voltage_limit_is_refused():
    with pytest.raises(ValueError, match='beyond its voltage_limit'):
        CalibrationPlan(max_voltage=2.5, voltage_limit=2.0)


def test_the_player_stops_at_the_position_limit_safe_and_keeps_what_it_measured():
    plan = CalibrationPlan(**{**QUICK, 'position_limit': 0.5e-3})
    player = PlanPlayer(plan, 100.0)
    x = 0.0
    while not player.finished:
        u = player.command(x)
        # a rig that follows the staircase within the limit (0.3 mm at 1.5 V),
        # then runs away in the first sinusoid
        x = 0.2e-3 * u if player.k == 0 else 1e-3
    assert 'beyond the limit' in player.stopped and '"sine' in player.stopped
    assert player.command(x) == 0.0  # the safe command from now on
    kept = player.recordings()
    staircase = player.experiments[0]
    assert [e.name for e, _ in kept] == [staircase.name]  # the complete experiment, only
    rec = kept[0][1]
    assert rec.x.size == staircase.u.size
    assert np.allclose(rec.x[:-1], 0.2e-3 * staircase.u[:-1])  # each sample answers its command


def test_an_experiment_a_stall_spoiled_is_measured_again_then_kept():
    """A late answer (the host stalled) spoils the experiment being measured: it
    starts again, and its recording is the clean run only; an experiment spoiled
    more than max_repeats times is kept as measured, and said so, rather than
    losing the whole plan on a loaded host."""
    plan = CalibrationPlan(**QUICK)
    player = PlanPlayer(plan, 100.0, max_repeats=2)
    first = player.experiments[0]
    for _ in range(first.u.size // 2):
        player.command(1e-4)
    assert player.repeat('a stall') and player.i == 0 and player.k == 0
    while player.k == 0:
        player.command(2e-4)
    rec = player.recordings()[0][1]
    assert rec.x.size == first.u.size and np.all(rec.x == 2e-4)  # the clean run only
    assert player.repeat('a stall') and player.repeat('a stall')  # the second sine, twice
    assert not player.repeat('a third stall') and player.k == 1  # kept from now on
    assert player.repeated[-1].startswith(f'"{player.experiments[1].name}" kept')
    assert player.repeats == {first.name: 1, player.experiments[1].name: 3}


def calibrated(plant, quick=True):
    plan = CalibrationPlan(**QUICK) if quick else CalibrationPlan()
    result = analyse(plan, run_offline(plant, plan), plant.encoder_resolution)
    return result, plan


def table2_errors(plant, config, targets=TARGETS, n=3):
    """max |error| over 3-5 s, runs (n per target) x targets, 10 kHz."""
    r = run_positioning(plant, config, np.repeat(targets, n), np.tile(np.arange(n), targets.size))
    return r.max_abs_error.reshape(-1, n)


def test_calibrating_the_default_sim_gives_a_controller_that_positions(tmp_path):
    plant = PlantParams.default()
    result, plan = calibrated(plant, quick=False)
    assert 0.3e9 < result.compensator_slope < 0.5e9 and 1000 < result.compensator_step < 3000
    path = tmp_path / 'controller.yaml'
    path.write_text(controller_yaml(result, base_parameters(), 'test', plan, 1000.0))
    cfg = load_config(path)  # loads unchanged
    assert cfg.provenance['source'] == 'test' and 'compensator' in cfg.provenance['fits']
    errors = table2_errors(plant, cfg)
    assert np.all(errors < 1e-6), errors  # every run below 1 um (issue 5)


# each about +20 % on the default plant (friction 2.1 / 3.2 N -> 2.5 / 3.8 N)
@pytest.mark.parametrize(
    'change',
    [dict(mass=2.5), dict(coulomb_friction=2.5, static_friction=3.8), dict(supply_pressure=4.5e5)],
)
def test_a_perturbed_plant_recalibrated_untouched_still_positions(tmp_path, change):
    plant = PlantParams.default().replace(**change)
    result, plan = calibrated(plant)
    path = tmp_path / 'controller.yaml'
    path.write_text(controller_yaml(result, base_parameters(), str(change), plan, 1000.0))
    cfg = load_config(path)
    # the measured S bounds the working range (a lower supply shortens the stroke)
    targets = np.clip(TARGETS, cfg.position_min, cfg.position_max)
    errors = table2_errors(plant, cfg, targets)
    # the Table 2 figure (mean of the runs) below 1 um at every target; single
    # runs reach 1.0-1.1 um on the larger-stiction and heavier plants
    assert np.all(errors.mean(axis=1) < 1e-6), (change, errors)


def calibrate_command(rate, output, report, *parameters):
    """``ros2 run pam_controller calibrate`` with the quick plan at ``rate``."""
    args = [f'sample_rate:={rate}', 'quick:=true', f'output:={output}', f'report:={report}']
    return ros2run(
        'pam_controller',
        'calibrate',
        '--ros-args',
        *[a for p in (*args, *parameters) for a in ('-p', p)],
    )


def test_calibrate_through_the_graph_writes_a_loadable_controller(processes, tmp_path):
    out = tmp_path / 'cal' / 'controller.yaml'
    # at 500 Hz: the same path at half the samples (lockstep runs as fast as the
    # answers come, about a millisecond each through calibrate's sample path)
    processes.start('sim', ros2run('pam_sim', 'sim_node', '--ros-args', '-p', 'rate:=500.0'))
    cal = processes.start(
        'calibrate',
        calibrate_command(
            500.0,
            out,
            tmp_path / 'cal',
            'source:=sim graph',
            # from Table 1 (not the installed 500 Hz design): back-offs until both
            # probes hold (three here: 10 trials, where the budget ends the search,
            # so the gains kept are those the back-offs reached)
            'start_from:=paper',
            'max_trials:=10',
            # the two outer targets of the five default ones, to spend less sim
            # time (the test's slowest part)
            'trial_targets:=[-0.001, 0.001]',
            # the tracking trials (2 min of sim time) are the same players through the
            # same node path; tests/test_tuning.py plays them one sample at a time
            'tracking_trials:=false',
        ),
    )
    assert cal.wait(timeout=600) == 0, processes.output('calibrate')
    # the rig time of the whole procedure is said before the trials, within its cap
    assert 'of the 15 min cap' in processes.output('calibrate')
    cfg = load_config(out)
    assert cfg.provenance['source'] == 'sim graph'
    assert float(cfg.provenance['rig_minutes_per_rate']) <= 15.0
    # the closed-loop trials ran through the topics, within their budget: Table 1
    # at 500 Hz on these tables trips or lacks the margin, so the tuner backed off
    # first, and the gains it kept passed both probes
    assert cfg.design_rates == (500.0,)
    trials = yaml.safe_load(cfg.provenance['tuning_trials'])
    assert len(trials) <= 10
    assert trials[0]['stage'] == 'start' and any(t['stage'] == 'backoff' for t in trials)
    assert 'margin met' in cfg.provenance['tuning']
    chosen = (cfg.gains.kp, cfg.gains.ki, cfg.gains.kd)
    kept = [
        t
        for t in trials
        if all(
            abs(t[k] / v - 1.0) < 1e-3
            for k, v in zip(('proposed.kp', 'proposed.ki', 'proposed.kd'), chosen, strict=True)
        )
        and t['probe'] in ('extra_delay=1', 'gain_scale=1.5')
    ]
    assert len(kept) == 2 and all(t['stable'] for t in kept), kept
    assert cfg.provenance['tuning_tracking'] == 'not tuned (the schema default)'
    assert 0.3e9 < cfg.compensator.y[-1] / cfg.compensator.x[-1] < 0.6e9
    assert (tmp_path / 'cal' / 'controller.measurements.npz').is_file()
    assert (tmp_path / 'cal' / 'fig8_amplitude.png').is_file()


def test_calibrate_on_a_source_at_another_rate_stops_safe_and_says_so(processes, tmp_path):
    """calibrate started for 1 kHz against a sim at 2 kHz would time its plan and
    run its trials' law on the wrong period: it stops at once with both rates and
    the parameter to set, keeps what it measured (nothing), and exits non-zero."""
    processes.start('sim', ros2run('pam_sim', 'sim_node', '--ros-args', '-p', 'rate:=2000.0'))
    cal = processes.start(
        'calibrate', calibrate_command(1000.0, tmp_path / 'c.yaml', tmp_path / 'report')
    )
    assert cal.wait(timeout=120) != 0
    log = processes.output('calibrate')
    assert 'every 0.5 ms (2000 Hz), and calibrate runs at 1000 Hz' in log, log
    assert 'start it with -p sample_rate:=2000' in log and 'stopped' in log, log
    assert not (tmp_path / 'c.yaml').exists()


@pytest.mark.parametrize(
    'parameter, said',
    [
        ('start_from:=NONE', "accepted: 'installed'"),  # a start file that does not load
        ('max_rig_minutes:=1.0', 'raise max_rig_minutes'),  # the trials would get none
    ],
)
def test_calibrate_refuses_what_would_fail_after_the_plan_before_it(
    processes, tmp_path, parameter, said
):
    parameter = parameter.replace('NONE', str(tmp_path / 'none.yaml'))
    cal = processes.start(
        'calibrate', calibrate_command(1000.0, tmp_path / 'c.yaml', tmp_path, parameter)
    )
    assert cal.wait(timeout=60) == 2
    out = processes.output('calibrate')
    assert 'refusing to start' in out and said in out, out


def test_calibrate_in_real_time_at_1khz_measures_through_the_valve(processes, tmp_path):
    """On a real-time loop at 1 kHz (a rig's clock, here the sim's wall clock)
    every answer must reach the valve within its sample: through rclpy's
    executor the answers fell a second behind and the valve refused them all
    as stale, so the plan measured a mover that never moved. Answered in the
    sample path, the plan is measured and fitted: S spans the stroke."""
    out = tmp_path / 'controller.yaml'
    processes.start(
        'sim',
        ros2run(
            'pam_sim', 'sim_node', '--ros-args', '-p', 'rate:=1000.0', '-p', 'clock_mode:=realtime'
        ),
    )
    cal = processes.start(
        'calibrate', calibrate_command(1000.0, out, tmp_path / 'report', 'tune:=false')
    )
    assert cal.wait(timeout=300) == 0, processes.output('calibrate')
    log = processes.output('calibrate')
    assert 'stopped' not in log and 'does not act' not in log, log
    cfg = load_config(out)
    assert cfg.feedforward.x[0] < -1.3e-3 and cfg.feedforward.x[-1] > 1.3e-3, log
    assert 0.3e9 < cfg.compensator.y[-1] / cfg.compensator.x[-1] < 0.6e9


def test_calibrate_stops_safe_on_an_encoder_sample_that_is_not_a_position(
    processes, ros_node, tmp_path
):
    """A source that sends NaN for the position mid-plan (a faulty encoder): what
    it measures can go into no table, so calibrate stops with the valve safe, says
    why, writes no controller file and exits non-zero. The source here is this
    test's node at 1 kHz, acknowledging calibrate's answers as a valve does."""
    from pam_common.node import PAM_QOS
    from pam_msgs.msg import EncoderSample, ValveCommand

    out = tmp_path / 'c.yaml'
    cal = processes.start('calibrate', calibrate_command(1000.0, out, tmp_path / 'report'))
    pub = ros_node.create_publisher(EncoderSample, '/pam/encoder', PAM_QOS)
    answered = []
    ros_node.create_subscription(
        ValveCommand, '/pam/valve_command', lambda m: answered.append(m), PAM_QOS
    )
    sent = []

    def tick():
        if pub.get_subscription_count() == 0:
            return
        k = len(sent) + 1
        position = float('nan') if k == 300 else 0.0
        m = EncoderSample(sequence=k, position=position, resolution=1e-7)
        m.header.stamp.sec, m.header.stamp.nanosec = k // 1000, (k % 1000) * 1_000_000
        m.applied_sequence = answered[-1].answered_sequence if answered else 0
        pub.publish(m)
        sent.append(m)

    ros_node.create_timer(0.001, tick)
    spin_until(ros_node, lambda: cal.poll() is not None, 120, 'calibrate to stop')
    log = processes.output('calibrate')
    assert cal.returncode != 0, log
    assert 'the encoder sample 300 is nan, not a finite position: its source is faulty' in log
    assert not out.exists()
    after = [m for m in answered if m.answered_sequence >= 300]
    assert after and all(m.voltage == 0.0 for m in after), [m.voltage for m in after[:5]]
