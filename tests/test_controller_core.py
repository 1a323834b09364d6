"""pam_controller as a library: configuration checks, the switch, closed loop on pam_sim."""

import re

import numpy as np
import pytest
import yaml

from pam_controller import core
from pam_controller.config import (
    ConfigError,
    compensator_table,
    default_config_file,
    load_config,
    load_config_dict,
)
from pam_controller.controller import Controller, TargetError
from pam_experiments.offline.closed_loop import run_positioning
from pam_sim.params import PlantParams
from pam_sim.plant import Plant

TABLE2_TARGETS = np.array([-1.0, -0.5, 0.0, 0.3, 0.5, 0.7, 1.0]) * 1e-3


@pytest.fixture(scope='module')
def raw():
    return yaml.safe_load(default_config_file().read_text())['controller_node']['ros__parameters']


@pytest.fixture(scope='module')
def plant():
    return PlantParams.default()


def test_the_three_variants_load(raw):
    for v in ('pid', 'proposed', 'proposed_linear_d'):
        assert load_config_dict(raw, v).variant == v


def test_an_unknown_variant_is_refused(raw):
    with pytest.raises(ConfigError, match=r"variant 'pd' is not one of"):
        load_config_dict(raw, 'pd')


def test_a_non_monotone_feedforward_table_is_refused_naming_the_entry(raw):
    bad = {**raw, 'tables': {**raw['tables']}}
    u = list(bad['tables']['feedforward_voltage'])
    u[5] = u[4]
    bad['tables']['feedforward_voltage'] = u
    with pytest.raises(ConfigError, match=r'feedforward_voltage .* entry \[5\]'):
        load_config_dict(bad)


def test_a_non_finite_gain_is_refused(raw):
    bad = {**raw, 'proposed': {**raw['proposed'], 'kd': float('nan')}}
    with pytest.raises(ConfigError, match='proposed.kd'):
        load_config_dict(bad)


def test_a_file_error_names_the_file(tmp_path, raw):
    bad = {**raw, 'voltage_limit': 50.0}
    path = tmp_path / 'c.yaml'
    path.write_text(yaml.safe_dump({'controller_node': {'ros__parameters': bad}}))
    with pytest.raises(ConfigError, match=r'c.yaml: voltage_limit = 50.0 V is outside \[0.01, 10'):
        load_config(path)


def test_numbers_without_a_dot_load_as_ros_2_reads_them(tmp_path):
    """`1e-4` is a double to rcl's parameter-file parser (what --params-file uses),
    a string to YAML 1.1: a controller or plant file written so loads its numbers,
    and a quoted one is still refused by name."""
    text = default_config_file().read_text()
    assert '    following_error_limit:' not in text  # the default, so the line below sets it
    assert text.count('  ros__parameters:\n') == 1
    text = text.replace(
        '  ros__parameters:\n', '  ros__parameters:\n    following_error_limit: 5e-5\n'
    )
    path = tmp_path / 'c.yaml'
    path.write_text(text)
    assert load_config(path).following_error_limit == 5e-5
    path.write_text(text.replace('5e-5', "'5e-5'"))
    with pytest.raises(
        ConfigError, match=r"following_error_limit must be a number \[m\], got '5e-5'"
    ):
        load_config(path)
    plant = tmp_path / 'plant.yaml'
    from pam_sim.params import default_plant_file

    plant_text = default_plant_file().read_text()
    assert 'mass: 1.75 ' in plant_text
    plant.write_text(plant_text.replace('mass: 1.75 ', 'mass: 2E0 '))
    assert PlantParams.from_yaml(plant).mass == 2.0


def test_compensator_d_follows_eq_4():
    # eq. (4) with the paper's numbers, SI: 0.4 MPa/mm, 0.002 MPa, +/-0.1 um
    d = compensator_table(band=1e-7, slope=4e8, step=2000.0, span=1e-3)
    mm, mpa = 1e-3, 1e6
    assert core.odd_pwl(d.x, d.y, 0.00005 * mm) == pytest.approx(20.4 * 0.00005 * mpa, rel=1e-3)
    assert core.odd_pwl(d.x, d.y, 0.5 * mm) == pytest.approx((0.4 * 0.5 + 0.002) * mpa)
    assert core.odd_pwl(d.x, d.y, -0.5 * mm) == pytest.approx(-(0.4 * 0.5 + 0.002) * mpa)


def test_targets_outside_the_range_or_not_finite_are_refused():
    ctrl = Controller(load_config(default_config_file()), 1e-4)
    for bad in (2e-3, -1.5e-3, float('nan'), float('inf')):
        with pytest.raises(TargetError):
            ctrl.set_target(bad)
    assert ctrl.phase == core.PHASE_IDLE


def test_reaching_is_open_loop_then_switches_bumplessly_after_reach_time():
    import dataclasses

    # the paper's fixed switch (Fig. 10); the arrival rule is the next test's
    cfg = dataclasses.replace(load_config(default_config_file()), reach_arrival_speed=0.0)
    ts = 1e-3
    ctrl = Controller(cfg, ts)
    plant = Plant(PlantParams.default(), ts, seed=1)
    ctrl.set_target(0.5e-3)
    u_ff = cfg.feedforward(0.5e-3)
    us, phases = [], []
    for _ in range(int(cfg.reach_time / ts) + 50):
        u = ctrl.step(plant.measured_position())
        us.append(u)
        phases.append(ctrl.phase)
        plant.step(u)
    n_reach = phases.count(core.PHASE_REACHING)
    assert n_reach == round(cfg.reach_time / ts) - 1
    assert all(u == pytest.approx(u_ff) for u in us[:n_reach])
    # bumpless: the first following command equals the last reaching one
    assert us[n_reach] == pytest.approx(us[n_reach - 1], abs=1e-9)


