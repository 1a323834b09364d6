"""The closed-loop design procedure (issue 13): the tuner, the margin, per-rate
files, the campaign on a LocalCluster."""

import json
import subprocess
import sys

import numpy as np
import pytest
import yaml
from conftest import ROOT, ros2run

from pam_controller.calibration.tuning import (
    TrialMetrics,
    Tuner,
    TuningSettings,
    derivative_cutoff_for,
    dominant_frequency,
    make_tuning_hook,
    rig_budget,
    search_start,
    tracking_looks,
    tune_tracking,
    with_values,
)
from pam_controller.config import ConfigError, default_config_file, load_config
from pam_experiments.cli import calibrate, campaign
from pam_experiments.offline import design as offline_design
from pam_experiments.offline.closed_loop import run_positioning
from pam_experiments.offline.design import OfflineTrials
from pam_sim.params import PlantParams

# Table 1 of the paper with the acceleration feedback the first release shipped
FIXED_GAINS = {
    'proposed.kp': 4.0,
    'proposed.ki': 4.0e10,
    'proposed.kd': 0.15,
    'proposed.ka': 1.25e5,
    'derivative_cutoff': 300.0,
    'acceleration_cutoff': 300.0,
}


def test_dominant_frequency_and_the_nyquist_cap():
    rate = 2000.0
    t = np.arange(2000) / rate
    assert dominant_frequency(np.sin(2 * np.pi * 37.0 * t) + 5.0, rate) == pytest.approx(
        37.0, abs=1
    )
    assert dominant_frequency(np.full(100, 3.0), rate) == 0.0
    s = TuningSettings()
    # the paper's rule, f_d = 10 f_vmax (30 Hz -> 300 Hz) where Nyquist allows it
    assert derivative_cutoff_for(30.0, 10000.0, s) == pytest.approx(300.0)
    # at 500 Hz the same vibration may not push f_d beyond 0.6 x 250 Hz
    assert derivative_cutoff_for(30.0, 500.0, s) == pytest.approx(150.0)
    assert derivative_cutoff_for(30.0, 500.0, s) < 250.0


class ToyLoop:
    """A runner whose score has its minimum at kp = 8 and that goes unstable
    beyond a loop gain of 10 (kp times the probe's gain scale, +2 per sample of
    delay): the tuner's logic without a simulator."""

    def __init__(self, limit=10.0):
        self.limit = limit
        self.calls = []

    def __call__(self, config, rate, targets, seeds, extra_delay=0, gain_scale=1.0):
        kp = config.gains.kp
        self.calls.append((kp, extra_delay, gain_scale))
        loop_gain = kp * gain_scale + 2.0 * extra_delay
        n = len(targets)
        if loop_gain > self.limit:
            err = np.full(n, 500e-6)
            return TrialMetrics(err, err, err, np.ones(n, bool), np.zeros(n))
        err = np.full(n, (0.5 + 0.05 * (kp - 8.0) ** 2) * 1e-6)
        return TrialMetrics(err, err, err * 0.1, np.zeros(n, bool), np.full(n, 20.0))


def test_the_tuner_climbs_to_the_best_gain_that_keeps_the_margin():
    base = load_config(default_config_file())
    toy = ToyLoop()
    result = Tuner(base, toy, [1000.0], TuningSettings(max_trials=60, refine_trials=0)).run()
    kp = result.values['proposed.kp']
    # kp = 8 is best nominally and stable, but x1.5 must stay below a loop gain of 10
    # (kp <= 6.67): of the search's sqrt(2) steps from 4 (5.66, 8) only 5.66 keeps it.
    assert kp == pytest.approx(4.0 * 2**0.5)
    assert result.margin_met
    assert 'margin met' in result.reason
    # never a step into an unstable set: every accepted nominal trial is stable
    assert all(t.stable for t in result.trials if t.probe == 'nominal' and t.stage != 'start')
    # the unstable probes were seen, and stopped the climb
    assert any(not t.stable for t in result.trials if t.probe != 'nominal')


def test_a_start_without_margin_is_backed_off_and_a_budget_is_kept():
    """On a loop that tolerates a loop gain of 5 only, Table 1's kp = 4 lacks the
    margin (x1.5 = 6): the tuner scales it down before searching; a budget of 8
    trials is never exceeded."""
    base = load_config(default_config_file())
    settings = TuningSettings(max_trials=30, refine_trials=0)
    result = Tuner(base, ToyLoop(limit=5.0), [1000.0], settings).run()
    assert result.values['proposed.kp'] == pytest.approx(4.0 * 0.8 * 0.8)
    assert 'scaled by 0.8^2 before the search' in result.reason and result.margin_met
    small = Tuner(base, ToyLoop(limit=5.0), [1000.0], TuningSettings(max_trials=8)).run()
    assert len(small.trials) <= 8
    assert 'budget' in small.reason


class RippleLoop(ToyLoop):
    """A plant that forces a residual on any loop (the supply ripple): 8 um at
    kp = 4, less with more gain, beyond the 5 um stable limit with no trip; the
    loop still goes unstable beyond a loop gain of 10."""

    def __call__(self, config, rate, targets, seeds, extra_delay=0, gain_scale=1.0):
        kp = config.gains.kp
        n = len(targets)
        if kp * gain_scale + 2.0 * extra_delay > self.limit:
            err = np.full(n, 500e-6)
            return TrialMetrics(err, err, err, np.ones(n, bool), np.zeros(n))
        err = np.full(n, 32e-6 / (kp * gain_scale))
        return TrialMetrics(err, err, err * 0.1, np.zeros(n, bool), np.full(n, 4.0))


class CreepingLoop(ToyLoop):
    """A loop that loses stability with gain without tripping: 2 um per unit of
    loop gain, beyond 5 um at kp = 4."""

    def __call__(self, config, rate, targets, seeds, extra_delay=0, gain_scale=1.0):
        n = len(targets)
        err = np.full(n, 2e-6 * config.gains.kp * gain_scale)
        return TrialMetrics(err, err, err * 0.1, np.zeros(n, bool), np.full(n, 40.0))


