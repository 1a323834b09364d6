"""Controller configuration: variants, gains, the measured tables; validation.

Read from ``config/controller.yaml`` (``controller_node: ros__parameters:``),
the same file the node loads. Everything is checked on load, as a whole; an
error names the entry and what is accepted. SI units.

Gains and their units. The paper's Table 1 gives numbers without units; the
units here make them consistent with its block diagram (Fig. 11) and the
paper's mm / MPa / V scales:
- pid (conventional, u in V from e in mm): Kp 1.2 V/mm, Ki 30 V/(mm s),
  Kd 0.005 V s/mm  ->  SI 1200 V/m, 3e4 V/(m s), 5 V s/m.
- proposed: the PD output is a position amplitude that Compensator D turns
  into a pressure difference (Fig. 8, 12), so Kp 4 is dimensionless and Kd
  0.15 is in s; the integrator bypasses D into the pressure node, so Ki 40 is
  MPa/(mm s) = 4e10 Pa/(m s). With D's outer slope 0.4 MPa/mm both
  controllers then share the integral time Ti = Kp D'/Ki = 0.04 s, the sign
  that these are the units the authors tuned in.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

import numpy as np
import yaml

from pam_common.schema import SchemaError, flatten, load_parameter_yaml, unflatten

from . import core
from .schema import CONTROLLER_SCHEMA, VARIANTS  # noqa: F401  (VARIANTS: part of this API)


class ConfigError(SchemaError):
    """A controller configuration that is refused, with the reason."""


def _strictly_increasing(where: str, xs: np.ndarray) -> None:
    bad = np.nonzero(np.diff(xs) <= 0.0)[0]
    if bad.size:
        i = int(bad[0]) + 1
        raise ConfigError(
            f'{where} must be strictly increasing: entry [{i}] = {xs[i]!r} does '
            f'not exceed entry [{i - 1}] = {xs[i - 1]!r}'
        )


@dataclass(frozen=True)
class Table:
    """A piecewise-linear relation y(x), extrapolated linearly beyond its ends."""

    x: np.ndarray
    y: np.ndarray

    def __call__(self, value):
        if np.ndim(value) == 0:
            return core.pwl(self.x, self.y, float(value))
        flat = [core.pwl(self.x, self.y, float(v)) for v in np.ravel(value)]
        return np.reshape(flat, np.shape(value))


@dataclass(frozen=True)
class Gains:
    kp: float
    ki: float
    kd: float
    ka: float = 0.0


@dataclass(frozen=True)
class TrackingSettings:
    velocity_gain: float = 0.0  # [V/(m/s)]
    acceleration_gain: float = 0.0  # [V/(m/s^2)]
    creep_gain: float = 0.0  # [V/m] on x_ref - x_ref low-passed at creep_time
    creep_time: float = 0.2  # [s]
    max_velocity: float = 0.01  # [m/s]
    max_acceleration: float = 0.2  # [m/s^2]
    max_jerk: float = 10.0  # [m/s^3]
    max_duration: float = 600.0  # [s]
    ka_scale: float = 0.5  # factor on proposed.ka while tracking
    kd_scale: float = 1.0  # factor on proposed.kd while tracking
    ki_scale: float = 1.0  # factor on proposed.ki while tracking


@dataclass(frozen=True)
class ControllerConfig:
    variant: str
    gains: Gains
    feedforward: Table  # S: x_r [m] -> u [V] (Fig. 5a, inverted)
    compensator: Table  # D on |y| >= 0: y [m] -> P1 - P2 [Pa] (eq. 4), odd
    cpv: Table  # C_PV: P1 - P2 [Pa] -> u [V] (Fig. 13)
    position_min: float = -1.0e-3
    position_max: float = 1.0e-3
    voltage_limit: float = 2.0
    safe_voltage: float = 0.0
    reach_time: float = CONTROLLER_SCHEMA['reach_time'].default
    reach_arrival_speed: float = CONTROLLER_SCHEMA['reach_arrival_speed'].default
    reach_time_max: float = CONTROLLER_SCHEMA['reach_time_max'].default
    reach_corrections: int = CONTROLLER_SCHEMA['reach_corrections'].default
    reach_correction_band: float = CONTROLLER_SCHEMA['reach_correction_band'].default
    switch_band: float = CONTROLLER_SCHEMA['switch_band'].default
    switch_count: int = CONTROLLER_SCHEMA['switch_count'].default
    derivative_cutoff: float = 300.0
    acceleration_cutoff: float = 300.0
    encoder_timeout_periods: int = 20
    following_error_limit: float = CONTROLLER_SCHEMA['following_error_limit'].default
    oscillation_window: float = CONTROLLER_SCHEMA['oscillation_window'].default
    oscillation_windows: int = CONTROLLER_SCHEMA['oscillation_windows'].default
    oscillation_floor: float = CONTROLLER_SCHEMA['oscillation_floor'].default
    recovery_band: float = CONTROLLER_SCHEMA['recovery_band'].default
    chatter_reversals: int = CONTROLLER_SCHEMA['chatter_reversals'].default
    chatter_window: float = CONTROLLER_SCHEMA['chatter_window'].default
    integral_band: float = 0.0  # [m] proposed only; the PID baseline integrates always
    tracking: TrackingSettings = None  # type: ignore[assignment]  (set by load_config_dict)
    design_rates: tuple = ()  # [Hz] the rates it was designed for; () not recorded
    provenance: dict = field(default_factory=dict)
    # the validated ros__parameters mapping it came from (for variants and edits)
    source: dict = field(default_factory=dict, repr=False, compare=False)

    # --- the kernel's view ---
    def vector(self, sample_period: float) -> np.ndarray:
        """Configuration vector discretised for ``sample_period`` [s]."""
        if not (math.isfinite(sample_period) and 1e-6 <= sample_period <= 0.1):
            raise ConfigError(f'sample period {sample_period!r} s must be in [1e-6, 0.1] s')
        c = np.zeros(core.N_CONFIG)
        c[core.C_TS] = sample_period
        c[core.C_KP] = self.gains.kp
        c[core.C_KI] = self.gains.ki
        c[core.C_KD] = self.gains.kd
        c[core.C_KA] = self.gains.ka
        c[core.C_DERIV_POLE] = math.exp(-2.0 * math.pi * self.derivative_cutoff * sample_period)
        c[core.C_ACCEL_POLE] = math.exp(-2.0 * math.pi * self.acceleration_cutoff * sample_period)
        c[core.C_U_LIMIT] = self.voltage_limit
        c[core.C_REACH_SAMPLES] = max(1, round(self.reach_time / sample_period))
        c[core.C_ARRIVAL_SPEED] = self.reach_arrival_speed
        c[core.C_REACH_MAX_SAMPLES] = max(
            c[core.C_REACH_SAMPLES], round(self.reach_time_max / sample_period)
        )
        c[core.C_SLOW_POLE] = math.exp(-sample_period / core.ARRIVAL_SPEED_TIME)
        c[core.C_REACH_CORRECTIONS] = self.reach_corrections
        c[core.C_REACH_CORRECT_BAND] = self.reach_correction_band
        c[core.C_SWITCH_BAND] = self.switch_band
        c[core.C_SWITCH_COUNT] = self.switch_count
        c[core.C_USE_FEEDFORWARD] = 0.0 if self.variant == 'pid' else 1.0
        c[core.C_USE_COMPENSATOR] = 0.0 if self.variant == 'pid' else 1.0
        c[core.C_SAFE_VOLTAGE] = self.safe_voltage
        c[core.C_TRIP_ERROR] = self.following_error_limit
        c[core.C_TRIP_WINDOW] = (
            round(self.oscillation_window / sample_period) if self.oscillation_windows > 0 else 0
        )
        c[core.C_TRIP_WINDOWS] = self.oscillation_windows
        c[core.C_TRIP_FLOOR] = self.oscillation_floor
        c[core.C_RECOVER_BAND] = self.recovery_band
        c[core.C_CHATTER_REVERSALS] = self.chatter_reversals
        c[core.C_CHATTER_POLE] = math.exp(-sample_period / self.chatter_window)
        c[core.C_I_BAND] = 0.0 if self.variant == 'pid' else self.integral_band
        tracking = self.tracking or TrackingSettings()
        c[core.C_KV_FF] = tracking.velocity_gain
        c[core.C_KACC_FF] = tracking.acceleration_gain
        c[core.C_KC_FF] = tracking.creep_gain
        c[core.C_CREEP_POLE] = math.exp(-sample_period / tracking.creep_time)
        c[core.C_KA_TRACK] = tracking.ka_scale
        c[core.C_KD_TRACK] = tracking.kd_scale
        c[core.C_KI_TRACK] = tracking.ki_scale
        return c

    def tables(self):
        """(s_x, s_u, d_x, d_p, cpv_p, cpv_u) as the kernel takes them."""
        return (
            self.feedforward.x,
            self.feedforward.y,
            self.compensator.x,
            self.compensator.y,
            self.cpv.x,
            self.cpv.y,
        )

    def rate_mismatch(self, rate: float) -> str | None:
        """None if the file was designed for ``rate`` (within 1 %), else what differs:
        the gains, the filters and the margin depend on the sample rate."""
        if not self.design_rates:
            return (
                f'the controller file records no design_rates; it is used at {rate:g} Hz '
                'untested (calibrate --rate writes them)'
            )
        if any(abs(rate / r - 1.0) <= 0.01 for r in self.design_rates):
            return None
        rates = ', '.join(f'{r:g}' for r in self.design_rates)
        calibrate = (
            f'`make calibrate ARGS="--rate {rate:g}"` (or calibrate -p sample_rate:={rate:g})'
        )
        if self.runs_faster_than_designed(rate):
            return (
                f'the controller file was designed for {rates} Hz and runs at {rate:g} Hz, '
                'faster: its gains and filters are continuous-time and one sample of delay '
                'here is shorter than the one its margin was checked with; a design for '
                f'{rate:g} Hz may hold the mover closer: {calibrate}'
            )
        return (
            f'the controller file was designed for {rates} Hz, not {rate:g} Hz: slower '
            f'than designed, one sample of delay here is longer than its margin was '
            f'checked with and its gains may be unstable; design one with {calibrate}'
        )

    def rate_notice(self, rate: float) -> tuple[str, str] | None:
        """What running at ``rate`` deserves, or None (the rate it was designed for):
        ('error', why) for a filter at or above Nyquist, ('note', what) faster than
        designed (it holds there), ('warning', why) slower or no rate recorded."""
        nyquist = self.nyquist_problem(rate)
        if nyquist:
            return 'error', nyquist
        problem = self.rate_mismatch(rate)
        if problem is None:
            return None
        return ('note' if self.runs_faster_than_designed(rate) else 'warning'), problem

    def runs_faster_than_designed(self, rate: float) -> bool:
        """True when ``rate`` is above a rate the file was designed for (by more than
        1 %): offline every installed design holds there, the margin's probes (+1
        sample, x1.5) included (docs/results/other-plants-and-rates-2026-12-25.md)."""
        return any(rate > 1.01 * r for r in self.design_rates)

    def nyquist_problem(self, rate: float) -> str | None:
        """None if the filters lie below the Nyquist frequency of ``rate``, else why not."""
        for name in ('derivative_cutoff', 'acceleration_cutoff'):
            f = getattr(self, name)
            if f >= 0.5 * rate:
                return (
                    f'{name} = {f:g} Hz is at or above the Nyquist frequency of {rate:g} Hz '
                    f'({0.5 * rate:g} Hz); accepted: below it (the procedure keeps f_d <= '
                    f'{0.3 * rate:g} Hz at this rate)'
                )
        return None

    def check_target(self, target: float) -> str | None:
        """None if the target is acceptable, else the reason it is refused."""
        if not isinstance(target, (int, float)) or not math.isfinite(target):
            return f'target {target!r} is not a finite number'
        if not self.position_min <= target <= self.position_max:
            return (
                f'target {target!r} m is outside the working range '
                f'[{self.position_min:g}, {self.position_max:g}] m'
            )
        return None


def check_design_rate(node, config: ControllerConfig, rate: float, allow: bool) -> None:
    """At start-up: refuse a file designed for faster rates only (ConfigError) unless
    ``allow``, and say so on the node's log when it runs at another rate: faster
    than designed (info), allowed slower, or no rate recorded (warnings)."""
    notice = config.rate_notice(rate)
    if notice is None:
        return
    level, problem = notice
    if level == 'error':
        raise ConfigError(problem)
    if config.variant == 'pid':
        return  # the procedure designs the proposed gains; the PID baseline's are Table 1's
    if level == 'note':
        node.get_logger().info(problem)
        return
    if config.design_rates and not allow:
        raise ConfigError(problem + '; or set allow_other_rate:=true to run it anyway')
    node.get_logger().warning(problem)


def compensator_table(band: float, slope: float, step: float, span: float) -> Table:
    """Compensator D of eq. (4) as a table: slope (step/band + slope) inside
    +/-band, then slope with the dead-zone step outside, up to span [m]."""
    inner = step + slope * band
    return Table(np.array([0.0, band, span]), np.array([0.0, inner, step + slope * span]))


def linearised_compensator(d: Table) -> Table:
    """The 'linearised Compensator D' of Fig. 14: the line through the origin
    and D's end point, i.e. D without its dead-zone inverse."""
    return Table(np.array([0.0, d.x[-1]]), np.array([0.0, d.y[-1]]))


