"""Plant parameters: names, units, physical ranges, loading and validation.

The values live in ``config/plant.yaml`` (under ``sim_node: ros__parameters:
plant:``), the single source of truth for the library, the node and the
tests. This module knows each parameter's unit and physical range and refuses
a file that is incomplete, has unknown keys or a value out of range, naming
the parameter and what is accepted. No rclpy here.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping

import numpy as np
import yaml

from pam_common.schema import load_parameter_yaml


@dataclass(frozen=True)
class ParamSpec:
    name: str
    unit: str
    low: float
    high: float
    description: str


# Order matters: it is the layout of the parameter vector the kernel reads.
SPECS: tuple[ParamSpec, ...] = (
    ParamSpec('mass', 'kg', 0.01, 100.0, 'moving mass M, eq. (2)'),
    ParamSpec('damping', 'N s/m', 0.0, 1.0e6, 'viscous damping B, eq. (2)'),
    ParamSpec('end_stop', 'm', 1.0e-4, 0.05, 'hard stops of the mover at +/- end_stop'),
    ParamSpec('a0', 'N', -1.0e3, 1.0e3, 'force offset, eq. (1)'),
    ParamSpec('a1', 'N/Pa', 1.0e-6, 1.0e-1, 'force per gauge pressure, eq. (1)'),
    ParamSpec('b0', 'N/m', -1.0e8, 1.0e8, 'force per contraction, eq. (1)'),
    ParamSpec('b1', 'N/(Pa m)', -1.0e3, 1.0e3, 'force per contraction and pressure, eq. (1)'),
    ParamSpec(
        'b2', 'N/(Pa^2 m)', -1.0e-2, 1.0e-2, 'force per contraction and pressure squared, eq. (1)'
    ),
    ParamSpec(
        'creep_stiffness',
        'N/m',
        0.0,
        1.0e8,
        'pair stiffness that relaxes (rubber creep); 0 = eq. (1) alone',
    ),
    ParamSpec('creep_time', 's', 1.0e-3, 1.0e3, 'relaxation time of creep_stiffness'),
    ParamSpec('muscle_volume', 'm^3', 1.0e-7, 1.0e-2, 'muscle volume V0 at zero contraction'),
    ParamSpec('tube_volume', 'm^3', 0.0, 1.0e-2, 'dead volume of tubes and fittings'),
    ParamSpec('volume_per_contraction', 'm^2', 0.0, 1.0e-1, 'dV/deps of one muscle'),
    ParamSpec('supply_pressure', 'Pa', 1.1e5, 1.0e6, 'absolute supply pressure'),
    ParamSpec('atmospheric_pressure', 'Pa', 5.0e4, 1.2e5, 'absolute ambient pressure'),
    ParamSpec('temperature', 'K', 200.0, 400.0, 'supply air temperature'),
    ParamSpec('gas_constant', 'J/(kg K)', 100.0, 1000.0, 'specific gas constant of air'),
    ParamSpec('heat_capacity_ratio', '1', 1.01, 1.67, 'kappa of the nozzle flow'),
    ParamSpec('polytropic_index', '1', 1.0, 1.67, 'n of the chamber pressure dynamics'),
    ParamSpec(
        'linear_flow_ratio', '1', 0.9, 0.99999, 'pressure ratio above which the flow is linearised'
    ),
    ParamSpec('valve_max_area', 'm^2', 1.0e-8, 1.0e-4, 'effective area of one fully open edge'),
    ParamSpec('valve_full_open_voltage', 'V', 0.1, 10.0, 'spool voltage for full opening'),
    ParamSpec('valve_edge_width', 'V', 1.0e-3, 5.0, 'softness of the metering edges'),
    ParamSpec(
        'valve_exhaust_ratio', '1', 0.05, 20.0, 'exhaust edge area relative to the supply edge'
    ),
    ParamSpec('valve_bandwidth', 'Hz', 1.0, 1.0e4, 'first-order spool bandwidth'),
    ParamSpec('valve_voltage_limit', 'V', 0.1, 10.0, 'the valve input range, +/-'),
    ParamSpec('coulomb_friction', 'N', 0.0, 1.0e3, 'dynamic friction, Fig. 3(a)'),
    ParamSpec('static_friction', 'N', 0.0, 1.0e3, 'static friction limit, Fig. 3(b)'),
    ParamSpec(
        'stribeck_velocity', 'm/s', 1.0e-9, 1.0, 'velocity scale of the static-to-dynamic drop'
    ),
    ParamSpec('stick_velocity', 'm/s', 0.0, 1.0e-3, '|v| below which the mover is at a stop'),
    ParamSpec('encoder_resolution', 'm', 1.0e-10, 1.0e-4, 'size of one encoder count'),
    ParamSpec('pressure_resolution', 'Pa', 0.0, 1.0e5, 'pressure sensor quantum (0 = none)'),
    ParamSpec('pressure_noise', 'Pa', 0.0, 1.0e5, 'pressure sensor noise, standard deviation'),
    ParamSpec('command_noise', 'V', 0.0, 1.0, 'valve input noise, standard deviation'),
    ParamSpec(
        'supply_ripple', 'Pa', 0.0, 1.0e5, 'supply pressure fluctuation, standard deviation'
    ),
    ParamSpec(
        'supply_ripple_bandwidth', 'Hz', 1.0e-3, 1.0e4, 'bandwidth of the supply fluctuation'
    ),
    ParamSpec('noise_interval', 's', 1.0e-6, 1.0e-2, 'period of the process-noise clock'),
    ParamSpec('time_step', 's', 1.0e-7, 1.0e-3, 'internal integration step'),
    ParamSpec(
        'friction_model',
        '1',
        0.0,
        1.0,
        'the guide\'s friction: 0 switch (stuck below static_friction, else the Stribeck '
        'curve, Fig. 3); 1 LuGre (pre-sliding bristles, Canudas de Wit et al. 1995)',
    ),
    ParamSpec(
        'bristle_stiffness',
        'N/m',
        1.0e3,
        1.0e10,
        'LuGre sigma_0: pre-sliding stiffness of the guide (static_friction / sigma_0 is '
        'the pre-sliding distance)',
    ),
    ParamSpec(
        'bristle_damping', 'N s/m', 0.0, 1.0e6, 'LuGre sigma_1: damping of the bristle deflection'
    ),
    ParamSpec(
        'valve_hysteresis',
        'V',
        0.0,
        1.0,
        "width of the spool's hysteresis band: the spool follows the command only once it "
        'leaves a band of this width around where the spool sits (play); 0 = none',
    ),
    ParamSpec(
        'valve_stiction_jump',
        'V',
        0.0,
        1.0,
        'the spool sticks where the command stops or turns, and breaks away by this jump '
        '(within valve_hysteresis; Choudhury, Thornhill, Shah 2005); 0 = play alone',
    ),
    ParamSpec(
        'slow_creep_stiffness',
        'N/m',
        0.0,
        1.0e8,
        'a second, slow creep element of the rubber (a two-term Prony series with '
        'creep_stiffness): pair stiffness that relaxes over slow_creep_time; 0 = none',
    ),
    ParamSpec('slow_creep_time', 's', 1.0e-1, 1.0e4, 'relaxation time of slow_creep_stiffness'),
)
NAMES = tuple(s.name for s in SPECS)
FRICTION_NAMES = ('switch', 'LuGre')  # friction_model 0, 1
INDEX = {s.name: i for i, s in enumerate(SPECS)}
SPEC = {s.name: s for s in SPECS}


class ParameterError(ValueError):
    """A parameter file or value that the model refuses, with the reason."""


def _check_value(name: str, value) -> float:
    spec = SPEC[name]
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ParameterError(
            f'plant parameter {name!r} must be a number in [{spec.unit}], got {value!r}'
        )
    value = float(value)
    if not math.isfinite(value) or not spec.low <= value <= spec.high:
        raise ParameterError(
            f'plant parameter {name!r} = {value!r} {spec.unit} is outside its '
            f'physical range [{spec.low:g}, {spec.high:g}] {spec.unit} '
            f'({spec.description})'
        )
    return value


class PlantParams:
    """Validated plant parameters, SI units. Immutable; ``replace`` makes a copy."""

    __slots__ = ('_values',)

    def __init__(self, values: Mapping[str, float]):
        unknown = sorted(set(values) - set(NAMES))
        if unknown:
            raise ParameterError(f'unknown plant parameter(s) {unknown}; accepted: {list(NAMES)}')
        missing = [n for n in NAMES if n not in values]
        if missing:
            raise ParameterError(f'missing plant parameter(s) {missing}')
        checked = {n: _check_value(n, values[n]) for n in NAMES}
        _check_consistency(checked)
        object.__setattr__(self, '_values', checked)

    def __getattr__(self, name):
        try:
            return self._values[name]
        except KeyError:
            raise AttributeError(name) from None

    def __setattr__(self, name, value):
        raise AttributeError('PlantParams is immutable; use replace()')

    def __repr__(self):
        return f'PlantParams({self._values!r})'

    def __eq__(self, other):
        return isinstance(other, PlantParams) and other._values == self._values

    def as_dict(self) -> dict:
        return dict(self._values)

    def replace(self, **changes) -> 'PlantParams':
        values = self.as_dict()
        values.update(changes)
        return PlantParams(values)

    def vector(self) -> np.ndarray:
        """The parameter vector in kernel layout (see ``INDEX``)."""
        return np.array([self._values[n] for n in NAMES], dtype=np.float64)

    @classmethod
    def from_yaml(cls, path: str | os.PathLike, node: str = 'sim_node') -> 'PlantParams':
        path = Path(path)
        try:
            doc = load_parameter_yaml(path.read_text())
        except (OSError, yaml.YAMLError) as exc:
            raise ParameterError(f'cannot read plant file {path}: {exc}') from exc
        try:
            plant = doc[node]['ros__parameters']['plant']
        except (TypeError, KeyError):
            raise ParameterError(
                f'{path}: expected "{node}: ros__parameters: plant:" with the plant parameters'
            ) from None
        if not isinstance(plant, dict):
            raise ParameterError(f'{path}: "plant" must be a mapping of parameter: value')
        try:
            return cls(plant)
        except ParameterError as exc:
            raise ParameterError(f'{path}: {exc}') from None

    @classmethod
    def default(cls) -> 'PlantParams':
        return cls.from_yaml(default_plant_file())


def _check_consistency(v: Mapping[str, float]) -> None:
    if v['friction_model'] not in (0.0, 1.0):
        raise ParameterError(
            f"friction_model {v['friction_model']!r} must be 0 (switch) or 1 (LuGre)"
        )
    if v['static_friction'] < v['coulomb_friction']:
        raise ParameterError(
            f"static_friction ({v['static_friction']} N) must be at least "
            f"coulomb_friction ({v['coulomb_friction']} N)"
        )
    if v['valve_stiction_jump'] > v['valve_hysteresis']:
        raise ParameterError(
            f"valve_stiction_jump ({v['valve_stiction_jump']} V) must not exceed "
            f"valve_hysteresis ({v['valve_hysteresis']} V): the jump is part of the band"
        )
    if v['supply_pressure'] <= v['atmospheric_pressure']:
        raise ParameterError('supply_pressure must exceed atmospheric_pressure')
    h, noise = v['time_step'], v['noise_interval']
    if abs(noise / h - round(noise / h)) > 1e-6:
        raise ParameterError(
            f'noise_interval ({noise} s) must be a whole multiple of time_step ({h} s)'
        )
    # A contracted muscle must keep a positive volume over the whole stroke.
    v_min = v['muscle_volume'] + v['tube_volume'] - v['volume_per_contraction'] * v['end_stop']
    if v_min <= 0.0:
        raise ParameterError(
            'muscle_volume + tube_volume - volume_per_contraction * end_stop '
            f'= {v_min:g} m^3 must be positive'
        )


def default_plant_file() -> Path:
    """config/plant.yaml: installed share/pam_sim/config, else the source tree."""
    env = os.environ.get('PAM_PLANT_FILE')
    if env:
        return Path(env)
    try:
        from ament_index_python.packages import get_package_share_directory

        share = Path(get_package_share_directory('pam_sim')) / 'config' / 'plant.yaml'
        if share.is_file():
            return share
    except Exception:  # not installed through ament: fall back to the source tree
        pass
    return Path(__file__).resolve().parents[3] / 'config' / 'plant.yaml'


def steps_per_period(params: PlantParams, period: float) -> int:
    """Internal steps in one sample period; the period must be a whole multiple."""
    h = params.time_step
    n = period / h
    if n < 0.5 or abs(n - round(n)) > 1e-6:
        # the accepted rates nearest the request: 1 / (k h) for the whole k around n
        near = sorted({1.0 / (k * h) for k in (math.floor(n), math.ceil(n)) if k >= 1})
        raise ParameterError(
            f'sample rate {1.0 / period:g} Hz (period {period * 1e6:g} us) is not a whole '
            f'multiple of the plant time_step ({h * 1e6:g} us): a rate must be '
            f'{1.0 / h:g} Hz / k for a whole k (nearest: '
            + ' and '.join(f'{r:g} Hz' for r in near)
            + '), or set plant.time_step to a divisor of the period'
        )
    return int(round(n))