def test_reaching_goes_on_while_the_mover_still_arrives_and_no_longer(plant):
    """Home from 1 mm the valve sits near its centre (S(0) = 0 V) and the mover
    creeps in, still 64 um out and sliding at reach_time: reaching goes on until
    it slows below reach_arrival_speed, so following starts some 20 um out, never
    later than reach_time_max; a step out from home, arriving in stick-slip,
    switches close to reach_time."""
    import dataclasses

    cfg = load_config(default_config_file())
    reach = {}
    for name, start, target in (('home', 1e-3, 1e-6), ('out', 1e-6, 0.3e-3)):
        r = run_positioning(
            plant, cfg, [target], [0], sample_rate=1000.0, start_position=start, trace_decimate=1
        )
        phase, x = r.traces[0][:, 4], r.traces[0][:, 0]
        switch = 1000 + int(np.argmax(phase[1001:] == core.PHASE_FOLLOWING)) + 1
        reach[name] = ((switch - 1000) * 1e-3, abs(target - x[switch]))
    assert cfg.reach_time + 0.2 < reach['home'][0] < cfg.reach_time_max
    assert reach['home'][1] < 30e-6  # the fixed switch leaves 64 um
    assert cfg.reach_time - 0.002 <= reach['out'][0] < cfg.reach_time + 0.1
    capped = dataclasses.replace(cfg, reach_time_max=0.8)
    r = run_positioning(
        plant, capped, [1e-6], [0], sample_rate=1000.0, start_position=1e-3, trace_decimate=1
    )
    assert abs(np.argmax(r.traces[0][1001:, 4] == core.PHASE_FOLLOWING) + 1 - 800) <= 1


def test_the_move_home_from_1mm_holds_a_millisecond_more_delay_at_1khz(plant):
    """The 1 kHz design moved home from 1 mm with its answer one sample later
    (a USB link's jitter): with the arrival rule every run holds; with the
    paper's fixed switch (and no chatter recovery) every run falls into a
    saturated limit cycle and trips."""
    import dataclasses

    cfg = load_config(default_config_file())
    kw = dict(sample_rate=1000.0, start_position=1e-3, extra_delay=1)
    held = run_positioning(plant, cfg, np.full(6, 1e-6), np.arange(6), **kw)
    assert not held.faulted.any() and held.max_abs_error.max() < 2e-6
    fixed = dataclasses.replace(cfg, reach_arrival_speed=0.0, chatter_reversals=0)
    assert run_positioning(plant, fixed, np.full(6, 1e-6), np.arange(6), **kw).faulted.all()


def test_a_reach_time_max_below_reach_time_is_refused(raw):
    with pytest.raises(ConfigError, match='reach_time_max 0.5 s must be at least reach_time'):
        load_config_dict(dict(raw, reach_time_max=0.5))


def test_tables_cannot_change_during_a_motion_but_gains_can():
    cfg = load_config(default_config_file())
    ctrl = Controller(cfg, 1e-3)
    ctrl.set_target(0.3e-3)
    ctrl.step(0.0)
    raw = dict(cfg.source)
    raw['tables'] = {**raw['tables'], 'cpv_gain': 3e-6}
    with pytest.raises(ConfigError, match='may not change during a motion'):
        ctrl.configure(load_config_dict(raw))
    raw2 = {**cfg.source, 'proposed': {**cfg.source['proposed'], 'kp': 5.0}}
    ctrl.configure(load_config_dict(raw2))
    assert ctrl.config.gains.kp == 5.0


def test_a_fault_reports_the_safe_command_at_once():
    """A FAULT latched between samples (an encoder watchdog) is published before
    the next sample: its state says the safe command, not the last one."""
    cfg = load_config(default_config_file())
    ctrl = Controller(cfg, 1e-3)
    ctrl.set_target(0.3e-3)
    for _ in range(50):
        u = ctrl.step(0.0)
    assert abs(u - cfg.safe_voltage) > 0.05  # reaching: the valve open
    ctrl.fault()
    assert ctrl.parts()['voltage'] == cfg.safe_voltage
    assert ctrl.parts()['voltage_feedback'] == 0.0


def test_batch_gives_the_single_run_result_run_for_run(plant):
    cfg = load_config(default_config_file())
    targets = np.array([0.5e-3, -0.5e-3, 0.3e-3])
    seeds = np.array([11, 12, 13])
    batch = run_positioning(
        plant, cfg, targets, seeds, sample_rate=1e4, duration=2.0, window=(1.5, 2.0)
    )
    for i in range(3):
        single = run_positioning(
            plant,
            cfg,
            targets[i : i + 1],
            seeds[i : i + 1],
            sample_rate=1e4,
            duration=2.0,
            window=(1.5, 2.0),
        )
        assert single.max_abs_error[0] == batch.max_abs_error[i]
        assert single.final_true_error[0] == batch.final_true_error[i]


def test_proposed_reaches_every_table2_target_below_1um_and_beats_pid(plant):
    """Design section 6 protocol, 10 kHz, 3 seeds per target (`make table2` runs 20)."""
    n = 3
    targets = np.repeat(TABLE2_TARGETS, n)
    seeds = np.tile(np.arange(n), TABLE2_TARGETS.size) + 1000
    proposed = run_positioning(
        plant, load_config(default_config_file(), 'proposed'), targets, seeds, sample_rate=1e4
    )
    pid = run_positioning(
        plant, load_config(default_config_file(), 'pid'), targets, seeds, sample_rate=1e4
    )
    per_target_proposed = proposed.max_abs_error.reshape(-1, n).mean(axis=1)
    per_target_pid = pid.max_abs_error.reshape(-1, n).mean(axis=1)
    # every run, not only the mean: max |error| over 3-5 s below 1 um (issue 4)
    assert proposed.max_abs_error.max() < 1e-6, proposed.max_abs_error.reshape(-1, n)
    assert np.all(per_target_pid > per_target_proposed), (per_target_pid, per_target_proposed)
    # design section 8: residual vibration at most half the PID baseline's
    assert proposed.half_range.mean() < 0.5 * pid.half_range.mean()


