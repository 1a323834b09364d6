"""Closed-loop tuning of the following phase (paper 3.2, steps 2.1 and 3), no rclpy.

After the open-loop experiments have measured S, C_PV and D, the paper
calibrates "the PD elements to reduce the residual vibration and the
integrator to reduce the steady-state error", sets f_d to ten times the
highest residual vibration frequency, and fine-tunes the acceleration
feedback. ``tune`` does that with short positioning trials, in the paper's
order, as a structured search:

1. Kp with Ki in proportion (the integral time kept), then Ki alone;
2. f_d (and the acceleration filter) = 10 x the highest residual vibration
   frequency of the best trial so far, below ``nyquist_fraction`` of the
   Nyquist frequency; then Kd;
3. Ka, from 0 (none) through a reference value up and down;
4. a refinement: CMA-ES (Hansen's covariance matrix adaptation, the ``cmaes``
   library) over the log of the gains together, started at the line
   searches' winner with their step as its spread, for ``refine_trials``
   trials: the line searches move one gain at a time by a fixed factor and
   stop at the first step that does not pay, where the gains interact
   (Kp with Kd, Ki with Ka). A candidate replaces the winner only if it
   scores better, scores better again on runs with other seeds (the best of
   many noisy trials is partly luck) and holds the margin.

Each step is a line search: from the best so far, multiply by
``step_factor`` while the score improves, the other way if the first
step did not. A trial is judged as the paper judges a run (Table 2): the
max |error| over the window after the step, over a few targets; a trial in
which any run trips (the core's following-error or oscillation trip, which
commands the safe voltage) or exceeds ``stable_limit`` is unstable, and the
search backs off from that direction. Then the margin: the
winner must stay stable with ``margin_delay`` more samples of command delay
and with the feedback part of the command raised by ``margin_gain``; if it
does not, every feedback gain is multiplied by ``backoff`` until it does.

The trials are run by a ``runner`` (offline on the library simulator:
pam_experiments.cli.calibrate; on a rig or the sim graph: calibrate),
the same search either way. Every trial is recorded (``TuningResult``) and
goes into the controller file's provenance, with the reason the gains won.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Protocol

import numpy as np
import yaml

from pam_common.schema import flatten

from ..config import (
    ConfigError,
    ControllerConfig,
    default_config_file,
    load_config,
    load_config_dict,
)
from ..schema import CONTROLLER_SCHEMA
from ..trajectory import TrajectorySpec

# the gains the search moves, and the filters it sets (step 2.1)
TUNED = ('proposed.kp', 'proposed.ki', 'proposed.kd', 'proposed.ka')
FILTERS = ('derivative_cutoff', 'acceleration_cutoff')
START_KEYS = (*TUNED, 'proposed.integral_band', *FILTERS)
# the refinement's validation runs: seeds this far from the trials' own
VALIDATION_SEED = 1000
VALIDATION = ('validation', 0, 1.0)


@dataclass(frozen=True)
class TrialMetrics:
    """What a runner measured in one trial at one rate, one entry per run."""

    max_abs_error: np.ndarray  # [m] max |x_r - x| over the window (Table 2's figure)
    half_range: np.ndarray  # [m] half the peak-to-peak of the error: residual vibration
    steady_error: np.ndarray  # [m] mean error over the window: what the integrator removes
    faulted: np.ndarray  # bool: the run tripped (safe command)
    residual_hz: np.ndarray  # [Hz] dominant frequency of the error over the window (0: none)


class TrialRunner(Protocol):
    def __call__(
        self,
        config: ControllerConfig,
        rate: float,
        targets: np.ndarray,
        seeds: np.ndarray,
        extra_delay: int = 0,
        gain_scale: float = 1.0,
    ) -> TrialMetrics: ...


@dataclass(frozen=True)
class TuningSettings:
    targets: tuple = (-1.0e-3, -0.5e-3, 0.3e-3, 0.7e-3, 1.0e-3)  # [m] the trial's targets
    runs_per_target: int = 2  # seeds 0..n-1
    max_trials: int = 100  # nominal trials (one per gain set, all rates); margin probes count too
    step_factor: float = math.sqrt(2.0)  # line-search step
    max_steps: int = 4  # per direction
    improvement: float = 0.02  # a step must lower the score by this fraction to count
    stable_limit: float = 5.0e-6  # [m] any run beyond: unstable (the campaign's "stable")
    # a start beyond stable_limit that trips in no run and gets worse with lower gains
    # holds a residual the plant forces (the supply ripple), not a loop losing
    # stability: the search then judges against this factor on the start's worst run
    # (a loop losing stability with a probe's delay or gain grows by more than that)
    forced_residual_factor: float = 1.5
    # [samples] the answer delay of the loop the design is for, in every trial: the
    # valve takes the answer to a sample this long after it (0: within the sample, as
    # a hosted loop does; a fraction: mid-period, as through the topics). Offline it
    # is a parameter (LOOP_DELAY by configuration); through the topics the loop's
    # own delay is in every trial already and this stays 0
    loop_delay: float = 0.0
    margin_delay: float = 1.0  # [samples] extra command delay the winner must tolerate
    margin_gain: float = 1.5  # factor on the feedback part the winner must tolerate
    backoff: float = 0.8  # factor on every feedback gain while the margin fails
    max_backoffs: int = 5
    nyquist_fraction: float = 0.6  # f_d at most this fraction of the Nyquist frequency
    cutoff_floor: float = 20.0  # [Hz] f_d at least this
    residual_factor: float = 10.0  # paper: f_d = 10 f_vmax
    ka_reference: float = 1.25e5  # [Pa/(m/s^2)] first Ka tried (the default plant's step 3)
    # the integral dead band (proposed.integral_band) tried, in encoder counts of the
    # loop's encoder (encoder_resolution [m], from its samples): against stiction
    # hunting, the slip past the target each time the integral breaks the mover away
    integral_band_counts: tuple = (0.0, 1.5, 2.5, 4.5, 6.5)
    encoder_resolution: float = 1.0e-7
    # [m] the band's price: the mover rests anywhere within it, so a band is taken
    # only while every run's |mean error| over the window (its hold offset) stays
    # within this, on both looks (a quarter of the paper's 0.5 um resolution, Fig. 18:
    # each stair then lands within +/-0.125 um)
    hold_tolerance: float = 1.25e-7
    # step 4: nominal trials of the CMA-ES refinement (0: the line searches alone), its
    # population, its first spread in log gain (ln sqrt(2): the line searches' step)
    # and how far from the line searches' winner it may go (a factor, each gain)
    refine_trials: int = 30
    refine_population: int = 6
    refine_sigma: float = math.log(math.sqrt(2.0))
    refine_range: float = 4.0
    # a trial run: Table 2's judgement (max |e| over 2-4 s after the step) with less rest
    # before the step (the runs start at rest), to spend less rig and CPU time
    duration: float = 4.2  # [s]
    step_time: float = 0.2  # [s]
    window: tuple = (2.2, 4.2)  # [s]
    # [s] before each run the mover returns home and rests (a rig cannot be reset); a
    # margin probe runs the return with its delay or gain as well: the move home is
    # where the paper's fixed switch tripped with one more sample of delay
    return_time: float = 2.0
    # [min] the rig time of the whole procedure per design rate -- the open-loop plan,
    # the trials and the tracking trials -- that caps max_trials (0: no cap). A design
    # made offline with more than a rig can spend is not the design a rig gets
    max_rig_minutes: float = 15.0
    # where the search starts: None, the paper's Table 1 (the schema's defaults, no Ka,
    # no band); or a design's flat gains, band and filters (``start_values``: the
    # installed design for the rate), so that a rig's minutes adapt a design made on
    # the simulator instead of finding one from Table 1 (the cold search needs about
    # 100 trials, 110 min of rig time, to reach the installed designs)
    start: dict | None = None
    start_name: str = "Table 1's gains"

    def __post_init__(self):
        checks = (
            (len(self.targets) >= 1, 'targets must name at least one target'),
            (self.runs_per_target >= 1, 'runs_per_target must be >= 1'),
            (self.max_trials >= 3, 'max_trials must be >= 3 (start, one step, margin)'),
            (self.step_factor > 1.0, 'step_factor must be > 1'),
            (0.0 < self.backoff < 1.0, 'backoff must be in (0, 1)'),
            (self.margin_delay >= 0, 'margin_delay must be >= 0 samples'),
            (
                math.isfinite(self.loop_delay) and 0.0 <= self.loop_delay <= 100.0,
                'loop_delay must be in [0, 100] samples',
            ),
            (self.margin_gain >= 1.0, 'margin_gain must be >= 1'),
            (0.0 < self.nyquist_fraction <= 1.0, 'nyquist_fraction must be in (0, 1]'),
            (self.stable_limit > 0.0, 'stable_limit must be > 0'),
            (self.forced_residual_factor > 1.0, 'forced_residual_factor must be > 1'),
            (self.refine_trials >= 0, 'refine_trials must be >= 0 (0: no refinement)'),
            (self.refine_population >= 2, 'refine_population must be >= 2'),
            (self.refine_sigma > 0.0, 'refine_sigma must be > 0'),
            (self.refine_range > 1.0, 'refine_range must be > 1'),
            (
                len(self.integral_band_counts) >= 1
                and all(0.0 <= c <= 10.0 for c in self.integral_band_counts),
                'integral_band_counts must name one or more bands in [0, 10] counts',
            ),
            (
                math.isfinite(self.encoder_resolution) and 0.0 < self.encoder_resolution < 1e-4,
                'encoder_resolution must be in (0, 1e-4) m',
            ),
            (
                math.isfinite(self.hold_tolerance) and 0.0 <= self.hold_tolerance <= 1e-5,
                'hold_tolerance must be in [0, 1e-5] m (0: no integral band)',
            ),
            (
                math.isfinite(self.max_rig_minutes) and 0.0 <= self.max_rig_minutes <= 1000.0,
                'max_rig_minutes must be in [0, 1000] min (0: no cap)',
            ),
            (
                self.start is None
                or (
                    set(self.start) <= set(START_KEYS)
                    and all(math.isfinite(v) and v >= 0.0 for v in self.start.values())
                ),
                f'start must give finite, non-negative values of {", ".join(START_KEYS)} only',
            ),
        )
        for ok, message in checks:
            if not ok:
                raise ValueError(f'tuning: {message}')

    def rig_seconds(self, trials: int) -> float:
        """Rig time of ``trials`` trials: each run returns to the start, rests, steps."""
        return (
            trials * len(self.targets) * self.runs_per_target * (self.return_time + self.duration)
        )


@dataclass(frozen=True)
class RigBudget:
    """The rig time of the whole procedure at one design rate [s], and the trial
    budget that fits in ``TuningSettings.max_rig_minutes`` with it."""

    plan_s: float  # the open-loop plan (measured once; every rate's budget pays for it)
    trial_s: float  # one trial (its runs at one rate)
    tracking_s: float  # the tracking trials at one rate, every Ka share
    max_trials: int
    cap_minutes: float  # 0: no cap

    @property
    def total_s(self) -> float:
        return self.plan_s + self.max_trials * self.trial_s + self.tracking_s

    def line(self) -> str:
        cap = f' of the {self.cap_minutes:g} min cap' if self.cap_minutes > 0 else ' (no cap)'
        return (
            f'rig time per rate: the open-loop plan {self.plan_s / 60:.1f} min + at most '
            f'{self.max_trials} trials x {self.trial_s:.0f} s = '
            f'{self.max_trials * self.trial_s / 60:.1f} min + the tracking trials '
            f'{self.tracking_s / 60:.1f} min = {self.total_s / 60:.1f} min{cap}'
        )


def rig_budget(settings: TuningSettings, plan_s: float, tracking_s: float) -> RigBudget:
    """The trials that fit in the rig time left after the plan and the tracking trials
    (per design rate); ValueError, with what to change, when not even a start, one
    step and its margin (3 trials) fit."""
    trial_s = settings.rig_seconds(1)
    cap = settings.max_rig_minutes
    trials = settings.max_trials
    if cap > 0.0:
        left = cap * 60.0 - plan_s - tracking_s
        trials = min(trials, int(left // trial_s))
        if trials < 3:
            raise ValueError(
                f'tuning: {cap:g} min of rig time per rate leave room for {max(trials, 0)} '
                f'trials of {trial_s:.0f} s after the open-loop plan ({plan_s / 60:.1f} min) '
                f'and the tracking trials ({tracking_s / 60:.1f} min); at least 3 are needed: '
                'raise max_rig_minutes, take fewer trial runs or targets, or the quick plan'
            )
    return RigBudget(float(plan_s), trial_s, float(tracking_s), trials, cap)


@dataclass
class Trial:
    index: int
    stage: str  # 'start', 'band', 'kp', 'ki', 'kd', 'ka', 'margin', 'backoff', 'cma'
    values: dict  # the tuned gains and filters
    probe: str  # 'nominal', 'validation' (other seeds), 'extra_delay=1', 'gain_scale=1.5'
    score_um: float  # worst over the rates of the mean max |e|
    worst_um: float  # worst run
    vibration_um: float  # worst mean half-range (residual vibration)
    steady_um: float  # worst mean |steady error|
    residual_hz: float  # highest residual vibration frequency seen
    trips: int
    stable: bool
    per_rate: dict = field(default_factory=dict)  # rate -> mean max |e| [um]
    offset_um: float = 0.0  # the worst run's |mean error| over the window: its hold offset

    def line(self) -> str:
        gains = ' '.join(f'{k.split(".")[-1]}={v:.4g}' for k, v in self.values.items())
        verdict = 'stable' if self.stable else f'UNSTABLE ({self.trips} trips)'
        return (
            f'{self.stage:<8}{self.probe:<16}{gains}: mean {self.score_um:.3f} um, worst '
            f'{self.worst_um:.3f} um, vibration {self.vibration_um:.3f} um, f_v '
            f'{self.residual_hz:.0f} Hz, {verdict}'
        )

    def record(self) -> dict:
        return dict(
            index=self.index,
            stage=self.stage,
            probe=self.probe,
            score_um=round(self.score_um, 4),
            worst_um=round(self.worst_um, 4),
            vibration_um=round(self.vibration_um, 4),
            steady_um=round(self.steady_um, 4),
            offset_um=round(self.offset_um, 4),
            residual_hz=round(self.residual_hz, 1),
            trips=self.trips,
            stable=self.stable,
            **{k: float(f'{v:.5g}') for k, v in self.values.items()},
        )


@dataclass
class TuningResult:
    values: dict  # chosen gains and filters (flat controller parameter names)
    start: dict  # where the search started
    trials: list  # [Trial]
    margin_met: bool
    reason: str  # why these won, in words
    rates: tuple

    def best_nominal(self) -> Trial:
        return min(
            (t for t in self.trials if t.probe == 'nominal' and t.values == self.values),
            key=lambda t: t.score_um,
        )


class TuningBudget(Exception):
    """The trial budget ran out; the search keeps the best so far."""


def derivative_cutoff_for(residual_hz: float, rate: float, s: TuningSettings) -> float:
    """The paper's f_d = 10 f_vmax, kept below a fraction of the Nyquist frequency."""
    nyquist_cap = s.nyquist_fraction * 0.5 * rate
    wanted = s.residual_factor * residual_hz if residual_hz > 0.0 else nyquist_cap
    return float(min(max(wanted, s.cutoff_floor), nyquist_cap))