def test_a_residual_the_plant_forces_is_not_backed_off_and_instability_still_is():
    """A start beyond the stable limit with no trip: where lower gains make it worse
    (a residual the plant forces) the search judges against 1.5 x the start's worst
    and climbs to the gain that keeps the margin (kp 4 -> 5.66; 8 trips with the gain
    probe), margin met, the reason saying so; where lower gains calm it (a loop
    losing stability) the gains are backed off as before, until x1.5 holds."""
    base = load_config(default_config_file())
    settings = TuningSettings(max_trials=40, refine_trials=0)
    forced = Tuner(base, RippleLoop(), [1000.0], settings).run()
    assert forced.values['proposed.kp'] == pytest.approx(4.0 * 2**0.5)
    assert forced.margin_met and 'forced by the plant' in forced.reason
    assert 'judged against 12 um' in forced.reason
    assert 'scaled by' not in forced.reason
    creeping = Tuner(base, CreepingLoop(), [1000.0], settings).run()
    assert 'forced by the plant' not in creeping.reason
    assert 'scaled by 0.8^4 before the search' in creeping.reason and creeping.margin_met
    # (then the search goes lower still: this loop's error only falls with the gain)
    assert creeping.values['proposed.kp'] <= 4.0 * 0.8**4 + 1e-9


def test_the_last_back_off_is_probed_before_the_budget_goes_to_the_search():
    """A loop that holds the margin only at Table 1's kp x 0.8^5 (the fifth and last
    back-off), on a budget that the search would use up: the fifth back-off's margin
    is probed first, so the file says margin met, at the gains that have it."""
    base = load_config(default_config_file())
    settings = TuningSettings(max_trials=16, refine_trials=0)
    result = Tuner(base, ToyLoop(limit=3.5), [1000.0], settings).run()
    assert result.values['proposed.kp'] == pytest.approx(4.0 * 0.8**5)
    assert result.margin_met and 'scaled by 0.8^5' in result.reason


def test_the_trial_budget_is_the_rig_time_the_plan_and_the_tracking_trials_leave():
    """15 min of rig time per rate: the plan (150 s) and four looks at the tracking
    trials (130 s) leave 620 s, ten trials of 5 targets x 2 runs x 6.2 s; no cap
    keeps max_trials; a cap that cannot hold three trials is refused with what to
    change."""
    s = TuningSettings()
    budget = rig_budget(s, 150.0, 130.0)
    assert budget.trial_s == pytest.approx(62.0) and budget.max_trials == 10
    assert budget.total_s <= 15 * 60 and 'of the 15 min cap' in budget.line()
    assert rig_budget(TuningSettings(max_rig_minutes=0.0), 150.0, 130.0).max_trials == 100
    with pytest.raises(ValueError, match='raise max_rig_minutes'):
        rig_budget(TuningSettings(max_rig_minutes=6.0), 150.0, 130.0)
    with pytest.raises(ValueError, match='max_rig_minutes must be'):
        TuningSettings(max_rig_minutes=-1.0)


def test_the_tuning_hook_spends_no_more_rig_time_than_the_cap():
    """Through the hook calibrate uses: a tuner that would take 60 trials gets what
    fits in 5 min after a 60 s plan and at most 52.5 s of tracking trials (seven
    looks of 7.5 s; one trial of 5 x 1 runs: 31 s -> 6 trials); the file's
    provenance says the whole procedure's rig time, within the cap."""
    params = yaml.safe_load(default_config_file().read_text())['controller_node']
    params = params['ros__parameters']
    settings = TuningSettings(max_trials=60, runs_per_target=1, max_rig_minutes=5.0)
    lines = []
    hook = make_tuning_hook(
        ToyLoop(),
        [1000.0],
        settings,
        lines.append,
        plan_seconds=60.0,
        tracking_seconds=lambda config, rate: 7.5,
    )
    _values, provenance, _rates, _report, _margin = hook(params)
    assert any('at most 6 trials x 31 s' in line for line in lines), lines
    assert len(yaml.safe_load(provenance['tuning_trials'])) <= 6
    assert provenance['rig_minutes_per_rate'] <= 5.0


def test_a_warm_start_searches_from_the_installed_design_and_a_bad_one_is_refused():
    """From the installed design for the rate (a rig's 15 minutes adapt it): the
    first trial is that design's gains, band and filters, and the reason says where
    the search began; a start the loop cannot hold is backed off as Table 1 is;
    a file that does not load is refused before anything runs, with what is
    accepted."""
    start, name = search_start('installed', 1000.0)
    installed = load_config(default_config_file(1000.0))
    assert start['proposed.kp'] == installed.gains.kp and name.startswith('the gains of')
    assert start['proposed.integral_band'] == installed.integral_band
    base = load_config(default_config_file())
    warm = {**start, 'proposed.kp': 5.0, 'proposed.ka': 0.0}
    settings = TuningSettings(max_trials=30, refine_trials=0, start=warm, start_name=name)
    result = Tuner(base, ToyLoop(), [1000.0], settings).run()
    first = result.trials[0]
    assert first.stage == 'start' and first.values['proposed.kp'] == 5.0
    assert first.values['proposed.integral_band'] == installed.integral_band
    assert f'the search started from {name}' in result.reason and result.margin_met
    held = TuningSettings(max_trials=30, refine_trials=0, start={**warm, 'proposed.kp': 9.0})
    backed = Tuner(base, ToyLoop(), [1000.0], held).run()
    assert any(t.stage == 'backoff' for t in backed.trials)
    assert 'lacked the margin here' in backed.reason
    assert search_start('paper', 1000.0) == (None, "Table 1's gains")
    with pytest.raises(ValueError, match="accepted: 'installed'"):
        search_start('/no/such/controller.yaml', 1000.0)
    with pytest.raises(ValueError, match='start must give'):
        TuningSettings(start={'proposed.kq': 1.0})
    assert calibrate.main(['--start-from', '/no/such/controller.yaml']) == 2


