"""The resolution test of the paper (Fig. 18): 0.5 um staircases near 0, +/-0.5 and +/-1 mm.

    python -m pam_experiments.cli.resolution [--config F] [--rate HZ] [--variant V] [--out DIR]

Every shipped controller file is checked at the rate it was designed for
(``design_rates``), unless ``--config`` names files. At each base position
the mover settles for ``settle`` s, then the target rises by ``step`` every
``dwell`` s (3 s). Per stair, the mean encoder position over the second half
of the dwell; the staircase is resolved when every rise lies within half a
step of the commanded one (0.25 .. 0.75 um for 0.5 um). The averaging must
span several periods of the residual vibration: at 1 kHz that is a 1-3 Hz
hunt, which a 0.5 s window (1 s stairs) catches at one phase or another.
Exits 1 when a design is not resolved at every base. Runs offline on the
same compiled plant and controller as the nodes (pam_sim.plant,
pam_controller.controller); no rclpy.
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pam_controller.config import config_dir, load_config
from pam_controller.controller import Controller
from pam_sim.params import PlantParams
from pam_sim.plant import Plant

BASES = (0.5e-3, 1.0e-3, 0.0, -0.5e-3, -1.0e-3)  # Fig. 18 (a)-(e)


@dataclass
class Staircase:
    base: float  # [m]
    t: np.ndarray  # [s]
    x: np.ndarray  # [m] encoder
    target: np.ndarray  # [m]
    rises: np.ndarray  # [m] measured rise per stair
    step: float

    @property
    def max_deviation(self) -> float:
        return float(np.max(np.abs(self.rises - self.step)))

    @property
    def resolved(self) -> bool:
        return bool(self.max_deviation <= 0.5 * self.step)


def staircase(
    plant_params, config, base, rate=1e4, step=0.5e-6, stairs=6, dwell=3.0, settle=2.0, seed=0
) -> Staircase:
    # at rest at the base with the valve at S(base): a rig that sat there
    plant = Plant(
        plant_params, 1.0 / rate, seed=seed, position=base, voltage=float(config.feedforward(base))
    )
    ctrl = Controller(config, 1.0 / rate)
    n_settle, n_dwell = int(settle * rate), int(dwell * rate)
    n = n_settle + stairs * n_dwell
    xs, targets = np.empty(n), np.empty(n)
    target = base
    ctrl.set_target(target)
    for k in range(n):
        if k >= n_settle and (k - n_settle) % n_dwell == 0:
            target = base + step * ((k - n_settle) // n_dwell + 1)
            ctrl.set_target(target)
        x = plant.measured_position()
        xs[k], targets[k] = x, target
        plant.step(ctrl.step(x))
    levels = [xs[n_settle - n_dwell // 2 : n_settle].mean()]
    for j in range(stairs):
        end = n_settle + (j + 1) * n_dwell
        levels.append(xs[end - n_dwell // 2 : end].mean())
    return Staircase(base, np.arange(n) / rate, xs, targets, np.diff(levels), step)


def shipped_designs() -> list[tuple[Path, float]]:
    """Every installed controller file with the rate it was designed for."""
    out = []
    for path in sorted(config_dir().glob('controller*.yaml')):
        cfg = load_config(path)
        out.append((path, cfg.design_rates[0] if cfg.design_rates else 1000.0))
    return sorted(out, key=lambda item: -item[1])


def check_design(path: Path, rate: float, variant: str, step: float, dwell: float, seed: int):
    """The five staircases of Fig. 18 with one controller file at ``rate``."""
    params = PlantParams.default()
    cfg = load_config(path, variant)
    results = []
    for base in BASES:
        b = min(base, cfg.position_max - 7 * step)  # the stairs stay inside the working range
        results.append(staircase(params, cfg, b, rate, step, dwell=dwell, seed=seed))
    return results


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument(
        '--config',
        type=Path,
        action='append',
        default=None,
        help='a controller file (repeatable); default: every shipped design at its design rate',
    )
    ap.add_argument(
        '--rate', type=float, default=None, help='[Hz] default: each file\'s design rate'
    )
    ap.add_argument('--variant', default='proposed')
    ap.add_argument('--step', type=float, default=0.5, help='stair height [um]')
    ap.add_argument(
        '--dwell',
        type=float,
        default=3.0,
        help='[s] per stair; its second half is averaged, and must span several periods '
        'of the residual vibration (1-3 Hz at 1 kHz)',
    )
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--out', type=Path, default=None, help='folder for fig18_resolution_*.png')
    args = ap.parse_args(argv)
    if args.config:
        designs = []
        for path in args.config:
            cfg = load_config(path)
            designs.append((path, args.rate or (cfg.design_rates or (1000.0,))[0]))
    else:
        designs = [(p, args.rate or r) for p, r in shipped_designs()]
    step = args.step * 1e-6
    unresolved = []
    for path, rate in designs:
        results = check_design(path, rate, args.variant, step, args.dwell, args.seed)
        print(
            f'Resolution test (Fig. 18), {path.name}, {args.variant}, {rate:g} Hz, stairs of '
            f'{args.step:g} um every {args.dwell:g} s (offline, no clock)'
        )
        print(f'{"base mm":>9}  {"measured rises um":<40}{"max dev um":>11}  resolved')
        for r in results:
            print(
                f'{r.base * 1e3:>9.3f}  {" ".join(f"{v * 1e6:5.2f}" for v in r.rises):<40}'
                f'{r.max_deviation * 1e6:>11.2f}  {"yes" if r.resolved else "no"}'
            )
        bad = [r for r in results if not r.resolved]
        verdict = 'resolved at every base' if not bad else f'NOT resolved at {len(bad)} base(s)'
        print(f'{path.name} at {rate:g} Hz: {verdict}\n')
        if bad:
            unresolved.append(path.name)
        if args.out:
            plot(results, args.out / f'fig18_resolution_{rate:.0f}hz.png', path.name, rate)
    if unresolved:
        print(f'resolution: {", ".join(unresolved)} not resolved at every base', file=sys.stderr)
        return 1
    return 0


def plot(results, out: Path, name: str, rate: float) -> None:
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    out.parent.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(len(results), 1, figsize=(7, 2 * len(results)), sharex=True)
    for ax, r in zip(axes, results, strict=False):
        ax.plot(r.t, (r.x - r.base) * 1e6, lw=0.8, label='encoder')
        ax.plot(r.t, (r.target - r.base) * 1e6, 'k--', lw=0.8, label='target')
        ax.set_ylabel(f'{r.base * 1e3:+.2f} mm\n[um]', fontsize=8)
        ax.set_xlim(1.5, r.t[-1])
        shown = r.t >= 1.5
        ax.set_ylim(
            ((r.x[shown] - r.base).min() - 0.5e-6) * 1e6,
            ((r.x[shown] - r.base).max() + 0.5e-6) * 1e6,
        )
    axes[0].legend(fontsize=7)
    axes[0].set_title(f'Fig. 18 (sim): 0.5 um stairs, {name} at {rate:g} Hz')
    axes[-1].set_xlabel('t [s]')
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)
    print(f'wrote {out}')


if __name__ == '__main__':
    sys.exit(main())