def dominant_frequency(e: np.ndarray, rate: float) -> float:
    """[Hz] the strongest frequency of the error (mean removed), 0 if it is flat."""
    e = np.asarray(e, dtype=float)
    e = e - e.mean()
    if e.size < 8 or not np.any(e):
        return 0.0
    spectrum = np.abs(np.fft.rfft(e * np.hanning(e.size)))
    spectrum[0] = 0.0
    k = int(np.argmax(spectrum))
    return float(k * rate / e.size)


def start_values(config: ControllerConfig) -> dict:
    """A design's gains, integral band and filters: a search's start (TuningSettings.start)."""
    if config.variant != 'proposed':
        config = load_config_dict(flatten(config.source), 'proposed')
    g = config.gains
    return {
        'proposed.kp': g.kp,
        'proposed.ki': g.ki,
        'proposed.kd': g.kd,
        'proposed.ka': g.ka,
        'proposed.integral_band': config.integral_band,
        'derivative_cutoff': config.derivative_cutoff,
        'acceleration_cutoff': config.acceleration_cutoff,
    }


def search_start(start_from: str, rate: float) -> tuple[dict | None, str]:
    """``TuningSettings.start`` and ``start_name`` for a procedure's ``start_from``:
    'installed' (the design installed for ``rate``, as controller_node picks it),
    'paper' (Table 1) or the path of a controller file. ValueError saying what is
    accepted."""
    if start_from == 'paper':
        return None, "Table 1's gains"
    path = default_config_file(rate) if start_from == 'installed' else Path(start_from)
    try:
        config = load_config(path)
    except ConfigError as exc:
        raise ValueError(
            f'start_from {start_from!r}: {exc}; accepted: '
            f"'installed' (the design for the rate), 'paper' (Table 1) or a controller file"
        ) from None
    rates = '/'.join(f'{r:g}' for r in config.design_rates) or 'unrecorded'
    return start_values(config), f'the gains of {path.name} (designed at {rates} Hz)'


