"""The design's checks offline (issue 13, first part): extra delay, gain scaling, a
disturbance force on the mover; and the disturbance topic of sim_node."""

import numpy as np
import pytest

from pam_controller.config import default_config_file, load_config
from pam_experiments.offline.closed_loop import make_probe, run_positioning
from pam_sim.params import PlantParams

TARGETS = np.array([-1e-3, 0.3e-3, 1e-3])


@pytest.fixture(scope='module')
def plant():
    return PlantParams.default()


@pytest.fixture(scope='module')
def proposed():
    return load_config(default_config_file())


def test_no_probe_changes_nothing(plant, proposed):
    a = run_positioning(plant, proposed, TARGETS, [0, 1, 2], sample_rate=1000.0)
    b = run_positioning(
        plant,
        proposed,
        TARGETS,
        [0, 1, 2],
        sample_rate=1000.0,
        extra_delay=0,
        gain_scale=1.0,
        disturbance=None,
    )
    assert np.array_equal(a.max_abs_error, b.max_abs_error)


def test_one_sample_of_delay_breaks_the_fixed_gains_at_1khz_not_the_1khz_design(plant, proposed):
    """Table 1's gains (with Ka) are a 10 kHz design: one extra sample of command
    delay at 1 kHz is 1 ms, more than they tolerate (the loop trips). The shipped
    1 kHz file, made by the procedure with its margin, holds the same probes;
    at 10 kHz the fixed gains tolerate them."""
    from test_tuning import FIXED_GAINS

    from pam_controller.calibration.tuning import with_values
    from pam_experiments.cli.margin import check_margin

    fixed = with_values(proposed, FIXED_GAINS)
    slow = check_margin(plant, fixed, 1000.0, runs=1, targets=TARGETS)
    fast = check_margin(plant, fixed, 10000.0, runs=1, targets=TARGETS)
    assert not any(m.stable for m in slow) and all(m.trips for m in slow)
    assert all(m.stable for m in fast), fast
    designed = check_margin(plant, proposed, 1000.0, runs=1, targets=TARGETS)
    assert all(m.stable for m in designed), designed


def test_the_delay_probe_delays_the_command_by_whole_samples(plant, proposed):
    """With a delay of d samples the command trace is the undelayed one shifted by
    d, as long as the two runs have not parted (open loop: the reaching phase)."""
    a = run_positioning(plant, proposed, [0.3e-3], [0], sample_rate=1000.0, trace_decimate=1)
    b = run_positioning(
        plant, proposed, [0.3e-3], [0], sample_rate=1000.0, trace_decimate=1, extra_delay=3
    )
    # the reaching phase (1.0 .. 1.6 s) is open loop: u = S(x_r) whatever x does
    ua, ub = a.traces[0][:, 2], b.traces[0][:, 2]
    assert np.array_equal(ub[1003:1500], ua[1000:1497])


def test_a_fractional_delay_holds_the_last_command_for_that_part_of_the_period(plant, proposed):
    """0.5 sample (an answer that reaches the valve mid-period, as through the
    topics): the command is the undelayed one, and the mover lags the undelayed
    run and leads the run one sample late while reaching (open loop)."""
    x, u = {}, {}
    for d in (0.0, 0.5, 1.0):
        r = run_positioning(
            plant, proposed, [0.3e-3], [0], sample_rate=1000.0, trace_decimate=1, extra_delay=d
        )
        x[d], u[d] = r.traces[0][:, 0], r.traces[0][:, 2]
    reach = slice(1005, 1100)  # the step at 1.0 s; the reaching phase's first 0.1 s
    assert np.array_equal(u[0.5][1000:1500], u[0.0][1000:1500])
    assert np.all(x[0.0][reach] > x[0.5][reach]) and np.all(x[0.5][reach] > x[1.0][reach])


def test_probes_refuse_what_they_cannot_do():
    with pytest.raises(ValueError, match='extra_delay'):
        make_probe(1e-3, extra_delay=-1)
    with pytest.raises(ValueError, match='gain_scale'):
        make_probe(1e-3, gain_scale=0.0)
    with pytest.raises(ValueError, match="kind 'ramp' is not one of"):
        make_probe(1e-3, disturbance=dict(kind='ramp', time=1.0, force=1.0))
    with pytest.raises(ValueError, match='unknown disturbance keys'):
        make_probe(1e-3, disturbance=dict(time=1.0, force=1.0, width=2))
    with pytest.raises(ValueError, match="stalls need 'duration'"):
        make_probe(1e-3, stalls=dict(time=1.0))
    with pytest.raises(ValueError, match='must be longer than one'):
        make_probe(1e-3, stalls=dict(time=1.0, duration=0.01, every=0.005))


