"""The design procedure's analysis (paper section 3.2), no rclpy.

Fits, the controller file, the report.

``analyse`` fits the recorded experiments of a plan (fitting.py) into S,
C_PV and Compensator D; ``controller_yaml`` writes a controller file that
controller_node loads unchanged, with provenance; ``write_report`` draws
Fig. 5a, 5b/13, 8 and 12.
"""

from __future__ import annotations

import datetime
import json
import math
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import yaml

from pam_common.schema import flatten, load_parameter_yaml, unflatten

from ..config import default_config_file, load_config
from .fitting import (
    FitError,
    fit_compensator,
    fit_cpv,
    fit_feedforward,
    fit_motion_feedforward,
)
from .plan import CalibrationPlan, Experiment
from .signals import Recording, fundamental_amplitude, static_map
from .tuning import LoopTooSlow


@dataclass
class CalibrationResult:
    feedforward_position: list  # [m]
    feedforward_voltage: list  # [V]
    cpv_gain: float  # [V/Pa]
    compensator_slope: float  # [Pa/m]
    compensator_step: float  # [Pa]
    fits: dict = field(default_factory=dict)  # residuals, stderr, hysteresis, points
    warnings: list = field(default_factory=list)
    amplitude_points: list = field(default_factory=list)  # (f, offset, a, x_amp, dp_amp)
    static: dict = field(default_factory=dict)  # u, x_up, x_down, dp_up, dp_down
    velocity_gain: float | None = None  # [V/(m/s)] tracking feed-forward; None: not measured
    acceleration_gain: float | None = None  # [V/(m/s^2)]
    creep_gain: float | None = None  # [V/m]
    creep_time: float | None = None  # [s]


def analyse(
    plan: CalibrationPlan, recordings: list[tuple[Experiment, Recording]], resolution: float
) -> CalibrationResult:
    """Fit S, C_PV and D from the recorded experiments; FitError if they cannot."""
    stairs = [(e, r) for e, r in recordings if e.kind == 'staircase']
    if not stairs:
        raise FitError('no complete staircase was recorded: S and C_PV cannot be fitted')
    for e, r in recordings:
        missing = np.count_nonzero(~np.isfinite(r.dp))
        if missing > 0.01 * r.dp.size:
            raise FitError(f'{missing} of {r.dp.size} pressure readings of "{e.name}" are missing')
    recordings = [(e, _fill(r)) for e, r in recordings]
    exp, rec = stairs[0]
    u, x, dp = static_map(rec, exp.dwell, lead_in=exp.lead_in)
    n = len(exp.levels)
    if u.size < 2 * n - 1:
        raise FitError(f'the staircase recorded {u.size} of {2 * n - 1} stairs')
    up, down = slice(0, n), slice(n - 1, 2 * n - 1)
    u_up, x_up, dp_up = u[up], x[up], dp[up]
    x_dn, dp_dn = x[down][::-1], dp[down][::-1]
    ff = fit_feedforward(u_up, x_up, x_dn, resolution)
    live = (ff.voltage.min(), ff.voltage.max())
    cpv = fit_cpv(u_up, 0.5 * (dp_up + dp_dn), live)

    points = []
    for e, r in recordings:
        if e.kind != 'sine':
            continue
        half = r.u.size // 2
        points.append(
            (
                e.frequency,
                e.offset,
                e.amplitude,
                fundamental_amplitude(r.x[half:], e.frequency, r.rate),
                fundamental_amplitude(r.dp[half:], e.frequency, r.rate),
            )
        )
    if not points:
        raise FitError('no sinusoid was recorded: Compensator D cannot be fitted')
    pts = np.array(points)
    d = fit_compensator(pts[:, 3], pts[:, 4], resolution)
    motion = [(r.rate, r.u, r.x, e.frequency) for e, r in recordings if e.kind == 'motion']
    mf = None
    if motion:
        mf = fit_motion_feedforward(motion, lambda x: np.interp(x, ff.position, ff.voltage))
    fits = dict(
        feedforward=dict(
            points=int(ff.position.size),
            hysteresis_m=ff.hysteresis,
            monotone_violation_m=ff.monotone_violation,
            saturated_below_v=ff.saturated_below,
            saturated_above_v=ff.saturated_above,
        ),
        cpv=dict(
            gain_v_per_pa=cpv.gain,
            stderr=cpv.stderr,
            residual_rms_pa=cpv.residual_rms,
            points=cpv.points,
            fit_range_v=list(live),
        ),
        compensator=dict(
            slope_pa_per_m=d.slope,
            slope_stderr=d.slope_stderr,
            dead_zone_pa=d.dead_zone,
            dead_zone_stderr=d.dead_zone_stderr,
            residual_rms_pa=d.residual_rms,
            points=d.points,
        ),
    )
    if mf is not None:
        fits['motion'] = dict(
            velocity_gain_v_per_m_s=mf.velocity_gain,
            acceleration_gain_v_per_m_s2=mf.acceleration_gain,
            creep_gain_v_per_m=mf.creep_gain,
            creep_time_s=mf.creep_time,
            frequencies_hz=list(mf.frequencies),
            r2=mf.r2,
            points=mf.points,
        )
    return CalibrationResult(
        ff.position.tolist(),
        ff.voltage.tolist(),
        float(cpv.gain),
        float(d.slope),
        float(d.dead_zone),
        _plain(fits),
        ff.warnings + cpv.warnings + d.warnings + (mf.warnings if mf else []),
        [list(map(float, p)) for p in points],
        dict(
            u=u_up.tolist(),
            x_up=x_up.tolist(),
            x_down=x_dn.tolist(),
            dp_up=dp_up.tolist(),
            dp_down=dp_dn.tolist(),
        ),
        mf.velocity_gain if mf else None,
        mf.acceleration_gain if mf else None,
        mf.creep_gain if mf else None,
        mf.creep_time if mf else None,
    )