def with_values(base: ControllerConfig, values: dict) -> ControllerConfig:
    """``base`` with some flat parameters replaced, validated as a whole."""
    flat = flatten(base.source)
    flat.update(values)
    return load_config_dict(flat)


def with_gains_scaled(base: ControllerConfig, factor: float) -> ControllerConfig:
    """``base`` with every feedback gain of its variant multiplied by ``factor`` (the
    unstable loops the trips must catch are the shipped ones with their gains raised)."""
    variant = 'pid' if base.variant == 'pid' else 'proposed'
    names = ('kp', 'ki', 'kd') + (('ka',) if variant == 'proposed' else ())
    return with_values(base, {f'{variant}.{k}': getattr(base.gains, k) * factor for k in names})


class Tuner:
    def __init__(
        self,
        base: ControllerConfig,
        runner: TrialRunner,
        rates,
        settings: TuningSettings | None = None,
        progress: Callable[[str], None] | None = None,
    ):
        if base.variant != 'proposed':
            base = load_config_dict(flatten(base.source), 'proposed')
        self.base = base
        self.runner = runner
        self.rates = tuple(float(r) for r in rates)
        if not self.rates:
            raise ValueError('tuning: no sample rate to design for')
        self.s = settings or TuningSettings()
        self.progress = progress or (lambda line: None)
        self.trials: list[Trial] = []
        self.cache: dict = {}
        self.refine_note = ''  # why the refinement stopped early, if it did
        self.band_note = ''  # the integral band chosen, if one was
        self.limit = self.s.stable_limit  # [m] a run beyond: unstable (forced_residual)
        n = self.s.runs_per_target
        # a rig with a shorter stroke than the trial's targets: the trials inside its range
        wanted = np.array(self.s.targets, dtype=float)
        self.targets = np.repeat(np.clip(wanted, base.position_min, base.position_max), n)
        self.seeds = np.tile(np.arange(n), len(self.s.targets))

    # --- trials ---
    def evaluate(self, values: dict, stage: str, probe: tuple = ('nominal', 0, 1.0)) -> Trial:
        key = (tuple(sorted(values.items())), probe)
        if key in self.cache:
            return self.cache[key]
        if len(self.trials) >= self.s.max_trials:
            raise TuningBudget()
        name, delay, scale = probe
        # the trials judge the design, not its safety net: the chatter recovery would
        # let a loop that is unstable with the probe's delay pass as one that recovers
        cfg = with_values(self.base, {**values, 'chatter_reversals': 0})
        scores, worst, vib, steady, freq, trips, per_rate = [], 0.0, [], [], 0.0, 0, {}
        offset = 0.0
        # the margin probes ask stable or not, on every run of a nominal trial: one run
        # per target let through sets that trip in 1 of 10 runs with the probe's delay
        # (the outer targets alone missed a 6 um vibration at 0.7 mm in the gain probe)
        targets, seeds = self.targets, self.seeds
        if name == 'validation':  # the same runs on other seeds: an unbiased second look
            seeds = self.seeds + VALIDATION_SEED
        for rate in self.rates:
            m = self.runner(cfg, rate, targets, seeds, self.s.loop_delay + delay, scale)
            scores.append(float(np.mean(m.max_abs_error)))
            per_rate[rate] = round(scores[-1] * 1e6, 4)
            worst = max(worst, float(np.max(m.max_abs_error)))
            vib.append(float(np.mean(m.half_range)))
            steady.append(float(np.mean(np.abs(m.steady_error))))
            offset = max(offset, float(np.max(np.abs(m.steady_error))))
            freq = max(freq, float(np.max(m.residual_hz)))
            trips += int(np.count_nonzero(m.faulted))
        stable = trips == 0 and worst < self.limit and math.isfinite(worst)
        t = Trial(
            len(self.trials) + 1,
            stage,
            dict(values),
            name,
            max(scores) * 1e6,
            worst * 1e6,
            max(vib) * 1e6,
            max(steady) * 1e6,
            freq,
            trips,
            stable,
            per_rate,
            offset * 1e6,
        )
        self.trials.append(t)
        self.cache[key] = t
        self.progress(f'trial {t.index:>3}/{self.s.max_trials} {t.line()}')
        return t

    @staticmethod
    def better(a: Trial, b: Trial, improvement: float) -> bool:
        """a beats b: stable where b is not, or a score lower by the improvement fraction."""
        if a.stable != b.stable:
            return a.stable
        return a.score_um < b.score_um * (1.0 - improvement)

    def line_search(self, best: Trial, stage: str, keys: tuple) -> Trial:
        """Multiply ``keys`` (together) by the step factor while the score improves."""
        f = self.s.step_factor
        for direction in (f, 1.0 / f):
            moved = False
            current = best
            for _ in range(self.s.max_steps):
                values = dict(current.values)
                for k in keys:
                    values[k] = values[k] * direction
                trial = self.evaluate(values, stage)
                if not trial.stable or not self.better(trial, current, self.s.improvement):
                    break  # back off: this direction got worse or unstable
                if not self.margin(trial.values, 'margin')[0]:
                    break  # better, but without the margin: not a step to take
                current, moved = trial, True
            if moved:
                return current
        return best

    def band_trials(self) -> int:
        """Trials the integral band step takes at most (kept from the refinement)."""
        return 2 * len(self.s.integral_band_counts) + 3

    def band_step(self, best: Trial) -> Trial:
        """Step 5, the integral dead band on the gains found: each band of
        ``integral_band_counts`` (encoder counts) run on the trials' runs and again
        on other seeds; the one with the lowest sum of the two replaces the band held
        if it beats the held one's sum by the improvement fraction, is stable on both,
        holds within ``hold_tolerance`` in every run of both (|mean e| over the
        window: the band's price, a hold anywhere within it) and keeps the margin.
        Last, because the band stops the hunting the gains leave, and a search with
        it in place chased the luck of a few runs (the band first gave worse Table 2
        means at +/-1 mm at 1 and 10 kHz)."""
        held = best.values['proposed.integral_band']
        tolerance_um = self.s.hold_tolerance * 1e6
        held_sum = best.score_um + self.evaluate(best.values, 'band', VALIDATION).score_um
        ranked = []
        for counts in self.s.integral_band_counts:
            band = float(f'{counts * self.s.encoder_resolution:.4g}')
            if band == held:
                continue
            values = dict(best.values, **{'proposed.integral_band': band})
            trial = self.evaluate(values, 'band')
            if not trial.stable or trial.offset_um > tolerance_um:
                continue
            second = self.evaluate(values, 'band', VALIDATION)
            if second.stable and second.offset_um <= tolerance_um:
                ranked.append((trial.score_um + second.score_um, trial.index, trial))
        for total, _, trial in sorted(ranked, key=lambda r: r[:2]):
            if (
                total < held_sum * (1.0 - self.s.improvement)
                and self.margin(trial.values, 'margin')[0]
            ):
                self.band_note = (
                    f'the integral band {trial.values["proposed.integral_band"] * 1e6:.2g} um '
                    f'took the mean of two looks from {held_sum / 2:.3f} to {total / 2:.3f} um'
                )
                return trial
        return best

    def backed_off(self, values: dict) -> dict:
        """``values`` with every tuned gain x backoff (the filters and band kept)."""
        return {k: (v * self.s.backoff if k in TUNED else v) for k, v in values.items()}

    def forced_residual(self, start: Trial) -> str:
        """A start that trips in no run but has a run beyond stable_limit is either a
        loop losing stability or a residual the plant forces on any loop (the supply
        ripple through the muscles); lower gains tell them apart: a loop losing
        stability calms, a forced residual grows. For a forced one the search judges
        against ``forced_residual_factor`` x the start's worst run from here on (the
        trials so far judged again), instead of backing the gains off: backing off
        made such starts worse in every trial and left the file MARGIN NOT MET.
        Returns the note for the file ('' when the limit stays)."""
        lower = self.evaluate(self.backed_off(start.values), 'backoff')
        if lower.trips or lower.score_um < start.score_um * (1.0 - self.s.improvement):
            return ''
        self.limit = float(f'{self.s.forced_residual_factor * start.worst_um:.3g}') * 1e-6
        for t in self.trials:
            t.stable = t.trips == 0 and t.worst_um * 1e-6 < self.limit
        note = (
            f'the start\'s residual (worst run {start.worst_um:.2f} um, beyond the '
            f'{self.s.stable_limit * 1e6:g} um limit with no trip) grew with the gains '
            f'x{self.s.backoff:g} ({lower.worst_um:.2f} um): forced by the plant, not a loss '
            f'of stability; the trials judged against {self.limit * 1e6:.3g} um'
        )
        self.progress(f'tuning: {note}')
        return note

    def margin(self, values: dict, stage: str) -> tuple[bool, list]:
        probes = [
            (f'extra_delay={self.s.margin_delay:g}', self.s.margin_delay, 1.0),
            (f'gain_scale={self.s.margin_gain:g}', 0, self.s.margin_gain),
        ]
        out = [self.evaluate(values, stage, p) for p in probes]
        return all(t.stable for t in out), out

    def refine(self, best: Trial) -> Trial:
        """Step 4: CMA-ES over the log of the gains the line searches set (a gain at 0,
        e.g. no Ka, stays 0), seeded with their winner; deterministic (seed 0). Each
        generation's candidates run as nominal trials (an unstable one scores the
        stable limit on top of its score, so the search moves away); the best of a
        generation that beats the winner is run again with other seeds beside the
        winner (VALIDATION_SEED), and replaces it if it wins there too and holds the
        margin (if not, it is told the search as unstable)."""
        from cmaes import CMA

        keys = [k for k in TUNED if best.values[k] > 0.0]
        if not keys or self.s.refine_trials <= 0:
            return best
        highs = np.array([CONTROLLER_SCHEMA[k].high for k in keys], dtype=float)
        origin = np.array([best.values[k] for k in keys], dtype=float)
        half = math.log(self.s.refine_range)
        upper = np.minimum(half, np.log(highs / origin))
        bounds = np.column_stack([np.full(len(keys), -half), upper])
        optimizer = CMA(
            mean=np.zeros(len(keys)),
            sigma=self.s.refine_sigma,
            bounds=bounds,
            seed=0,
            population_size=self.s.refine_population,
        )
        penalty = self.limit * 1e6
        spent = 0
        try:
            # the integral band step after it keeps its trials
            while (
                spent < self.s.refine_trials
                and len(self.trials) + optimizer.population_size + self.band_trials()
                <= self.s.max_trials
            ):
                candidates = []
                for _ in range(optimizer.population_size):
                    z = optimizer.ask()
                    values = dict(best.values)
                    for k, v in zip(keys, origin * np.exp(z), strict=True):
                        values[k] = float(f'{v:.4g}')  # as the file will hold it
                    candidates.append((self.evaluate(values, 'cma'), z))
                    spent += 1
                ranked = sorted(
                    (c for c in candidates if c[0].stable), key=lambda c: c[0].score_um
                )
                rejected = None
                if ranked and self.better(ranked[0][0], best, self.s.improvement):
                    # the best of many noisy trials is partly luck (the winner's curse): it
                    # must also win on runs it was not chosen on, and keep the margin
                    challenger = ranked[0][0]
                    fresh = self.evaluate(challenger.values, 'cma', VALIDATION)
                    holder = self.evaluate(best.values, 'cma', VALIDATION)
                    if (
                        fresh.stable
                        and self.better(fresh, holder, self.s.improvement)
                        and self.margin(challenger.values, 'margin')[0]
                    ):
                        best = challenger
                    else:
                        rejected = challenger
                told = []
                for trial, z in candidates:
                    value = trial.score_um if math.isfinite(trial.score_um) else 1e6
                    if not trial.stable or trial is rejected:
                        value = penalty + min(value, 1e6)
                    told.append((z, value))
                optimizer.tell(told)
                if optimizer.should_stop():
                    break
            else:
                if spent < self.s.refine_trials:
                    self.refine_note = (
                        f'the trial budget ({self.s.max_trials}) ended the refinement, '
                        f'{self.band_trials()} trials kept for the integral band'
                    )
        except TuningBudget:
            self.refine_note = f'the trial budget ({self.s.max_trials}) ended the refinement'
        return best

    # --- the procedure ---
    def run(self) -> TuningResult:
        base = self.base
        # from the paper's Table 1 (the schema's defaults), whatever the base file holds,
        # so that a re-run does not depend on what an earlier one chose; or from the
        # design the settings name (a warm start), filters within this rate's Nyquist
        start = {
            'proposed.kp': CONTROLLER_SCHEMA['proposed.kp'].default,
            'proposed.ki': CONTROLLER_SCHEMA['proposed.ki'].default,
            'proposed.kd': CONTROLLER_SCHEMA['proposed.kd'].default,
            'proposed.ka': 0.0,  # step 3 adds it
            'proposed.integral_band': 0.0,  # the paper's integrator; the band step decides
            'derivative_cutoff': min(
                base.derivative_cutoff, derivative_cutoff_for(0.0, min(self.rates), self.s)
            ),
            'acceleration_cutoff': min(
                base.acceleration_cutoff, derivative_cutoff_for(0.0, min(self.rates), self.s)
            ),
        }
        if self.s.start:
            start.update({k: float(v) for k, v in self.s.start.items()})
            for k in FILTERS:
                start[k] = min(start[k], derivative_cutoff_for(0.0, min(self.rates), self.s))
        notes = [] if not self.s.start else [f'the search started from {self.s.start_name}']
        best = None
        try:
            best = self.evaluate(start, 'start')
            if best.trips == 0 and not best.stable:
                note = self.forced_residual(best)
                if note:
                    notes.append(note)
            backoffs = 0
            # back off until the starting point holds with its margin: a search from
            # an unstable point learns nothing (and on a rig, every trial would trip);
            # the last back-off's margin is checked too (it was left unchecked, and a
            # 10 kHz set of 0.02 um on a random plant ended MARGIN NOT MET unprobed)
            while not (best.stable and self.margin(best.values, 'margin')[0]):
                if backoffs >= self.s.max_backoffs:
                    break
                backoffs += 1
                best = self.evaluate(self.backed_off(best.values), 'backoff')
            if backoffs:
                notes.append(
                    f'{self.s.start_name} lacked the margin here and were scaled by '
                    f'{self.s.backoff:g}^{backoffs} before the search'
                )
            # step 2.1: Kp with Ki (integral time kept), then Ki alone
            best = self.line_search(best, 'kp', ('proposed.kp', 'proposed.ki'))
            best = self.line_search(best, 'ki', ('proposed.ki',))
            # step 2.1: f_d from the residual vibration, then Kd
            fd = derivative_cutoff_for(best.residual_hz, min(self.rates), self.s)
            if abs(fd - best.values['derivative_cutoff']) > 0.05 * fd:
                values = dict(best.values, derivative_cutoff=fd, acceleration_cutoff=fd)
                trial = self.evaluate(values, 'f_d')
                if (
                    trial.stable
                    and trial.score_um <= best.score_um * 1.1
                    and self.margin(trial.values, 'margin')[0]
                ):
                    best = trial
                    notes.append(
                        f'f_d = {fd:.0f} Hz from the residual vibration '
                        f'({best.residual_hz:.0f} Hz measured)'
                    )
            best = self.line_search(best, 'kd', ('proposed.kd',))
            # step 3: acceleration feedback, from none: the reference, then less of it;
            # a start with Ka searches its own
            if best.values['proposed.ka'] > 0.0:
                best = self.line_search(best, 'ka', ('proposed.ka',))
            for fraction in (1.0, 0.5, 0.25) if best.values['proposed.ka'] == 0.0 else ():
                values = dict(best.values, **{'proposed.ka': self.s.ka_reference * fraction})
                trial = self.evaluate(values, 'ka')
                if (
                    trial.stable
                    and self.better(trial, best, self.s.improvement)
                    and self.margin(trial.values, 'margin')[0]
                ):
                    best = self.line_search(trial, 'ka', ('proposed.ka',))
                    break
            # step 4: the gains together
            before = best
            best = self.refine(best)
            if self.refine_note:
                notes.append(self.refine_note)
            if best is not before:
                notes.append(
                    f'the CMA-ES refinement took the mean from {before.score_um:.3f} to '
                    f'{best.score_um:.3f} um'
                )
            # step 5: the integral dead band
            best = self.band_step(best)
            if self.band_note:
                notes.append(self.band_note)
        except TuningBudget:
            notes.append(f'the trial budget ({self.s.max_trials}) ran out; the best so far kept')
            # best is the last set accepted with its margin
        try:
            margin_met = best.stable and self.margin(best.values, 'margin')[0]
        except TuningBudget:
            margin_met = False
            notes.append('the trial budget ran out before the margin check')
        reason = (
            f'lowest mean max |e| ({best.score_um:.3f} um over {len(self.targets)} runs'
            f' at {", ".join(f"{r:g}" for r in self.rates)} Hz) among '
            f'{sum(t.probe == "nominal" for t in self.trials)} stable-checked gain sets'
            + (
                f'; margin met (+{self.s.margin_delay:g} sample, x{self.s.margin_gain:g})'
                + (
                    f' on a loop delay of {self.s.loop_delay:g} sample'
                    if self.s.loop_delay
                    else ''
                )
                if margin_met
                else '; MARGIN NOT MET'
            )
            + ('; ' + '; '.join(notes) if notes else '')
        )
        return TuningResult(best.values, start, self.trials, margin_met, reason, self.rates)


