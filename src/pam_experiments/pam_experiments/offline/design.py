"""The design procedure's experiments on the library simulator (a library of
cli.calibrate and cli.campaign): the open-loop plan played on the
compiled model, and the closed-loop trials (TrialRunner) of the tuning.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from pam_controller.calibration.plan import CalibrationPlan, narrowed
from pam_controller.calibration.tuning import (
    TRACKING_TRIALS,
    TrialMetrics,
    TuningSettings,
    dominant_frequency,
)
from pam_experiments.offline.closed_loop import run_positioning
from pam_experiments.offline.tracking import run_case
from pam_sim.openloop import run_open_loop
from pam_sim.params import PlantParams


def run_offline(plant, plan: CalibrationPlan, rate: float = 1000.0, seed: int = 0):
    """The plan on the library simulator: [(experiment, recording)]. As on the
    rig (PlanPlayer): a staircase that passes the position limit is run again
    short of that stair (plan.narrowed); any other limit stops the procedure,
    and what came before is kept."""
    out = []
    experiments = plan.experiments(rate)
    k = 0
    while k < len(experiments):
        e = experiments[k]
        rec = run_open_loop(plant, e.u, rate, seed=seed + k, start_position=0.0)
        beyond = np.nonzero(np.abs(rec.x) > plan.position_limit)[0]
        if beyond.size:
            smaller = narrowed(plan, e.u[beyond[0]]) if e.kind == 'staircase' else None
            if smaller is None:
                break
            plan, experiments = smaller, smaller.experiments(rate)
            continue
        out.append((e, rec))
        k += 1
    return out


def effective_plan(plan: CalibrationPlan, recs) -> CalibrationPlan:
    """The plan as it ran: narrowed when the staircase had to stop short (provenance)."""
    if recs and recs[0][0].kind == 'staircase':
        top = recs[0][0].levels[-1]
        if top < plan.max_voltage - 1e-9:
            return narrowed(plan, top + plan.step) or plan
    return plan


HOME = 0.0  # [m] where the rig's trials return before each run (TrialPlayer's home)


class OfflineTrials:
    """Closed-loop trials on the library simulator (a TrialRunner): the Table 2
    protocol per target, run by the compiled batch kernel."""

    def __init__(self, plant: PlantParams, settings: TuningSettings, seed: int = 0):
        self.plant = plant
        self.s = settings
        self.seed = seed

    def __call__(self, config, rate, targets, seeds, extra_delay=0, gain_scale=1.0):
        s = self.s
        decimate = max(1, int(rate // 2000))  # the error at >= 2 kHz for its spectrum
        r = run_positioning(
            self.plant,
            config,
            targets,
            np.asarray(seeds) + self.seed,
            sample_rate=rate,
            duration=s.duration,
            step_time=s.step_time,
            window=s.window,
            trace_decimate=decimate,
            extra_delay=extra_delay,
            gain_scale=gain_scale,
        )
        trace_rate = rate / decimate
        a, b = (int(round(w * trace_rate)) for w in s.window)
        e = targets[:, None] - r.traces[:, a:b, 1]
        freq = np.array([dominant_frequency(run, trace_rate) for run in e])
        faulted = r.faulted
        if extra_delay or gain_scale != 1.0:
            # a margin probe: the rig's return home before each run runs with the probe
            # too (TrialPlayer), so here each run's move home from its target does
            faulted = faulted | self.moves_home(
                config, rate, targets, seeds, extra_delay, gain_scale
            )
        return TrialMetrics(r.max_abs_error, r.half_range, e.mean(axis=1), faulted, freq)

    def moves_home(self, config, rate, targets, seeds, extra_delay, gain_scale) -> np.ndarray:
        """Did each run's move home from its target (``return_time``, the probe on) trip?"""
        s = self.s
        targets = np.asarray(targets, dtype=float)
        tripped = np.zeros(targets.size, dtype=bool)
        for start in np.unique(targets):
            if start == HOME:
                continue
            runs = targets == start
            r = run_positioning(
                self.plant,
                config,
                np.full(int(runs.sum()), HOME),
                np.asarray(seeds)[runs] + self.seed,
                sample_rate=rate,
                duration=s.step_time + s.return_time,
                step_time=s.step_time,
                window=(s.step_time, s.step_time + s.return_time),
                start_position=float(start),
                extra_delay=extra_delay,
                gain_scale=gain_scale,
            )
            tripped[runs] = r.faulted
        return tripped


class OfflineTrackingTrials:
    """Tracking trials on the library simulator: a move, a ramp and a sine of
    the tracking protocol (TRACKING_TRIALS), with the tracking controller, at the
    loop delay the design is made for (``loop_delay`` samples, as the positioning
    trials: TuningSettings.loop_delay)."""

    def __init__(self, plant, seed=0, loop_delay: float = 0.0):
        self.plant, self.seed, self.loop_delay = plant, seed, float(loop_delay)

    def __call__(self, config, rate, extra_delay=0.0):
        out = []
        delay = self.loop_delay + extra_delay  # the margin's look: that much more
        for case, (spec, _start) in TRACKING_TRIALS.items():  # run_case knows the start
            r = run_case(self.plant, config, case, spec, rate, 'track', self.seed, delay)
            out.append((case, r.rms_um * 1e-6, r.faulted))
        return out


def design_plant(
    plant: PlantParams,
    rates,
    tuning: TuningSettings,
    seed: int,
    quick=False,
    start_from: str = 'paper',
):
    """The whole procedure on one plant, as calibrate runs it (the open-loop plan
    once, at the first rate; the closed-loop tuning at each rate, its search from
    ``start_from``: 'paper', 'installed' -- the design installed for that rate --
    or a controller file): (``{rate: (params, margin_met)}``, '') or ({}, why the
    fits failed)."""
    from pam_controller.calibration.design import analyse, design_parameters
    from pam_controller.calibration.fitting import FitError
    from pam_controller.calibration.plan import QUICK
    from pam_controller.calibration.trials import tracking_trial_seconds
    from pam_controller.calibration.tuning import make_tuning_hook, search_start

    plan = CalibrationPlan(**(QUICK if quick else {}))
    try:
        recs = run_offline(plant, plan, rates[0], seed)
        plan = effective_plan(plan, recs)
        result = analyse(plan, recs, plant.encoder_resolution)
    except FitError as exc:
        return {}, f'the procedure could not fit: {exc}'
    # the integral dead band is tried in counts of the plant's encoder
    tuning = dataclasses.replace(tuning, encoder_resolution=plant.encoder_resolution)
    designs = {}
    for rate in rates:
        start, name = search_start(start_from, rate)
        at_rate = dataclasses.replace(tuning, start=start, start_name=name)
        # the rig budget as calibrate spends it: the plan and the tracking trials
        # (not run here: the campaign judges positioning) are charged
        hook = make_tuning_hook(
            OfflineTrials(plant, at_rate, seed),
            [rate],
            at_rate,
            progress=lambda _: None,
            plan_seconds=plan.duration(),
            tracking_seconds=tracking_trial_seconds,
        )
        params, _lines, margin_met = design_parameters(result, plan, rate, 'sweep', '', hook)
        designs[rate] = (params, bool(margin_met))
    return designs, ''
