"""Closed-loop trials one sample at a time, for a rig or the sim graph (no rclpy).

``TrialPlayer`` plays what ``tuning`` asks of a runner -- a few positioning
runs with a gain set, optionally with extra samples of command delay or the
feedback part scaled (the margin probes) -- as a loop answers encoder
samples: the calibrate node feeds it every sample and sends what it returns.
A rig cannot be reset, so every run first returns to ``home`` and rests
there (``return_time``), then steps to its target at ``settings.step_time``
after the rest began and is judged over ``settings.window`` (Table 2's
max |error|). The paper's controller core computes every command, with its
trips: a run that trips gets the safe command to its end and counts as
unstable; the next run starts with a fresh controller. A run whose mover
has not moved a tenth of its step ``stall_time`` after it (with the
controller in control, not tripped) stops the trial with ``stalled`` set:
the commands do not act (the air supply, the valve, or a sample stream
that is not the valve's), and no gain can be judged on such a mover.
"""

from __future__ import annotations

import math

import numpy as np

from .. import core
from ..config import ControllerConfig
from ..controller import Controller
from ..trajectory import Limits, approach, build_reference
from .tuning import TRACKING_TRIALS, TrialMetrics, TuningSettings, dominant_frequency


class TrialPlayer:
    def __init__(
        self,
        config: ControllerConfig,
        rate: float,
        targets,
        settings: TuningSettings,
        extra_delay: int = 0,
        gain_scale: float = 1.0,
        home: float = 0.0,
        return_time: float | None = None,
        stall_time: float = 2.0,
    ):
        self.config = config
        self.rate = float(rate)
        self.targets = [float(t) for t in targets]
        for t in self.targets + [home]:
            reason = config.check_target(t)
            if reason:
                raise ValueError(f'trial: {reason}')
        self.s = settings
        self.delay = int(extra_delay)
        self.scale = float(gain_scale)
        self.home = float(home)
        if return_time is None:
            return_time = settings.return_time
        self.n_return = int(round(return_time * rate))
        self.n_step = int(round(settings.step_time * rate))
        self.n_run = int(round(settings.duration * rate))
        self.win = (int(round(settings.window[0] * rate)), int(round(settings.window[1] * rate)))
        self.n_stall = self.n_step + int(round(stall_time * rate))
        self.stalled = ''  # why the trial stopped on a mover that does not move
        self.x_step = 0.0  # where the current run's step began
        self.progress = 0.0  # the furthest it came towards its target since [m]
        self.run = 0
        self.k = 0  # sample within the current run (return included)
        self.errors = [[] for _ in self.targets]
        self.faulted = [False] * len(self.targets)
        self.held = np.zeros(self.delay + 1)
        self.finished = not self.targets
        self._new_controller()

    @property
    def samples(self) -> int:
        """Samples the whole trial takes (rig time x rate)."""
        return len(self.targets) * (self.n_return + self.n_run)

    def _new_controller(self):
        self.ctrl = Controller(self.config, 1.0 / self.rate)
        self.ctrl.set_target(self.home)  # return home first
        self.held[:] = 0.0

    def command(self, x: float) -> float:
        """The command for this encoder sample [m]; the safe voltage once finished."""
        if self.finished:
            return self.config.safe_voltage
        k_run = self.k - self.n_return  # sample within the judged run (the rest is < 0)
        if k_run == self.n_step:
            if self.ctrl.phase == core.PHASE_FAULT:
                self.faulted[self.run] = True  # it tripped on the way home: no run
            else:
                self.ctrl.restart()  # a run starts from rest, as in Table 2
                self.ctrl.set_target(self.targets[self.run])
            self.x_step, self.progress = float(x), 0.0
        if k_run > self.n_step:
            step = self.targets[self.run] - self.x_step
            self.progress = max(self.progress, math.copysign(1.0, step) * (float(x) - self.x_step))
            if k_run == self.n_stall and self._stalled(step):
                self.stop()
                return self.config.safe_voltage
        u = self.ctrl.step(float(x))
        if self.ctrl.phase == core.PHASE_FAULT:
            self.faulted[self.run] = self.faulted[self.run] or k_run >= self.n_step
            u = self.config.safe_voltage
        else:  # a probe's delay and gain act on the return home too (the move home)
            if self.scale != 1.0:
                ff = self.ctrl.state[core.K_U_FF]
                lim = self.config.voltage_limit
                u = min(max(ff + self.scale * (u - ff), -lim), lim)
            if self.delay > 0:
                self.held[self.k % (self.delay + 1)] = u
                u = self.held[(self.k + 1) % (self.delay + 1)]
        if self.win[0] <= k_run < self.win[1]:
            self.errors[self.run].append(self.targets[self.run] - float(x))
        self.k += 1
        if k_run + 1 >= self.n_run:
            self.run += 1
            self.k = 0
            if self.run >= len(self.targets):
                self.finished = True
            else:
                self._new_controller()
        return u

    def _stalled(self, step: float) -> bool:
        """The mover came less than a tenth of a step of 20 um or more towards its
        target, with the controller in control: ``stalled`` says so."""
        if abs(step) < 20e-6 or self.ctrl.phase == core.PHASE_FAULT:
            return False
        if self.progress >= 0.1 * abs(step):
            return False
        s = (self.n_stall - self.n_step) / self.rate
        self.stalled = (
            f'the mover did not move: {s:g} s after the step to {self.targets[self.run] * 1e3:g}'
            f' mm it had come {self.progress * 1e6:.1f} um of {abs(step) * 1e6:.0f} um, with '
            f'the controller commanding (last {self.ctrl.state[core.K_U]:+.3g} V); the '
            'commands do not act (the air supply? the valve? the sample stream?)'
        )
        return True

    def stop(self) -> None:
        """Give up (an interrupt, a lost encoder): what is not done counts as unstable."""
        for i in range(self.run, len(self.targets)):
            self.faulted[i] = True
        self.finished = True

    def metrics(self) -> TrialMetrics:
        n = len(self.targets)
        worst = np.full(n, np.inf)
        half, mean, freq = np.zeros(n), np.zeros(n), np.zeros(n)
        for i, e in enumerate(self.errors):
            if e:
                e = np.asarray(e)
                worst[i] = np.max(np.abs(e))
                half[i] = 0.5 * (e.max() - e.min())
                mean[i] = e.mean()
                freq[i] = dominant_frequency(e, self.rate)
        return TrialMetrics(worst, half, mean, np.array(self.faulted), freq)