def load_config_dict(params: Mapping, variant: str | None = None) -> ControllerConfig:
    """Validate a ``ros__parameters`` mapping (nested as in the YAML, or flat with
    dotted names) as a whole, through the controller schema."""
    if not isinstance(params, Mapping):
        raise ConfigError('controller parameters must be a mapping')
    flat = flatten(params)
    if variant is not None:
        flat['variant'] = variant
    try:
        v = CONTROLLER_SCHEMA.validate(flat)
    except SchemaError as exc:
        raise ConfigError(str(exc)) from None
    variant = v['variant']
    if variant == 'pid':
        gains = Gains(v['pid.kp'], v['pid.ki'], v['pid.kd'], 0.0)
    else:
        gains = Gains(v['proposed.kp'], v['proposed.ki'], v['proposed.kd'], v['proposed.ka'])

    if v['reach_time_max'] < v['reach_time']:
        raise ConfigError(
            f'reach_time_max {v["reach_time_max"]:g} s must be at least reach_time '
            f'{v["reach_time"]:g} s (the reaching phase runs reach_time, and longer only '
            'while the mover still arrives)'
        )
    band, limit = v['recovery_band'], v['following_error_limit']
    if band > 0.0 and (band <= v['switch_band'] or (limit > 0.0 and band >= limit)):
        raise ConfigError(
            f'recovery_band {band:g} m must lie between switch_band {v["switch_band"]:g} m '
            f'(what counts as settled) and following_error_limit {limit:g} m (the trip '
            'would act first), or be 0 (no knock recovery)'
        )
    s_x = np.array(v['tables.feedforward_position'])
    s_u = np.array(v['tables.feedforward_voltage'])
    if s_x.size != s_u.size:
        raise ConfigError(
            f'tables.feedforward_position has {s_x.size} entries but '
            f'tables.feedforward_voltage has {s_u.size}'
        )
    _strictly_increasing('tables.feedforward_position', s_x)
    _strictly_increasing('tables.feedforward_voltage (S must be monotone)', s_u)

    if v['tables.compensator_input'] is not None or v['tables.compensator_output'] is not None:
        d_x, d_p = _pair(v, 'tables.compensator_input', 'tables.compensator_output')
        if d_x[0] != 0.0 or d_p[0] != 0.0:
            raise ConfigError('the Compensator D table must start at (0, 0): it is odd-symmetric')
        _strictly_increasing('tables.compensator_input', d_x)
        _strictly_increasing('tables.compensator_output (D must be monotone)', d_p)
        comp = Table(d_x, d_p)
    else:
        comp = compensator_table(
            band=_given(v, 'tables.compensator_band'),
            slope=_given(v, 'tables.compensator_slope'),
            step=_given(v, 'tables.compensator_step'),
            span=v['tables.compensator_span'],
        )
    if variant == 'proposed_linear_d':
        comp = linearised_compensator(comp)

    if v['tables.cpv_pressure'] is not None or v['tables.cpv_voltage'] is not None:
        c_p, c_u = _pair(v, 'tables.cpv_pressure', 'tables.cpv_voltage')
        _strictly_increasing('tables.cpv_pressure', c_p)
        _strictly_increasing('tables.cpv_voltage (C_PV must be monotone)', c_u)
        cpv = Table(c_p, c_u)
    else:
        gain = _given(v, 'tables.cpv_gain')
        cpv = Table(np.array([-1e6, 1e6]), np.array([-gain * 1e6, gain * 1e6]))

    pos_min, pos_max = v['position_min'], v['position_max']
    if pos_min >= pos_max:
        raise ConfigError(f'position_min ({pos_min}) must be below position_max ({pos_max})')
    if s_x[0] > pos_min or s_x[-1] < pos_max:
        raise ConfigError(
            f'tables.feedforward_position spans [{s_x[0]:g}, {s_x[-1]:g}] m, which '
            f'does not cover the working range [{pos_min:g}, {pos_max:g}] m'
        )
    limit = v['voltage_limit']
    if abs(v['safe_voltage']) > limit:
        raise ConfigError(
            f'safe_voltage = {v["safe_voltage"]!r} is outside '
            f'[{-limit:g}, {limit:g}] V (the voltage_limit)'
        )
    provenance = {
        k[len('provenance.') :]: val for k, val in v.items() if k.startswith('provenance.')
    }
    return ControllerConfig(
        variant=variant,
        gains=gains,
        feedforward=Table(s_x, s_u),
        compensator=comp,
        cpv=cpv,
        position_min=pos_min,
        position_max=pos_max,
        voltage_limit=limit,
        safe_voltage=v['safe_voltage'],
        reach_time=v['reach_time'],
        reach_arrival_speed=v['reach_arrival_speed'],
        reach_time_max=v['reach_time_max'],
        reach_corrections=v['reach_corrections'],
        reach_correction_band=v['reach_correction_band'],
        switch_band=v['switch_band'],
        switch_count=v['switch_count'],
        derivative_cutoff=v['derivative_cutoff'],
        acceleration_cutoff=v['acceleration_cutoff'],
        encoder_timeout_periods=v['encoder_timeout_periods'],
        following_error_limit=v['following_error_limit'],
        oscillation_window=v['oscillation_window'],
        oscillation_windows=v['oscillation_windows'],
        oscillation_floor=v['oscillation_floor'],
        recovery_band=v['recovery_band'],
        chatter_reversals=v['chatter_reversals'],
        chatter_window=v['chatter_window'],
        integral_band=v['proposed.integral_band'],
        tracking=TrackingSettings(
            **{
                k[len('tracking.') :]: float(val)
                for k, val in v.items()
                if k.startswith('tracking.')
            }
        ),
        design_rates=tuple(float(r) for r in (v['design_rates'] or ())),
        provenance=provenance,
        source=unflatten(flat),
    )