def tune(base, runner, rates, settings=None, progress=None) -> TuningResult:
    return Tuner(base, runner, rates, settings, progress).run()


def tuned_parameters(result: TuningResult) -> dict:
    """The flat controller parameters the tuning chose, rounded for a file."""
    out = {}
    for k, v in result.values.items():
        p = CONTROLLER_SCHEMA[k]
        out[k] = float(f'{v:.4g}') if p.type is float else v
    return out


# the tracking controller's looks, (ka_scale, kd_scale): its shares of Ka and Kd
# while the mover slides. A sliding mover has little damping of its own, and with
# a command delay the following law's full Kd drives it into a high-frequency
# oscillation (the shipped designs at one sample more of delay: every trial tripped
# at kd_scale 1, none at 0.5; at their own delay 0.5 also took the worst RMS 2-3x
# lower). Full Ka on a sliding mover sustains a limit cycle (37-350 um).
TRACKING_LOOKS = ((0.5, 1.0), (0.5, 0.5), (0.25, 0.5))
TRACKING_FALLBACK = (0.0, 0.5)  # every look tripped, or the winner lacked the margin: safest
# then the share of Ki while tracking, upwards while it pays: the feed-forward has no
# friction term, and the integral takes up the friction each reversal of the motion
# flips (offline on the shipped designs, 15 tracking cases: Ki x2 / x4 / x8 lowered
# the RMS by 11 / 20 / 29 % on average at 1 kHz, 9 / 13.5 / 15 % at 10 kHz; x4: 14
# of 15 cases better and no trip at one more sample of delay). Two looks up, not
# three: each look is half a minute of rig time out of the 15 the procedure has
TRACKING_KI_LOOKS = (4.0, 8.0)
# the tracking trials: moves, a ramp and a sine of the tracking protocol
# (pam_experiments.protocols.tracking holds the same), name -> (spec, start):
# each from home, approached slowly when its start is elsewhere. p2p_1mm
# crosses home from +0.5 mm: the start's own hold decides what Ka a move takes
TRACKING_TRIALS = {
    'p2p_0.5mm': (
        TrajectorySpec(
            'point_to_point', end_position=0.5e-3, max_velocity=2e-3, max_acceleration=0.02
        ),
        0.0,
    ),
    'p2p_1mm': (
        TrajectorySpec(
            'point_to_point', end_position=-0.5e-3, max_velocity=2e-3, max_acceleration=0.02
        ),
        0.5e-3,
    ),
    'ramp_1mm/s': (TrajectorySpec('ramp', end_position=0.8e-3, max_velocity=1e-3), 0.0),
    'sine_500um_0.5Hz': (
        TrajectorySpec('sine', amplitude=500e-6, frequency=0.5, cycles=2, hold_time=2),
        0.0,
    ),
    # a faster one: at half a sample of delay the half-sample 1 kHz design took the full
    # Ka share on the four above (2.74 um worst) and then held this sine at 37 um RMS
    'sine_200um_2Hz': (
        TrajectorySpec('sine', amplitude=200e-6, frequency=2.0, cycles=4, hold_time=2),
        0.0,
    ),
}