def _fill(r: Recording) -> Recording:
    """Carry the last reading over the few missing pressure samples."""
    p1, p2 = r.p1.copy(), r.p2.copy()
    for p in (p1, p2):
        bad = ~np.isfinite(p)
        if bad.any() and (~bad).any():
            idx = np.where(~bad, np.arange(p.size), 0)
            np.maximum.accumulate(idx, out=idx)
            p[:] = p[idx]
            p[~np.isfinite(p)] = p[np.isfinite(p)][0]
    return Recording(r.rate, r.u, r.x, p1, p2, r.x_true)


def _plain(value):
    """numpy scalars and arrays to Python numbers and lists (for YAML and JSON)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def controller_parameters(
    result: CalibrationResult,
    base: dict,
    source: str,
    plan: CalibrationPlan,
    rate: float,
    extra: dict | None = None,
) -> dict:
    """The ros__parameters of a controller file: ``base`` with the measured
    tables, and the provenance of the measurement."""
    params = dict(base)
    tables = dict(params.get('tables', {}))
    for key in ('cpv_pressure', 'cpv_voltage', 'compensator_input', 'compensator_output'):
        tables.pop(key, None)  # the measured gain and eq. (4) parameters replace table forms
    span = max(abs(result.feedforward_position[0]), abs(result.feedforward_position[-1]))
    tables.update(
        feedforward_position=[float(f'{v:.6e}') for v in result.feedforward_position],
        feedforward_voltage=[float(f'{v:.5f}') for v in result.feedforward_voltage],
        cpv_gain=float(f'{result.cpv_gain:.5e}'),
        compensator_band=float(tables.get('compensator_band', 1.0e-7)),
        compensator_slope=float(f'{result.compensator_slope:.5e}'),
        compensator_step=float(f'{result.compensator_step:.1f}'),
        compensator_span=float(f'{max(span, 1e-4):.3e}'),
    )
    params['tables'] = tables
    if result.velocity_gain is not None:
        params['tracking'] = dict(
            params.get('tracking', {}),
            velocity_gain=float(f'{result.velocity_gain:.4g}'),
            acceleration_gain=float(f'{result.acceleration_gain:.4g}'),
            creep_gain=float(f'{result.creep_gain:.4g}'),
            creep_time=float(f'{result.creep_time:.4g}'),
        )
    # the working range must lie inside the measured S
    lo, hi = result.feedforward_position[0], result.feedforward_position[-1]
    params['position_min'] = max(
        float(params.get('position_min', -1e-3)), math.ceil(lo * 1e7) / 1e7
    )
    params['position_max'] = min(
        float(params.get('position_max', 1e-3)), math.floor(hi * 1e7) / 1e7
    )
    params['provenance'] = dict(
        date=datetime.datetime.now(datetime.timezone.utc).isoformat(timespec='seconds'),
        source=source,
        sample_rate_hz=rate,
        plan=yaml.safe_dump(
            {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(plan).items()},
            default_flow_style=True,
        ).strip(),
        fits=yaml.safe_dump(result.fits, default_flow_style=True).strip(),
        warnings='; '.join(result.warnings) or 'none',
        **{k: str(v) for k, v in (extra or {}).items()},
    )
    return params


def controller_yaml(
    result: CalibrationResult,
    base: dict,
    source: str,
    plan: CalibrationPlan,
    rate: float,
    extra: dict | None = None,
) -> str:
    """The controller file: ``base`` (the ros__parameters of a controller file)
    with the measured tables, and the provenance of the measurement."""
    return parameters_yaml(controller_parameters(result, base, source, plan, rate, extra))


def parameters_yaml(params: dict) -> str:
    header = (
        '# Controller parameters measured by the design procedure of the paper\n'
        '# (section 3.2): S from the static x-u staircase (Fig. 5a), C_PV from P1-P2 vs u\n'
        '# (Fig. 5b, 13), Compensator D from the amplitude relation (Fig. 8, eq. 3-4).\n'
        '# Kp, Ki, Kd, f_d and Ka by its closed-loop trials (steps 2.1 and 3) where\n'
        '# provenance.tuning says so. Written by pam_controller calibrate; SI units.\n'
    )
    return header + yaml.safe_dump(
        {'controller_node': {'ros__parameters': params}}, sort_keys=False, width=100
    )


def write_report(out, result: CalibrationResult, source: str, tuning_lines=()) -> list:
    """PNG figures like Fig. 5a, 5b, 8, 12, 13 and a Markdown summary."""
    import matplotlib

    matplotlib.use('Agg')
    from pathlib import Path

    import matplotlib.pyplot as plt

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    st = result.static
    u = np.array(st['u'])
    files = []

    def save(fig, name):
        fig.tight_layout()
        fig.savefig(out / name, dpi=100)
        plt.close(fig)
        files.append(out / name)

    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(u, np.array(st['x_up']) * 1e3, 'o', ms=3, label='u increasing')
    ax.plot(u, np.array(st['x_down']) * 1e3, 's', ms=3, label='u decreasing')
    ax.plot(
        result.feedforward_voltage,
        np.array(result.feedforward_position) * 1e3,
        'k-',
        label='S (fit)',
    )
    ax.set(xlabel='u [V]', ylabel='x [mm]', title='Fig. 5a: feed-forward element S')
    ax.legend(fontsize=8)
    save(fig, 'fig5a_S.png')

    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(u, np.array(st['dp_up']) / 1e6, 'o', ms=3, label='u increasing')
    ax.plot(u, np.array(st['dp_down']) / 1e6, 's', ms=3, label='u decreasing')
    lo, hi = result.fits['cpv']['fit_range_v']
    uu = np.linspace(lo, hi, 10)
    ax.plot(
        uu,
        uu / result.cpv_gain / 1e6,
        'k-',
        label=f'1/C_PV = {1 / result.cpv_gain / 1e6:.3f} MPa/V',
    )
    ax.set(xlabel='u [V]', ylabel='P1 - P2 [MPa]', title='Fig. 5b / 13: C_PV')
    ax.legend(fontsize=8)
    save(fig, 'fig5b_13_cpv.png')

    pts = np.array(result.amplitude_points)
    fig, ax = plt.subplots(figsize=(5, 4))
    ax.plot(pts[:, 3] * 1e3, pts[:, 4] / 1e6, 'o', ms=4)
    xs = np.linspace(0, pts[:, 3].max(), 10)
    ax.plot(
        xs * 1e3,
        (result.compensator_slope * xs + result.compensator_step) / 1e6,
        'k-',
        label=f'{result.compensator_slope / 1e9:.3f} x + {result.compensator_step / 1e6:.4f}',
    )
    ax.plot(xs * 1e3, 0.4 * xs * 1e3 + 0.002, 'r--', label='paper eq. (3)')
    ax.set(
        xlabel='amplitude of x [mm]',
        ylabel='amplitude of P1 - P2 [MPa]',
        title='Fig. 8: amplitude relation',
    )
    ax.legend(fontsize=8)
    save(fig, 'fig8_amplitude.png')

    fig, ax = plt.subplots(figsize=(5, 4))
    band = 1e-7
    y = np.linspace(-0.5e-6, 0.5e-6, 401)
    inner = result.compensator_step + result.compensator_slope * band
    d = np.where(
        np.abs(y) <= band,
        y * inner / band,
        np.sign(y) * (result.compensator_step + result.compensator_slope * np.abs(y)),
    )
    ax.plot(y * 1e6, d / 1e6)
    ax.set(xlabel='PD output y [um]', ylabel='P1 - P2 [MPa]', title='Fig. 12: Compensator D')
    save(fig, 'fig12_D.png')

    f = result.fits
    md = [
        '# Calibration report',
        '',
        f'Source: {source}.',
        '',
        '| relation | measured | paper |',
        '|---|---|---|',
        f"| eq. (3) slope | {result.compensator_slope / 1e9:.3f} +/- "
        f"{f['compensator']['slope_stderr'] / 1e9:.3f} MPa/mm | 0.4 MPa/mm |",
        f"| eq. (3) dead zone | {result.compensator_step / 1e6:.4f} +/- "
        f"{f['compensator']['dead_zone_stderr'] / 1e6:.4f} MPa | 0.002 MPa |",
        f"| C_PV | {result.cpv_gain * 1e6:.3f} V/MPa (residual "
        f"{f['cpv']['residual_rms_pa'] / 1e6:.4f} MPa) | (Fig. 13, not given) |",
        f"| S | {f['feedforward']['points']} points, hysteresis "
        f"{f['feedforward']['hysteresis_m'] * 1e6:.1f} um | (Fig. 5a) |",
        '',
        'Warnings: ' + ('; '.join(result.warnings) or 'none'),
        '',
    ]
    md += list(tuning_lines)
    md += [f'![{p.stem}]({p.name})' for p in files]
    (out / 'report.md').write_text('\n'.join(md) + '\n')
    return [out / 'report.md'] + files


def base_parameters(path=None) -> dict:
    doc = load_parameter_yaml(Path(path or default_config_file()).read_text())
    return doc['controller_node']['ros__parameters']


def design_parameters(result: CalibrationResult, plan, rate, source, stopped='', tune=None):
    """The controller file's parameters from the fitted relations, tuned by
    ``tune`` if given (see write_controller_file): (params, report lines, margin met)."""
    params = controller_parameters(
        result, base_parameters(), source, plan, rate, {'stopped': stopped} if stopped else None
    )
    tuning_lines, margin_met = [], True
    if tune is not None:
        values, provenance, design_rates, tuning_lines, margin_met = tune(params)
        params = unflatten({**flatten(params), **values})
        params['design_rates'] = [float(r) for r in design_rates]
        params['sample_rate'] = float(design_rates[0])  # controller_node's default rate
        params['provenance'] = params.pop('provenance')  # last, for the reader
        params['provenance'].update({k: str(v) for k, v in provenance.items()})
    else:
        params.pop('design_rates', None)  # the base file's design is not this one
        params['provenance']['tuning'] = (
            "none: the gains are the base file's, not tuned on this plant"
        )
    return params, tuning_lines, margin_met


def write_controller_file(
    recordings, plan, rate, resolution, source, output, report, stopped='', tune=None
) -> int:
    """Fit what was measured, tune, write YAML and report.

    ``tune``, if given, is called with the parameters holding the measured tables
    and returns (values, provenance, design_rates, report_lines, margin_met):
    the tuned flat parameters, provenance entries, the rates the file is designed
    for, Markdown lines for the report. 0 on success, 3 if the data do not
    suffice, 5 if the tuned gains miss the margin (the file is written all the
    same, marked so in its provenance), 6 if the loop the trials ran on
    answered too late for any design (no file; the measurements are kept)."""
    try:
        result = analyse(plan, recordings, resolution)
    except FitError as exc:
        print(
            f'calibrate: cannot fit: {exc}' + (f' (stopped: {stopped})' if stopped else ''),
            file=sys.stderr,
        )
        return 3
    try:
        params, tuning_lines, margin_met = design_parameters(
            result, plan, rate, source, stopped, tune
        )
    except LoopTooSlow as exc:
        print(f'calibrate: no controller file: {exc}', file=sys.stderr)
        return 6
    Path(output).parent.mkdir(parents=True, exist_ok=True)
    Path(output).write_text(parameters_yaml(params))
    load_config(output)  # what we wrote must load (it would refuse otherwise)
    files = write_report(report, result, source, tuning_lines) if report else []
    f = result.fits
    print(f'calibrate ({source}):')
    print(
        f"  eq. (3) slope      {result.compensator_slope / 1e9:.3f} +/- "
        f"{f['compensator']['slope_stderr'] / 1e9:.3f} MPa/mm   (paper 0.4)"
    )
    print(
        f"  eq. (3) dead zone  {result.compensator_step / 1e6:.4f} +/- "
        f"{f['compensator']['dead_zone_stderr'] / 1e6:.4f} MPa     (paper 0.002)"
    )
    print(
        f"  C_PV               {result.cpv_gain * 1e6:.3f} V/MPa  (P1-P2 residual "
        f"{f['cpv']['residual_rms_pa'] / 1e6:.4f} MPa)"
    )
    print(
        f"  S                  {f['feedforward']['points']} points over "
        f"[{result.feedforward_position[0] * 1e3:+.3f}, "
        f"{result.feedforward_position[-1] * 1e3:+.3f}] mm, "
        f"hysteresis {f['feedforward']['hysteresis_m'] * 1e6:.1f} um"
    )
    if result.velocity_gain is not None:
        print(
            f'  motion feed-fwd   {result.creep_gain:.1f} V/m creep ({result.creep_time:g} s) + '
            f'{result.velocity_gain:.1f} V/(m/s) + {result.acceleration_gain:.3g} V/(m/s^2)  '
            f"(r2 {f['motion']['r2']:.3f} over {f['motion']['frequencies_hz'][0]:g}-"
            f"{f['motion']['frequencies_hz'][-1]:g} Hz; tracking)"
        )
    for w in result.warnings:
        print(f'  warning: {w}')
    print(f'wrote {output}' + (f' and {len(files)} report files in {report}' if files else ''))
    if not margin_met:
        print('calibrate: the tuned gains miss the margin (see provenance)', file=sys.stderr)
        return 5
    return 0


def save_measurements(path, recordings):
    arrays = {}
    for k, (_e, r) in enumerate(recordings):
        arrays[f'{k}_u'] = r.u
        arrays[f'{k}_x'] = r.x
        arrays[f'{k}_p1'] = r.p1
        arrays[f'{k}_p2'] = r.p2
    meta = [
        dict(
            name=e.name,
            kind=e.kind,
            offset=e.offset,
            amplitude=e.amplitude,
            frequency=e.frequency,
            dwell=e.dwell,
        )
        for e, _ in recordings
    ]
    np.savez_compressed(path, meta=json.dumps(meta), **arrays)
