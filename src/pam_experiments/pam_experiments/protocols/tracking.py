"""The tracking protocol: its cases, how a run is judged, the table.

Pure numpy: the offline kernel (``tracking``), the graph runner
(``nodes.tracking_runner``) and the bag analysis (``runs_from_bag`` below) share it,
so that a case is the same case and a figure the same figure in every mode.

A run: the plant at rest at ``HOME`` (0) with the run's seed, the mover
brought to the case's start by a slow point-to-point trajectory (the
approach: a quarter of the limits, as the controller's own lead-in) when the
start is elsewhere, held there for ``PRE_HOLD`` (the loop in its following
phase), the reference, then its end held for the case's hold time. The
approach matters for the PID baseline: restarted at rest away from 0 it has
no feed-forward to hold the mover, which sags and trips on following error
before the reference begins. Judged on x_ref - x: RMS and max over the reference,
the final error at the end of the hold, the settle time (from the end until
|error| stays below 1 um; -1 never), and for sines the phase lag of x behind
x_ref at the sine's frequency.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from pam_controller.calibration.tuning import TRACKING_TRIALS  # the same five, tuned on
from pam_controller.trajectory import (
    SETTLED,
    Limits,
    TrajectorySpec,
    approach,
    build_reference,
)

PRE_HOLD = 1.0  # [s] held at the start before the reference begins
HOME = 0.0  # [m] where every run's plant is at rest first
STREAM_RATE = 20.0  # [Hz] targets per second for the positioning variant
VARIANTS = ('tracking', 'pid', 'positioning')
DEFAULT_HOLD = 1.0  # [s] the hold when a spec leaves hold_time 0 (as the controller does)

SAMPLED_RATE = 200.0  # [Hz] of the sampled cases' positions (the loop interpolates them)


def multisine(components, duration: float, hold: float = 2.0) -> TrajectorySpec:
    """A sampled sum of sines [(frequency [Hz], amplitude [m])], from 0 at t = 0."""
    t = np.arange(int(round(duration * SAMPLED_RATE)) + 1) / SAMPLED_RATE
    x = sum(a * np.sin(2.0 * math.pi * f * t) for f, a in components)
    return TrajectorySpec(
        'samples', times=tuple(t.tolist()), positions=tuple(x.tolist()), hold_time=hold
    )


def smooth_random(
    seed: int,
    duration: float = 4.0,
    reach: float = 0.3e-3,
    top_frequency: float = 3.0,
    limits: Limits | None = None,
    share: float = 0.5,
) -> TrajectorySpec:
    """A seeded random smooth trajectory from rest at 0 back to rest, sampled:
    six sines of random frequency (0.2 Hz to ``top_frequency``), amplitude and
    phase under a Hann window, scaled so that it reaches +/-``reach`` at most and
    ``share`` of the velocity and acceleration limits (the controller's
    tracking limits by default)."""
    limits = limits or Limits(-1e-3, 1e-3, 0.01, 0.2, 10.0, 600.0)
    rng = np.random.default_rng(seed)
    t = np.arange(int(round(duration * SAMPLED_RATE)) + 1) / SAMPLED_RATE
    f = rng.uniform(0.2, top_frequency, 6)
    a = rng.uniform(0.2, 1.0, 6) / f  # falling with frequency, as a smooth path does
    phase = rng.uniform(0.0, 2.0 * math.pi, 6)
    window = np.sin(math.pi * t / duration) ** 2
    x = window * np.sum(a[:, None] * np.sin(2.0 * math.pi * f[:, None] * t + phase[:, None]), 0)
    dt = 1.0 / SAMPLED_RATE
    v, acc = np.gradient(x, dt), np.gradient(np.gradient(x, dt), dt)
    scale = min(
        reach / np.abs(x).max(),
        share * limits.max_velocity / np.abs(v).max(),
        share * limits.max_acceleration / np.abs(acc).max(),
    )
    return TrajectorySpec(
        'samples', times=tuple(t.tolist()), positions=tuple((scale * x).tolist()), hold_time=2.0
    )


# the cases: moves of 0.1-1 mm, ramps at 0.5-2 mm/s, sines of 10-500 um at 0.1-5 Hz,
# a multisine to 4.7 Hz and a random smooth path (sampled, as a user's own trajectory comes)
CASES = {
    'p2p_0.1mm': TrajectorySpec(
        'point_to_point', end_position=0.1e-3, max_velocity=1e-3, max_acceleration=0.02
    ),
    'p2p_0.5mm': TRACKING_TRIALS['p2p_0.5mm'][0],
    'p2p_1mm': TRACKING_TRIALS['p2p_1mm'][0],
    'ramp_0.5mm/s': TrajectorySpec('ramp', end_position=0.5e-3, max_velocity=0.5e-3),
    'ramp_1mm/s': TRACKING_TRIALS['ramp_1mm/s'][0],
    'ramp_2mm/s': TrajectorySpec('ramp', end_position=-0.8e-3, max_velocity=2e-3),
    # a sine of whole periods ends at its full speed: 2 s of hold to settle after it
    'sine_10um_2Hz': TrajectorySpec('sine', amplitude=10e-6, frequency=2.0, cycles=4, hold_time=2),
    'sine_100um_1Hz': TrajectorySpec(
        'sine', amplitude=100e-6, frequency=1.0, cycles=3, hold_time=2
    ),
    'sine_200um_2Hz': TRACKING_TRIALS['sine_200um_2Hz'][0],
    'sine_500um_0.1Hz': TrajectorySpec(
        'sine', amplitude=500e-6, frequency=0.1, cycles=1, hold_time=2
    ),
    'sine_500um_0.5Hz': TRACKING_TRIALS['sine_500um_0.5Hz'][0],
    'sine_100um_3Hz': TrajectorySpec(
        'sine', amplitude=100e-6, frequency=3.0, cycles=6, hold_time=2
    ),
    'sine_100um_5Hz': TrajectorySpec(
        'sine', amplitude=100e-6, frequency=5.0, cycles=10, hold_time=2
    ),
    # peak 1.4 mm/s, 0.026 m/s^2
    'multisine_4.7Hz': multisine(((0.7, 40e-6), (1.9, 30e-6), (3.1, 20e-6), (4.7, 15e-6)), 4.0),
    'random_smooth': smooth_random(7),
}
# where each case starts (the mover's position; p2p_1mm goes from +0.5 to -0.5 mm)
STARTS = {'p2p_1mm': TRACKING_TRIALS['p2p_1mm'][1], 'ramp_2mm/s': 0.8e-3}


def start_of(case: str, spec: TrajectorySpec | None = None) -> float:
    """Where the case starts: its entry in STARTS, else its spec's own start
    (``spec``: a case that is not in CASES, e.g. a drawn trajectory)."""
    spec = spec or CASES[case]
    if spec.kind == 'samples':
        return STARTS.get(case, float(spec.positions[0]))
    return STARTS.get(case, spec.offset if spec.kind == 'sine' else 0.0)


def approach_spec(
    start: float, limits: Limits, hold: float = PRE_HOLD, always=False
) -> TrajectorySpec | None:
    """To the start from HOME (or from anywhere on a rig), then held there;
    None when the start is HOME (unless always)."""
    if start == HOME and not always:
        return None
    return approach(start, limits, hold)


def hold_of(spec: TrajectorySpec) -> float:
    return spec.hold_time if spec.hold_time > 0.0 else DEFAULT_HOLD


def check_cases(cases) -> list[str]:
    cases = list(cases)
    unknown = [c for c in cases if c not in CASES]
    if unknown or not cases:
        raise ValueError(f'unknown cases {unknown or cases}; accepted: {list(CASES)}')
    return cases


def spec_record(spec: TrajectorySpec) -> dict:
    """The spec as JSON (for the experiment's events), no empty sample lists."""
    out = {k: v for k, v in spec.__dict__.items() if k not in ('times', 'positions')}
    if spec.kind == 'samples':
        out.update(times=list(spec.times), positions=list(spec.positions))
    return out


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
    t: np.ndarray = field(repr=False)
    x_ref: np.ndarray = field(repr=False)
    x: np.ndarray = field(repr=False)
    run: int = 0
    action_rms_um: float | None = None  # the follow_trajectory result's own RMS (graph)

    def record(self) -> dict:
        extra = {}
        if self.action_rms_um is not None:
            extra['action_rms_um'] = round(self.action_rms_um, 4)

        def figure(value):  # None where there is none (a trip before the reference)
            return round(value, 4) if math.isfinite(value) else None

        return dict(
            case=self.case,
            variant=self.variant,
            run=self.run,
            rms_um=figure(self.rms_um),
            max_um=figure(self.max_um),
            final_um=figure(self.final_um),
            settle_s=round(self.settle_s, 4),
            phase_lag_deg=None if self.phase_lag_deg is None else round(self.phase_lag_deg, 2),
            faulted=self.faulted,
            **extra,
        )


def judge(
    case: str,
    spec: TrajectorySpec,
    rate: float,
    x_ref: np.ndarray,
    x: np.ndarray,
    n_pre: int,
    n_body: int,
    lead_in: int,
    faulted: bool,
    t0: float = 0.0,
) -> TrackingResult:
    """One run: x_ref and x over the pre-hold (n_pre samples), the reference
    (n_body, of which lead_in of lead-in) and the hold (the rest)."""
    body = slice(n_pre, n_pre + n_body)
    e = x_ref[body] - x[body]
    hold_e = x_ref[-1] - x[n_pre + n_body :]
    above = np.nonzero(np.abs(hold_e) >= SETTLED)[0]
    settle = 0.0 if above.size == 0 else (above[-1] + 1) / rate
    if hold_e.size == 0 or (above.size and above[-1] + 1 >= hold_e.size):
        settle = -1.0  # never below SETTLED (or no hold recorded: a trip ended the bag)
    lag = None
    if spec.kind == 'sine' and spec.amplitude > 0.0:
        lag = phase_lag(x_ref[body][lead_in:], x[body][lead_in:], spec.frequency, rate)
    return TrackingResult(
        case,
        '',
        float(np.sqrt(np.mean(e**2)) * 1e6),
        float(np.max(np.abs(e)) * 1e6),
        float(abs(hold_e[-1]) * 1e6) if hold_e.size else math.nan,
        settle,
        lag,
        faulted,
        t0 + np.arange(x.size) / rate,
        x_ref,
        x,
    )


def phase_lag(ref, x, f, rate) -> float:
    """[deg] the lag of x behind ref at frequency f (the fundamentals' phases)."""
    t = np.arange(ref.size) / rate
    z = np.exp(-2j * np.pi * f * t)
    lag = np.angle(np.sum((ref - ref.mean()) * z)) - np.angle(np.sum((x - x.mean()) * z))
    return float(math.degrees((lag + math.pi) % (2 * math.pi) - math.pi))


def table(results, title: str) -> str:
    lines = [
        title,
        f'{"case":<18}{"variant":<13}{"RMS":>9}{"max":>9}{"final":>8}{"settle s":>10}'
        f'{"lag deg":>9}  RMS vs PID',
    ]
    pid = {r.case: r.rms_um for r in results if r.variant == 'pid'}
    for r in results:
        lag = '' if r.phase_lag_deg is None else f'{r.phase_lag_deg:.1f}'
        settle = 'never' if r.settle_s < 0 else f'{r.settle_s:.2f}'
        vs = ''
        if math.isnan(r.rms_um):
            vs = 'tripped before the reference'
        elif r.variant != 'pid' and r.case in pid and not math.isnan(pid[r.case]):
            vs = f'{pid[r.case] / r.rms_um:.1f}x' if r.rms_um > 0 else 'inf'
        lines.append(
            f'{r.case:<18}{r.variant:<13}{r.rms_um:9.2f}{r.max_um:9.2f}{r.final_um:8.2f}'
            f'{settle:>10}{lag:>9}  {vs}' + ('  FAULT' if r.faulted else '')
        )
    tr = [r for r in results if r.variant == 'tracking']
    if tr:
        judged = [r for r in tr if r.case in pid]
        better = sum(pid[r.case] >= 3.0 * r.rms_um for r in judged)
        final = sum(r.final_um < 1.0 for r in tr)
        lines.append(
            f'goals: tracking RMS >= 3x below PID in {better}/{len(judged)} runs; final error '
            f'< 1 um in {final}/{len(tr)} (printed, not asserted)'
        )
    return '\n'.join(lines)


def runs_from_bag(data) -> list[TrackingResult]:
    """The runs of a tracking bag (``nodes.tracking_runner``), judged from the loop's
    per-sample record. The reference is rebuilt from the spec and the limits
    the runner recorded (``build_reference``, as the controller builds it).
    Followed as a trajectory, the loop's own x_r is the reference sample by
    sample; it starts at the first sample after the runner sent it at which
    x_r leaves the start (at most one sample late). Fed as a stream of
    targets, x_r is the staircase of targets: the rebuilt reference is the
    judge, from the sample at which the runner sent the first target."""
    t, x_loop = data.target_t, data.target_x
    if t.size < 2 or data.encoder_t.size < 2:
        return []
    # the encoder samples at the loop's stamps (hosted blocks: the same arrays)
    x = np.interp(t, data.encoder_t, data.encoder_x)
    rate = 1.0 / float(np.median(np.diff(t)))
    ends = {(e['case'], e['run']): e for e in data.events if e['event'] == 'case_end'}
    out = []
    for begin in (e for e in data.events if e['event'] == 'trajectory_start'):
        end = ends.get((begin['case'], begin['run']))
        if end is None:
            continue
        spec = TrajectorySpec(**begin['spec'])
        start = float(begin['start'])
        ref = build_reference(spec, rate, start, Limits(**begin['limits']))
        k0 = int(np.searchsorted(t, begin['t'] - 0.5 / rate))
        if begin['mode'] == 'trajectory':
            moved = np.nonzero(np.abs(x_loop[k0:] - start) > 1e-12)[0]
            if moved.size == 0:
                continue
            k0 += max(int(moved[0]) - 1, 0)
        n_body, n_hold = ref.x.size, int(round(hold_of(spec) * rate))
        n_pre = min(int(round(PRE_HOLD * rate)), k0)
        lo, hi = k0 - n_pre, k0 + n_body + n_hold
        faulted = 'fault' in end.get('message', '')
        if hi > t.size:
            if not faulted or t.size <= k0 + 1:
                continue  # the bag ends inside the run
            # a trip on the last case ends the bag with it: judged on what there is
            hi = t.size
            n_body = min(n_body, hi - k0)
        if begin['mode'] == 'trajectory':
            x_ref = x_loop[lo:hi].copy()
        else:
            x_ref = np.concatenate([np.full(n_pre, start), ref.x, np.full(n_hold, ref.x[-1])])
        r = judge(
            begin['case'],
            spec,
            rate,
            x_ref,
            x[lo:hi],
            n_pre,
            n_body,
            ref.lead_in,
            faulted,
        )
        r.variant = begin['variant']
        r.run = int(begin['run'])
        if end.get('rms_error') is not None:
            r.action_rms_um = float(end['rms_error']) * 1e6
        out.append(r)
    for end in ends.values():
        if end.get('approach'):  # tripped on the way to the start: no reference followed
            out.append(approach_fault(end['case'], end['variant'], int(end['run'])))
    return out


def approach_fault(case: str, variant: str, run: int) -> TrackingResult:
    """A run that tripped before its reference began: faulted, no figures."""
    empty = np.zeros(0)
    nan = math.nan
    return TrackingResult(case, variant, nan, nan, nan, -1.0, None, True, empty, empty, empty, run)
