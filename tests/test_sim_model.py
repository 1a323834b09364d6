"""pam_sim as a library: parameters, physics shape (T1, T2), sensors, repeatability."""

import math

import numpy as np
import pytest
import yaml

from pam_sim.params import ParameterError, PlantParams, default_plant_file
from pam_sim.plant import Plant


@pytest.fixture(scope='module')
def params():
    return PlantParams.default()


def settle(plant, u, seconds):
    for _ in range(int(seconds / plant.period)):
        plant.step(u)


def test_default_file_loads_and_names_every_parameter(params):
    doc = yaml.safe_load(default_plant_file().read_text())
    assert set(doc['sim_node']['ros__parameters']['plant']) == set(params.as_dict())


def test_out_of_range_parameter_is_refused_with_name_and_range(params):
    with pytest.raises(ParameterError, match=r"'mass' = -1.0 kg is outside .*\[0.01, 100\] kg"):
        params.replace(mass=-1.0)


def test_unknown_and_missing_parameters_are_refused(params):
    with pytest.raises(ParameterError, match='unknown plant parameter'):
        PlantParams({**params.as_dict(), 'colour': 1.0})
    values = params.as_dict()
    del values['damping']
    with pytest.raises(ParameterError, match="missing plant parameter.*damping"):
        PlantParams(values)


def test_a_bad_file_is_refused_naming_the_file(tmp_path, params):
    doc = {
        'sim_node': {'ros__parameters': {'plant': {**params.as_dict(), 'static_friction': 1.0}}}
    }
    path = tmp_path / 'plant.yaml'
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(
        ParameterError, match=r'plant.yaml: static_friction .* must be at least coulomb'
    ):
        PlantParams.from_yaml(path)


def test_static_map_is_monotone_and_saturates_beyond_1_2_volts(params):
    """T1 (Fig. 5a): x(u) monotone, nonlinear, flat beyond about +/-1.2 V."""
    plant = Plant(params, 1e-3, seed=1)
    xs = []
    voltages = [-1.6, -1.2, -0.6, -0.3, 0.0, 0.3, 0.6, 1.2, 1.6]
    for u in voltages:
        plant.reset(0.0, seed=1)
        settle(plant, u, 2.0)
        xs.append(plant.position)
    assert all(b > a for a, b in zip(xs, xs[1:], strict=False))
    gain_centre = (xs[5] - xs[3]) / 0.6
    gain_saturated = (xs[8] - xs[7]) / 0.4
    assert gain_saturated < 0.1 * gain_centre
    # the paper's stroke: saturating near +/-1.5 mm (section 2.3.1)
    assert 1.3e-3 < xs[-1] < 1.6e-3 and -1.6e-3 < xs[0] < -1.3e-3


@pytest.mark.parametrize('u', [0.3, 0.8, -0.5])
def test_open_loop_steps_do_not_overshoot(params, u):
    """T2 (Fig. 4): open-loop steps are smooth, no overshoot, no vibration.

    The supply is held steady: its fluctuation moves a mover at rest by a few
    um near the stroke end (muscle 1 near supply pressure), which is not the
    step response."""
    plant = Plant(params.replace(supply_ripple=0.0), 1e-4, seed=2)
    plant.reset(0.0, seed=2)
    trace = []
    for _ in range(20000):
        plant.step(u)
        trace.append(plant.position)
    trace = np.array(trace) * np.sign(u)
    final = trace[-1]
    assert final > 1e-4
    assert trace.max() <= final + 0.2e-6  # no overshoot beyond 0.2 um
    assert np.all(np.diff(trace) >= -1e-9)  # monotone approach: no vibration


def test_sensors_are_quantised_like_the_rig(params):
    plant = Plant(params, 1e-4, seed=3)
    settle(plant, 0.2, 0.5)
    assert plant.measured_position() == pytest.approx(round(plant.position / 1e-7) * 1e-7)
    p1, p2 = plant.measured_pressures()
    assert (p1 / 1200.0) == pytest.approx(round(p1 / 1200.0)) and abs(
        p1 - plant.pressures[0]
    ) < 3000