def run_library_loop(cfg, rate, target=0.3e-3, seconds=3.0, seed=1, knock=None, plant=None):
    """Plant and ControllerLoop stepped as a host does; returns (trace, loop).
    ``knock``: (start [s], seconds, force [N]) on the mover; ``plant``: PlantParams
    (the default plant's if None)."""
    from pam_controller.loop import ControllerLoop

    plant = Plant(plant or PlantParams.default(), 1.0 / rate, seed=seed)
    loop = ControllerLoop(cfg, 1.0 / rate)
    period_ns = round(1e9 / rate)
    rows = []
    for k in range(int(seconds * rate)):
        if k == int(0.5 * rate):
            loop.offer_target(0, target)
        if knock is not None:
            start, length, force = knock
            plant.set_external_force(force if start <= k / rate < start + length else 0.0)
        x = plant.measured_position()
        u = loop.on_sample((k + 1) * period_ns, x)
        rows.append((plant.position, u, loop.ctrl.phase, loop.ctrl.state[core.K_TRIP_ARMED]))
        plant.step(u)
    return np.array(rows), loop


def test_a_reach_that_lands_far_off_reaches_again_with_s_corrected():
    """The shipped tables on another plant (muscles a third softer: the open-loop
    reach lands 279 um past 1 mm at 1 kHz, beyond the following-error limit, where
    the default plant's lands 1-58 um off): the reach ends beyond
    reach_correction_band, S(x_r) moves by its slope times the error and the mover
    reaches again, to within 20 um of the target, then holds it without a trip;
    the loop says what it did and why. With the paper's one reach
    (reach_corrections 0) the following phase starts 279 um off and trips, and the
    trip's reason names the reach's residual and what to do about it."""
    import dataclasses

    plant = PlantParams.default().replace(b0=-1.0e5)
    cfg = load_config(default_config_file(1000.0))
    trace, loop = run_library_loop(cfg, 1000.0, target=1e-3, plant=plant, seconds=4.0)
    s = loop.ctrl.state
    assert loop.ctrl.phase == core.PHASE_FOLLOWING and loop.stats['trips'] == 0
    assert s[core.K_REACH_CORRECTED] == 1 and loop.stats['corrected_reaches'] == 1
    assert s[core.K_REACH_LEFT] < 20e-6, s[core.K_REACH_LEFT]
    assert np.abs(1e-3 - trace[-500:, 0]).max() < 1.5e-6
    assert s[core.K_REACH_DU] < -0.1  # [V]: the softer pair went past, it needs less
    said = re.search(
        r'reach corrected \(1 of 3\): the open-loop reach ended ([-+.\d]+) um', loop.message
    )
    assert said and -400 < float(said.group(1)) < -150, loop.message  # where it was corrected

    one_reach = dataclasses.replace(cfg, reach_corrections=0)
    trace, loop = run_library_loop(one_reach, 1000.0, target=1e-3, plant=plant)
    assert loop.ctrl.phase == core.PHASE_FAULT
    said = re.search(r'the reaching phase left the mover (\d+) um from the target', loop.message)
    assert said and 150 < int(said.group(1)) < 400, loop.message
    assert 'measure it with calibrate' in loop.message
    from pam_controller.config import Gains

    g = cfg.gains
    unstable = dataclasses.replace(cfg, gains=Gains(g.kp, g.ki, 0.6, g.ka))
    trace, loop = run_library_loop(unstable, 1000.0)
    assert loop.ctrl.phase == core.PHASE_FAULT and 'reaching phase left' not in loop.message


@pytest.mark.parametrize('rate,kd', [(1000.0, 0.6), (10000.0, 1.0)])
def test_an_unstable_gain_set_trips_before_the_mover_leaves_the_limit(rate, kd):
    """The following-error trip (in the core, so every mode has it): an unstable
    derivative gain (4-7x the designed 0.15) latches FAULT and the safe command
    before |x_r - x| exceeds following_error_limit (100 um) by more than one
    sample's travel."""
    import dataclasses

    from pam_controller.config import Gains

    base = load_config(default_config_file())
    cfg = dataclasses.replace(base, gains=Gains(base.gains.kp, base.gains.ki, kd, base.gains.ka))
    trace, loop = run_library_loop(cfg, rate)
    fault = np.nonzero(trace[:, 2] == core.PHASE_FAULT)[0]
    assert fault.size, 'the unstable loop never tripped'
    k = fault[0]
    armed = trace[:k, 3] > 0.5
    travel = np.abs(trace[:k][armed, 0] - 0.3e-3).max()
    assert travel < cfg.following_error_limit + 5e-6, travel
    assert np.all(trace[k:, 1] == cfg.safe_voltage)  # safe from then on
    assert loop.message.startswith('FAULT:') and loop.stats['trips'] == 1


def test_the_designed_gains_never_trip():
    trace, loop = run_library_loop(load_config(default_config_file()), 1000.0, seconds=4.0)
    assert loop.stats['trips'] == 0 and trace[-1, 2] == core.PHASE_FOLLOWING