def test_a_stall_of_the_host_holds_the_valve_on_its_last_command(plant, proposed):
    """While the host is stalled the valve keeps the command it had: 3 ms from
    1.2 s, and again every 50 ms (the reaching phase: the command is S(x_r) before
    and after, so only the first sample of the step can differ)."""
    stalls = dict(time=0.9995, duration=0.003, every=0.05)
    r = run_positioning(
        plant, proposed, [0.3e-3], [0], sample_rate=1000.0, trace_decimate=1, stalls=stalls
    )
    u = r.traces[0][:, 2]
    assert np.all(u[999:1003] == u[998])  # the stall holds the pre-step command
    assert u[1003] != u[998]  # then the reaching command
    assert np.all(u[1049:1052] == u[1048])


def test_the_move_home_rides_out_stalls_of_the_host_that_trip_the_paper_switch(plant, proposed):
    """Stalls of 5 ms every 100 ms (a loaded PC, the board holding the valve on
    its last command: the driver itself stalled, so no hold voltage) on the 1 kHz
    design's move home from 1 mm: with the arrival rule and the chatter recovery no
    run trips; with the paper's fixed switch and neither recovery (only the trips)
    runs trip."""
    import dataclasses

    stalls = dict(time=1.0, duration=0.005, every=0.1, hold_after=0)
    kw = dict(sample_rate=1000.0, start_position=1e-3, stalls=stalls)
    homes, seeds = np.full(10, 1e-6), np.arange(10)
    held = run_positioning(plant, proposed, homes, seeds, **kw)
    assert not held.faulted.any()
    paper = dataclasses.replace(proposed, reach_arrival_speed=0.0, chatter_reversals=0)
    assert run_positioning(plant, paper, homes, seeds, **kw).faulted.sum() >= 2


def test_a_disturbance_step_moves_the_mover_and_the_proposed_loop_rejects_it(plant, proposed):
    """A 5 N step (above the guide's 3.2 N static friction) in the following phase:
    the open loop is pushed off; the proposed loop holds within a few um and is
    back below 1 um, the PID baseline hunts above 1 um for seconds."""
    from pam_experiments.cli.disturbance import rejection

    pid = load_config(default_config_file(), 'pid')
    peaks, recovery, res, before = rejection(plant, proposed, 1.0e4, 0.5e-3, 5.0, runs=2)
    pid_peaks, pid_recovery, _, _ = rejection(plant, pid, 1.0e4, 0.5e-3, 5.0, runs=2)
    assert not res.faulted.any()
    assert np.all(peaks < 5e-6) and np.all(recovery < 0.5), (peaks, recovery)
    assert np.median(pid_recovery) > 1.0 and np.median(pid_peaks) > np.median(peaks)
    # the force acted: without the loop's answer (u held), the mover would move
    off = run_positioning(
        plant,
        proposed,
        [0.5e-3],
        [0],
        sample_rate=1.0e4,
        duration=4.0,
        window=(2.0, 4.0),
        trace_decimate=1,
        disturbance=dict(kind='pulse', time=3.0, force=200.0, duration=0.05),
    )
    assert np.abs(0.5e-3 - off.traces[0][30000:, 1]).max() > 5e-6


def test_the_plant_refuses_an_absurd_force(plant):
    from pam_sim.params import ParameterError
    from pam_sim.plant import Plant

    p = Plant(plant, 1e-3)
    with pytest.raises(ParameterError, match='external force'):
        p.set_external_force(float('nan'))
    p.set_external_force(2.0)
    assert p.external_force == 2.0


def test_a_knock_and_a_load_are_recovered_within_a_second_and_runaway_still_trips(plant):
    """The 1 kHz design holding 0.5 mm: a 10 N, 20 ms knock (35 um off) and a 6 N
    load left on are back within 1 um (or the run's own residual) within 1 s, no
    trip; the same loop with every feedback gain x4 trips (the trip is kept for
    instability: the knock recovery is for a settled loop pushed off)."""
    from pam_controller.calibration.tuning import with_gains_scaled
    from pam_experiments.cli.disturbance import KNOCKS, UNSTABLE_GAIN, knocks

    cfg = load_config(default_config_file(1000.0))
    cases = [c for c in KNOCKS if c[0] in ('pulse 10 N 20 ms', 'step 6 N')]
    assert len(cases) == 2
    for name, recovered, trips, peak, seconds in knocks(plant, cfg, 1000.0, 0.5e-3, 2, cases):
        assert trips == 0 and recovered == 2, (name, recovered, trips, seconds)
        assert peak > 1e-6 and seconds <= 1.0, (name, peak, seconds)  # it was pushed off
    unstable = with_gains_scaled(cfg, UNSTABLE_GAIN)
    assert unstable.gains.kp == pytest.approx(UNSTABLE_GAIN * cfg.gains.kp)
    ((_, recovered, trips, _, seconds),) = knocks(plant, unstable, 1000.0, 0.5e-3, 2, cases[:1])
    assert trips == 2 and recovered == 0 and seconds == float('inf')


