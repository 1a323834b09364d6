"""The tracking protocol offline (issue 14): point-to-point moves, ramps and sinusoids.

    python -m pam_experiments.tracking [--rate 10000] [--json F] [--out DIR] [--cases a,b]
    (make tracking ARGS="--json F")

Every case starts with the mover held at the reference's start (1 s of the
positioning law, so that the loop is in its following phase), then follows
the reference, then holds its end for the case's hold time. Variants:

- ``tracking``: the tracking controller (pam_controller.core.track): S of
  the reference plus the measured velocity and acceleration feed-forward,
  the following-phase law (Compensator D, integrator, Ka) throughout, and the
  positioning law's hold at the end;
- ``pid``: the PID baseline following the same reference (no feed-forward);
- ``positioning``: the positioning controller fed the reference as a stream
  of targets (20 per second), each with its open-loop reaching phase.

Figures per case and variant: RMS and max of x_ref - x over the reference
(lead-in included), the final error after the hold, the settle time (from
the end until |error| stays below 1 um), and for sines the phase lag of x
behind x_ref. Offline (compiled sim and controller), no clock.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numba
import numpy as np

from pam_controller import core
from pam_controller.config import default_config_file, load_config
from pam_controller.trajectory import Limits, TrajectorySpec, build_reference
from pam_sim import model as plant_model
from pam_sim.params import PlantParams, steps_per_period

from .table2 import parse_overrides

PRE_HOLD = 1.0  # [s] held at the start before the reference begins
STREAM_RATE = 20.0  # [Hz] targets per second for the positioning variant
VARIANTS = ('tracking', 'pid', 'positioning')

# the cases: moves of 0.1-1 mm, ramps at 0.5-2 mm/s, sines of 10-500 um at 0.1-2 Hz
CASES = {
    'p2p_0.1mm': TrajectorySpec(
        'point_to_point', end_position=0.1e-3, max_velocity=1e-3, max_acceleration=0.02
    ),
    'p2p_0.5mm': TrajectorySpec(
        'point_to_point', end_position=0.5e-3, max_velocity=2e-3, max_acceleration=0.02
    ),
    'p2p_1mm': TrajectorySpec(
        'point_to_point', end_position=-0.5e-3, max_velocity=2e-3, max_acceleration=0.02
    ),
    'ramp_0.5mm/s': TrajectorySpec('ramp', end_position=0.5e-3, max_velocity=0.5e-3),
    'ramp_1mm/s': TrajectorySpec('ramp', end_position=0.8e-3, max_velocity=1e-3),
    'ramp_2mm/s': TrajectorySpec('ramp', end_position=-0.8e-3, max_velocity=2e-3),
    # a sine of whole periods ends at its full speed: 2 s of hold to settle after it
    'sine_10um_2Hz': TrajectorySpec('sine', amplitude=10e-6, frequency=2.0, cycles=4, hold_time=2),
    'sine_100um_1Hz': TrajectorySpec(
        'sine', amplitude=100e-6, frequency=1.0, cycles=3, hold_time=2
    ),
    'sine_200um_2Hz': TrajectorySpec(
        'sine', amplitude=200e-6, frequency=2.0, cycles=4, hold_time=2
    ),
    'sine_500um_0.1Hz': TrajectorySpec(
        'sine', amplitude=500e-6, frequency=0.1, cycles=1, hold_time=2
    ),
    'sine_500um_0.5Hz': TrajectorySpec(
        'sine', amplitude=500e-6, frequency=0.5, cycles=2, hold_time=2
    ),
}
# where each case starts (the mover's position; p2p_1mm goes from +0.5 to -0.5 mm)
STARTS = {'p2p_1mm': 0.5e-3, 'ramp_2mm/s': 0.8e-3}


@numba.njit(cache=True)
def _run(
    p, n_sub, cfg, s_x, s_u, d_x, d_p, cpv_p, cpv_u, x0, ref_x, ref_v, ref_a, n_pre, n_hold,
    mode, stream_every, seed, x_meas, u_out,
):  # fmt: skip
    st = np.zeros(plant_model.N_STATE)
    rng = np.zeros(2, dtype=np.uint64)
    plant_model.reset(p, st, rng, x0, 0.0, seed)
    cs = np.zeros(core.N_STATE)
    core.set_target(cfg, cs, x0, s_x, s_u)
    n_ref = ref_x.shape[0]
    res = p[plant_model.ENC_RES]
    for k in range(n_pre + n_ref + n_hold):
        j = k - n_pre
        if 0 <= j < n_ref:
            if mode == 0:
                core.track(cfg, cs, ref_x[j], ref_v[j], ref_a[j], s_x, s_u)
            elif j % stream_every == 0:
                core.set_target(cfg, cs, ref_x[j], s_x, s_u)
        elif j == n_ref:
            if mode == 0:
                core.end_tracking(cfg, cs, s_x, s_u)
            else:
                core.set_target(cfg, cs, ref_x[n_ref - 1], s_x, s_u)
        x = plant_model.encoder_counts(p, st) * res
        u = core.step(cfg, cs, x, s_x, s_u, d_x, d_p, cpv_p, cpv_u)
        x_meas[k] = x
        u_out[k] = u
        plant_model.advance(p, st, rng, u, n_sub)
    return cs[core.K_PHASE]


@dataclass
class TrackingResult:
    case: str
    variant: str
    rms_um: float
    max_um: float
    final_um: float
    settle_s: float  # -1: not below 1 um to the end of the hold
    phase_lag_deg: float | None
    faulted: bool
    t: np.ndarray
    x_ref: np.ndarray
    x: np.ndarray

    def record(self) -> dict:
        return dict(
            case=self.case,
            variant=self.variant,
            rms_um=round(self.rms_um, 4),
            max_um=round(self.max_um, 4),
            final_um=round(self.final_um, 4),
            settle_s=round(self.settle_s, 4),
            phase_lag_deg=None if self.phase_lag_deg is None else round(self.phase_lag_deg, 2),
            faulted=self.faulted,
        )


def run_case(plant, config, case: str, spec: TrajectorySpec, rate: float, mode: str, seed=0):
    """One case with one controller: mode 'track' or 'stream'."""
    period = 1.0 / rate
    start = STARTS.get(case, spec.offset if spec.kind == 'sine' else 0.0)
    ref = build_reference(spec, rate, start, Limits.of(config))
    n_pre = int(round(PRE_HOLD * rate))
    n = n_pre + ref.x.size + ref.hold
    x_meas, u = np.zeros(n), np.zeros(n)
    phase = _run(
        plant.vector(), steps_per_period(plant, period), config.vector(period),
        *config.tables(), float(start), ref.x, ref.v, ref.a, n_pre, ref.hold,
        0 if mode == 'track' else 1, max(1, int(round(rate / STREAM_RATE))), int(seed),
        x_meas, u,
    )  # fmt: skip
    body = slice(n_pre, n_pre + ref.x.size)
    e = ref.x - x_meas[body]
    hold_e = ref.x[-1] - x_meas[n_pre + ref.x.size :]
    above = np.nonzero(np.abs(hold_e) >= 1e-6)[0]
    settle = 0.0 if above.size == 0 else (above[-1] + 1) / rate
    if above.size and above[-1] + 1 >= hold_e.size:
        settle = -1.0
    lag = None
    if spec.kind == 'sine' and spec.amplitude > 0.0:
        lag = _phase_lag(ref.x[ref.lead_in :], x_meas[body][ref.lead_in :], spec.frequency, rate)
    x_ref_full = np.concatenate([np.full(n_pre, start), ref.x, np.full(ref.hold, ref.x[-1])])
    return TrackingResult(
        case,
        '',
        float(np.sqrt(np.mean(e**2)) * 1e6),
        float(np.max(np.abs(e)) * 1e6),
        float(abs(hold_e[-1]) * 1e6),
        settle,
        lag,
        bool(phase == core.PHASE_FAULT),
        np.arange(n) / rate,
        x_ref_full,
        x_meas,
    )


def _phase_lag(ref, x, f, rate) -> float:
    """[deg] the lag of x behind ref at frequency f (the fundamentals' phases)."""
    t = np.arange(ref.size) / rate
    z = np.exp(-2j * np.pi * f * t)
    lag = np.angle(np.sum((ref - ref.mean()) * z)) - np.angle(np.sum((x - x.mean()) * z))
    return float(math.degrees((lag + math.pi) % (2 * math.pi) - math.pi))


def run_protocol(plant, rate, config_file=None, cases=None, seed=0) -> list[TrackingResult]:
    tracking_cfg = load_config(config_file or default_config_file(rate), 'proposed')
    pid_cfg = load_config(config_file or default_config_file(rate), 'pid')
    out = []
    for case in cases or CASES:
        spec = CASES[case]
        for variant, cfg, mode in (
            ('tracking', tracking_cfg, 'track'),
            ('pid', pid_cfg, 'track'),
            ('positioning', tracking_cfg, 'stream'),
        ):
            r = run_case(plant, cfg, case, spec, rate, mode, seed)
            r.variant = variant
            out.append(r)
    return out


def table(results, rate) -> str:
    lines = [
        f'Tracking protocol offline at {rate:g} Hz (x_ref - x; RMS and max over the reference, '
        'final after the hold) [um]',
        f'{"case":<18}{"variant":<13}{"RMS":>9}{"max":>9}{"final":>8}{"settle s":>10}'
        f'{"lag deg":>9}  RMS vs PID',
    ]
    pid = {r.case: r.rms_um for r in results if r.variant == 'pid'}
    for r in results:
        lag = '' if r.phase_lag_deg is None else f'{r.phase_lag_deg:.1f}'
        settle = 'never' if r.settle_s < 0 else f'{r.settle_s:.2f}'
        ratio = pid[r.case] / r.rms_um if r.rms_um > 0 else math.inf
        lines.append(
            f'{r.case:<18}{r.variant:<13}{r.rms_um:9.2f}{r.max_um:9.2f}{r.final_um:8.2f}'
            f'{settle:>10}{lag:>9}  {"" if r.variant == "pid" else f"{ratio:.1f}x"}'
            + ('  FAULT' if r.faulted else '')
        )
    tr = [r for r in results if r.variant == 'tracking']
    better = sum(pid[r.case] >= 3.0 * r.rms_um for r in tr)
    final = sum(r.final_um < 1.0 for r in tr)
    lines.append(
        f'goals: tracking RMS >= 3x below PID in {better}/{len(tr)} cases; final error '
        f'< 1 um in {final}/{len(tr)} (printed, not asserted)'
    )
    return '\n'.join(lines)


def figures(results, out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    files = []
    for case in dict.fromkeys(r.case for r in results):
        rs = [r for r in results if r.case == case]
        fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
        ax1.plot(rs[0].t, rs[0].x_ref * 1e3, 'k--', lw=1, label='reference')
        for r in rs:
            ax1.plot(r.t, r.x * 1e3, lw=0.8, label=r.variant)
            ax2.plot(r.t, (r.x_ref - r.x) * 1e6, lw=0.8, label=r.variant)
        ax1.set(ylabel='x [mm]', title=f'tracking: {case}')
        ax2.set(xlabel='t [s]', ylabel='x_ref - x [um]')
        ax2.set_ylim(-20, 20)
        ax1.legend(fontsize=7)
        fig.tight_layout()
        path = out / f'{case.replace("/", "_per_")}.png'
        fig.savefig(path, dpi=90)
        plt.close(fig)
        files.append(path)
    return files


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--rate', type=float, default=10000.0, help='loop rate [Hz] (default 10 kHz)')
    ap.add_argument('--config', default=None, help='controller file (default: the rate\'s)')
    ap.add_argument('--cases', default=None, help=f'comma separated, of: {", ".join(CASES)}')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--json', help='write one record per case and variant')
    ap.add_argument('--out', default='results/tracking', help='figures folder ("" for none)')
    args = ap.parse_args(argv)
    try:
        plant = PlantParams.default().replace(**parse_overrides(args.set))
        cases = args.cases.split(',') if args.cases else list(CASES)
        unknown = [c for c in cases if c not in CASES]
        if unknown:
            raise ValueError(f'unknown cases {unknown}; accepted: {list(CASES)}')
        results = run_protocol(plant, args.rate, args.config, cases, args.seed)
    except (ValueError, OSError) as exc:
        print(f'tracking: {exc}', file=sys.stderr)
        return 2
    print(table(results, args.rate))
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(json.dumps([r.record() for r in results], indent=1))
        print(f'wrote {args.json}')
    if args.out:
        files = figures(results, Path(args.out))
        print(f'wrote {len(files)} figures in {args.out}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