class TrackingTrialPlayer:
    """Tracking trials one sample at a time (the ``tracking_runner`` of
    ``tuning.tune_tracking``, through the topics): for each case, a fresh
    controller returns the mover home and rests there (``return_time``), a slow
    approach brings it to the case's start and holds it (``pre_hold``), then the
    tracking controller follows the case's reference and holds its end. Judged
    as the tracking protocol judges it: RMS of x_ref - x over the reference; a
    trip on the way (approach, reference or hold) counts, and the rest of that
    case gets the safe command. ``extra_delay``: that many whole samples of
    command delay added to the loop's own (the delay margin's look)."""

    def __init__(
        self,
        config: ControllerConfig,
        rate: float,
        cases: dict,  # name -> (TrajectorySpec, start [m])
        home: float = 0.0,
        return_time: float = 2.0,
        pre_hold: float = 1.0,
        extra_delay: float = 0.0,
    ):
        self.config = config
        self.rate = float(rate)
        self.home = float(home)
        self.delay = int(round(extra_delay))
        self.held = np.zeros(self.delay + 1)
        limits = Limits.of(config)
        reason = config.check_target(self.home)
        if reason:
            raise ValueError(f'tracking trial: {reason}')
        self.n_return = int(round(return_time * rate))
        self.n_pre = int(round(pre_hold * rate))
        self.cases = []  # (name, approach Reference or None, reference, hold samples)
        for name, (spec, start) in cases.items():
            reason = config.check_target(start)
            if reason:
                raise ValueError(f'tracking trial {name}: {reason}')
            ap = None
            if start != self.home:
                ap = build_reference(approach(start, limits, pre_hold), rate, self.home, limits)
            ref = build_reference(spec, rate, start, limits)  # TrajectoryError if refused
            self.cases.append((name, ap, ref, ref.hold))
        self.case = 0
        self.k = 0
        self.errors = []
        self.rms = [math.inf] * len(self.cases)
        self.tripped = [False] * len(self.cases)
        self.stalled = ''  # (TrialPlayer's; a tracking case judges its own RMS)
        self.finished = not self.cases

    @property
    def samples(self) -> int:
        return sum(self._bounds(i)[-1] for i in range(len(self.cases)))

    def _bounds(self, i):
        """Sample offsets within case i: approach start, reference start, hold start, end."""
        _, ap, ref, hold = self.cases[i]
        a = self.n_return
        b = a + (ap.x.size + self.n_pre if ap is not None else self.n_pre)
        c = b + ref.x.size
        return a, b, c, c + hold

    def command(self, x: float) -> float:
        if self.finished:
            return self.config.safe_voltage
        _, ap, ref, _ = self.cases[self.case]
        a, b, c, end = self._bounds(self.case)
        k = self.k
        if k == 0:
            self.ctrl = Controller(self.config, 1.0 / self.rate)
            self.ctrl.set_target(self.home)
            self.errors = []
            self.held[:] = 0.0
        elif ap is not None and a <= k < a + ap.x.size:
            j = k - a
            self.ctrl.track(ap.x[j], ap.v[j], ap.a[j])
        elif ap is not None and k == a + ap.x.size:
            self.ctrl.end_tracking()
        if b <= k < c:
            j = k - b
            self.ctrl.track(ref.x[j], ref.v[j], ref.a[j])
            self.errors.append(ref.x[j] - float(x))
        elif k == c:
            self.ctrl.end_tracking()
        u = self.ctrl.step(float(x))
        if self.ctrl.phase == core.PHASE_FAULT:
            self.tripped[self.case] = self.tripped[self.case] or k >= a
            u = self.config.safe_voltage
        elif self.delay > 0:
            self.held[self.k % (self.delay + 1)] = u
            u = self.held[(self.k + 1) % (self.delay + 1)]
        self.k += 1
        if self.k >= end:
            if self.errors and not self.tripped[self.case]:
                self.rms[self.case] = float(np.sqrt(np.mean(np.square(self.errors))))
            self.case += 1
            self.k = 0
            self.finished = self.case >= len(self.cases)
        return u

    def stop(self) -> None:
        for i in range(self.case, len(self.cases)):
            self.tripped[i] = True
        self.finished = True

    def results(self) -> list:
        """[(case, rms [m], tripped)], as tune_tracking takes them."""
        return [
            (name, self.rms[i], self.tripped[i]) for i, (name, *_rest) in enumerate(self.cases)
        ]


def tracking_trial_seconds(config: ControllerConfig, rate: float, home: float = 0.0) -> float:
    """[s] the rig time of one look at the tracking trials (``TRACKING_TRIALS``, each
    case with its return home, approach and holds) at ``rate``: the rig budget's
    share for them (``tuning.rig_budget``)."""
    return TrackingTrialPlayer(config, rate, TRACKING_TRIALS, home=home).samples / float(rate)
