"""The simulated rig one sample at a time, with or without a hosted controller (no rclpy).

Sample k of a run: the plant has held the command answering sample k-1 for
one period (an external command that came later in the period, in real
time: the previous one until it came, as at a valve); a reset scheduled for
this sample time is applied; the sensors are read; a hosted controller
(pam_common.hosting) answers at once and its command holds until the next
sample. The same order as the offline batch
(pam_experiments.offline.closed_loop), so hosted lockstep gives the library's numbers
sample for sample, and as the real-time loop, whose wall-clock stalls
therefore never change the physics: it catches up sample by sample.
"""

from __future__ import annotations

import math

from pam_common.arbiter import holds_on_hold_voltage

from .params import ParameterError
from .plant import Plant


class SimLoop:
    def __init__(self, plant: Plant, period_ns: int, controller=None, hold_after: int = 0):
        self.plant = plant
        # an external command's hold voltage replaces it once this many samples have
        # gone unanswered since the one it answers (0: the last command holds, as a
        # valve does); ValveCommand.hold_voltage
        self.hold_after = int(hold_after)
        self.hold = None  # [V] the last command's hold voltage, or None
        self.answered = 0  # the sample the last command answers
        self.held_periods = 0  # periods stepped on the hold voltage
        self.period_ns = int(period_ns)
        self.controller = controller  # a pam_common.hosting.HostedController, or None
        self.sequence = 0  # of the last sample
        self.time_ns = 0  # sample time of the last sample
        self.command = 0.0  # held until the next sample [V]
        self.period_command = 0.0  # the command in force at the start of this period
        self.command_late = 0.0  # [periods] how far into this period ``command`` came
        self.pending_reset = None  # (stamp [ns], position, seed)
        self.counts = 0
        self.p1 = self.p2 = 0.0

    def schedule_reset(self, at_ns: int, position: float, seed: int) -> None:
        if not (math.isfinite(position) and abs(position) < self.plant.params.end_stop):
            raise ParameterError(f'reset position {position!r} m is outside the end stops')
        self.pending_reset = (int(at_ns), position, seed)

    def reset_now(self, position: float, seed: int) -> None:
        """Back to rest at position [m]; seed < 0 keeps the noise stream going."""
        self.plant.reset(position=position, seed=None if seed < 0 else int(seed))
        self.command = self.period_command = 0.0
        self.command_late = 0.0
        self.hold = None  # the hold of a command to the mover before the reset

    def take_command(
        self, u: float, late: float = 0.0, hold: float | None = None, answered: int = 0
    ) -> None:
        """A command from outside the loop (external), in force from ``late`` periods
        into the current period: 0 (lockstep) the whole period, 1 or more (it came
        after the period's end) from the next. ``hold``: what to hold instead once
        ``hold_after`` samples after ``answered`` (the sample it answers) have had no
        newer answer."""
        self.command = u
        self.command_late = min(max(late, 0.0), 1.0)
        self.hold = hold
        self.answered = int(answered)

    def holding(self) -> bool:
        """True when the period after the last sample is stepped on the hold voltage."""
        return (
            self.controller is None
            and self.hold is not None
            and holds_on_hold_voltage(self.sequence, self.answered, self.hold_after)
        )

    def sample(self, stamp_ns: int) -> float | None:
        """Compute the sample stamped ``stamp_ns``; returns the hosted controller's
        command (None without one, or for a stale sample)."""
        if self.sequence > 0 and self.holding():
            # the answers stopped coming: the hold voltage, not an answer to one old error
            self.command, self.command_late = self.hold, 0.0
            self.held_periods += 1
            self.plant.step(self.command)
        elif self.sequence > 0:
            # the model clamps and counts bad commands
            if self.command_late > 0.0:
                self.plant.step_late(self.period_command, self.command, self.command_late)
            else:
                self.plant.step(self.command)
        self.period_command = self.command
        self.command_late = 0.0
        self.time_ns = stamp_ns
        if self.pending_reset is not None and stamp_ns >= self.pending_reset[0]:
            _, position, seed = self.pending_reset
            self.pending_reset = None
            self.reset_now(position, seed)
        self.sequence += 1
        self.counts = self.plant.encoder_counts()
        self.p1, self.p2 = self.plant.measured_pressures()
        if self.controller is None:
            return None
        u = self.controller.on_sample(stamp_ns, self.counts * self.plant.params.encoder_resolution)
        self.command = self.controller.safe_voltage if u is None else u
        return u
