"""The paper's positioning protocol (section 4, design brief section 6), no rclpy.

A protocol is a list of runs; each run starts at rest near the origin, steps
to its target at ``step_time`` and lasts ``run_length``; its figure is the
maximum |error| over ``window`` (relative to the run start: 3 s .. 5 s).
``RunSequencer`` turns sample times into the actions a runner takes, so the
same schedule drives the graph in lockstep, in real time or on the rig.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from pam_common.paper import TABLE2_TARGETS as PAPER_TARGETS


@dataclass(frozen=True)
class Run:
    index: int
    target: float  # [m]
    seed: int


@dataclass(frozen=True)
class Protocol:
    targets: tuple = PAPER_TARGETS
    runs_per_target: int = 20
    run_length: float = 5.0  # [s]
    step_time: float = 1.0  # [s] after the run start
    window: tuple = (3.0, 5.0)  # [s] after the run start
    start_position: float = 1.0e-6  # [m] (paper: 1 um)
    seed_base: int = 0

    def __post_init__(self):
        if not self.targets:
            raise ValueError('a protocol needs at least one target')
        for t in self.targets:
            if not math.isfinite(t):
                raise ValueError(f'target {t!r} is not finite')
        if self.runs_per_target < 1:
            raise ValueError(f'runs_per_target must be >= 1, got {self.runs_per_target}')
        if not 0.0 < self.step_time < self.run_length:
            raise ValueError(
                f'step_time {self.step_time} s must lie inside the run (0, {self.run_length}) s'
            )
        lo, hi = self.window
        if not self.step_time <= lo < hi <= self.run_length:
            raise ValueError(
                f'window {self.window} s must lie between the step '
                f'({self.step_time} s) and the end of the run ({self.run_length} s)'
            )

    def runs(self) -> list[Run]:
        """Targets in order, runs_per_target each; seed = seed_base + run index."""
        out = []
        for t in self.targets:
            for _ in range(self.runs_per_target):
                out.append(Run(len(out), float(t), self.seed_base + len(out)))
        return out

    @property
    def duration(self) -> float:
        return len(self.targets) * self.runs_per_target * self.run_length


class RunSequencer:
    """Feed it sample times; it says when to start a run, step, and end it.

    Actions: ('start', run) at the first sample (the runner resets the plant,
    or settles a rig, and records the start time), ('step', run) once
    step_time has passed since the start, ('end', run) at run_length, then
    ('done', None).
    """

    def __init__(self, protocol: Protocol):
        self.protocol = protocol
        self.runs = protocol.runs()
        self.index = 0
        self.phase = 'idle'  # idle -> started -> stepped -> (next run) ... -> done
        self.t_start = None

    @property
    def current(self) -> Run | None:
        return self.runs[self.index] if self.index < len(self.runs) else None

    def begin(self, t: float):
        """The plant is ready (reset done) at sample time t: the run starts."""
        self.t_start = t
        self.phase = 'started'

    def update(self, t: float):
        """The action due at sample time t, or None."""
        if self.index >= len(self.runs):
            return ('done', None)
        run = self.runs[self.index]
        if self.phase == 'idle':
            self.phase = 'starting'
            return ('start', run)
        if self.phase == 'started' and t - self.t_start >= self.protocol.step_time - 1e-9:
            self.phase = 'stepped'
            return ('step', run)
        if self.phase == 'stepped' and t - self.t_start >= self.protocol.run_length - 1e-9:
            self.index += 1
            self.phase = 'idle'
            return ('end', run)
        return None