def test_a_loop_chattering_between_the_valve_limits_trips_though_its_error_stays_small(plant):
    """The 10 kHz design with every feedback gain x4 chatters at about 190 Hz between
    the valve's limits; the mass filters that to an error below the oscillation
    trip's 10 um floor, so without the chatter trip it ran on for good (8-9 um, no
    trip, recovery on or off). With the recovery off every run trips now; with it
    on, every run trips or, re-reached, holds below 1 um: none chatters on. The
    design as shipped trips in none."""
    import dataclasses

    from pam_controller.calibration.tuning import with_gains_scaled

    cfg = load_config(default_config_file(10000.0))
    targets, seeds = np.full(3, 0.5e-3), np.arange(3)
    kw = dict(sample_rate=10000.0, duration=6.0, window=(3.0, 6.0), trace_decimate=1)
    assert not run_positioning(plant, cfg, targets, seeds, **kw).faulted.any()
    x4 = with_gains_scaled(cfg, 4.0)
    no_recovery = dataclasses.replace(x4, chatter_reversals=0)
    off = run_positioning(plant, no_recovery, targets, seeds, **kw)
    assert off.faulted.all()
    on = run_positioning(plant, x4, targets, seeds, **kw)
    assert np.all(on.faulted | (on.max_abs_error < 1e-6)), on.max_abs_error


def test_a_stalled_controller_is_ridden_out_on_the_hold_voltage(plant, proposed):
    """50 ms stalls every 0.9 s while following at 0.3 mm: held on the last command
    (an answer to the error of one sample), the mover is pushed microns off; on its
    hold voltage (the law's feed-forward and integral, after 3 samples without an
    answer, as the executors do) it stays within the Table 2 figure."""
    targets, seeds = np.full(10, 0.3e-3), np.arange(10)
    worst = {}
    for hold_after in (0, 3):
        stalls = dict(time=2.1, duration=0.05, every=0.9, hold_after=hold_after)
        r = run_positioning(
            plant, proposed, targets, seeds, sample_rate=1000.0, extra_delay=0.4, stalls=stalls
        )
        assert not r.faulted.any()
        worst[hold_after] = float(np.mean(r.max_abs_error))
    assert worst[3] < 1.0e-6 < 2.0e-6 < worst[0], worst


def test_a_rate_without_a_design_runs_the_fastest_design_below_it(plant):
    """A rate no design was made for takes the fastest installed design below it:
    there one sample of delay is shorter than the one its margin was checked with,
    and it holds with that probe too (the 2 kHz design at 4 kHz, +1 sample). Below
    the slowest design (500 Hz) the slowest: at 250 Hz it holds every target, where
    the 1 kHz file, with four times the delay it was designed for, trips."""
    assert load_config(default_config_file(4000.0)).design_rates == (2000.0,)
    assert load_config(default_config_file(800.0)).design_rates == (500.0,)
    assert load_config(default_config_file(20000.0)).design_rates == (10000.0,)
    assert load_config(default_config_file(250.0)).design_rates == (500.0,)
    targets = np.array([-1e-3, 0.3e-3, 0.7e-3, 1e-3])
    seeds = [0, 1, 2, 3]
    faster = run_positioning(
        plant, load_config(default_config_file(4000.0)), targets, seeds, sample_rate=4000.0,
        extra_delay=1,
    )  # fmt: skip
    assert not faster.faulted.any() and faster.max_abs_error.max() < 2e-6
    slowest = run_positioning(
        plant, load_config(default_config_file(250.0)), targets, seeds, sample_rate=250.0
    )
    assert not slowest.faulted.any() and slowest.max_abs_error.max() < 5e-6
    one_khz = run_positioning(
        plant, load_config(default_config_file(1000.0)), targets, seeds, sample_rate=250.0
    )
    assert one_khz.faulted.any()