def test_same_seed_repeats_exactly_and_another_seed_differs(params):
    def run(seed):
        plant = Plant(params, 1e-4, seed=seed)
        out = []
        for k in range(3000):
            plant.step(0.3 + 0.01 * math.sin(k * 0.01))
            out.append((plant.position, plant.measured_pressures()))
        return out

    assert run(5) == run(5)
    assert run(5) != run(6)


@pytest.mark.parametrize('bad', [float('nan'), float('inf'), -float('inf'), 50.0])
def test_a_bad_command_is_clamped_and_counted_never_integrated(params, bad):
    plant = Plant(params, 1e-4, seed=4)
    for _ in range(100):
        plant.step(bad)
    assert plant.clamped_commands == 100
    assert all(math.isfinite(v) for v in (plant.position, plant.velocity, *plant.pressures))
    if math.isnan(bad):  # NaN -> valve centre: the mover stays put
        assert abs(plant.position - 1e-6) < 1e-6


def test_reset_refuses_a_position_beyond_the_end_stops(params):
    plant = Plant(params, 1e-4)
    with pytest.raises(ParameterError, match='inside the end stops'):
        plant.reset(position=0.01)


def test_period_must_be_a_multiple_of_the_internal_step(params):
    # and the refusal names the accepted rates nearest the request (40 kHz / k)
    with pytest.raises(ParameterError, match=r'whole multiple.*nearest: 8000 Hz and 10000 Hz'):
        Plant(params, 1.1e-4)


def test_amplitude_relation_has_the_papers_dead_zone_and_slope(params):
    """T3 (Fig. 8, eq. 3): small sinusoids show a dead zone, then a line."""
    from pam_controller.calibration.signals import (
        fit_amplitude_relation,
        fundamental_amplitude,
        sinusoid,
    )
    from pam_sim.openloop import run_open_loop

    rate, f = 1e4, 5.0
    xa, pa = [], []
    for a in (0.002, 0.005, 0.01, 0.02, 0.03, 0.05):
        rec = run_open_loop(params, sinusoid(0.0, a, f, 2.0, rate), rate, seed=1)
        xa.append(fundamental_amplitude(rec.x[-10000:], f, rate))
        pa.append(fundamental_amplitude(rec.dp[-10000:], f, rate))
    assert xa[0] == 0.0 and pa[0] > 500.0  # pressure moves, the mover does not
    fit = fit_amplitude_relation(xa, pa, 3e-7)
    assert 0.3e9 < fit.slope < 0.5e9  # 0.3 .. 0.5 MPa/mm
    assert 0.001e6 < fit.dead_zone < 0.003e6  # 0.001 .. 0.003 MPa


def test_step_metrics_see_overshoot_and_vibration():
    from pam_controller.calibration.signals import step_metrics

    t = np.linspace(0, 1, 1000)
    ringing = 1e-4 * (1 - np.exp(-5 * t) * np.cos(60 * t))
    m = step_metrics(ringing, 1e-7)
    assert m['overshoot'] > 0.1 and m['reversals'] >= 4
    smooth = 1e-4 * (1 - np.exp(-5 * t))
    m = step_metrics(smooth, 1e-7)
    assert m['overshoot'] == 0.0 and m['reversals'] == 0


def test_a_force_just_above_static_friction_never_freezes_the_physics(params):
    """Regression: with 6.25 us steps this run once stuck at 291 um for good, the
    spool and pressures frozen, while the controller drove u to its limit."""
    from pam_controller.config import default_config_file, load_config
    from pam_experiments.offline.closed_loop import run_positioning

    fine = params.replace(time_step=6.25e-6)
    r = run_positioning(
        fine,
        load_config(default_config_file()),
        np.array([0.3e-3]),
        np.array([0]),
        trace_decimate=1,
    )
    assert r.max_abs_error[0] < 2e-6
    assert np.abs(r.traces[0, -10000:, 2]).max() < 1.0  # the command never ran away