def test_with_no_ka_the_tracking_trials_look_only_at_the_kd_shares():
    base = with_values(load_config(default_config_file()), {'proposed.ka': 0.0})
    looks = []

    def runner(config, rate, extra_delay=0.0):
        t = config.tracking
        looks.append((t.ka_scale, t.kd_scale, t.ki_scale, extra_delay))
        return [('ramp', 3e-6, False)]

    values, lines = tune_tracking(base, runner, [1000.0], lambda _: None, margin_delay=1.0)
    # the Kd shares, then a raised Ki share that does not pay, then the margin
    assert looks == [
        (1.0, 1.0, 1.0, 0.0),
        (1.0, 0.5, 1.0, 0.0),
        (1.0, 1.0, 4.0, 0.0),
        (1.0, 1.0, 1.0, 1.0),
    ]
    assert values['tracking.ki_scale'] == 1.0
    assert 'Kd shares' in lines[0]
    assert tracking_looks(base) >= len(looks)


def test_the_tracking_trials_raise_the_ki_share_while_it_pays_and_the_margin_holds():
    """Ki x4 and x8 while tracking lower the RMS here: the file takes x8 where it
    holds one more sample of delay, and the full Ki share (looked at with that
    delay too) where it trips there; the lines say which and why."""
    base = load_config(default_config_file())

    def runner_with(margin_trips_above):
        def runner(config, rate, extra_delay=0.0):
            t = config.tracking
            rms = 3e-6 / t.ki_scale**0.5 + (1e-6 if t.kd_scale == 1.0 else 0.0)
            tripped = extra_delay > 0 and t.ki_scale > margin_trips_above
            return [('ramp', rms, tripped)]

        return runner

    values, lines = tune_tracking(base, runner_with(10.0), [1000.0], lambda _: None, 1.0)
    assert values['tracking.ki_scale'] == 8.0 and values['tracking.kd_scale'] == 0.5
    assert 'ki_scale=4: worst RMS 1.50 um' in '; '.join(lines)
    assert tracking_looks(base) >= len(lines)
    values, lines = tune_tracking(base, runner_with(1.0), [1000.0], lambda _: None, 1.0)
    assert values['tracking.ki_scale'] == 1.0 and values['tracking.kd_scale'] == 0.5
    assert 'ki_scale=8: worst RMS 1.06 um, 1 trips' in lines[-2]
    assert lines[-1].endswith('ki_scale=1: worst RMS 3.00 um')


def test_tracking_only_keeps_the_positioning_design_and_chooses_the_shares_again(tmp_path):
    """calibrate --tracking-only on a file whose tracking shares were set by hand
    (full Ka and Kd while sliding, which trips): the tracking trials choose them
    again at the file's loop delay, with the margin's look, and nothing of the
    positioning design changes; a missing file is refused with the reason."""
    source = yaml.safe_load(open(default_config_file()))
    params = source['controller_node']['ros__parameters']
    params['tracking'].update(ka_scale=1.0, kd_scale=1.0)
    given, out = tmp_path / 'given.yaml', tmp_path / 'out.yaml'
    given.write_text(yaml.safe_dump(source, sort_keys=False))
    assert calibrate.main(['--tracking-only', str(given), '--output', str(out)]) == 0
    written = yaml.safe_load(open(out))['controller_node']['ros__parameters']
    assert (written['tracking']['ka_scale'], written['tracking']['kd_scale']) != (1.0, 1.0)
    assert 'tracking margin (+1 sample of delay)' in written['provenance']['tuning_tracking']
    for key in ('proposed', 'tables', 'answer_delay_tolerance', 'design_rates'):
        assert written[key] == params[key], key
    assert load_config(str(out), 'proposed').tracking.kd_scale == written['tracking']['kd_scale']
    code = calibrate.main(['--tracking-only', str(tmp_path / 'none.yaml'), '--output', str(out)])
    assert code == 2


def test_the_refinement_goes_past_the_line_search_step_up_to_the_margin():
    """The line searches stop at kp = 5.66 (their next sqrt(2) step, 8, lacks the
    margin); CMA-ES over the gains together finds a better kp between the two,
    never one beyond the margin (x1.5 within a loop gain of 10: kp <= 6.67), and
    a budget that ends it keeps its best so far; the same settings give the same
    result."""
    base = load_config(default_config_file())
    result = Tuner(base, ToyLoop(), [1000.0], TuningSettings(max_trials=100)).run()
    kp = result.values['proposed.kp']
    assert 4.0 * 2**0.5 * 1.02 < kp <= 10.0 / 1.5, kp
    assert 'CMA-ES refinement took the mean from 0.775' in result.reason
    assert result.margin_met
    chosen = [t for t in result.trials if t.values == result.values]
    assert {t.probe for t in chosen} == {
        'nominal',
        'validation',
        'extra_delay=1',
        'gain_scale=1.5',
    }
    assert all(t.stable for t in chosen)
    assert any(t.stage == 'cma' and not t.stable for t in result.trials)  # it looked beyond
    again = Tuner(base, ToyLoop(), [1000.0], TuningSettings(max_trials=100)).run()
    assert again.values == result.values
    short = Tuner(base, ToyLoop(), [1000.0], TuningSettings(max_trials=24)).run()
    assert 'ended the refinement' in short.reason and short.margin_met
    assert short.best_nominal().score_um <= 0.775


class LuckyLoop(ToyLoop):
    """ToyLoop, except that above kp = 6 the trials' own seeds are lucky (0.3 um)
    and others are not (0.9 um): a set that only looks better."""

    def __call__(self, config, rate, targets, seeds, extra_delay=0, gain_scale=1.0):
        m = super().__call__(config, rate, targets, seeds, extra_delay, gain_scale)
        if config.gains.kp <= 6.0 or m.faulted.any():
            return m
        err = np.where(np.asarray(seeds) < 1000, 0.3e-6, 0.9e-6)
        return TrialMetrics(err, err, err * 0.1, m.faulted, m.residual_hz)


