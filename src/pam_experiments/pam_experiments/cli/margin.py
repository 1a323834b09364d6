"""The margin check of the design procedure, offline on the library sim.

    python -m pam_experiments.cli.margin [--config F] [--rates 1000,10000] [--extra-delay 1]
                                     [--gain-scale 1.5] [--runs 2] [--set k=v]   (make margin)

A controller file passes at a rate when the Table 2 protocol stays stable
with ``extra_delay`` more samples of command delay, and again with the
feedback part of the command raised by ``gain_scale``: no run trips, and
every run's max |error| over 3-5 s stays below ``limit`` (5 um, the
robustness campaign's "stable"). The protocol's moves are checked both ways:
each Table 2 step out from home, and the move back home from each target (a
user's next target, the experiment runner's return). The chatter recovery is
off for the check: it judges the loop, not its safety net. 1.5 is a gain
margin of 3.5 dB, at the low end of what servo practice asks (6 dB for a
linear loop; here Compensator D's step makes the small-signal gain large by
design, and the sim's stick-slip lives just below 1 um). Every figure is
offline (compiled sim).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from dataclasses import dataclass

import numpy as np

from pam_common import paper
from pam_controller.config import default_config_file, load_config
from pam_experiments.cli_common import parse_overrides
from pam_experiments.offline.closed_loop import run_positioning
from pam_sim.params import PlantParams

HOME = 1.0e-6  # [m] where the protocol's runs start (run_positioning's start_position)


@dataclass
class MarginResult:
    rate: float
    probe: str  # 'extra_delay=1' or 'gain_scale=1.5'
    worst_um: float
    trips: int
    runs: int
    limit_um: float

    @property
    def stable(self) -> bool:
        return self.trips == 0 and self.worst_um < self.limit_um


def check_margin(
    plant,
    config,
    rate: float,
    extra_delay: float = 1,
    gain_scale: float = 1.5,
    runs: int = 2,
    limit: float = 5e-6,
    targets=paper.TABLE2_TARGETS,
):
    """[MarginResult] for the delay probe and the gain probe at ``rate``, over the
    steps out from home and the moves back home from each target."""
    config = dataclasses.replace(config, chatter_reversals=0)
    t = np.repeat(np.array(targets, dtype=float), runs)
    seeds = np.tile(np.arange(runs), len(targets))
    out = []
    for name, kw in (
        (f'extra_delay={extra_delay:g}', dict(extra_delay=extra_delay)),
        (f'gain_scale={gain_scale:g}', dict(gain_scale=gain_scale)),
    ):
        out_runs = run_positioning(plant, config, t, seeds, sample_rate=rate, **kw)
        worst, trips = out_runs.max_abs_error.max(), int(out_runs.faulted.sum())
        for start in np.unique(t):
            back = run_positioning(
                plant,
                config,
                np.full(runs, HOME),
                np.arange(runs),
                sample_rate=rate,
                start_position=float(start),
                **kw,
            )
            worst = max(worst, back.max_abs_error.max())
            trips += int(back.faulted.sum())
        out.append(MarginResult(rate, name, float(worst * 1e6), trips, 2 * t.size, limit * 1e6))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument(
        '--config', default=None, help='controller YAML (default: config/controller.yaml)'
    )
    ap.add_argument('--variant', default=None, help='proposed, pid or proposed_linear_d')
    ap.add_argument('--rates', default='1000,10000', help='sample rates [Hz], comma separated')
    ap.add_argument(
        '--extra-delay',
        type=float,
        default=1,
        help='samples of extra command delay (or a fraction)',
    )
    ap.add_argument('--gain-scale', type=float, default=1.5, help='factor on the feedback part')
    ap.add_argument('--runs', type=int, default=2, help='runs per Table 2 target')
    ap.add_argument(
        '--set',
        action='append',
        default=[],
        metavar='KEY=VALUE',
        help='plant override (SI), e.g. --set mass=2.0',
    )
    args = ap.parse_args(argv)
    try:
        plant = PlantParams.default().replace(**parse_overrides(args.set))
        rates = [float(r) for r in args.rates.split(',')]
        # each rate's own design unless a file is named (then it is checked at every rate)
        configs = {
            r: load_config(args.config or default_config_file(r), args.variant) for r in rates
        }
        results = [
            m
            for rate in rates
            for m in check_margin(
                plant, configs[rate], rate, args.extra_delay, args.gain_scale, args.runs
            )
        ]
    except (ValueError, OSError) as exc:
        print(f'margin: {exc}', file=sys.stderr)
        return 2
    print(f'margin check, offline, Table 2 targets x {args.runs} runs, out from home and back')
    for rate in rates:
        cfg = configs[rate]
        print(f'  {rate:g} Hz: {args.config or default_config_file(rate)} ({cfg.variant})')
        notice = cfg.rate_mismatch(rate) and cfg.rate_notice(rate)
        if notice:
            print(f'  {"note" if notice[0] == "note" else "WARNING"}: {notice[1]}')
    print(f'{"rate [Hz]":>10}  {"probe":<16}{"worst [um]":>11}{"trips":>7}  verdict')
    for m in results:
        print(
            f'{m.rate:>10g}  {m.probe:<16}{m.worst_um:>11.2f}{m.trips:>4}/{m.runs:<3} '
            f'{"stable" if m.stable else "UNSTABLE"} (limit {m.limit_um:g} um, no trip)'
        )
    return 0 if all(m.stable for m in results) else 1


if __name__ == '__main__':
    sys.exit(main())