def test_a_mover_coming_to_rest_inside_a_step_never_freezes_the_physics(params):
    """Regression: a mover that ends a step slower than the stick velocity but not
    yet reversed (here v0 = 1.05 mm/s, stick_velocity 1 mm/s to make the window
    wide; on the default plant 3.5 nm/s -> 0.7 nm/s, a calibrate trial at 500 Hz)
    once left the whole state as it was, every step from then on: the valve's
    commands never acted again (a silent stall of the sim graph)."""
    from pam_sim import model

    wide = params.replace(stick_velocity=1e-3)
    plant = Plant(wide, 1e-3, seed=3, position=0.0)
    plant.state[model.S_STUCK] = 0.0
    plant.state[model.S_V] = 1.05e-3
    p1, p2 = plant.pressures
    plant.step(2.0)
    assert plant.velocity == 0.0 or plant.velocity < 1.05e-3  # it came to rest
    settle(plant, 2.0, 0.2)
    q1, q2 = plant.pressures
    assert plant.state[model.S_SPOOL] > 1.5  # the spool follows the command
    assert (q1 - q2) - (p1 - p2) > 50e3  # and fills muscle 1
    assert plant.position > 100e-6  # which pulls the mover


def test_amplitude_slope_is_independent_of_position(params):
    """T3: eq. (3)'s slope holds at every offset (the paper measured it at 0.5 V),
    although the static stroke is +/-1.5 mm: the pair is stiffer to a 5 Hz
    sinusoid than to a static change (the creep element, docs/plant.md)."""
    from pam_controller.calibration.signals import (
        fit_amplitude_relation,
        fundamental_amplitude,
        sinusoid,
    )
    from pam_sim.openloop import run_open_loop

    rate, f = 1e4, 5.0
    slopes = []
    for offset in (-0.5, 0.0, 0.5):
        xa, pa = [], []
        for a in (0.01, 0.02, 0.03, 0.05):
            rec = run_open_loop(params, sinusoid(offset, a, f, 2.0, rate), rate, seed=1)
            xa.append(fundamental_amplitude(rec.x[-10000:], f, rate))
            pa.append(fundamental_amplitude(rec.dp[-10000:], f, rate))
        slopes.append(fit_amplitude_relation(xa, pa, 3e-7).slope)
    assert all(0.33e9 < s < 0.47e9 for s in slopes), slopes
    assert max(slopes) < 1.15 * min(slopes), slopes


def library_positions(params, config, rate, target, x0, n, step, **probe):
    """The offline batch's measured positions of one run (seed 5) from rest at x0,
    stepping to target at sample ``step``, every sample; ``probe``: extra_delay,
    stalls (pam_experiments.offline.closed_loop.run_positioning)."""
    from pam_experiments.offline.closed_loop import run_positioning

    return run_positioning(
        params,
        config,
        np.array([target]),
        np.array([5]),
        sample_rate=rate,
        duration=n / rate,
        step_time=step / rate,
        window=(1.0, n / rate),
        start_position=x0,
        trace_decimate=1,
        **probe,
    ).traces[0, :, 1]


def sim_positions(sim, law, params, x0, target, n, step, answer):
    """The measured positions of a SimLoop run, every sample, with ``law`` (a
    Controller) stepping each and ``answer(k, u)`` handing its command to the sim."""
    law.set_target(x0)
    measured = []
    for k in range(n):
        if k == step:
            law.set_target(target)
        sim.sample(k * 1_000_000)
        x = sim.counts * params.encoder_resolution
        measured.append(x)
        answer(k, law.step(x))
    return np.array(measured)


@pytest.mark.parametrize('late', [0.0, 0.25, 0.6])
def test_an_external_command_acts_from_when_it_came_as_the_librarys_delay(params, late):
    """sim_node in real time applies an external controller's answer from the
    moment it comes (SimLoop.take_command with its lateness in the period), the
    previous command until then, as a valve does: the same physics as the
    offline kernel's fractional answer delay, sample for sample."""
    from pam_controller.config import default_config_file, load_config
    from pam_controller.controller import Controller
    from pam_sim.loop import SimLoop

    rate, target, x0, n, step = 1000.0, 0.3e-3, 1.0e-6, 1500, 200
    config = load_config(default_config_file(rate))

    def library(delay):
        return library_positions(params, config, rate, target, x0, n, step, extra_delay=delay)

    sim = SimLoop(Plant(params, 1.0 / rate, seed=5, position=x0), 1_000_000)
    law = Controller(config, 1.0 / rate)

    def answer(k, u):
        sim.take_command(u, late)

    measured = sim_positions(sim, law, params, x0, target, n, step, answer)
    offline = library(late)
    assert np.array_equal(measured, offline)
    if late:  # and it is not the answer within the sample
        assert not np.array_equal(library(0.0), offline)