def test_the_refinement_does_not_take_a_set_that_only_won_on_its_own_seeds():
    base = load_config(default_config_file())
    result = Tuner(base, LuckyLoop(), [1000.0], TuningSettings(max_trials=100)).run()
    assert result.values['proposed.kp'] <= 6.0, result.values
    lucky = [t for t in result.trials if t.probe == 'validation' and t.values['proposed.kp'] > 6]
    assert lucky and all(t.score_um == pytest.approx(0.9) for t in lucky)


def test_an_unstable_trial_is_stopped_safe_and_not_taken():
    """A trial with gains far too high trips (the core's oscillation or
    following-error trip): the valve gets the safe command, and the tuner marks
    the set unstable."""
    plant = PlantParams.default()
    cfg = with_values(load_config(default_config_file()), {**FIXED_GAINS, 'proposed.kd': 0.6})
    s = TuningSettings()
    runs = run_positioning(
        plant,
        cfg,
        np.array([1e-3]),
        np.array([0]),
        sample_rate=1000.0,
        duration=s.duration,
        step_time=s.step_time,
        window=s.window,
        trace_decimate=1,
    )
    assert runs.faulted[0]
    tail = runs.traces[0, -100:]
    assert np.all(tail[:, 2] == cfg.safe_voltage)  # the safe command, held
    # the mover did not run to the stops before the trip (end stops at 3 mm)
    assert np.max(np.abs(runs.traces[0, :, 0])) < 2.5e-3
    trial = OfflineTrials(plant, s)(cfg, 1000.0, np.array([1e-3]), np.array([0]))
    assert trial.faulted.all()


def test_the_margin_refuses_the_fixed_gains_at_1khz(tmp_path):
    """Table 1's gains (with Ka) hold nominally at 1 kHz on the default plant,
    but not with one more sample of delay: the procedure's margin refuses them."""
    plant = PlantParams.default()
    base = load_config(default_config_file())
    tuner = Tuner(base, OfflineTrials(plant, TuningSettings()), [1000.0])
    ok, probes = tuner.margin(dict(FIXED_GAINS), 'margin')
    assert not ok
    assert not probes[0].stable and probes[0].probe == 'extra_delay=1'


def test_a_plant_the_fixed_gains_cannot_hold_at_1khz_is_held_by_the_procedure(tmp_path):
    """+40 % valve area: the shipped gains with freshly measured tables trip at
    1 kHz; the procedure (tables, then tuning with its margin) holds every
    Table 2 target, and writes why into the file."""
    plant = PlantParams.default().replace(valve_max_area=8.1e-6)
    targets = np.array([-1e-3, -0.5e-3, 0.0, 0.3e-3, 0.5e-3, 0.7e-3, 1e-3])
    untuned = tmp_path / 'untuned.yaml'
    code = calibrate.calibrate(
        plant, [1000.0], str(untuned), '', quick=True, tune=False, progress=lambda _: None
    )
    assert code == 0
    # judged as the procedure judges a design: without the chatter recovery's net
    fixed = with_values(load_config(untuned), {**FIXED_GAINS, 'chatter_reversals': 0})
    before = run_positioning(plant, fixed, targets, np.zeros(7, int), sample_rate=1000.0)
    assert before.faulted.any() or before.max_abs_error.max() > 5e-6

    tuned = tmp_path / 'tuned.yaml'
    code = calibrate.calibrate(
        plant,
        [1000.0],
        str(tuned),
        '',
        quick=True,
        settings=TuningSettings(max_trials=30),
        progress=lambda _: None,
    )
    assert code == 0
    cfg = load_config(tuned)
    after = run_positioning(plant, cfg, targets, np.zeros(7, int), sample_rate=1000.0)
    assert not after.faulted.any()
    assert after.max_abs_error.max() < 5e-6
    doc = yaml.safe_load(tuned.read_text())['controller_node']['ros__parameters']
    assert doc['design_rates'] == [1000.0]
    assert 'margin met' in doc['provenance']['tuning']
    trials = yaml.safe_load(doc['provenance']['tuning_trials'])
    assert len(trials) <= 30 and {'proposed.kp', 'stage', 'stable'} <= set(trials[0])


def test_calibrate_says_when_the_margin_cannot_be_met(tmp_path):
    """A margin no gain set meets (the feedback x20): exit code 5, and the file
    says MARGIN NOT MET."""
    out = tmp_path / 'c.yaml'
    code = calibrate.main(
        [
            '--quick',
            '--rate',
            '1000',
            '--max-trials',
            '8',
            '--margin-gain',
            '20',
            '--output',
            str(out),
            '--report',
            '',
        ]
    )
    assert code == 5
    assert (
        'MARGIN NOT MET'
        in yaml.safe_load(out.read_text())['controller_node']['ros__parameters']['provenance'][
            'tuning'
        ]
    )


def test_bad_rates_are_refused_with_what_is_accepted(capsys):
    assert calibrate.main(['--rate', '1000,fast']) == 2
    assert 'expected Hz' in capsys.readouterr().err
    assert calibrate.main(['--rate', '0']) == 2
    assert '[1, 20000] Hz' in capsys.readouterr().err


def _file_designed_for(tmp_path, rates):
    doc = yaml.safe_load((ROOT / 'config/controller.yaml').read_text())
    doc['controller_node']['ros__parameters']['design_rates'] = rates
    path = tmp_path / 'designed.yaml'
    path.write_text(yaml.safe_dump(doc))
    return path