def _given(v: dict, name: str) -> float:
    if v[name] is None:
        p = CONTROLLER_SCHEMA[name]
        raise ConfigError(f'missing {name} [{p.unit}]: {p.description}')
    return v[name]


def _pair(v: dict, xs_name: str, ys_name: str):
    xs, ys = v[xs_name], v[ys_name]
    if xs is None or ys is None:
        raise ConfigError(f'{xs_name} and {ys_name} go together; one of them is missing')
    if len(xs) != len(ys):
        raise ConfigError(f'{xs_name} and {ys_name} differ in length')
    return np.array(xs), np.array(ys)


def load_config(
    path: str | Path, variant: str | None = None, node: str = 'controller_node'
) -> ControllerConfig:
    path = Path(path)
    try:
        doc = load_parameter_yaml(path.read_text())
        params = doc[node]['ros__parameters']
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f'cannot read controller file {path}: {exc}') from exc
    except (TypeError, KeyError):
        raise ConfigError(f'{path}: expected "{node}: ros__parameters:"') from None
    try:
        return load_config_dict(params, variant)
    except ConfigError as exc:
        raise ConfigError(f'{path}: {exc}') from None


def config_dir() -> Path:
    try:
        from ament_index_python.packages import get_package_share_directory

        share = Path(get_package_share_directory('pam_controller')) / 'config'
        if (share / 'controller.yaml').is_file():
            return share
    except Exception:
        pass
    return Path(__file__).resolve().parents[3] / 'config'