def test_a_stalled_controller_is_held_on_its_hold_voltage_as_the_library_does(params):
    """sim_node's executor (SimLoop, command_hold_after 3): while no answer comes, the
    last command holds for two samples, then the hold voltage it carried
    (ValveCommand.hold_voltage) until the answers resume: the offline stall probe's
    physics sample for sample, and not the last command's."""
    from pam_controller.config import default_config_file, load_config
    from pam_controller.controller import Controller
    from pam_sim.loop import SimLoop

    rate, target, x0, n, step = 1000.0, 0.3e-3, 1.0e-6, 2200, 200
    stall_at, stall = 1500, 60  # samples: while following
    config = load_config(default_config_file(rate))

    def library(hold_after):
        stalls = dict(time=stall_at / rate, duration=stall / rate, hold_after=hold_after)
        return library_positions(params, config, rate, target, x0, n, step, stalls=stalls)

    sim = SimLoop(Plant(params, 1.0 / rate, seed=5, position=x0), 1_000_000, hold_after=3)
    law = Controller(config, 1.0 / rate)

    def answer(k, u):  # a stalled controller answers late: none reaches the valve
        if not stall_at <= k < stall_at + stall:
            sim.take_command(u, 0.0, law.hold_voltage(), sim.sequence)

    measured = sim_positions(sim, law, params, x0, target, n, step, answer)
    assert sim.held_periods == stall - 2
    assert np.array_equal(measured, library(3))
    assert not np.array_equal(library(0), library(3))


def test_the_valves_hysteresis_is_a_band_the_command_moves_in_without_the_spool(params):
    """valve_hysteresis w: a command that turns back moves the spool only after it
    has crossed the band (w), then drags it along at w/2 behind; within the band
    the spool stays where it was, and w = 0 is the valve without hysteresis."""
    from pam_sim import model

    w = 0.04
    plant = Plant(params.replace(valve_hysteresis=w, command_noise=0.0), 1e-4, seed=1)

    def spool_after(u, seconds=0.1):  # the spool lag (100 Hz) settles well within 0.1 s
        settle(plant, u, seconds)
        return plant.state[model.S_SPOOL]

    assert spool_after(0.30) == pytest.approx(0.30 - w / 2, abs=1e-6)  # dragged up
    assert spool_after(0.29) == pytest.approx(0.28, abs=1e-6)  # turned back: held
    assert spool_after(0.27) == pytest.approx(0.28, abs=1e-6)  # still inside the band
    assert spool_after(0.20) == pytest.approx(0.20 + w / 2, abs=1e-6)  # dragged down
    free = Plant(params.replace(command_noise=0.0), 1e-4, seed=1)
    settle(free, 0.29, 0.1)
    assert free.state[model.S_SPOOL] == pytest.approx(0.29, abs=1e-6)


