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

from . import core

VARIANTS = ('pid', 'proposed', 'proposed_linear_d')


class ConfigError(ValueError):
    """A controller configuration that is refused, with the reason."""


def _number(where: str, value, low=-math.inf, high=math.inf, unit='') -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ConfigError(f'{where} must be a number{f" [{unit}]" if unit else ""}, got {value!r}')
    value = float(value)
    if not math.isfinite(value) or not low <= value <= high:
        raise ConfigError(f'{where} = {value!r} is outside [{low:g}, {high:g}]'
                          f'{f" {unit}" if unit else ""}')
    return value


def _table(where: str, values, unit: str, min_len: int = 2) -> np.ndarray:
    if not isinstance(values, (list, tuple, np.ndarray)) or len(values) < min_len:
        raise ConfigError(f'{where} must be a list of at least {min_len} numbers [{unit}], '
                          f'got {values!r}')
    return np.array([_number(f'{where}[{i}]', v, unit=unit) for i, v in enumerate(values)])


def _strictly_increasing(where: str, xs: np.ndarray) -> None:
    bad = np.nonzero(np.diff(xs) <= 0.0)[0]
    if bad.size:
        i = int(bad[0]) + 1
        raise ConfigError(f'{where} must be strictly increasing: entry [{i}] = {xs[i]!r} does '
                          f'not exceed entry [{i - 1}] = {xs[i - 1]!r}')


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
class ControllerConfig:
    variant: str
    gains: Gains
    feedforward: Table          # S: x_r [m] -> u [V] (Fig. 5a, inverted)
    compensator: Table          # D on |y| >= 0: y [m] -> P1 - P2 [Pa] (eq. 4), odd
    cpv: Table                  # C_PV: P1 - P2 [Pa] -> u [V] (Fig. 13)
    position_min: float = -1.0e-3
    position_max: float = 1.0e-3
    voltage_limit: float = 2.0
    safe_voltage: float = 0.0
    reach_time: float = 0.3
    switch_band: float = 0.0
    switch_count: int = 10
    derivative_cutoff: float = 300.0
    acceleration_cutoff: float = 300.0
    encoder_timeout_periods: int = 20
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
        c[core.C_SWITCH_BAND] = self.switch_band
        c[core.C_SWITCH_COUNT] = self.switch_count
        c[core.C_USE_FEEDFORWARD] = 0.0 if self.variant == 'pid' else 1.0
        c[core.C_USE_COMPENSATOR] = 0.0 if self.variant == 'pid' else 1.0
        c[core.C_SAFE_VOLTAGE] = self.safe_voltage
        return c

    def tables(self):
        """(s_x, s_u, d_x, d_p, cpv_p, cpv_u) as the kernel takes them."""
        return (self.feedforward.x, self.feedforward.y, self.compensator.x, self.compensator.y,
                self.cpv.x, self.cpv.y)

    def with_variant(self, variant: str) -> 'ControllerConfig':
        return load_config_dict(self.source, variant=variant)

    def check_target(self, target: float) -> str | None:
        """None if the target is acceptable, else the reason it is refused."""
        if not isinstance(target, (int, float)) or not math.isfinite(target):
            return f'target {target!r} is not a finite number'
        if not self.position_min <= target <= self.position_max:
            return (f'target {target!r} m is outside the working range '
                    f'[{self.position_min:g}, {self.position_max:g}] m')
        return None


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
    """Validate a ``ros__parameters`` mapping (nested, as in the YAML)."""
    if not isinstance(params, Mapping):
        raise ConfigError('controller parameters must be a mapping')
    p = dict(params)
    variant = variant if variant is not None else p.get('variant', 'proposed')
    if variant not in VARIANTS:
        raise ConfigError(f'variant {variant!r} is not one of {list(VARIANTS)}')

    def sub(name) -> dict:
        value = p.get(name)
        if not isinstance(value, Mapping):
            raise ConfigError(f'missing section {name!r}')
        return dict(value)

    g = sub('pid' if variant == 'pid' else 'proposed')
    gains = Gains(
        kp=_number(f'{variant}.kp', g.get('kp'), 0.0, 1e12),
        ki=_number(f'{variant}.ki', g.get('ki'), 0.0, 1e14),
        kd=_number(f'{variant}.kd', g.get('kd'), 0.0, 1e9),
        ka=_number(f'{variant}.ka', g.get('ka', 0.0), 0.0, 1e9, 'Pa/(m/s^2)') if variant != 'pid' else 0.0,
    )

    t = sub('tables')
    s_x = _table('tables.feedforward_position', t.get('feedforward_position'), 'm')
    s_u = _table('tables.feedforward_voltage', t.get('feedforward_voltage'), 'V')
    if s_x.size != s_u.size:
        raise ConfigError(f'tables.feedforward_position has {s_x.size} entries but '
                          f'tables.feedforward_voltage has {s_u.size}')
    _strictly_increasing('tables.feedforward_position', s_x)
    _strictly_increasing('tables.feedforward_voltage (S must be monotone)', s_u)

    if 'compensator_input' in t or 'compensator_output' in t:
        d_x = _table('tables.compensator_input', t.get('compensator_input'), 'm')
        d_p = _table('tables.compensator_output', t.get('compensator_output'), 'Pa')
        if d_x.size != d_p.size:
            raise ConfigError('tables.compensator_input and tables.compensator_output differ in length')
        if d_x[0] != 0.0 or d_p[0] != 0.0:
            raise ConfigError('the Compensator D table must start at (0, 0): it is odd-symmetric')
        _strictly_increasing('tables.compensator_input', d_x)
        _strictly_increasing('tables.compensator_output (D must be monotone)', d_p)
        comp = Table(d_x, d_p)
    else:
        comp = compensator_table(
            band=_number('tables.compensator_band', t.get('compensator_band'), 1e-12, 1e-3, 'm'),
            slope=_number('tables.compensator_slope', t.get('compensator_slope'), 1e3, 1e12, 'Pa/m'),
            step=_number('tables.compensator_step', t.get('compensator_step'), 0.0, 1e6, 'Pa'),
            span=_number('tables.compensator_span', t.get('compensator_span', 1e-3), 1e-5, 1e-1, 'm'))
    if variant == 'proposed_linear_d':
        comp = linearised_compensator(comp)

    if 'cpv_pressure' in t or 'cpv_voltage' in t:
        c_p = _table('tables.cpv_pressure', t.get('cpv_pressure'), 'Pa')
        c_u = _table('tables.cpv_voltage', t.get('cpv_voltage'), 'V')
        if c_p.size != c_u.size:
            raise ConfigError('tables.cpv_pressure and tables.cpv_voltage differ in length')
        _strictly_increasing('tables.cpv_pressure', c_p)
        _strictly_increasing('tables.cpv_voltage (C_PV must be monotone)', c_u)
        cpv = Table(c_p, c_u)
    else:
        gain = _number('tables.cpv_gain', t.get('cpv_gain'), 1e-9, 1e-2, 'V/Pa')
        cpv = Table(np.array([-1e6, 1e6]), np.array([-gain * 1e6, gain * 1e6]))

    pos_min = _number('position_min', p.get('position_min', -1e-3), -0.05, 0.05, 'm')
    pos_max = _number('position_max', p.get('position_max', 1e-3), -0.05, 0.05, 'm')
    if pos_min >= pos_max:
        raise ConfigError(f'position_min ({pos_min}) must be below position_max ({pos_max})')
    if s_x[0] > pos_min or s_x[-1] < pos_max:
        raise ConfigError(f'tables.feedforward_position spans [{s_x[0]:g}, {s_x[-1]:g}] m, which '
                          f'does not cover the working range [{pos_min:g}, {pos_max:g}] m')
    limit = _number('voltage_limit', p.get('voltage_limit', 2.0), 0.01, 10.0, 'V')
    cfg = ControllerConfig(
        variant=variant, gains=gains, feedforward=Table(s_x, s_u), compensator=comp, cpv=cpv,
        position_min=pos_min, position_max=pos_max, voltage_limit=limit,
        safe_voltage=_number('safe_voltage', p.get('safe_voltage', 0.0), -limit, limit, 'V'),
        reach_time=_number('reach_time', p.get('reach_time', 0.3), 0.0, 60.0, 's'),
        switch_band=_number('switch_band', p.get('switch_band', 0.0), 0.0, 1e-2, 'm'),
        switch_count=int(_number('switch_count', p.get('switch_count', 10), 1, 1e6)),
        derivative_cutoff=_number('derivative_cutoff', p.get('derivative_cutoff', 300.0), 0.1, 1e5, 'Hz'),
        acceleration_cutoff=_number('acceleration_cutoff', p.get('acceleration_cutoff', 300.0), 0.1, 1e5, 'Hz'),
        encoder_timeout_periods=int(_number('encoder_timeout_periods',
                                            p.get('encoder_timeout_periods', 20), 1, 1e6)),
        provenance=dict(p.get('provenance', {}) or {}),
        source=p,
    )
    return cfg