def default_config_file(rate: float | None = None) -> Path:
    """The installed controller file for ``rate`` [Hz]: ``controller_<rate>hz.yaml``
    where the design procedure made one for that rate, ``controller.yaml`` (the 1 kHz
    design: the graph's default rate) for 1 kHz or no rate, and for a rate no design
    was made for, the design of the fastest installed rate below it: a design runs
    faster than it was made for with a shorter sample of delay than its margin was
    checked with (offline, every installed design at 1.25-10 times its rate holds
    every Table 2 target with the margin's probes too, worst mean 0.54-1.56 um), and
    the nodes accept it so (``check_design_rate``); below the slowest design (500 Hz)
    the slowest, which the nodes refuse unless told (``allow_other_rate``: at 250 Hz
    it holds, worst mean 1.6 um over 5 runs, at 100 Hz it trips). One design per rate
    serves the hosted loop and controller_node over the topics: at 1 kHz the answer
    over the topics comes 0.17-0.25 ms after its sample at the median (p99 0.4-0.7
    ms), and the 1 kHz design, checked stable to 1.3 samples of constant delay, held
    the mover better there than ``controller_1000hz_half_sample.yaml``, the design
    made for half a sample plus the margin (docs/calibration.md), which stays
    installed for a slower loop (``config_file``)."""
    folder = config_dir()
    # not a rate (None, a string from -p sample_rate:=abc, ...): the parameter check refuses it
    if (
        isinstance(rate, bool)
        or not isinstance(rate, (int, float))
        or not math.isfinite(rate)
        or rate <= 0
    ):
        return folder / 'controller.yaml'
    designs = {r: path for r, path in _installed_files(folder) if path.name.endswith('hz.yaml')}
    designs[1000.0] = folder / 'controller.yaml'
    below = [r for r in designs if r <= 1.01 * rate]
    return designs[max(below) if below else min(designs)]


def _installed_files(folder: Path):
    """(rate [Hz], path) of every ``controller_<rate>hz[_<loop>].yaml`` in ``folder``."""
    for path in sorted(folder.glob('controller_*hz*.yaml')):
        digits = path.name.removeprefix('controller_').split('hz', 1)[0]
        if digits.isdigit():
            yield float(digits), path


def installed_design_rates() -> list[float]:
    """The rates [Hz] an installed controller file was made for (the 1 kHz
    ``controller.yaml`` and every ``controller_<rate>hz[_<loop>].yaml``)."""
    return sorted({1000.0} | {rate for rate, _ in _installed_files(config_dir())})
