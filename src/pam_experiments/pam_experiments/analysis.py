"""Analysis of positioning experiments from their bags (no rclpy).

Per run (found from the runner's events in the bag): the Table 2 figure,
max |x_r - x| over the window (3 s .. 5 s of the run); the residual
vibration, half the peak-to-peak error over the window, and its dominant
frequency. Per target: mean and standard deviation beside the paper's.
Figures like Fig. 14 (variants compared at 1 mm) and Fig. 15-17 (targets);
a Markdown and CSV report. Units at this edge are um and mm.
"""

from __future__ import annotations

import csv
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from pam_common.paper import TABLE2_MEAN_UM as PAPER_MEAN_UM
from pam_common.paper import TABLE2_STD_UM as PAPER_STD_UM
from pam_common.paper import TABLE2_TARGETS as PAPER_TARGETS
from pam_recording.bag import BagData

UM, MM = 1e-6, 1e-3


@dataclass
class RunResult:
    variant: str
    index: int
    target: float  # [m]
    seed: int
    max_abs_error: float  # [m] Table 2 figure
    half_range: float  # [m] residual vibration amplitude
    frequency: float  # [Hz] dominant frequency of the error in the window (nan: none)
    samples: int  # encoder samples in the window
    t: np.ndarray  # [s] since the run start, whole run
    error: np.ndarray  # [m] x_r - x over the whole run (before the step: to the start)
    fault: str = ''  # the controller's reason when it fell into FAULT during the run


def dominant_frequency(t: np.ndarray, e: np.ndarray) -> float:
    """Frequency of the largest spectral line of e (mean removed); nan if e is flat."""
    if e.size < 8 or np.ptp(e) == 0.0:
        return float('nan')
    dt = np.median(np.diff(t))
    spectrum = np.abs(np.fft.rfft(e - e.mean()))
    freqs = np.fft.rfftfreq(e.size, dt)
    return float(freqs[1 + int(np.argmax(spectrum[1:]))])


def runs_from_bag(data: BagData, window: tuple | None = None) -> list[RunResult]:
    proto = data.parameters.get('protocol', {})
    window = tuple(window or proto.get('window', (3.0, 5.0)))
    run_length = float(proto.get('run_length', 5.0))
    start_position = float(proto.get('start_position', 1e-6))
    step_time = float(proto.get('step_time', 1.0))
    starts = [e for e in data.events if e['event'] == 'run_start']
    ends = {e['run']: e for e in data.events if e['event'] == 'run_end'}
    out = []
    for ev in starts:
        if ev['run'] not in ends:
            continue  # an interrupted run is not a figure
        t0 = ev['t']
        sel = (data.encoder_t >= t0) & (data.encoder_t < t0 + run_length)
        t = data.encoder_t[sel] - t0
        x = data.encoder_x[sel]
        target = np.where(t < step_time, start_position, ev['target'])
        err = target - x
        win = (t >= window[0] - 1e-9) & (
            t < window[1] - 1e-9
        )  # [3 s, 5 s): the end sample is the next run's
        if not win.any():
            # samples lost (a recorder that could not keep up): no figure, said loudly
            print(
                f'analysis: {data.path}: run {ev["run"]} has no encoder samples in its '
                f'window {window} s; left out',
                file=sys.stderr,
            )
            continue
        ew, tw = err[win], t[win]
        out.append(
            RunResult(
                data.variant,
                ev['run'],
                ev['target'],
                ev['seed'],
                float(np.abs(ew).max()),
                float(0.5 * np.ptp(ew)),
                dominant_frequency(tw, ew),
                int(win.sum()),
                t,
                err,
                ends[ev['run']].get('fault', ''),
            )
        )
    return out


@dataclass
class TargetRow:
    variant: str
    target: float
    runs: int
    mean: float  # [m]
    std: float  # [m] (sample standard deviation; 0 for one run)
    residual: float  # [m] mean half range
    frequency: float  # [Hz] median dominant frequency
    paper_mean: float  # [m] or nan
    paper_std: float
    below_1um: int = 0  # runs whose figure is below 1 um (the paper's claim)
    faults: int = 0  # runs in which the controller fell into FAULT


