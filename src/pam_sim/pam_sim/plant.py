"""A single simulated rig, one sample period at a time (no rclpy).

    plant = Plant(PlantParams.default(), period=1e-4, seed=3)
    plant.reset(position=1e-6)
    for k in range(n):
        counts = plant.encoder_counts()
        plant.step(u)          # hold u for one period

The sensors follow the rig: the encoder is quantised (100 nm), the pressure
sensors are noisy and quantised (0.0012 MPa); noise is seeded.
"""

from __future__ import annotations

import math

import numpy as np

from . import model
from .params import ParameterError, PlantParams, steps_per_period


class Plant:
    def __init__(
        self,
        params: PlantParams,
        period: float,
        seed: int = 0,
        position: float = 1.0e-6,
        voltage: float = 0.0,
    ):
        self.params = params
        self.period = float(period)
        self._p = params.vector()
        self._n = steps_per_period(params, self.period)
        self.state = np.zeros(model.N_STATE)
        self.rng = np.zeros(2, dtype=np.uint64)
        self.reset(position=position, seed=seed, voltage=voltage)
        # load the compiled kernels now, not inside somebody's real-time loop
        scratch, scratch_rng = self.state.copy(), self.rng.copy()
        model.advance(self._p, scratch, scratch_rng, 0.0, 1)
        model.encoder_counts(self._p, scratch)
        model.measure_pressure(self._p, scratch, scratch_rng, 1)

    def reset(self, position: float = 1.0e-6, seed: int | None = None, voltage: float = 0.0):
        """Back to rest at ``position`` [m]; ``seed`` None keeps the noise stream going."""
        if not math.isfinite(position) or abs(position) >= self.params.end_stop:
            raise ParameterError(
                f'reset position {position!r} m must be finite and inside the '
                f'end stops +/-{self.params.end_stop} m'
            )
        if seed is None:
            saved = self.rng.copy()
        elif seed < 0 or seed >= 2**63:
            raise ParameterError(f'seed {seed!r} must be in [0, 2^63)')
        model.reset(
            self._p,
            self.state,
            self.rng,
            float(position),
            float(voltage),
            0 if seed is None else int(seed),
        )
        if seed is None:
            self.rng[:] = saved
        self.seed = seed if seed is not None else getattr(self, 'seed', 0)

    def step(self, voltage: float) -> None:
        """Hold the valve command ``voltage`` [V] for one sample period."""
        model.advance(self._p, self.state, self.rng, float(voltage), self._n)

    def step_late(self, held: float, voltage: float, late: float) -> None:
        """One sample period in which ``voltage`` [V] came ``late`` periods (0-1)
        into it: ``held`` until then (an answer that reaches the valve mid-period,
        as through the topics; the offline kernel's fractional delay)."""
        first = min(max(int(round(late * self._n)), 0), self._n)
        if first:
            model.advance(self._p, self.state, self.rng, float(held), first)
        if first < self._n:
            model.advance(self._p, self.state, self.rng, float(voltage), self._n - first)

    def set_external_force(self, newtons: float) -> None:
        """An external force on the mover [N] from now on (a disturbance; 0 removes it)."""
        if not math.isfinite(newtons) or abs(newtons) > 1.0e4:
            raise ParameterError(
                f'external force {newtons!r} N must be finite and within +/-1e4 N'
            )
        self.state[model.S_F_EXT] = float(newtons)

    @property
    def external_force(self) -> float:
        return float(self.state[model.S_F_EXT])

    # --- sensors ---
    def encoder_counts(self) -> int:
        return model.encoder_counts(self._p, self.state)

    def measured_position(self) -> float:
        return self.encoder_counts() * self.params.encoder_resolution

    def measured_pressures(self) -> tuple[float, float]:
        return (
            model.measure_pressure(self._p, self.state, self.rng, 1),
            model.measure_pressure(self._p, self.state, self.rng, 2),
        )

    # --- truth, for analysis and tests ---
    @property
    def time(self) -> float:
        return float(self.state[model.S_TIME])

    @property
    def position(self) -> float:
        return float(self.state[model.S_X])

    @property
    def velocity(self) -> float:
        return float(self.state[model.S_V])

    @property
    def pressures(self) -> tuple[float, float]:
        return float(self.state[model.S_P1]), float(self.state[model.S_P2])

    @property
    def stuck(self) -> bool:
        return bool(self.state[model.S_STUCK] > 0.5)

    @property
    def clamped_commands(self) -> int:
        return int(self.state[model.S_U_CLAMPED])