def tune_tracking(config, tracking_runner, rates, progress=print, margin_delay=0.0):
    """The tracking controller's tuned shares of Ka and Kd while the mover slides
    (TRACKING_LOOKS), then of Ki (TRACKING_KI_LOOKS, upwards while it pays).
    ``tracking_runner(config, rate, extra_delay=0)`` -> [(case, rms [m], tripped)]
    of the tracking trials; the look with the lowest worst RMS over the cases and
    rates, among those that never trip, wins, and must not trip with
    ``margin_delay`` more samples of command delay either (the positioning
    design's delay margin, one more look; a raised Ki share that trips there is
    looked at again with the full Ki). Where it still trips, or every look
    tripped, the fallback (no Ka, half Kd, full Ki) is taken and the lines say
    so. (values, [lines])."""
    best, lines = None, []
    looks = _tracking_looks(config)
    if config.gains.ka == 0.0:
        lines.append('Ka is 0: only the Kd shares are looked at')

    def look(ka_scale, kd_scale, extra_delay=0.0, ki_scale=1.0):
        cfg = with_values(
            config,
            {
                'tracking.ka_scale': ka_scale,
                'tracking.kd_scale': kd_scale,
                'tracking.ki_scale': ki_scale,
            },
        )
        worst, trips = 0.0, 0
        for rate in rates:
            for _case, rms, tripped in tracking_runner(cfg, rate, extra_delay=extra_delay):
                worst = max(worst, rms)
                trips += int(tripped)
        return worst, trips

    def say(line):
        progress(line)
        lines.append(line)

    for ka_scale, kd_scale in looks:
        worst, trips = look(ka_scale, kd_scale)
        say(
            f'tracking trial ka_scale={ka_scale:g} kd_scale={kd_scale:g}: worst RMS '
            f'{worst * 1e6:.2f} um' + (f', {trips} trips' if trips else '')
        )
        if trips == 0 and (best is None or worst < best[2] * 0.98):
            best = (ka_scale, kd_scale, worst)
    ka_fallback, kd_fallback = TRACKING_FALLBACK
    fallback = {'tracking.ka_scale': ka_fallback, 'tracking.kd_scale': kd_fallback}
    if best is None:
        say('every tracking trial tripped: the fallback, no Ka and half Kd while tracking')
        return fallback | {'tracking.ki_scale': 1.0}, lines
    ki_scale = 1.0
    for candidate in TRACKING_KI_LOOKS:
        worst, trips = look(best[0], best[1], ki_scale=candidate)
        say(
            f'tracking trial ka_scale={best[0]:g} kd_scale={best[1]:g} ki_scale={candidate:g}: '
            f'worst RMS {worst * 1e6:.2f} um' + (f', {trips} trips' if trips else '')
        )
        if trips or worst >= best[2] * 0.98:
            break
        ki_scale, best = candidate, (best[0], best[1], worst)
    values = {'tracking.ka_scale': best[0], 'tracking.kd_scale': best[1]}
    if margin_delay > 0.0:
        for share in dict.fromkeys((ki_scale, 1.0)):
            worst, trips = look(best[0], best[1], margin_delay, share)
            say(
                f'tracking margin (+{margin_delay:g} sample of delay) ka_scale={best[0]:g} '
                f'kd_scale={best[1]:g} ki_scale={share:g}: worst RMS {worst * 1e6:.2f} um'
                + (f', {trips} trips' if trips else '')
            )
            if not trips:
                return values | {'tracking.ki_scale': share}, lines
        say('the fallback, no Ka and half Kd (and the full Ki) while tracking')
        return fallback | {'tracking.ki_scale': 1.0}, lines
    return values | {'tracking.ki_scale': ki_scale}, lines