def test_the_valves_stiction_sticks_where_the_command_stops_and_breaks_away_by_its_jump(
    params,
):
    """valve_stiction_jump J within the band S (Choudhury, Thornhill, Shah 2005):
    after the command stops, the spool holds until the command has gone on by J
    (the same way) or by S (back), then jumps and follows (S - J) / 2 behind."""
    from pam_sim import model
    from pam_sim.params import ParameterError

    band, jump = 0.04, 0.01
    plant = Plant(
        params.replace(valve_hysteresis=band, valve_stiction_jump=jump, command_noise=0.0),
        1e-4,
        seed=1,
    )

    def spool_after(u, seconds=0.1):
        settle(plant, u, seconds)
        return plant.state[model.S_SPOOL]

    lag = 0.5 * (band - jump)
    assert spool_after(0.300) == pytest.approx(0.300 - lag, abs=1e-6)  # away from rest
    assert spool_after(0.305) == pytest.approx(0.300 - lag, abs=1e-6)  # on by less than J
    assert spool_after(0.312) == pytest.approx(0.312 - lag, abs=1e-6)  # on by more: slipped
    assert spool_after(0.290) == pytest.approx(0.312 - lag, abs=1e-6)  # back by less than S
    assert spool_after(0.270) == pytest.approx(0.270 + lag, abs=1e-6)  # back by more
    with pytest.raises(ParameterError, match='must not exceed valve_hysteresis'):
        params.replace(valve_hysteresis=0.01, valve_stiction_jump=0.02)


def test_the_slow_creep_drifts_the_mover_for_seconds_and_leaves_the_static_map(params):
    """Rubber creeps over a spectrum of times: with the slow element the mover still
    drifts seconds after a valve step, where the fast element alone has stopped within
    2 s; in the end both rest at the same static position (the element relaxes)."""
    from pam_sim import model

    def positions(slow_stiffness):
        plant = Plant(
            params.replace(
                slow_creep_stiffness=slow_stiffness, slow_creep_time=2.0, supply_ripple=0.0
            ),
            1.0e-3,
        )
        out = []
        for seconds in (2.0, 2.0, 8.0):  # to t = 2, 4, 12 s
            settle(plant, 0.6, seconds)
            out.append(plant.state[model.S_X])
        return np.array(out)

    fast_only, both = positions(0.0), positions(3.0e4)
    assert abs(fast_only[1] - fast_only[0]) < 1e-6  # at rest from 2 s on
    assert both[1] - both[0] > 10e-6  # still creeping towards the static position
    assert abs(both[2] - fast_only[2]) < 5e-6  # the same static map in the end


@pytest.mark.graph  # a fresh interpreter: the order of imports is the point
def test_a_script_that_imports_numba_first_still_gets_the_source_keyed_kernel_cache():
    """numba keys a cache on one file: a script that imports numba before pam_sim must
    still use the cache keyed on every kernel source, or the closed loop keeps a stale
    plant after pam_sim changes (this happened to a sweep script)."""
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k != 'NUMBA_CACHE_DIR'}
    probe = (
        'import numba\n'
        'import pam_sim\n'
        'from numba.core import config\n'
        'from pam_common.kernel_cache import cache_dir\n'
        'print(config.CACHE_DIR == cache_dir(), config.CACHE_DIR)\n'
    )
    out = subprocess.run(
        [sys.executable, '-c', probe], env=env, capture_output=True, text=True, check=True
    ).stdout
    assert out.startswith('True'), out


def test_old_kernel_caches_go_and_recent_ones_stay(tmp_path):
    """Every source change makes a new numba cache (about 3 MB each): the ones
    unused for a week beyond the 8 most recent are removed; one in use stays."""
    import os
    import time

    from pam_common.kernel_cache import KEEP_CACHES, prune

    now = time.time()
    ages_days = [0.5, 1, 2, 3, 4, 5, 6, 6.5, 8, 10, 30, 6.9]  # the last: young, beyond 8
    for i, age in enumerate(ages_days):
        old = tmp_path / f'cache{i:02d}'
        (old / 'pam_sim_x').mkdir(parents=True)
        (old / 'pam_sim_x' / 'k.nbi').write_bytes(b'x')
        os.utime(old, (now - age * 86400, now - age * 86400))
    current = tmp_path / 'current'
    removed = prune(str(current))
    kept = sorted(p.name for p in tmp_path.iterdir())
    # current + the 7 most recent of the others are the 8 newest; of the rest, those
    # older than a week go, and the ones used 6.5 and 6.9 days ago stay
    assert len(removed) == 3 and all(not os.path.exists(p) for p in removed)
    assert 'current' in kept and 'cache11' in kept
    assert {'cache08', 'cache09', 'cache10'}.isdisjoint(kept)
    assert len(kept) == KEEP_CACHES + 2