@pytest.mark.graph
def test_a_file_designed_for_1khz_is_refused_at_800hz_and_runs_at_10khz(tmp_path):
    """Slower than designed, one sample of delay is longer than the margin was
    checked with: controller_node refuses the file unless allow_other_rate; faster,
    it runs (offline the 1 kHz design at 10 kHz holds with the margin's probes), and
    the offline protocols say which it is."""
    path = _file_designed_for(tmp_path, [1000.0])
    cfg = load_config(path)
    assert cfg.rate_mismatch(1000.0) is None
    assert cfg.rate_mismatch(1005.0) is None  # within 1 %
    assert 'designed for 1000 Hz, not 800 Hz: slower' in cfg.rate_mismatch(800.0)
    assert 'designed for 1000 Hz and runs at 10000 Hz, faster' in cfg.rate_mismatch(10000.0)
    assert cfg.runs_faster_than_designed(10000.0) and not cfg.runs_faster_than_designed(800.0)
    node = subprocess.run(
        ros2run(
            'pam_controller',
            'controller_node',
            '--ros-args',
            '-p',
            f'config_file:={path}',
            '-p',
            'sample_rate:=800.0',
        ),
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert node.returncode == 2, node.stdout + node.stderr
    assert 'designed for 1000 Hz, not 800 Hz' in node.stderr
    assert 'allow_other_rate' in node.stderr
    for rate, said in (
        ('800', 'WARNING: the controller file was designed for 1000 Hz, not'),
        ('10000', 'note: the controller file was designed for 1000 Hz and runs'),
    ):
        offline = subprocess.run(
            [sys.executable, '-m', 'pam_experiments.cli.table2', '--config', str(path),
             '--runs', '1', '--rates', rate, '--variants', 'proposed', '--targets', '0.3'],
            capture_output=True,
            text=True,
            timeout=120,
        )  # fmt: skip
        assert offline.returncode == 0
        assert said in offline.stdout, offline.stdout


def test_a_design_runs_faster_than_it_was_made_for_and_not_slower():
    """check_design_rate as the nodes call it: faster than designed, a line on the
    log at info level; slower, refused unless allowed, then a warning."""
    from pam_controller.config import check_design_rate

    class Log:
        def __init__(self):
            self.lines = []

        def info(self, text):
            self.lines.append(('info', text))

        def warning(self, text):
            self.lines.append(('warning', text))

    class Node:
        def __init__(self):
            self.log = Log()

        def get_logger(self):
            return self.log

    cfg = load_config(default_config_file(1000.0))
    node = Node()
    check_design_rate(node, cfg, 2500.0, allow=False)
    assert node.log.lines and node.log.lines[0][0] == 'info'
    assert 'runs at 2500 Hz, faster' in node.log.lines[0][1]
    with pytest.raises(ConfigError, match='slower than designed.*allow_other_rate'):
        check_design_rate(Node(), cfg, 800.0, allow=False)
    allowed = Node()
    check_design_rate(allowed, cfg, 800.0, allow=True)
    assert allowed.log.lines[0][0] == 'warning'
    quiet = Node()
    check_design_rate(quiet, cfg, 1000.0, allow=False)
    assert quiet.log.lines == []


@pytest.mark.graph
def test_a_filter_above_nyquist_is_refused_at_start_up(tmp_path):
    doc = yaml.safe_load((ROOT / 'config/controller_500hz.yaml').read_text())
    doc['controller_node']['ros__parameters']['derivative_cutoff'] = 300.0
    path = tmp_path / 'f.yaml'
    path.write_text(yaml.safe_dump(doc))
    cfg = load_config(path)
    assert 'at or above the Nyquist frequency of 500 Hz' in cfg.nyquist_problem(500.0)
    assert cfg.nyquist_problem(1000.0) is None
    node = subprocess.run(
        ros2run('pam_controller', 'controller_node', '--ros-args', '-p', f'config_file:={path}',
                '-p', 'sample_rate:=500.0'),
        capture_output=True,
        text=True,
        timeout=60,
    )  # fmt: skip
    assert node.returncode == 2 and 'derivative_cutoff = 300 Hz' in node.stderr, node.stderr


def test_the_installed_design_is_picked_by_rate():
    from pam_controller.config import default_config_file

    for rate in (500.0, 1000.0, 2000.0, 5000.0, 10000.0):
        cfg = load_config(default_config_file(rate))
        assert cfg.rate_mismatch(rate) is None and cfg.nyquist_problem(rate) is None
    assert default_config_file(1234.0).name == 'controller.yaml'
    assert default_config_file(1000.0).name == 'controller.yaml'
    assert default_config_file(None).name == 'controller.yaml'
    # the design for a loop whose answers come half a 1 kHz period late stays
    # installed for config_file, with the delay it was made for recorded
    slow = default_config_file(1000.0).parent / 'controller_1000hz_half_sample.yaml'
    doc = yaml.safe_load(slow.read_text())['controller_node']['ros__parameters']
    assert doc['answer_delay_tolerance'] == 1.5
    assert 'on a loop delay of 0.5 sample' in doc['provenance']['tuning']
    assert load_config(slow).rate_mismatch(1000.0) is None


def test_design_rates_are_validated():
    doc = yaml.safe_load((ROOT / 'config/controller.yaml').read_text())
    params = doc['controller_node']['ros__parameters']
    params['design_rates'] = [1000.0, -5.0]
    from pam_controller.config import load_config_dict

    with pytest.raises(ConfigError, match='design_rates'):
        load_config_dict(params)


def test_the_draws_are_deterministic_and_inside_their_ranges():
    a, drawn_a = campaign.draw_plant(7, 3)
    b, drawn_b = campaign.draw_plant(7, 3)
    assert drawn_a == drawn_b
    assert campaign.draw_plant(7, 4)[1] != drawn_a
    base = PlantParams.default()
    for _ in range(20):
        _, d = campaign.draw_plant(7, _)
        assert 0.6 <= d['mass'] / base.mass <= 1.4
        assert 0.5 <= d['valve_edge_width'] / base.valve_edge_width <= 2.0
        assert 4e5 <= d['supply_pressure'] <= 6e5
        assert 1.2 <= d['static_friction'] / d['coulomb_friction'] <= 1.85


@pytest.mark.graph
def test_a_four_plant_campaign_on_a_local_cluster_resumes(tmp_path):
    """4 plants on a 2-worker LocalCluster (a small budget), the report printed;
    a re-run finds them done and runs nothing."""
    args = [
        sys.executable, '-m', 'pam_experiments.cli.campaign', '--plants', '4', '--seed', '3',
        '--rates', '1000', '--max-trials', '4', '--table2-runs', '1', '--quick-plan',
        '--workers', '2', '--out', str(tmp_path),
    ]  # fmt: skip
    first = subprocess.run(args, capture_output=True, text=True, timeout=600)
    assert first.returncode == 0, first.stdout + first.stderr
    assert '0 already in' in first.stdout and '4 to run' in first.stdout
    assert '| 1000 |' in first.stdout and 'Worst plants at 1000 Hz' in first.stdout
    lines = (tmp_path / 'seed3' / 'results.jsonl').read_text().splitlines()
    records = [json.loads(x) for x in lines]
    assert sorted(r['index'] for r in records) == [0, 1, 2, 3]
    # every plant either gave its Table 2 means or was refused by the procedure
    # itself, with the reason, and the report lists it; nothing else (a crash) passes
    for r in records:
        result = r['rates']['1000']
        if 'error' in result:
            assert result['error'].startswith('the procedure could not fit'), result['error']
            assert f"plant {r['index']}: {result['error']}" in first.stdout
        else:
            assert len(result['mean_um']) == 7 and all(m > 0 for m in result['mean_um'])
    assert sum('mean_um' in r['rates']['1000'] for r in records) >= 2
    assert (tmp_path / 'seed3' / 'campaign.png').stat().st_size > 1000
    again = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert again.returncode == 0
    assert '4 already in' in again.stdout and '0 to run' in again.stdout
    # the same seed draws the same plants: the records are repeatable
    assert campaign.draw_plant(3, 2)[1] == next(r for r in records if r['index'] == 2)['plant']


def test_the_shipped_designs_on_random_plants_count_the_reaches_they_corrected(tmp_path):
    """`campaign --shipped`: the installed design for the rate on a random plant, not
    re-made. Plant 10 of seed 1 (valve edge 0.78x, supply 1.17x: the open-loop reach
    lands 300 um past the targets at 1 kHz, and tripped at every target but 0 before
    the reach was corrected) reaches again with S corrected at every target but 0,
    trips on none and holds every target within 1.5 um; plant 0 holds every target."""
    from pam_controller.config import default_config_file, load_config

    settings = campaign.CampaignSettings(rates=(1000.0,), table2_runs=1, shipped=True)
    far = campaign.run_plant(1, 10, settings)
    assert far['shipped'] is True
    result = far['rates']['1000']
    installed = load_config(default_config_file(1000.0)).gains
    assert result['gains']['kp'] == installed.kp and result['gains']['ki'] == installed.ki
    assert result['corrected_reach_runs'] == 6 and result['trips'] == 0, result
    assert result['worst_reach_left_um'] < 100.0 and result['worst_mean_um'] < 1.5, result
    near = campaign.run_plant(1, 0, settings)['rates']['1000']
    assert near['trips'] == 0 and near['worst_mean_um'] < 2.0, near
    # a results file keeps the two kinds apart: a re-made campaign does not resume
    # from the shipped records
    path = tmp_path / 'results.jsonl'
    path.write_text(json.dumps(far) + '\n')
    assert campaign.load_results(path, 1, shipped=False) == {}
    assert list(campaign.load_results(path, 1, shipped=True)) == [10]


def _play(player, plant):
    """Feed a TrialPlayer from the library plant, one sample at a time."""
    commands = []
    while not player.finished:
        u = player.command(plant.measured_position())
        commands.append(u)
        plant.step(u)
    return np.array(commands)


def test_the_trial_player_plays_the_trials_a_rig_would_run():
    """The runner the calibrate node uses through the topics, here fed by the
    library plant: a trial holds sub-5 um at both targets after returning home;
    an unstable set trips, and the player sends the safe command from then on."""
    from pam_controller.calibration.trials import TrialPlayer
    from pam_sim.plant import Plant

    base = load_config(default_config_file())
    s = TuningSettings()
    player = TrialPlayer(base, 1000.0, [0.5e-3, -0.3e-3], s)
    assert player.samples == 2 * (2000 + 4200)
    _play(player, Plant(PlantParams.default(), 1e-3, seed=1))
    m = player.metrics()
    assert not m.faulted.any() and np.all(m.max_abs_error < 5e-6), m

    unstable = with_values(base, {**FIXED_GAINS, 'proposed.kd': 0.6})
    player = TrialPlayer(unstable, 1000.0, [1e-3], s)
    u = _play(player, Plant(PlantParams.default(), 1e-3, seed=1))
    m = player.metrics()
    assert m.faulted.all()
    assert np.all(u[-500:] == base.safe_voltage)
    with pytest.raises(ValueError, match='working range'):
        TrialPlayer(base, 1000.0, [5e-3], s)


def test_the_margin_probes_judge_the_move_home_on_a_rig_and_offline():
    """The move home is where the paper's fixed switch tripped with one more sample
    of delay (the 1 kHz design, `make margin`): a probe's delay acts on the trial's
    return home too. Through the player (the rig's path) the run after the 1 mm
    step, whose return is that move, trips; offline each run's move home from its
    target is run with the probe. With the arrival rule neither trips; nominal
    trials leave the return as it was."""
    from pam_controller.calibration.trials import TrialPlayer
    from pam_sim.plant import Plant

    base = load_config(default_config_file(1000.0))
    fixed = with_values(base, {'reach_arrival_speed': 0.0, 'chatter_reversals': 0})
    rule = with_values(base, {'chatter_reversals': 0})
    s = TuningSettings()

    def played(config, delay):
        player = TrialPlayer(config, 1000.0, [1e-3, 0.3e-3], s, extra_delay=delay)
        _play(player, Plant(PlantParams.default(), 1e-3, seed=1))
        return player.metrics().faulted

    assert played(fixed, 1).tolist() == [False, True]
    assert not played(fixed, 0).any() and not played(rule, 1).any()

    offline = OfflineTrials(PlantParams.default(), s, 0)
    targets, seeds = np.full(4, 1e-3), np.arange(4)
    out = run_positioning(
        PlantParams.default(), fixed, targets, seeds, sample_rate=1000.0, duration=s.duration,
        step_time=s.step_time, window=s.window, extra_delay=1,
    )  # fmt: skip
    assert not out.faulted.any()  # the step out holds with the probe: the move home trips
    assert offline(fixed, 1000.0, targets, seeds, 1, 1.0).faulted.all()
    assert not offline(fixed, 1000.0, targets, seeds, 0, 1.0).faulted.any()
    assert not offline(rule, 1000.0, targets, seeds, 1, 1.0).faulted.any()


def test_a_trial_on_a_mover_that_does_not_move_stops_and_says_why():
    """The commands do not act (the supply off, a sample stream that is not the
    valve's): the mover stands still where it rests. No gain may be judged on it:
    the player stops 2 s after the step with the reason, and every run counts
    as failed; a mover that moves, however badly, is judged."""
    from pam_controller.calibration.trials import TrialPlayer

    base = load_config(default_config_file())
    s = TuningSettings()
    player = TrialPlayer(base, 1000.0, [-1e-3, 1e-3], s)
    n = 0
    while not player.finished:
        player.command(11.4e-6)
        n += 1
    assert n == 2000 + 200 + 2000 + 1  # return, rest, 2 s after the step: the safe command
    assert 'did not move' in player.stalled and 'of 1011 um' in player.stalled
    assert player.metrics().faulted.all()

    sluggish = TrialPlayer(base, 1000.0, [1e-3], s)
    x = 0.0
    while not sluggish.finished:
        sluggish.command(x)
        if sluggish.k > 2200:
            x = min(x + 0.1e-6, 0.2e-3)  # 0.2 mm of a 1 mm step: judged
    assert sluggish.stalled == '' and sluggish.metrics().max_abs_error[0] > 0.7e-3


def test_a_staircase_that_passes_the_position_limit_is_run_again_shorter():
    """A rig with a longer stroke (here: a plant of the campaign whose staircase
    reached 2 mm at 1.5 V) is measured short of that stair, not stopped: on the
    graph (PlanPlayer) and offline alike, and the fits then succeed."""
    from pam_controller.calibration.design import analyse
    from pam_controller.calibration.plan import CalibrationPlan, PlanPlayer

    plan = CalibrationPlan()
    player = PlanPlayer(plan, 1000.0)
    u = [player.command(0.0) for _ in range(5000)]  # up the staircase's lead-in and first stairs
    assert max(abs(v) for v in u) > 0.0
    player.command(2.5e-3)  # the mover passes the 2 mm limit
    assert not player.stopped and player.narrowed
    assert player.plan.max_voltage < plan.max_voltage and player.k == 0
    assert player.command(0.0) == player.experiments[0].u[0]  # the shorter staircase starts

    plant, _ = campaign.draw_plant(1, 53)
    recs = offline_design.run_offline(plant, plan, 1000.0, seed=1)
    assert recs[0][0].levels[-1] < plan.max_voltage
    result = analyse(plan, recs, plant.encoder_resolution)
    assert result.feedforward_position[-1] > 1.0e-3


def test_the_tracking_trial_player_runs_the_tracking_trials_a_rig_would_run():
    """calibrate's tracking trials through the topics (here fed by the library
    plant, 1 kHz): two moves (one approached from +0.5 mm), a ramp and a sine,
    each tracked a few um RMS as the offline trials track them; full Ka and Kd while
    sliding trip, which the player counts and answers with the safe command. The
    margin's look (one sample more of delay) holds the design's shares and trips
    full Kd."""
    from pam_controller.calibration.trials import TrackingTrialPlayer
    from pam_controller.calibration.tuning import TRACKING_TRIALS
    from pam_experiments.offline.tracking import run_case
    from pam_sim.plant import Plant

    base = with_values(load_config(default_config_file()), {'tracking.ka_scale': 0.25})
    player = TrackingTrialPlayer(base, 1000.0, TRACKING_TRIALS)
    _play(player, Plant(PlantParams.default(), 1e-3, seed=1))
    results = player.results()
    assert [name for name, *_ in results] == list(TRACKING_TRIALS)
    for name, rms, tripped in results:
        offline = run_case(
            PlantParams.default(), base, name, TRACKING_TRIALS[name][0], 1000.0, 'track', 1
        )
        assert not tripped and rms < 10e-6, (name, rms)
        # within half, or 3 counts: p2p_1mm is approached from +0.5 mm here and
        # starts there offline (0.60 / 0.32 um with the shipped Ki share of 8)
        assert rms == pytest.approx(offline.rms_um * 1e-6, rel=0.5, abs=0.3e-6), name

    # (with the full Ki share: a Ki share of 8 holds even full Ka and Kd here)
    full = with_values(
        base, {'tracking.ka_scale': 1.0, 'tracking.kd_scale': 1.0, 'tracking.ki_scale': 1.0}
    )
    player = TrackingTrialPlayer(full, 1000.0, TRACKING_TRIALS)
    u = _play(player, Plant(PlantParams.default(), 1e-3, seed=1))
    assert any(tripped for *_, tripped in player.results())
    assert u[-1] == base.safe_voltage

    for kd_scale, trips in ((base.tracking.kd_scale, False), (1.0, True)):
        cfg = with_values(base, {'tracking.kd_scale': kd_scale, 'tracking.ki_scale': 1.0})
        player = TrackingTrialPlayer(cfg, 1000.0, TRACKING_TRIALS, extra_delay=1)
        _play(player, Plant(PlantParams.default(), 1e-3, seed=1))
        assert any(tripped for *_, tripped in player.results()) == trips, kd_scale


def test_every_trial_runs_on_the_loop_delay_and_the_file_records_what_was_checked():
    """A design for a loop whose answers come 0.75 sample late (through the topics):
    the nominal trials run with 0.75, the delay probe with 0.75 + 1, and the file
    says the design was checked stable up to 1.75 samples."""
    from pam_common.schema import flatten
    from pam_controller.calibration.tuning import make_tuning_hook

    base = load_config(default_config_file())
    toy = ToyLoop(limit=14.0)
    s = TuningSettings(max_trials=30, loop_delay=0.75)
    values, provenance, *_rest, margin_met = make_tuning_hook(
        toy, [1000.0], s, progress=lambda line: None
    )(flatten(base.source))
    assert {d for _, d, _ in toy.calls} == {0.75, 1.75}
    assert margin_met and values['answer_delay_tolerance'] == 1.75
    assert 'on a loop delay of 0.75 sample' in provenance['tuning']
    with pytest.raises(ValueError, match='loop_delay'):
        TuningSettings(loop_delay=-1.0)
    # a loop whose answers came 131 periods late at the p99 (a host that stalls
    # for 100 ms every few seconds at 1 kHz): no design is made for it, said why
    from pam_controller.calibration.tuning import LoopTooSlow

    with pytest.raises(LoopTooSlow, match='131 sample periods late'):
        make_tuning_hook(
            ToyLoop(limit=14.0), [1000.0], s, lambda line: None, loop_delay=lambda: 131
        )(flatten(base.source))


class HuntingLoop(ToyLoop):
    """ToyLoop with stick-slip hunting: an integral band of b lowers the max |e| by
    b (the hunting it stops, down to a floor) and costs a hold offset of 0.45 b."""

    def __call__(self, config, rate, targets, seeds, extra_delay=0, gain_scale=1.0):
        m = super().__call__(config, rate, targets, seeds, extra_delay, gain_scale)
        band = config.integral_band
        if np.any(m.faulted):
            return m
        err = np.maximum(m.max_abs_error - band, 0.1e-6)
        return TrialMetrics(err, err, np.full(err.shape, 0.45 * band), m.faulted, m.residual_hz)


def test_the_integral_band_is_chosen_last_and_within_the_hold_tolerance():
    """The band that lowers the max |e| most on both looks, of those whose hold
    offset (mean |e|) stays within hold_tolerance (the widest, here); none with a
    tolerance of 0; the gains are those the searches found without it."""
    base = load_config(default_config_file())
    kw = dict(max_trials=100, refine_trials=0, encoder_resolution=1e-7)
    plain = Tuner(base, ToyLoop(), [1000.0], TuningSettings(**kw)).run()
    banded = Tuner(base, HuntingLoop(), [1000.0], TuningSettings(**kw)).run()
    # 0.25 um: offset 0.11 um, within the tolerance (0.125 um); 0.45 um would cost 0.2 um
    assert banded.values['proposed.integral_band'] == pytest.approx(2.5e-7)
    assert 'the integral band 0.25 um took' in banded.reason
    assert {k: v for k, v in banded.values.items() if k != 'proposed.integral_band'} == {
        k: v for k, v in plain.values.items() if k != 'proposed.integral_band'
    }
    wide = Tuner(base, HuntingLoop(), [1000.0], TuningSettings(**kw, hold_tolerance=3e-7)).run()
    assert wide.values['proposed.integral_band'] == pytest.approx(6.5e-7)
    none = Tuner(base, HuntingLoop(), [1000.0], TuningSettings(**kw, hold_tolerance=0.0)).run()
    assert none.values['proposed.integral_band'] == 0.0
    assert banded.margin_met and none.margin_met
    with pytest.raises(ValueError, match='hold_tolerance'):
        TuningSettings(hold_tolerance=-1e-7)
    with pytest.raises(ValueError, match='integral_band_counts'):
        TuningSettings(integral_band_counts=(0.0, 20.0))


def test_the_gain_search_lowers_a_detuned_designs_table2_score():
    """gain_search from a design with its gains at a third: the search must find
    gain sets that do better on its seeds, and report the start's figure beside."""
    from pam_controller.calibration.tuning import with_gains_scaled
    from pam_experiments.cli.gain_search import search

    base = with_gains_scaled(load_config(default_config_file(1000.0), 'proposed'), 1 / 3)
    best_values, best, start, history = search(
        PlantParams.default(),
        base,
        1000.0,
        generations=3,
        population=4,
        runs=2,
        targets_mm=(0.3, 1.0),
        progress=lambda line: None,
    )
    assert len(history) == 12 and best_values
    assert best.score < start.score
    assert best_values['proposed.kp'] != pytest.approx(base.gains.kp)


def test_the_margin_constrained_gain_search_never_picks_a_set_that_fails_a_probe():
    """--margin: a wide search from the 1 kHz design meets gain sets that beat it
    but trip with one more sample of delay or the feedback x1.5; none of them may
    become the search's best (unconstrained, the best is such a set)."""
    from pam_experiments.cli.gain_search import search

    base = load_config(default_config_file(1000.0), 'proposed')
    common = dict(
        generations=3,
        population=4,
        runs=1,
        sigma=1.0,
        extra_delay=0.5,
        targets_mm=(0.5, 1.0),
        progress=lambda line: None,
    )
    best_values, best, start, history = search(
        PlantParams.default(), base, 1000.0, margin=True, **common
    )
    failed = [row['values'] for row in history if row.get('holds_margin') is False]
    assert failed, 'the wide search met no set that fails a margin probe: the test says nothing'
    assert best_values not in failed
    if best_values:
        assert any(r['values'] == best_values and r['holds_margin'] for r in history)


def test_gain_search_writes_a_design_only_when_it_holds_and_wins(tmp_path, capsys):
    """--output is written for gains that hold the margin and beat the start on the
    check's seeds, and loads as a design with its provenance; with two samples of
    loop delay the +1 sample probe trips them, and nothing is written."""
    from pam_experiments.cli import gain_search

    small = ['--generations', '1', '--population', '4', '--runs', '1', '--check-runs', '1']
    found, refused = tmp_path / 'found.yaml', tmp_path / 'refused.yaml'
    report = tmp_path / 'search.json'
    assert gain_search.main(small + ['--output', str(found), '--json', str(report)]) == 0
    printed = capsys.readouterr()
    assert 'start nominal' in printed.out and 'best holding +1 sample' in printed.out
    seen = json.loads(report.read_text())
    assert len(seen['history']) == 4 and seen['holds_margin'] and seen['beats_start']
    design = load_config(found)
    assert design.provenance['gain_search'].startswith('Kp, Ki, Kd, Ka by gain_search')
    assert design.gains.kp == pytest.approx(seen['best']['proposed.kp'])

    assert gain_search.main(small + ['--extra-delay', '2', '--output', str(refused)]) == 1
    assert 'not written: none of the best 5 holds the margin' in capsys.readouterr().err
    assert not refused.exists()