def _tracking_looks(config) -> tuple:
    """The (ka_scale, kd_scale) looks for ``config``: with no Ka every Ka share is
    the same controller, so only the Kd shares differ."""
    if config.gains.ka == 0.0:
        return tuple(dict.fromkeys((1.0, kd) for _ka, kd in TRACKING_LOOKS))
    return TRACKING_LOOKS


def tracking_looks(config) -> int:
    """How many looks at the tracking trials tune_tracking takes at most (the Ki
    shares' and the margin's, twice where the raised Ki share lacks it, too)."""
    return len(_tracking_looks(config)) + len(TRACKING_KI_LOOKS) + 2


def tracking_rig_seconds(tracking_seconds, config, rates) -> float:
    """[s] the rig time the tracking trials may take: every look of tune_tracking
    (TRACKING_LOOKS and the margin's) at the rate whose look takes longest;
    ``tracking_seconds(config, rate)`` is one look's (trials.tracking_trial_seconds)."""
    return max(tracking_seconds(config, r) for r in rates) * (
        len(TRACKING_LOOKS) + len(TRACKING_KI_LOOKS) + 2
    )


class LoopTooSlow(ValueError):
    """The loop the trials ran on answered too late for any design."""


def make_tuning_hook(
    runner,
    rates,
    settings,
    progress=print,
    tracking_runner=None,
    loop_delay=None,
    plan_seconds=0.0,
    tracking_seconds=None,
):
    """The ``tune`` hook of write_controller_file: tune on the measured tables.

    ``loop_delay``: () -> the answer delay [samples] the trials ran with, measured
    (through the topics); else the settings' loop_delay (offline). With the delay
    margin, when met, it is the file's answer_delay_tolerance. ``plan_seconds``
    (the open-loop plan) and ``tracking_seconds(config, rate)`` (one share of the
    tracking trials; given, they are charged, whether run here or not) are the rig
    time the trials' budget leaves room for (``rig_budget``): the trial budget is
    what fits in ``max_rig_minutes``."""

    def tune(params: dict):
        base = load_config_dict(params, 'proposed')
        tracking_s = 0.0
        if tracking_seconds is not None:
            tracking_s = tracking_rig_seconds(tracking_seconds, base, rates)
        budget = rig_budget(settings, plan_seconds, tracking_s)
        s = dataclasses.replace(settings, max_trials=budget.max_trials)
        progress(
            f'tuning: at most {s.max_trials} trials of {len(s.targets)} x '
            f'{s.runs_per_target} runs at {", ".join(f"{r:g}" for r in rates)} Hz'
        )
        progress('tuning: ' + budget.line())
        result = Tuner(base, runner, rates, s, progress).run()
        rig_minutes = s.rig_seconds(len(result.trials)) / 60.0
        progress(f'tuning: {len(result.trials)} trials, on a rig ~{rig_minutes:.1f} min per rate')
        values = tuned_parameters(result)
        tracking_lines, tracking_spent = [], 0.0
        if tracking_runner is not None:
            chosen = with_values(base, values)
            extra, tracking_lines = tune_tracking(
                chosen, tracking_runner, rates, progress, settings.margin_delay
            )
            values.update(extra)
            tracking_spent = tracking_s * tracking_looks(chosen) / (len(TRACKING_LOOKS) + 1)
        spent = (plan_seconds + rig_minutes * 60.0 + tracking_spent) / 60.0
        progress(
            f'tuning: the whole procedure, on a rig: ~{spent:.1f} min per rate (the plan '
            f'{plan_seconds / 60:.1f}, the trials {rig_minutes:.1f}, the tracking trials '
            f'{tracking_spent / 60:.1f})'
        )
        delay = float(loop_delay()) if loop_delay is not None else settings.loop_delay
        tolerance = round(delay + (settings.margin_delay if result.margin_met else 0.0), 3)
        highest = CONTROLLER_SCHEMA['answer_delay_tolerance'].high
        if tolerance > highest:
            raise LoopTooSlow(
                f'the trials\' answers reached the valve {delay:g} sample periods late (p99): '
                f'beyond the {highest:g} a design is checked for, this loop cannot hold a '
                'design at this rate; calibrate at a lower sample_rate, on a quieter host, '
                'or with the hosted loop'
            )
        values['answer_delay_tolerance'] = tolerance
        progress(
            f'tuning: the answer delay the trials ran with: {delay:g} sample(s); checked '
            f'stable up to {values["answer_delay_tolerance"]:g} (answer_delay_tolerance)'
        )
        progress('tuning: ' + result.reason)
        trials = [t.record() for t in result.trials]
        provenance = dict(
            tuning=result.reason,
            tuning_rig_minutes=round(rig_minutes, 1),
            rig_minutes_per_rate=round(spent, 1),
            tuning_start=yaml.safe_dump(result.start, default_flow_style=True).strip(),
            tuning_settings=yaml.safe_dump(
                {k: list(v) if isinstance(v, tuple) else v for k, v in vars(s).items()},
                default_flow_style=True,
            ).strip(),
            tuning_trials=yaml.safe_dump(trials, default_flow_style=True, width=10**6).strip(),
            tuning_tracking='; '.join(tracking_lines) or 'not tuned (the schema default)',
        )
        lines = [
            '',
            '## Closed-loop tuning (steps 2.1 and 3)',
            '',
            result.reason + '.',
            '',
            '| # | stage | probe | kp | ki | kd | ka | I band [um] | f_d [Hz] | mean [um] '
            '| worst [um] | stable |',
            '|---|---|---|---|---|---|---|---|---|---|---|---|',
        ]
        for t in result.trials:
            v = t.values
            lines.append(
                f'| {t.index} | {t.stage} | {t.probe} | {v["proposed.kp"]:.3g} | '
                f'{v["proposed.ki"]:.3g} | {v["proposed.kd"]:.3g} | {v["proposed.ka"]:.3g} | '
                f'{v["proposed.integral_band"] * 1e6:.2g} | {v["derivative_cutoff"]:.0f} | '
                f'{t.score_um:.3f} | {t.worst_um:.3f} | '
                f'{"yes" if t.stable else "NO"} |'
            )
        lines += ['', *(f'- {line}' for line in tracking_lines), '']
        return values, provenance, rates, lines, result.margin_met

    return tune


__all__ = [
    'TrialMetrics',
    'TrialRunner',
    'TuningSettings',
    'Trial',
    'TuningResult',
    'Tuner',
    'tune',
    'tuned_parameters',
    'make_tuning_hook',
    'tracking_looks',
    'tracking_rig_seconds',
    'dominant_frequency',
    'derivative_cutoff_for',
    'with_values',
]
