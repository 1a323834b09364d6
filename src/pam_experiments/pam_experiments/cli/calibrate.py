"""The design procedure offline: the calibration plan and the closed-loop tuning
on the library simulator.

    python -m pam_experiments.cli.calibrate [--set mass=2.0] [--rate R[,R2]]
        [--max-trials N] [--no-tune] --output F --report DIR
    python -m pam_experiments.cli.calibrate --tracking-only FILE --output F
    (make calibrate ARGS="...")

The same plan, fits, tuning and controller file as ``ros2 run pam_controller
calibrate`` through the topics of a rig or the sim (pam_controller.calibration),
played on pam_sim's compiled model instead of a graph: the open-loop
experiments measure S, C_PV and D (section 3.2, step 1 and 2.2-2.3), then
closed-loop trials choose Kp, Ki, f_d, Kd and Ka (steps 2.1 and 3) and check
the margin at every design rate (pam_controller.calibration.tuning).
``--tracking-only`` keeps a file's positioning design and takes its tracking
trials again (the tracking controller's shares of Ka and Kd, at the loop
delay the file was designed for), for a file made before they changed.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import yaml

from pam_common.schema import load_parameter_yaml
from pam_controller.calibration.design import parameters_yaml, write_controller_file
from pam_controller.calibration.plan import QUICK, CalibrationPlan
from pam_controller.calibration.trials import tracking_trial_seconds
from pam_controller.calibration.tuning import (
    TuningSettings,
    make_tuning_hook,
    search_start,
    tune_tracking,
)
from pam_controller.config import load_config
from pam_experiments.cli_common import parse_overrides
from pam_experiments.offline.design import (
    OfflineTrackingTrials,
    OfflineTrials,
    effective_plan,
    run_offline,
)
from pam_sim.params import PlantParams


def parse_rates(text: str) -> list[float]:
    try:
        rates = [float(r) for r in str(text).split(',') if r.strip()]
    except ValueError:
        raise ValueError(f'--rate {text!r}: expected Hz, e.g. 1000 or 1000,10000') from None
    if not rates or any(not (1.0 <= r <= 20000.0) for r in rates):
        raise ValueError(f'--rate {text!r}: every rate must be in [1, 20000] Hz')
    return rates


def calibrate(
    plant,
    rates,
    output,
    report,
    quick=False,
    seed=0,
    position_limit=CalibrationPlan.position_limit,
    settings: TuningSettings | None = None,
    tune=True,
    source='',
    progress=print,
) -> int:
    """The whole procedure on ``plant``: the exit code of write_controller_file."""
    plan = CalibrationPlan(**{**(QUICK if quick else {}), 'position_limit': position_limit})
    # the integral dead band is tried in counts of the plant's encoder
    settings = dataclasses.replace(
        settings or TuningSettings(), encoder_resolution=plant.encoder_resolution
    )
    # the open-loop relations do not depend on the rate: measured once, at the first
    recs = run_offline(plant, plan, rates[0], seed)
    plan = effective_plan(plan, recs)
    hook = make_tuning_hook(
        OfflineTrials(plant, settings, seed),
        rates,
        settings,
        progress,
        tracking_runner=OfflineTrackingTrials(plant, seed, settings.loop_delay),
        plan_seconds=plan.duration(),
        tracking_seconds=tracking_trial_seconds,
    )
    return write_controller_file(
        recs,
        plan,
        rates[0],
        plant.encoder_resolution,
        source or 'library simulator',
        output,
        report,
        tune=hook if tune else None,
    )


def retune_tracking(path, output, plant, seed=0, margin_delay=1.0, progress=print) -> int:
    """The file's tracking trials again on ``plant``, at its design rates and the
    loop delay its tuning ran with; the file with the new shares to ``output``."""
    with open(path) as f:
        params = load_parameter_yaml(f.read())['controller_node']['ros__parameters']
    config = load_config(path, 'proposed')
    settings = yaml.safe_load(params.get('provenance', {}).get('tuning_settings', '{}'))
    loop_delay = float(settings.get('loop_delay', 0.0))
    rates = list(config.design_rates) or [1000.0]
    progress(
        f'tracking trials of {path} at {", ".join(f"{r:g}" for r in rates)} Hz, loop delay '
        f'{loop_delay:g} sample(s), margin +{margin_delay:g}'
    )
    runner = OfflineTrackingTrials(plant, seed, loop_delay)
    values, lines = tune_tracking(config, runner, rates, progress, margin_delay)
    for key, value in values.items():
        params['tracking'][key.split('.', 1)[1]] = value
    params.setdefault('provenance', {})['tuning_tracking'] = '; '.join(lines)
    Path(output).parent.mkdir(parents=True, exist_ok=True)
    with open(output, 'w') as f:
        f.write(parameters_yaml(params))
    progress(f'wrote {output}: ' + ', '.join(f'{k} {v:g}' for k, v in values.items()))
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(
        prog='python -m pam_experiments.cli.calibrate',
        description='the procedure on the library sim',
    )
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument('--output', default='results/calibration/controller.yaml')
    ap.add_argument('--report', default='results/calibration')
    ap.add_argument(
        '--rate',
        default='1000',
        help='design rate(s) [Hz], comma separated: the gains must hold at each (default 1000)',
    )
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument(
        '--tracking-only',
        metavar='FILE',
        default=None,
        help="keep FILE's positioning design, take its tracking trials again, write --output",
    )
    ap.add_argument('--quick', action='store_true', help='a shorter open-loop plan')
    ap.add_argument(
        '--no-tune', action='store_true', help='measure the tables only; keep the base gains'
    )
    ap.add_argument(
        '--max-trials', type=int, default=TuningSettings.max_trials, help='tuning trial budget'
    )
    ap.add_argument(
        '--trial-runs',
        type=int,
        default=TuningSettings.runs_per_target,
        help='runs per target in each tuning trial (more: less noise, more time)',
    )
    ap.add_argument(
        '--start-from',
        default='installed',
        help="where the gain search starts: installed (the design installed for the first "
        "rate), paper (Table 1's gains) or a controller file (default %(default)s)",
    )
    ap.add_argument(
        '--max-rig-minutes',
        type=float,
        default=TuningSettings.max_rig_minutes,
        help='rig time of the whole procedure per rate (plan, trials, tracking trials) that '
        'caps --max-trials, as on a rig (0: no cap; default %(default)s)',
    )
    ap.add_argument(
        '--refine-trials',
        type=int,
        default=TuningSettings.refine_trials,
        help='CMA-ES trials over the gains together after the line searches (0: none; '
        'default %(default)s)',
    )
    ap.add_argument(
        '--margin-delay',
        type=float,
        default=TuningSettings.margin_delay,
        help='extra samples of delay the gains must tolerate (default %(default)s)',
    )
    ap.add_argument(
        '--loop-delay',
        type=float,
        default=TuningSettings.loop_delay,
        help='[samples] the answer delay of the loop the design is for, in every trial '
        '(0: hosted, the answer within the sample; a fraction: it reaches the valve '
        'mid-period, as through the topics; default %(default)s)',
    )
    ap.add_argument(
        '--margin-gain',
        type=float,
        default=TuningSettings.margin_gain,
        help='factor on the feedback the gains must tolerate (default %(default)s)',
    )
    ap.add_argument(
        '--hold-tolerance',
        type=float,
        default=TuningSettings.hold_tolerance,
        help="[m] every trial run's hold offset (|mean error|) an integral band may cost; "
        '0: no band (default %(default)g: a quarter of the paper\'s 0.5 um resolution)',
    )
    ap.add_argument(
        '--position-limit',
        type=float,
        default=CalibrationPlan.position_limit,
        help='[m] a measured |x| beyond this stops the procedure (default %(default)g)',
    )
    args = ap.parse_args(argv)
    try:
        plant = PlantParams.default().replace(**parse_overrides(args.set))
        rates = parse_rates(args.rate)
        settings = TuningSettings(
            max_trials=args.max_trials,
            runs_per_target=args.trial_runs,
            refine_trials=args.refine_trials,
            margin_delay=args.margin_delay,
            loop_delay=args.loop_delay,
            margin_gain=args.margin_gain,
            hold_tolerance=args.hold_tolerance,
            max_rig_minutes=args.max_rig_minutes,
        )
        start, start_name = search_start(args.start_from, rates[0])
        settings = dataclasses.replace(settings, start=start, start_name=start_name)
        CalibrationPlan(position_limit=args.position_limit)
    except ValueError as exc:
        print(f'calibrate: {exc}', file=sys.stderr)
        return 2
    if args.tracking_only:
        try:
            return retune_tracking(
                args.tracking_only, args.output, plant, args.seed, args.margin_delay
            )
        except (OSError, ValueError, KeyError) as exc:
            print(f'calibrate: --tracking-only {args.tracking_only}: {exc}', file=sys.stderr)
            return 2
    source = 'library simulator' + (
        f' ({", ".join(args.set)})' if args.set else ' (config/plant.yaml)'
    )
    return calibrate(
        plant,
        rates,
        args.output,
        args.report,
        args.quick,
        args.seed,
        args.position_limit,
        settings,
        not args.no_tune,
        source,
    )


if __name__ == '__main__':
    sys.exit(main())