def summarize(results: list[RunResult]) -> list[TargetRow]:
    rows = []
    keys = sorted({(r.variant, r.target) for r in results}, key=lambda k: (k[0], k[1]))
    for variant, target in keys:
        rs = [r for r in results if r.variant == variant and r.target == target]
        m = np.array([r.max_abs_error for r in rs])
        freqs = np.array([r.frequency for r in rs])
        paper = [i for i, t in enumerate(PAPER_TARGETS) if math.isclose(t, target, abs_tol=1e-9)]
        rows.append(
            TargetRow(
                variant,
                target,
                len(rs),
                float(m.mean()),
                float(m.std(ddof=1)) if len(rs) > 1 else 0.0,
                float(np.mean([r.half_range for r in rs])),
                float(np.nanmedian(freqs)) if np.isfinite(freqs).any() else float('nan'),
                PAPER_MEAN_UM[paper[0]] * UM if paper else float('nan'),
                PAPER_STD_UM[paper[0]] * UM if paper else float('nan'),
                int(np.sum(m < 1e-6 - 1e-12)),
                sum(1 for r in rs if r.fault),
            )
        )
    return rows


def format_table(rows: list[TargetRow]) -> str:
    lines = [
        f'{"variant":<18}{"target mm":>10}{"runs":>6}{"mean um":>10}{"std um":>9}'
        f'{"resid um":>10}{"f Hz":>7}{"paper um":>10}{"paper std":>10}{"<1 um":>7}{"FAULT":>6}'
    ]
    for r in rows:
        lines.append(
            f'{r.variant:<18}{r.target / MM:>10.2f}{r.runs:>6}{r.mean / UM:>10.3f}'
            f'{r.std / UM:>9.3f}{r.residual / UM:>10.3f}{r.frequency:>7.1f}'
            f'{r.paper_mean / UM:>10.3f}{r.paper_std / UM:>10.3f}'
            f'{r.below_1um:>7}{r.faults:>6}'
        )
    return '\n'.join(lines)


def fault_lines(results: list[RunResult]) -> list[str]:
    """One line per run in which the controller fell into FAULT, with its reason."""
    return [
        f'{r.variant} run {r.index} ({r.target / MM:+.2f} mm): {r.fault}'
        for r in results
        if r.fault
    ]