def load_config(path: str | Path, variant: str | None = None,
                node: str = 'controller_node') -> ControllerConfig:
    path = Path(path)
    try:
        doc = yaml.safe_load(path.read_text())
        params = doc[node]['ros__parameters']
    except (OSError, yaml.YAMLError) as exc:
        raise ConfigError(f'cannot read controller file {path}: {exc}') from exc
    except (TypeError, KeyError):
        raise ConfigError(f'{path}: expected "{node}: ros__parameters:"') from None
    try:
        return load_config_dict(params, variant)
    except ConfigError as exc:
        raise ConfigError(f'{path}: {exc}') from None


def default_config_file() -> Path:
    try:
        from ament_index_python.packages import get_package_share_directory
        share = Path(get_package_share_directory('pam_controller')) / 'config' / 'controller.yaml'
        if share.is_file():
            return share
    except Exception:
        pass
    return Path(__file__).resolve().parents[3] / 'config' / 'controller.yaml'


def unflatten(flat: Mapping[str, object]) -> dict:
    """ROS dotted parameter names ('tables.cpv_gain') to the nested YAML form."""
    out: dict = {}
    for key, value in flat.items():
        node = out
        *parents, leaf = key.split('.')
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = list(value) if isinstance(value, (tuple, np.ndarray)) else value
    return out


def flatten(nested: Mapping, prefix: str = '') -> dict:
    out = {}
    for key, value in nested.items():
        name = f'{prefix}{key}'
        if isinstance(value, Mapping):
            out.update(flatten(value, name + '.'))
        else:
            out[name] = value
    return out