def test_a_knock_on_the_settled_mover_is_recovered_not_tripped():
    """A 10 N, 20 ms knock while the 1 kHz design holds 0.3 mm pushes the mover
    tens of um away: beyond recovery_band the settled loop re-enters the
    reaching phase from where the mover is, says so, and holds the target again
    (with the chatter recovery on, the loop's response reverses between the
    valve limits first and that recovery acts); with the knock recovery off the
    chatter recovery holds it alone; with both off it trips. The PID
    baseline (no reaching phase) rides it out."""
    import dataclasses

    knock = (2.5, 0.02, 10.0)
    cfg = load_config(default_config_file())
    trace, loop = run_library_loop(cfg, 1000.0, seconds=5.0, knock=knock)
    assert loop.stats['trips'] == 0 and loop.stats['recoveries'] == 1, loop.stats
    # the loop's answer to the knock reverses between the valve limits first: the
    # chatter recovery takes it back to reaching, before |e| reaches recovery_band
    assert loop.message.startswith('recovered: the command reversed between the valve')
    assert 'reaching again' in loop.message
    knock_only = dataclasses.replace(cfg, chatter_reversals=0)
    trace, loop = run_library_loop(knock_only, 1000.0, seconds=5.0, knock=knock)
    assert loop.stats['trips'] == 0 and loop.stats['recoveries'] == 1, loop.stats
    assert loop.message.startswith('recovered: a disturbance pushed the settled mover')
    assert 'reaching again' in loop.message
    after = slice(int(2.5e3), int(2.6e3))
    assert np.abs(trace[after, 0] - 0.3e-3).max() > cfg.recovery_band
    assert core.PHASE_REACHING in trace[after, 2]
    assert np.abs(trace[-1000:, 0] - 0.3e-3).max() < 2e-6  # held again (true position)
    # without it the following phase's response grows into chatter between the
    # valve's limits, which the chatter recovery catches; with neither it trips
    chatter = dataclasses.replace(cfg, recovery_band=0.0)
    trace, loop = run_library_loop(chatter, 1000.0, seconds=5.0, knock=knock)
    assert loop.stats['trips'] == 0 and loop.stats['recoveries'] == 1, loop.stats
    assert loop.message.startswith('recovered: the command reversed between the valve limits')
    assert np.abs(trace[-1000:, 0] - 0.3e-3).max() < 2e-6
    off = dataclasses.replace(cfg, recovery_band=0.0, chatter_reversals=0)
    assert run_library_loop(off, 1000.0, seconds=5.0, knock=knock)[0][-1, 2] == core.PHASE_FAULT
    pid = load_config(default_config_file(), 'pid')
    pid, loop = run_library_loop(pid, 1000.0, seconds=5.0, knock=knock)
    assert loop.stats['trips'] == 0 and pid[-1, 2] == core.PHASE_FOLLOWING
    assert np.abs(pid[-1000:, 0] - 0.3e-3).max() < 5e-6


def test_a_recovery_band_outside_settled_and_the_trip_is_refused(raw):
    for band in (1e-6, 1e-4):  # switch_band 2 um, following_error_limit 100 um
        with pytest.raises(ConfigError, match='recovery_band .* must lie between switch_band'):
            load_config_dict(dict(raw, recovery_band=band))
    assert load_config_dict(dict(raw, recovery_band=0.0)).recovery_band == 0.0


def test_a_refusal_message_is_cleared_by_the_next_accepted_target():
    """The state's message says why the last request was refused, until a later
    request is accepted (also one stamped ahead, which applies later)."""
    from pam_controller.loop import ControllerLoop

    loop = ControllerLoop(load_config(default_config_file()), 1e-3)
    reason, _ = loop.offer_target(0, 5e-3)
    assert 'outside the working range' in reason and loop.message.startswith('rejected target')
    reason, when = loop.offer_target(2_000_000_000, 0.3e-3)  # stamped 2 s ahead
    assert reason is None and when == 'scheduled'
    assert loop.message == ''
    assert loop.check_goal(float('nan')) and loop.message.startswith('rejected goal')
    loop.offer_target(0, 0.2e-3)
    assert loop.message == ''


def test_a_target_stamped_on_another_clock_is_refused_not_scheduled_for_ever():
    """A wall-clock stamp sent to a graph on sim time lies decades ahead of the
    samples: it was silently scheduled, and the mover never moved."""
    from pam_controller.loop import ControllerLoop

    loop = ControllerLoop(load_config(default_config_file()), 1e-3)
    for k in range(1, 4):
        loop.on_sample(k * 1_000_000, 0.0)  # the source's clock at 3 ms
    wall = 1_798_093_841_990_000_000
    reason, when = loop.offer_target(wall, 0.3e-3)
    assert when == 'refused' and 'ahead of the encoder samples (0.003 s)' in reason
    assert 'another clock' in reason and 'or 0 to apply it at once' in reason
    assert loop.message.startswith('rejected target') and not loop.schedule.pending
    reason, when = loop.offer_target(3_000 * 1_000_000_000, 0.3e-3)  # 50 min ahead: a plan
    assert reason is None and when == 'scheduled'


@pytest.mark.parametrize(
    'fields, says',
    [
        ((-1.0, 0.0, 0.0), 'goal tolerance -1.0 m: accepted 0 (the default, 1e-06 m)'),
        ((0.0, float('inf'), 0.0), 'goal settle_time inf s: accepted 0 (the default, 2 s)'),
        ((0.0, 0.0, -3.0), 'goal timeout -3.0 s: accepted 0 (the default, 10 s)'),
        ((0.0, 0.0, 1e5), 'or a positive number, at most 3600 s'),
        ((0.0, 5.0, 3.0), 'settle_time 5 s is longer than its timeout 3 s'),
        ((0.0, 12.0, 0.0), 'settle_time 12 s is longer than its timeout 10 s'),
    ],
)
def test_a_goal_whose_fields_could_never_settle_is_refused_with_the_field(fields, says):
    """A negative tolerance was taken as the default, an infinite settle time ended the
    action's callback (OverflowError), a settle window longer than the timeout timed
    out by construction."""
    from pam_controller.goals import goal_settings
    from pam_controller.loop import ControllerLoop

    loop = ControllerLoop(load_config(default_config_file()), 1e-3)
    reason = loop.check_goal(0.2e-3, *fields)
    assert reason and says in reason and loop.message.startswith('rejected goal')
    assert loop.check_goal(0.2e-3, 0.0, 0.0, 0.0) is None
    assert goal_settings(0.0, 0.0, 0.0) == (1e-6, 2.0, 10.0)
    assert goal_settings(2e-7, 3.0, 3.0) == (2e-7, 3.0, 3.0)