def write_report(
    out: Path, results: list[RunResult], bags: list[Path], rate_note: str = ''
) -> list[Path]:
    out.mkdir(parents=True, exist_ok=True)
    rows = summarize(results)
    files = []
    with open(out / 'table2.csv', 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(
            [
                'variant',
                'target_m',
                'runs',
                'mean_max_abs_error_m',
                'std_m',
                'residual_half_range_m',
                'dominant_frequency_hz',
                'paper_mean_m',
                'paper_std_m',
                'runs_below_1um',
                'runs_in_fault',
            ]
        )
        for r in rows:
            w.writerow(
                [
                    r.variant,
                    r.target,
                    r.runs,
                    r.mean,
                    r.std,
                    r.residual,
                    r.frequency,
                    r.paper_mean,
                    r.paper_std,
                    r.below_1um,
                    r.faults,
                ]
            )
    with open(out / 'runs.csv', 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(
            [
                'variant',
                'run',
                'target_m',
                'seed',
                'max_abs_error_m',
                'half_range_m',
                'dominant_frequency_hz',
                'window_samples',
                'fault',
            ]
        )
        for r in results:
            w.writerow(
                [
                    r.variant,
                    r.index,
                    r.target,
                    r.seed,
                    r.max_abs_error,
                    r.half_range,
                    r.frequency,
                    r.samples,
                    r.fault,
                ]
            )
    files += [out / 'table2.csv', out / 'runs.csv']
    files += write_figures(out, results)
    md = [
        '# Positioning experiment',
        '',
        f'Bags: {", ".join(str(b) for b in bags)}.',
        rate_note,
        '',
        'Figure per run: max |x_r - x| over 3-5 s (Table 2); residual: half the peak-to-peak '
        'error over the same window; f: its dominant frequency; <1 um: the runs below 1 um; '
        'FAULT: the runs in which the controller latched FAULT (the reasons: runs.csv).',
        '',
        '```',
        format_table(rows),
        *fault_lines(results),
        '```',
        '',
    ]
    md += [f'![{p.stem}]({p.name})' for p in files if p.suffix == '.png']
    (out / 'report.md').write_text('\n'.join(md) + '\n')
    return [out / 'report.md'] + files


def write_figures(out: Path, results: list[RunResult]) -> list[Path]:
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    files = []
    variants = sorted({r.variant for r in results})
    # Fig. 14: the variants at the largest target, first run of each
    target = max((r.target for r in results), key=abs)
    fig, ax = plt.subplots(figsize=(8, 4))
    for v in variants:
        rs = [r for r in results if r.variant == v and r.target == target]
        if rs:
            ax.plot(
                rs[0].t, rs[0].error / UM, label=f'{v} (max {rs[0].max_abs_error / UM:.2f} um)'
            )
    ax.set_ylim(-4, 4)
    ax.axvspan(3, 5, color='grey', alpha=0.1)
    ax.set_xlabel('t [s] from the run start (step at 1 s)')
    ax.set_ylabel('x_r - x [um]')
    ax.set_title(f'Fig. 14 (sim graph): controllers at x_r = {target / MM:g} mm')
    ax.legend(fontsize=8)
    path = out / 'fig14_controllers.png'
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    files.append(path)
    # Fig. 15-17: every target, first run, per variant
    for v in variants:
        rs = [r for r in results if r.variant == v]
        targets = sorted({r.target for r in rs})
        fig, axes = plt.subplots(
            len(targets), 1, figsize=(8, 1.8 * len(targets) + 0.6), sharex=True, squeeze=False
        )
        for ax, t in zip(axes[:, 0], targets, strict=False):
            run = next(r for r in rs if r.target == t)
            ax.plot(run.t, run.error / UM)
            ax.set_ylim(-3, 3)
            ax.axvspan(3, 5, color='grey', alpha=0.1)
            ax.set_ylabel(f'{t / MM:+.1f} mm\ne [um]', fontsize=8)
        axes[-1, 0].set_xlabel('t [s] from the run start')
        axes[0, 0].set_title(f'Fig. 15-17 (sim graph): {v}, error per target')
        path = out / f'fig15_17_targets_{v}.png'
        fig.tight_layout()
        fig.savefig(path, dpi=100)
        plt.close(fig)
        files.append(path)
    return files


def loop_timing(latency, period: float) -> str:
    """How a hosted real-time loop answered, from its blocks' latencies (due time ->
    command ready, wall clock): one line for a report."""
    late = np.asarray(latency)
    if late.size == 0 or not np.any(late):
        return ''
    return (
        f'{np.mean(late <= period) * 100:.3f} % of {late.size} samples answered within the '
        f'{period * 1e6:g} us period (wall clock); due -> command ready median '
        f'{np.median(late) * 1e6:.0f} us, p99 {np.percentile(late, 99) * 1e6:.0f} us, max '
        f'{late.max() * 1e6:.0f} us'
    )


def analyze_experiment(bags, out: Path | None, note: str = '', timing: dict | None = None):
    """(runs, Table 2 rows, report files) of the experiment bags; ValueError when a
    bag holds no run a protocol runner marked. ``timing``: filled with each hosted
    real-time bag's loop_timing line."""
    from pam_recording.bag import read_bag, typestore

    store = typestore()
    results = []
    for bag in bags:
        data = read_bag(bag, store)
        if timing is not None and data.latency.size and data.sample_period > 0:
            line = loop_timing(data.latency, data.sample_period)
            if line:
                timing[str(bag)] = line
        runs = runs_from_bag(data)
        if not runs:
            raise ValueError(
                f'{bag}: no complete run (no run_start/run_end events on '
                '/pam/experiment/events) in the bag. analyze judges runs that a protocol '
                'runner marked: record with `ros2 run pam_recording recorder --ros-args -p '
                'bag:=DIR` while `ros2 run pam_experiments positioning_runner` (or `make '
                'positioning`) runs the experiment; a bag of hand-sent targets has no runs '
                'to judge (tracking bags: `make tracking ARGS="--analyze BAG"`)'
            )
        results += runs
    rows = summarize(results)
    files = write_report(out, results, [Path(b) for b in bags], note) if out else []
    return results, rows, files
