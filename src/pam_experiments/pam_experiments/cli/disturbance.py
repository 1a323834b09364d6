"""Disturbance rejection (the paper's claim that raised PD gains make the loop
robust to disturbance forces, section 5), offline on the library sim.

    python -m pam_experiments.cli.disturbance [--force 2.0] [--target 0.5]
        [--rates 10000,2000,1000] [--runs 5] [--out DIR]          (make disturbance)

Each run positions at the target as in Table 2 (step at 1 s), then a step of
``force`` [N] acts on the mover at 3 s, in the following phase, to the end
of the run (6 s). Per run: the peak |error| after the step, and the
recovery time: from the step until |error| stays below 1 um (the encoder
reading). Proposed against the PID baseline, printed, and plotted (Fig.
disturbance.png).

Then the knocks (KNOCKS: pulses of 2-20 N for 20 ms, sines of 0.5-2 N at 5
Hz for 0.4 s and a 6 N load left on, while the loop holds the target): per
rate and variant, the runs that recovered (no trip, and |error| back below 1
um, or within 0.2 um of what the run held before, within RECOVERY_S = 1 s),
the trips, the peak and the median recovery time. A settled loop pushed
beyond recovery_band re-enters the reaching phase instead of tripping
(pam_controller.core); last, the trip kept for instability: the loop with
every feedback gain x UNSTABLE_GAIN. Every figure is offline (compiled sim, seeded).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from pam_controller.calibration.tuning import with_gains_scaled
from pam_controller.config import default_config_file, load_config
from pam_experiments.cli_common import parse_overrides
from pam_experiments.offline.closed_loop import run_positioning
from pam_sim.params import PlantParams

STEP_AT, DURATION = 3.0, 6.0
# (name, disturbance) while the loop holds: at 3 s, the run ends at 6 s
KNOCKS = (
    ('pulse 2 N 20 ms', dict(kind='pulse', force=2.0, duration=0.02)),
    ('pulse 10 N 20 ms', dict(kind='pulse', force=10.0, duration=0.02)),
    ('pulse 20 N 20 ms', dict(kind='pulse', force=20.0, duration=0.02)),
    ('pulse -10 N 20 ms', dict(kind='pulse', force=-10.0, duration=0.02)),
    ('sine 0.5 N 5 Hz 0.4 s', dict(kind='sine', force=0.5, frequency=5.0, duration=0.4)),
    ('sine 2 N 5 Hz 0.4 s', dict(kind='sine', force=2.0, frequency=5.0, duration=0.4)),
    # a load put on the mover and left there (above the guide's 3.2 N breakaway)
    ('step 6 N', dict(kind='step', force=6.0)),
)
RECOVERY_S = 1.0  # [s] a knock is recovered when the error is back within this, no trip
# every feedback gain x this (Kp, Ki, Kd, Ka in the file, as a user could set them):
# a loop far beyond its margin, which the trips must still stop (the knock recovery
# is for a settled loop pushed off, not this)
UNSTABLE_GAIN = 4.0


def recovery_times(res, target, rate, at=STEP_AT, slack=0.2e-6) -> np.ndarray:
    """[s] per run, from ``at`` until |e| stays within max(1 um, the run's own max |e|
    over the second before + ``slack``; the PID holds a few um; ``slack`` None: 1 um
    whatever the run held before); inf when it is still out in the last 0.2 s of the
    run, or the run tripped."""
    per_s = rate / res.decimate
    k0, k_before = int(round(at * per_s)), int(round((at - 1.0) * per_s))
    out = []
    for tr, tripped in zip(res.traces, res.faulted, strict=True):
        e = np.abs(target - tr[:, 1])
        threshold = 1e-6
        if slack is not None:
            threshold = max(threshold, float(e[k_before:k0].max()) + slack)
        above = np.nonzero(e[k0:] > threshold)[0]
        if tripped or (above.size and above[-1] >= e.size - k0 - int(0.2 * per_s)):
            out.append(math.inf)
        else:
            out.append(0.0 if above.size == 0 else (above[-1] + 1) / per_s)
    return np.array(out)


def knocks(plant, cfg, rate, target, runs, cases=KNOCKS, seed=0):
    """[(name, recovered runs, trips, median peak |e| [m], median recovery [s])] for
    each knock at STEP_AT while holding ``target``: recovered = no trip and back
    within RECOVERY_S (recovery_times)."""
    out = []
    for name, d in cases:
        res = run_positioning(
            plant,
            cfg,
            np.full(runs, target),
            np.arange(runs) + seed,
            sample_rate=rate,
            duration=DURATION,
            window=(DURATION - 1.0, DURATION),
            trace_decimate=max(1, int(rate // 1000)),
            disturbance=dict(d, time=STEP_AT),
        )
        per_s = rate / res.decimate
        k0 = int(round(STEP_AT * per_s))
        peak = np.median([np.abs(target - tr[k0:, 1]).max() for tr in res.traces])
        times = recovery_times(res, target, rate)
        recovered = int(np.sum(times <= RECOVERY_S))
        out.append((name, recovered, int(res.faulted.sum()), float(peak), float(np.median(times))))
    return out


def rejection(plant, cfg, rate, target, force, runs, seed=0):
    """(peak |e| [m], recovery [s] (inf: not within the run, or tripped)) per run, the
    result and each run's max |e| over the second before the step."""
    res = run_positioning(
        plant,
        cfg,
        np.full(runs, target),
        np.arange(runs) + seed,
        sample_rate=rate,
        duration=DURATION,
        window=(2.0, STEP_AT),
        trace_decimate=1,
        disturbance=dict(kind='step', time=STEP_AT, force=force),
    )
    k0 = int(round(STEP_AT * rate))
    before = np.array([np.abs(target - tr[int(2.0 * rate) : k0, 1]).max() for tr in res.traces])
    peaks = [float(np.abs(target - tr[k0:, 1]).max()) for tr in res.traces]
    # "back below 1 um": the step's table counts from 1 um, whatever the run held before
    recoveries = recovery_times(res, target, rate, slack=None)
    return np.array(peaks), recoveries, res, before


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--force', type=float, default=2.0, help='step force on the mover [N]')
    ap.add_argument('--target', type=float, default=0.5, help='target [mm]')
    ap.add_argument('--rates', default='10000,2000,1000', help='sample rates [Hz]')
    ap.add_argument('--runs', type=int, default=5)
    ap.add_argument('--variants', default='proposed,pid')
    ap.add_argument('--config', default=None, help='controller YAML')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument(
        '--out', default='results/disturbance', help='figure folder ("" for no figure)'
    )
    args = ap.parse_args(argv)
    try:
        plant = PlantParams.default().replace(**parse_overrides(args.set))
        rates = [float(r) for r in args.rates.split(',')]
        rows = []
        for rate in rates:
            for v in args.variants.split(','):
                cfg = load_config(args.config or default_config_file(rate), v.strip())
                peaks, rec, res, before = rejection(
                    plant, cfg, rate, args.target * 1e-3, args.force, args.runs
                )
                rows.append((v.strip(), rate, peaks, rec, res, before))
    except (ValueError, OSError) as exc:
        print(f'disturbance: {exc}', file=sys.stderr)
        return 2
    print(
        f'disturbance rejection, offline: a {args.force:g} N step on the mover at '
        f'{STEP_AT:g} s (following phase), target {args.target:g} mm, {args.runs} runs'
    )
    print(
        f'{"variant":<10}{"rate [Hz]":>10}{"before [um]":>13}{"peak |e| [um]":>19}'
        f'{"recovery to <1 um [s]":>30}{"trips":>7}'
    )
    for v, rate, peaks, rec, res, before in rows:
        finite = rec[np.isfinite(rec)]
        rec_txt = (
            f'{np.median(finite):.3f} (max {finite.max():.3f})'
            if finite.size
            else 'not within the run'
        )
        if finite.size and finite.size < rec.size:
            rec_txt += f', {rec.size - finite.size} not'
        peak_txt = f'{np.median(peaks) * 1e6:.2f} (max {peaks.max() * 1e6:.1f})'
        print(
            f'{v:<10}{rate:>10g}{np.median(before) * 1e6:>13.2f}{peak_txt:>19}'
            f'{rec_txt:>30}{int(res.faulted.sum()):>5}/{rec.size}'
        )
    print(
        'before: max |e| over 2-3 s (the residual before the step); peak: max |e| after it; '
        'median (max) of the runs; recovery: from the step until |e| stays below 1 um'
    )
    print(
        f'\nknocks at {STEP_AT:g} s while holding {args.target:g} mm, {args.runs} runs each: '
        f'recovered (no trip, |e| back below 1 um, or within 0.2 um of the run\'s residual '
        f'before, within {RECOVERY_S:g} s) / trips / median peak |e| [um] / median recovery [s]'
    )
    print(f'{"variant":<10}{"rate [Hz]":>10}  ' + ''.join(f'{n:>26}' for n, _ in KNOCKS))
    for v, rate, *_ in rows:
        cfg = load_config(args.config or default_config_file(rate), v)
        cells = knocks(plant, cfg, rate, args.target * 1e-3, args.runs)
        print(
            f'{v:<10}{rate:>10g}  '
            + ''.join(
                f'{f"{r}/{args.runs} {k} {p * 1e6:.0f} {_seconds(t)}":>26}'
                for _, r, k, p, t in cells
            )
        )
    print(
        f'\nthe trips kept for instability: the proposed loop with every feedback gain x'
        f'{UNSTABLE_GAIN:g}, holding {args.target:g} mm, no knock, {args.runs} runs: trips, '
        'and the largest max |e| over 3-6 s of a run that did not trip'
    )
    for rate in rates:
        cfg = load_config(args.config or default_config_file(rate), 'proposed')
        res = run_positioning(
            plant,
            with_gains_scaled(cfg, UNSTABLE_GAIN),
            np.full(args.runs, args.target * 1e-3),
            np.arange(args.runs),
            sample_rate=rate,
            duration=DURATION,
            window=(STEP_AT, DURATION),
        )
        held = res.max_abs_error[~res.faulted]
        bounded = f', {held.max() * 1e6:.1f} um' if held.size else ''
        print(f'{"proposed":<10}{rate:>10g}  {int(res.faulted.sum())}/{args.runs}{bounded}')
    if args.out:
        plot(Path(args.out), rows, args.target * 1e-3)
    return 0


def _seconds(t: float) -> str:
    return 'not' if not math.isfinite(t) else f'{t:.2f}'


def plot(out: Path, rows, target):
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(
        len(rows), 1, figsize=(7, 1.9 * len(rows) + 0.6), sharex=True, squeeze=False
    )
    for ax, (v, rate, _, _, res, _) in zip(axes[:, 0], rows, strict=True):
        t = np.arange(res.traces.shape[1]) / rate
        ax.plot(t, (target - res.traces[0][:, 1]) * 1e6, lw=0.7)
        ax.axvline(STEP_AT, color='k', ls='--', lw=0.8)
        ax.set_ylim(-15, 15)
        ax.set_ylabel('e [um]')
        ax.set_title(f'{v}, {rate:g} Hz', fontsize=9)
    axes[-1, 0].set_xlabel('t [s]')
    fig.tight_layout()
    fig.savefig(out / 'disturbance.png', dpi=100)
    plt.close(fig)
    print(f'wrote {out / "disturbance.png"}')


if __name__ == '__main__':
    sys.exit(main())