def test_commands_that_do_not_act_are_noticed_while_moving():
    from pam_controller.applied import AppliedWatch

    w = AppliedWatch(100)
    assert w.check(1000, 0, moving=False) == 0  # idle: nothing to notice
    assert all(w.check(n, n - 1, moving=True) == 0 for n in range(1001, 1050))  # acting
    # refused from here on: the valve keeps the answer to 1049
    assert all(w.check(n, 1049, moving=True) == 0 for n in range(1050, 1151))  # 100: the limit
    assert w.check(1151, 1049, moving=True) == 101  # beyond it: reported
    w.reset()
    assert w.check(5000, 1049, moving=True) == 0  # afresh from the next sample
    assert all(w.check(n, 1049, moving=True) == 0 for n in range(5001, 5101))
    assert w.check(5101, 1049, moving=True) == 101  # never applied since


def test_a_transport_stall_with_nothing_answered_is_not_commands_that_do_not_act():
    """A participant joining the graph can hold a process's DDS traffic for 333 ms
    (Fast DDS's shared-memory health check): no sample comes, nothing is answered,
    and the one answer caught in it is refused as stale when it lands (333 samples
    old). That is one answer lost, not a valve that ignores the controller."""
    from pam_controller.applied import AppliedWatch

    w = AppliedWatch(100)
    assert all(w.check(n, n - 1, moving=True) == 0 for n in range(9000, 9279))
    # the answer to 9278 is caught in the stall and refused; the valve keeps 9277's
    assert w.check(9612, 9277, moving=True) == 0
    assert all(w.check(n, n - 1, moving=True) == 0 for n in range(9613, 9700))  # acting again
    assert all(w.check(n, 9699, moving=True) == 0 for n in range(9700, 9801))  # then refused
    assert w.check(9801, 9699, moving=True) == 101  # 101 answers that never acted


def test_the_watch_gives_discovery_its_start_and_a_stall_is_reported_once():
    """calibrate commands from its first sample: until one of its commands shows
    applied the watch waits start_limit; then limit. A late answer of the open-loop
    plan is reported once a stall, not at every sample of its backlog."""
    from pam_controller.applied import AppliedWatch, LateAnswers

    w = AppliedWatch(100, start_limit=2000)
    assert all(w.check(n, 0, moving=True) == 0 for n in range(1000, 3001))  # discovery
    assert w.check(3001, 0, moving=True) == 2001  # never acted within the start
    w = AppliedWatch(100, start_limit=2000)
    assert all(w.check(n, 0, moving=True) == 0 for n in range(1000, 1500))
    assert w.check(1500, 1499, moving=True) == 0 and w.acked
    assert all(w.check(n, 1499, moving=True) == 0 for n in range(1501, 1601))
    assert w.check(1601, 1499, moving=True) == 101  # now the plain limit

    late = LateAnswers(25)
    assert late.check(5000, 4999) == 0  # in place by the next sample
    assert late.check(5027, 5000) == 26  # the valve held an answer 26 periods
    assert late.check(5028, 5000) == 0  # the same stall's backlog: not again
    assert late.check(6100, 6060) == 39  # a later stall is


def test_calibrate_follows_one_stream_of_samples_and_ignores_another():
    """A second sim in the domain (its own sequence), or one that restarted, is
    not the stream calibrate answers: its samples are refused and counted."""
    from pam_controller.applied import SampleStream

    s = SampleStream(max_gap=500)
    assert s.take(16000) and s.take(16001) and s.take(16003)  # a gap of one lost sample
    assert not s.take(23417)  # another source far ahead
    assert not s.take(16003) and not s.take(12)  # a repeat; a restarted source
    assert s.take(16004)  # the followed stream goes on
    assert s.refused == 3 and 'sample 12 after 16004' not in s.last_refused
    assert 'sample 12 after 16003' in s.last_refused and 'second sim' in s.last_refused


def test_the_answer_delay_is_measured_against_what_the_design_tolerates():
    """A loop whose answers are in place by the next sample has lag 0; one
    whose answers come two periods late in 20 % of the samples is slower than a
    design checked up to 1 sample (answer_delay_tolerance), not than one up to 3;
    one with 2 % of its answers that late (rare late answers, through which the
    valve holds) is not slower than either."""
    from pam_controller.applied import AnswerDelay

    fast, slow, tolerant = AnswerDelay(1.0, 100), AnswerDelay(1.0, 100), AnswerDelay(3.0, 100)
    rare = AnswerDelay(1.0, 100)
    for n in range(2, 1002):
        fast.add(n, n - 1)
        late = 3 if n % 5 == 0 else 1  # every 5th answer two periods later
        slow.add(n, n - late)
        tolerant.add(n, n - late)
        rare.add(n, n - (3 if n % 50 == 0 else 1))
    assert fast.summary() == dict(
        samples=1000, p50=0, p90=0, p99=0, max=0, slower_than_design=False
    )
    s = slow.summary()
    assert (s['p50'], s['p90'], s['p99'], s['slower_than_design']) == (0, 2, 2, True)
    assert not tolerant.summary()['slower_than_design']
    r = rare.summary()
    assert (r['p90'], r['p99'], r['slower_than_design']) == (0, 2, False)
    assert slow.summary() is None  # counted afresh: too few samples since
    slow.add(5, 0)  # nothing of ours applied yet: not a lag
    slow.add(5, 7)  # a restarted source: not a lag
    assert slow.n == 0


