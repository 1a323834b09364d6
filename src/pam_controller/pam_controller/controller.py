"""The controller for one loop, sample by sample (no rclpy).

    ctrl = Controller(load_config('config/controller.yaml'), sample_period=1e-3)
    ctrl.set_target(0.5e-3)        # raises TargetError with the reason if refused
    u = ctrl.step(x_measured)      # one valve command [V] per encoder sample

Wraps the compiled kernel in ``core``; the same kernel runs in the offline
batch (``offline``), so the node and the batch give the same numbers.
"""

from __future__ import annotations

import numpy as np

from . import core
from .config import ConfigError, ControllerConfig

PHASE_NAMES = {
    core.PHASE_IDLE: 'idle',
    core.PHASE_REACHING: 'reaching',
    core.PHASE_FOLLOWING: 'following',
    core.PHASE_FAULT: 'fault',
}


class TargetError(ValueError):
    """A target the controller refuses."""


class Controller:
    def __init__(self, config: ControllerConfig, sample_period: float):
        self.sample_period = float(sample_period)
        self.state = np.zeros(core.N_STATE)
        self.configure(config)
        # load the compiled kernels now, not on the first sample of a loop
        scratch = np.zeros(core.N_STATE)
        core.set_target(self._cfg, scratch, 0.0, self._tables[0], self._tables[1])
        core.step(self._cfg, scratch, 0.0, *self._tables)
        core.track(self._cfg, scratch, 0.0, 0.0, 0.0, self._tables[0], self._tables[1])
        core.end_tracking(self._cfg, scratch, self._tables[0], self._tables[1])
        core.hold_voltage(self._cfg, scratch, self._tables[4], self._tables[5])

    def configure(self, config: ControllerConfig) -> None:
        """Take a new configuration. Tables may change only when not moving."""
        if hasattr(self, 'config') and self.moving:
            new, old = config.tables(), self.config.tables()
            if any(not np.array_equal(a, b) for a, b in zip(new, old, strict=True)):
                raise ConfigError(
                    'the tables S, C_PV and D may not change during a motion '
                    f'(phase {self.phase_name}); wait until idle'
                )
        self.config = config
        self._cfg = config.vector(self.sample_period)
        self._tables = config.tables()

    def hold_voltage(self) -> float:
        """The command to hold if the next answers do not come (core.hold_voltage)."""
        return float(core.hold_voltage(self._cfg, self.state, self._tables[4], self._tables[5]))

    @property
    def phase(self) -> int:
        return int(self.state[core.K_PHASE])

    @property
    def phase_name(self) -> str:
        return PHASE_NAMES[self.phase]

    @property
    def moving(self) -> bool:
        return self.phase in (core.PHASE_REACHING, core.PHASE_FOLLOWING)

    @property
    def target(self) -> float:
        return float(self.state[core.K_TARGET])

    def set_target(self, target: float) -> None:
        reason = self.config.check_target(target)
        if reason:
            raise TargetError(reason)
        if self.phase == core.PHASE_FAULT:
            raise TargetError('controller is in FAULT; clear the fault first')
        core.set_target(self._cfg, self.state, float(target), self._tables[0], self._tables[1])

    def track(self, x_ref: float, v_ref: float, a_ref: float) -> None:
        """This sample's reference (tracking, core.track); call before step."""
        core.track(self._cfg, self.state, x_ref, v_ref, a_ref, self._tables[0], self._tables[1])

    def end_tracking(self) -> None:
        core.end_tracking(self._cfg, self.state, self._tables[0], self._tables[1])

    def step(self, position: float) -> float:
        """One encoder sample [m] in, the valve command [V] out."""
        return core.step(self._cfg, self.state, float(position), *self._tables)

    def fault(self) -> None:
        """Enter FAULT: from now on the safe valve command, until clear_fault()."""
        self.state[core.K_PHASE] = core.PHASE_FAULT
        # what the state reports from now on, before the next sample's step says so
        self.state[core.K_U] = self._cfg[core.C_SAFE_VOLTAGE]
        self.state[core.K_U_FB] = 0.0

    def restart(self) -> None:
        """Forget the motion so far (filters, integrator, phase): a new run."""
        if self.phase == core.PHASE_FAULT:
            raise TargetError('controller is in FAULT; clear the fault first')
        core.reset(self.state)

    def clear_fault(self) -> None:
        """Back to IDLE (safe command) with a fresh state, waiting for a target."""
        core.reset(self.state)

    def parts(self) -> dict:
        s = self.state
        return dict(
            phase=self.phase,
            target=s[core.K_TARGET],
            error=s[core.K_ERROR],
            pressure_pd=s[core.K_P_PD],
            pressure_integral=s[core.K_P_I],
            pressure_acceleration=s[core.K_P_A],
            voltage_feedforward=s[core.K_U_FF],
            voltage_feedback=s[core.K_U_FB],
            voltage=s[core.K_U],
            saturated=bool(s[core.K_SATURATED] > 0.5),
        )