def test_a_source_at_another_rate_than_the_design_is_told_apart_from_jitter_and_loss():
    """A 1 kHz design on a 5 kHz source (sim_node -p rate:=5000 beside the default
    controller_node) runs its per-sample law five times too fast; it must be named
    with the source's rate. A 1 kHz source that loses samples, stamps with the
    host's jitter, or stalls (a driver that reads a 190-480 ms backlog at once, its
    samples stamped when read) is no mismatch; a restarted one is measured afresh."""
    from pam_controller.applied import SourceRate

    ms = 1_000_000

    def feed(watch, period_ns, n, seq=1, t=0, every=1, jitter=0, stall=None, skips=()):
        """n samples; stall = (first sample, samples): those are read at the
        stall's end, 10 us apart, and stamped when read; skips = {sample: periods}:
        a sim in real time that skips ahead after a stall (its time stretches)."""
        rng = np.random.default_rng(3)
        flagged = False
        skips = dict(skips)
        for k in range(n):
            seq += every
            t += every * period_ns + skips.get(k, 0) * period_ns
            stamp = t + int(rng.uniform(0, jitter))
            if stall is not None and stall[0] <= k < stall[0] + stall[1]:
                stamp = t + (stall[0] + stall[1] - k) * (period_ns - 10_000)
            flagged = watch.add(seq, stamp) or flagged
        return flagged, seq, t

    # 190 ms: the machine's own stalls; 333 ms: a participant joining (Fast DDS's
    # shared-memory health check); 480 ms: just within encoder_fault_time
    for stall_len in (190, 333, 480):
        for stall_at in (500, 980, 1000, 1020, 1990):  # inside a window, at and around its ends
            ok = SourceRate(ms)
            flagged, _, _ = feed(ok, ms, 6000, jitter=400_000, stall=(stall_at, stall_len))
            assert not flagged and not ok.mismatched and ok.reason('x', 'y') == '', (
                stall_len,
                stall_at,
            )
    # a sim in real time skips the stalled samples (its time stretches over the
    # stall): two stalls a second apart (a participant joining, then this machine)
    # read 694 Hz in two windows in a row and latched FAULT at 1 kHz
    for first, second in ((300, 1300), (200, 900), (990, 1010)):
        ok = SourceRate(ms)
        assert not feed(ok, ms, 6000, jitter=400_000, skips={first: 540, second: 333})[0]
        assert ok.measured_rate == pytest.approx(1000.0, rel=0.01)
    lossy = SourceRate(ms)
    assert not feed(lossy, ms, 3000, every=3)[0]  # every third sample read: still 1 kHz
    fast = SourceRate(ms)
    flagged, seq, t = feed(fast, ms // 5, 10000, every=4)  # 5 kHz, the newest of four read
    assert flagged and fast.mismatched
    reason = fast.reason('this design is for 1000 Hz', 'run at 5000 Hz')
    assert reason == (
        'the encoder samples come every 0.2 ms (5000 Hz), and this design is for 1000 Hz: '
        'run at 5000 Hz'
    )
    assert fast.measured_rate == 5000.0
    # the source restarted at the design's rate: its sequence starts again
    assert not feed(fast, ms, 3000, seq=0, t=t)[0] and not fast.mismatched
    slow = SourceRate(ms)
    assert feed(slow, 2 * ms, 2000)[0] and '(500 Hz)' in slow.reason('x', 'y')


def test_a_loop_whose_commands_are_not_heard_refuses_every_request_with_the_reason():
    """Beside an executor that hosts its own controller, controller_node's commands
    never act: a target, a goal or a trajectory is refused with why, not run into
    a FAULT while the hosted controller holds the mover."""
    from pam_controller.config import default_config_file, load_config
    from pam_controller.loop import ControllerLoop
    from pam_controller.trajectory import TrajectoryError, TrajectorySpec

    loop = ControllerLoop(load_config(default_config_file()), 1e-3)
    loop.on_sample(1_000_000, 0.0)
    loop.not_heard = '/sim_node hosts its own controller'
    reason, when = loop.offer_target(0, 0.2e-3)
    assert reason == '/sim_node hosts its own controller' and when == 'refused'
    assert loop.message == 'rejected target: /sim_node hosts its own controller'
    assert loop.check_goal(0.2e-3) == '/sim_node hosts its own controller'
    with pytest.raises(TrajectoryError, match='hosts its own controller'):
        loop.make_run(TrajectorySpec(kind='move', end_position=0.1e-3), 0.0)
    assert loop.ctrl.phase == core.PHASE_IDLE and loop.stats['rejected_targets'] == 2
    loop.not_heard = ''
    assert loop.offer_target(0, 0.2e-3)[0] is None and loop.ctrl.phase == core.PHASE_REACHING


def test_a_restarted_source_is_followed_and_cuts_a_motion_with_a_fault():
    """A restarted lockstep sim stamps from 0 again: the loop, told the source
    restarted, takes those samples (not stale); idle it just follows, moving it
    latches FAULT with the reason (the new mover is not where the law left it)."""
    from pam_controller.config import default_config_file, load_config
    from pam_controller.loop import ControllerLoop

    loop = ControllerLoop(load_config(default_config_file()), 1e-3)
    for k in range(1, 5):
        loop.on_sample(k * 1_000_000, 0.0)
    assert loop.on_sample(1_000_000, 0.0) is None  # stale, while the source is the same
    loop.source_restarted('the encoder source restarted (sample 1 after 4)')
    assert loop.on_sample(1_000_000, 0.0) is not None and loop.ctrl.phase == core.PHASE_IDLE
    loop.offer_target(0, 0.2e-3)
    loop.on_sample(2_000_000, 0.0)
    assert loop.ctrl.moving
    loop.source_restarted('the encoder source restarted (sample 1 after 2)')
    assert loop.ctrl.phase == core.PHASE_FAULT
    assert loop.message == (
        'FAULT: the encoder source restarted (sample 1 after 2) while moving; safe valve '
        'command until ~/clear_fault'
    )
    assert loop.on_sample(1_000_000, 0.0) == loop.ctrl.config.safe_voltage


def test_samples_a_realtime_reader_missed_are_stepped_so_the_law_keeps_the_sources_clock():
    """controller_node in real time reads the newest sample only; after a burst it
    sees one sample in five. Told how many it missed, the loop steps them first
    (position interpolated, not answered): its reference stays on the source's
    clock and its velocity estimate on the mover's speed. Without that, the ramp's
    reference falls behind the mover, a fifth of the source's pace, and the loop
    trips on its following error, as every tracking case through the topics did."""
    from pam_controller.config import default_config_file, load_config
    from pam_controller.loop import ControllerLoop
    from pam_controller.trajectory import TrajectorySpec

    period, speed = 1e-3, 1e-3  # 1 kHz, a 1 mm/s ramp

    def ramp(told):
        loop = ControllerLoop(load_config(default_config_file(1000.0)), period)
        spec = TrajectorySpec('ramp', end_position=0.8e-3, max_velocity=speed)
        run = loop.make_run(spec, 0.0)
        loop.start_trajectory(run)
        for k in range(0, 400, 5):  # the reader sees every fifth sample
            x = run.ref.x[min(k, run.ref.x.size - 1)]  # the mover on its reference
            loop.on_sample(k * 1_000_000, x, 4 if (told and k) else 0)
        return loop, run

    loop, run = ramp(told=True)
    assert run.k == 396  # every source sample from the first seen to the last
    assert loop.stats['replayed_samples'] == 79 * 4
    assert loop.stats['samples_answered'] == 80
    v = loop.ctrl.state[core.K_V_FILT]
    assert abs(v - speed) < 0.1 * speed, v
    assert loop.ctrl.phase != core.PHASE_FAULT
    # not told, its reference lags the mover by more and more: the following-error trip
    blind, _ = ramp(told=False)
    assert blind.ctrl.phase == core.PHASE_FAULT
    assert 'following error' in blind.message, blind.message


def test_the_creep_feed_forward_follows_the_reference_and_decays_after_it_without_a_knock():
    """While tracking, the feed-forward carries Kc (x_ref - x_slow): a move asks the
    valve for more than S while the rubber has not relaxed. At the end of the move
    that share does not drop at once (it would knock the mover by Kc / S' times the
    deflection); it decays with the creep time, to S(x_r) alone."""
    import dataclasses

    base = load_config(default_config_file())
    cfg = dataclasses.replace(
        base,
        tracking=dataclasses.replace(
            base.tracking, velocity_gain=0.0, acceleration_gain=0.0, creep_gain=200.0,
            creep_time=0.2,
        ),
    )  # fmt: skip
    ts = 1e-3
    ctrl = Controller(cfg, ts)
    ctrl.set_target(0.0)
    ramp = np.linspace(0.0, 0.3e-3, 301)  # 0.3 mm in 0.3 s
    ffs = []
    for x_ref in ramp:
        ctrl.track(x_ref, 1e-3, 0.0)
        ctrl.step(x_ref)
        ffs.append(ctrl.parts()['voltage_feedforward'] - cfg.feedforward(x_ref))
    # x_slow lags a ramp by about its time constant: Kc v tau at the end
    assert ffs[-1] == pytest.approx(200.0 * 1e-3 * 0.2 * (1 - np.exp(-0.3 / 0.2)), rel=0.05)
    ctrl.end_tracking()
    ctrl.step(0.3e-3)
    after = ctrl.parts()['voltage_feedforward'] - cfg.feedforward(0.3e-3)
    assert after == pytest.approx(ffs[-1], rel=0.02)  # no step at the end
    for _ in range(int(5 * 0.2 / ts)):
        ctrl.step(0.3e-3)
    assert abs(ctrl.parts()['voltage_feedforward'] - cfg.feedforward(0.3e-3)) < 0.01 * after
    # a positioning target takes S alone (the reaching phase and the integrator take the rest)
    ctrl.set_target(0.1e-3)
    assert ctrl.parts()['voltage_feedforward'] == pytest.approx(cfg.feedforward(0.1e-3))


def test_the_integral_rests_inside_its_band_while_holding_and_never_while_tracking():
    """proposed.integral_band: holding a target, an error within the band leaves the
    integral where it is (outside it integrates); while tracking it integrates."""
    import dataclasses

    cfg = dataclasses.replace(load_config(default_config_file()), integral_band=0.25e-6)
    ctrl = Controller(cfg, 1e-3)
    ctrl.set_target(0.0)
    for _ in range(int(cfg.reach_time / 1e-3) + 5):  # into the following phase
        ctrl.step(0.0)
    assert ctrl.phase == core.PHASE_FOLLOWING

    def integral_moves(position):
        before = ctrl.state[core.K_INTEGRAL]
        ctrl.step(position)
        return ctrl.state[core.K_INTEGRAL] != before

    assert not integral_moves(0.2e-6) and not integral_moves(-0.2e-6)
    assert integral_moves(0.3e-6) and integral_moves(-0.3e-6)
    ctrl.track(0.0, 0.0, 0.0)
    assert integral_moves(0.2e-6)


def test_the_shipped_integral_band_quiets_the_hunting_at_1khz(plant):
    """On the default plant the 1 kHz design hunts without its band (the integral
    breaks the stuck mover away, it slips past the target by the Stribeck gap, and
    back): with it, a slip that lands within the band ends the hunting, so the
    Table 2 figure (max |e| over 3-5 s) falls, at the price of a hold offset
    within the band and the encoder's quantum."""
    import dataclasses

    cfg = load_config(default_config_file(1000.0))
    assert cfg.integral_band > 0.0
    targets = np.repeat([-1.0e-3, 0.3e-3, 1.0e-3], 6)
    seeds = np.tile(np.arange(6), 3)
    runs = {}
    for band in (0.0, cfg.integral_band):
        c = dataclasses.replace(cfg, integral_band=band)
        runs[band] = run_positioning(plant, c, targets, seeds, 1000.0, trace_decimate=1)
    plain, banded = runs[0.0], runs[cfg.integral_band]
    assert not plain.faulted.any() and not banded.faulted.any()
    assert banded.max_abs_error.mean() < 0.9 * plain.max_abs_error.mean()
    assert banded.half_range.mean() < plain.half_range.mean()  # less residual vibration
    assert banded.max_abs_error.mean() < 0.7e-6, banded.max_abs_error  # the 1 kHz goal
    error = banded.targets[:, None] - banded.traces[:, 3000:, 1]  # measured, 3-5 s
    assert np.abs(error.mean(axis=1)).max() <= cfg.integral_band + 0.1e-6


def test_a_loop_that_chatters_on_after_its_recovery_trips_and_says_why():
    """The 10 kHz design with every feedback gain x4 chatters between the valve
    limits at about 190 Hz with an error below the oscillation floor: after its
    one chatter recovery it chatters again and the chatter trip latches FAULT,
    the safe command from then on, with the reason in the message."""
    from pam_controller.calibration.tuning import with_gains_scaled

    cfg = with_gains_scaled(load_config(default_config_file(10000.0)), 4.0)
    trace, loop = run_library_loop(cfg, 10000.0, seconds=3.0, seed=2)
    fault = np.nonzero(trace[:, 2] == core.PHASE_FAULT)[0]
    assert fault.size and loop.stats['trips'] == 1, loop.stats
    assert loop.ctrl.state[core.K_TRIP] == core.TRIP_CHATTER
    assert 'kept reversing between the valve limits' in loop.message
    assert 'after its chatter recovery' in loop.message and loop.message.startswith('FAULT:')
    assert np.all(trace[fault[0] :, 1] == cfg.safe_voltage)


def test_the_hold_voltage_is_the_feedforward_and_integral_while_following():
    """What the valve holds when the answers stop: while following, S(x_r) and the
    integral through C_PV (not the PD, compensation and acceleration parts, which
    answer one sample's error); while reaching, idle or in FAULT the command itself."""
    config = load_config(default_config_file())
    plant = Plant(PlantParams.default(), 1e-3, seed=3, position=1e-6)
    ctrl = Controller(config, 1e-3)
    ctrl.set_target(1e-6)
    u = ctrl.step(plant.encoder_counts() * 1e-7)
    assert ctrl.hold_voltage() == u  # idle: the safe command
    ctrl.set_target(0.3e-3)
    differs = 0
    for _ in range(2000):
        u = ctrl.step(plant.encoder_counts() * 1e-7)
        if ctrl.phase == core.PHASE_REACHING:
            assert ctrl.hold_voltage() == u
        else:
            assert ctrl.phase == core.PHASE_FOLLOWING
            s = ctrl.state
            gain = config.cpv.y[-1] / config.cpv.x[-1]  # C_PV: a gain through the origin
            expected = s[core.K_U_FF] + gain * s[core.K_INTEGRAL]
            assert ctrl.hold_voltage() == pytest.approx(expected, abs=1e-12)
            differs += abs(ctrl.hold_voltage() - u) > 1e-4
        plant.step(u)
    assert differs > 100  # the PD and acceleration parts are not in it


def test_late_arrivals_measure_a_backlog_against_the_transports_own_delay():
    """A constant offset between the stamping clock and this one cancels; samples
    held behind a backlog measure how far behind they come; the reference follows a
    slow drift (the windows forget); a restarted source starts afresh."""
    from pam_common.timing import LateArrivals

    ms = 1_000_000
    late = LateArrivals(20 * ms)
    offset = 3_600_000 * ms  # the stamping clock an hour off this one
    # 1 kHz, each sample 0.3-0.5 ms on its way
    for k in range(1000):
        assert late.late_ns(k * ms, k * ms + offset + (3 + k % 3) * ms // 10) <= ms // 5
    # held 200 ms, then let out two a sample: 200 ms late at first, then less
    arrivals = [1000 * ms + 200 * ms + (k // 2) * ms for k in range(400)]
    lateness = [late.late_ns((1000 + k) * ms, a + offset) for k, a in enumerate(arrivals)]
    assert 199 * ms < lateness[0] < 201 * ms
    assert all(b <= a + ms for a, b in zip(lateness, lateness[1:], strict=False))
    assert lateness[-1] < lateness[0]
    assert sum(v > late.limit_ns for v in lateness) > 300
    # a clock 0.1 % fast (1 ms a second): the reference forgets the old offset
    worst = 0
    for k in range(5000):
        t = 2000 + k
        worst = max(worst, late.late_ns(t * ms, t * ms + offset + (t - 2000) * ms // 1000))
    assert worst < 4 * ms, worst
    late.reset()
    assert late.late_ns(0, 5 * ms) == 0


def test_a_sample_that_is_not_a_position_latches_fault_and_leaves_the_filters_clean():
    """A source that sends NaN or inf for the position (a faulty encoder or a bad
    publisher on /pam/encoder): the loop latches FAULT at once with the sample
    named, answers the safe command, and does not step the law (a NaN in its
    filters stayed for good and, tripping, read as an error of nan um); after
    ~/clear_fault the loop holds a target again."""
    from pam_controller.loop import ControllerLoop

    cfg = load_config(default_config_file(1000.0))
    for bad in (float('nan'), float('inf')):
        loop = ControllerLoop(cfg, 1e-3)
        loop.offer_target(0, 0.3e-3)
        for k in range(200):
            u = loop.on_sample((k + 1) * 1_000_000, bad if k == 100 else 0.3e-3)
            if k == 100:
                assert u == cfg.safe_voltage and loop.ctrl.phase == core.PHASE_FAULT
                assert f'is {bad!r}, not a finite position' in loop.message, loop.message
        assert loop.stats['non_finite_samples'] == 1 and loop.stats['trips'] == 0
        assert np.all(np.isfinite(loop.ctrl.state))
        loop.clear_fault()
        loop.offer_target(0, 0.3e-3)
        for k in range(200, 300):
            u = loop.on_sample((k + 1) * 1_000_000, 0.3e-3)
        assert loop.ctrl.phase != core.PHASE_FAULT and np.isfinite(u) and u != cfg.safe_voltage
