"""The controller's per-sample loop around the control law (no rclpy).

What a host does on every encoder sample, wherever it runs (controller_node
over topics, or hosted beside the I/O): apply the targets due at this
sample, refuse a stale sample, step the control law, track a MoveTo goal,
count. Targets and goals are refused with the reason. The node only turns
messages into calls and results into messages.
"""

from __future__ import annotations

import collections
import math

from . import core
from .config import ControllerConfig
from .controller import Controller, TargetError
from .goals import GoalResult, GoalTracker, goal_settings
from .targets import TargetSchedule
from .trajectory import Limits, TrajectoryError, TrajectoryRun, build_reference

# at most this many missed samples are stepped before a sample (1 s at 1 kHz; longer
# gaps are the encoder watchdog's)
MAX_REPLAY = 1000
FAULT_SUFFIX = '; safe valve command until ~/clear_fault'  # how every FAULT message ends


class ControllerLoop:
    def __init__(self, config: ControllerConfig, sample_period: float):
        self.ctrl = Controller(config, sample_period)
        self.period = sample_period
        self.schedule = TargetSchedule()
        self.goal: GoalTracker | None = None
        self.trajectory: TrajectoryRun | None = None
        self.fault_message = ''  # why the loop is in FAULT (what a refusal repeats)
        # why no request (target, goal, trajectory) is taken at all, or '': the valve's
        # executor hosts its own controller, so this one's commands never act
        self.not_heard = ''
        self.message = ''
        self.stats = dict(
            samples_answered=0,
            stale_samples=0,
            rejected_targets=0,
            faults=0,
            trips=0,
            saturated_samples=0,
            recoveries=0,
            corrected_reaches=0,
        )
        self.last_stamp_ns = -1
        self.last_position: float | None = None
        self.stats['replayed_samples'] = 0
        self.stats['non_finite_samples'] = 0
        self.core_recoveries = 0.0  # the core's count of knock recoveries, as last seen
        self.core_chatters = 0.0  # the core's count of chatter recoveries, as last seen
        self.core_corrected = 0.0  # the core's corrected reaches of this target, as last seen
        # goal results not yet taken by the host (a deque: another thread takes them)
        self.finished: collections.deque[GoalResult] = collections.deque()
        self.finished_trajectories: collections.deque = collections.deque()

    # --- targets ---
    def _refuse(self, what: str, reason: str) -> str:
        self.stats['rejected_targets'] += 1
        self.message = f'rejected {what}: {reason}'
        return reason

    def offer_target(self, stamp_ns: int, position: float, restart: bool = False):
        """A target from the topic. Returns (reason refused or None, 'scheduled'|'now'|'late')."""
        reason = (
            self.not_heard
            or self.ctrl.config.check_target(position)
            or self.schedule.ahead_problem(stamp_ns)
        )
        if reason:
            return self._refuse('target', reason), 'refused'
        when = self.schedule.offer(stamp_ns, position, restart)
        if self.message.startswith('rejected '):
            self.message = ''  # the refusal belonged to an earlier request
        if when != 'scheduled':
            reason = self.apply_target(position, restart)
        return reason, when

    def apply_target(
        self, position: float, restart: bool = False, preempt: str = 'preempted by /pam/target'
    ) -> str | None:
        if (
            restart
            and self.ctrl.phase != core.PHASE_FAULT
            and self.ctrl.config.check_target(position) is None
        ):
            self.ctrl.restart()  # a new run: filters and integrator start afresh
        if self.ctrl.phase == core.PHASE_FAULT:
            return self._refuse('target', self.in_fault())
        try:
            self.ctrl.set_target(position)
        except TargetError as exc:
            return self._refuse('target', str(exc))
        self.message = ''
        self.end_goal('preempted', preempt)
        self.end_trajectory('preempted', preempt)
        return None

    # --- goals ---
    def check_goal(
        self, position: float, tolerance: float = 0.0, settle_time: float = 0.0, timeout=0.0
    ) -> str | None:
        """Why a MoveTo goal is refused (its fields as the action has them), or None."""
        try:
            goal_settings(tolerance, settle_time, timeout)
            reason = None
        except ValueError as exc:
            reason = str(exc)
        reason = reason or self.not_heard or self.ctrl.config.check_target(position)
        if reason is None and self.ctrl.phase == core.PHASE_FAULT:
            reason = self.in_fault()
        if reason:
            self._refuse('goal', reason)
        return reason

    def start_goal(self, tracker: GoalTracker) -> str | None:
        """A new goal pre-empts the old one and takes its target now."""
        self.end_goal('preempted', 'preempted by a new goal')
        reason = self.apply_target(tracker.target, preempt='preempted by a new goal')
        if reason:
            self.finished.append(tracker.finish('rejected', float('nan'), reason))
            return reason
        self.goal = tracker
        return None

    def end_goal(self, outcome: str, message: str = '') -> None:
        if self.goal is not None:
            self.finished.append(self.goal.finish(outcome, self.ctrl.parts()['error'], message))
            self.goal = None

    # --- trajectories (tracking) ---
    def make_run(self, spec, position: float) -> TrajectoryRun:
        """The reference of ``spec`` from ``position`` (the mover), checked as a
        whole; TrajectoryError (a ValueError) with the reason if refused."""
        if self.not_heard:
            raise TrajectoryError(self.not_heard)
        if self.ctrl.phase == core.PHASE_FAULT:
            raise TrajectoryError(self.in_fault())
        ref = build_reference(spec, 1.0 / self.period, position, Limits.of(self.ctrl.config))
        return TrajectoryRun(ref)

    def start_trajectory(self, run: TrajectoryRun) -> None:
        """Follow ``run`` from the next sample on; pre-empts a goal, target or trajectory."""
        self.end_goal('preempted', 'preempted by a trajectory')
        self.end_trajectory('preempted', 'preempted by a new trajectory')
        self.schedule.clear()
        self.message = ''
        self.trajectory = run

    def end_trajectory(self, outcome: str, message: str = '') -> None:
        run = self.trajectory
        if run is not None:
            self.trajectory = None
            if run.tracking and self.ctrl.phase != core.PHASE_FAULT:
                self.ctrl.end_tracking()  # hold where the reference was
            self.finished_trajectories.append(run.finish(outcome, message))

    def refuse_trajectory(self, reason: str) -> str:
        return self._refuse('trajectory', reason)

    # --- faults ---
    def fault(self, message: str) -> None:
        if self.ctrl.phase != core.PHASE_FAULT:
            self.stats['faults'] += 1
        self.ctrl.fault()
        self.message = message
        self.fault_message = message
        self.end_goal('fault', 'fault: ' + message)
        self.end_trajectory('fault', 'fault: ' + message)

    def tripped(self, error: float, why: int) -> None:
        cfg = self.ctrl.config
        if why == core.TRIP_ERROR:
            reason = (
                f'following error {error * 1e6:+.1f} um beyond the limit '
                f'{cfg.following_error_limit * 1e6:g} um'
            )
        elif why == core.TRIP_CHATTER:
            reason = (
                'the command kept reversing between the valve limits (chatter) for '
                f'{cfg.oscillation_windows * cfg.oscillation_window * 1e3:g} ms'
                + (' after its chatter recovery' if cfg.chatter_reversals > 0 else '')
                + f': the loop is unstable (error {error * 1e6:+.1f} um)'
            )
        else:
            reason = (
                f'oscillation above {cfg.oscillation_floor * 1e6:g} um (half peak-to-peak), not '
                f'decaying over {cfg.oscillation_windows} windows of '
                f'{cfg.oscillation_window * 1e3:g} ms (error {error * 1e6:+.1f} um)'
            )
        left = self.ctrl.state[core.K_REACH_LEFT]
        corrected = self.ctrl.state[core.K_REACH_CORRECTED]
        if cfg.variant != 'pid' and (left > cfg.following_error_limit > 0.0 or corrected > 0):
            # what a new rig meets first: the shipped tables were measured on another
            # plant, the open-loop reach lands far off (on the default plant, 1-58 um
            # from the target) and the following phase, tuned for the last tens of um,
            # starts from its corrected reaches' residual or beyond the trip's own limit
            after = f' after {corrected:.0f} corrected reaches' if corrected > 0 else ''
            reason += (
                f'; the reaching phase{after} left the mover {left * 1e6:.0f} um from the '
                'target: the feed-forward table S does not fit this plant (measure it with '
                'calibrate)'
            )
        self.stats['trips'] += 1
        self.fault(f'FAULT: {reason}{FAULT_SUFFIX}')

    def in_fault(self) -> str:
        """A request refused in FAULT: with the fault's reason, so that whoever sent
        it learns why without reading the node's log."""
        why = self.fault_message.removeprefix('FAULT: ').removesuffix(FAULT_SUFFIX)
        return f'controller is in FAULT{": " + why if why else ""}; clear the fault first'

    def clear_fault(self) -> None:
        self.ctrl.clear_fault()
        self.schedule.clear()
        self.message = ''
        self.fault_message = ''

    # --- the sample ---
    def source_restarted(self, reason: str) -> None:
        """The encoder's source started afresh (its sequence went back: a restarted
        sim or driver): its stamps may start again too, so the next sample is taken
        whatever its stamp. A motion under way latches FAULT with ``reason`` (the
        mover of a restarted source is not where the law left it, and its integrator
        was wound for the old one); idle, the loop follows the new source from its
        first sample, with filters afresh."""
        self.last_stamp_ns = -1
        self.last_position = None
        self.schedule.clear()  # stamped on the old source's clock
        if self.ctrl.moving:
            self.fault(f'FAULT: {reason} while moving{FAULT_SUFFIX}')
        elif self.ctrl.phase == core.PHASE_IDLE:
            self.ctrl.restart()

    def on_sample(self, stamp_ns: int, position: float, missed: int = 0):
        """One encoder sample: the command [V], or None for a stale sample (not
        newer than the last one), which is counted and not answered.

        ``missed``: samples of the source that never reached this loop since the last
        one (a real-time reader takes the newest only). They are stepped first, at
        their own stamps, with the position interpolated, and not answered: the
        filters then see the motion over the gap at its speed (not a jump in one
        period, which the acceleration feedback turns into a kick), and a reference
        or a reaching phase stays on the source's clock."""
        if stamp_ns <= self.last_stamp_ns:
            self.stats['stale_samples'] += 1
            return None
        if not math.isfinite(position):
            # a source that sends no position is faulty: the mover is where nobody
            # knows, so the valve goes safe; the core is not stepped (a NaN would stay
            # in its filters and, tripping, read as an error of nan um)
            self.stats['non_finite_samples'] += 1
            self.last_stamp_ns = stamp_ns
            if self.ctrl.phase != core.PHASE_FAULT:
                self.fault(
                    f'FAULT: the encoder sample at stamp {stamp_ns} ns is {position!r}, not a '
                    f'finite position: its source is faulty{FAULT_SUFFIX}'
                )
            return self.ctrl.config.safe_voltage
        missed = min(int(missed), MAX_REPLAY) if self.last_position is not None else 0
        if missed > 0:
            x0, step_ns = self.last_position, int(round(self.period * 1e9))
            for i in range(1, missed + 1):
                self._step(
                    stamp_ns - (missed + 1 - i) * step_ns,
                    x0 + (position - x0) * i / (missed + 1),
                )
            self.stats['replayed_samples'] += missed
            self.stats['samples_answered'] -= missed  # stepped, not answered
        return self._step(stamp_ns, position)

    def _step(self, stamp_ns: int, position: float):
        self.last_stamp_ns = stamp_ns
        self.last_position = position
        for t in self.schedule.due(stamp_ns):
            self.apply_target(t.position, t.restart)
        run = self.trajectory
        if run is not None:
            run.before_step(self.ctrl)  # this sample's reference
        was = self.ctrl.phase
        u = self.ctrl.step(position)
        self._after_step(was, run, 1, int(self.ctrl.state[core.K_SATURATED] > 0.5))
        return u

    # --- samples a host's compiled loop answered (pam_sim.compiled_loop) ---
    def compiled_until(self) -> int:
        """The first sample stamp [ns] that needs ``on_sample`` (a target due at it;
        2**63 - 1: none). A MoveTo goal's window and a trajectory's reference and
        figures are stepped by the compiled loop itself (goals.goal_monitor,
        trajectory.trajectory_before_step / trajectory_after_step)."""
        pending = self.schedule.pending
        return pending[0].stamp_ns if pending else 2**63 - 1

    def after_compiled(
        self, n: int, last_stamp_ns: int, phase_before: float | None, saturated: int
    ) -> None:
        """``n`` samples answered by the law alone, the same bookkeeping as ``on_sample``;
        only the last can have changed the phase (the compiled loop stops there)."""
        self.last_stamp_ns = last_stamp_ns
        self.schedule.last_sample_ns = last_stamp_ns
        was = self.ctrl.phase if phase_before is None else int(phase_before)
        self._after_step(was, None, n, saturated, goal_sample=False)
        run = self.trajectory
        if run is not None and run.finished:
            self.finished_trajectories.append(run.finish('done'))
            self.trajectory = None
        goal = self.goal
        if goal is not None:
            goal.check(float(self.ctrl.state[core.K_ERROR]))
            if goal.done:
                self.finished.append(goal.result)
                self.goal = None

    def _after_step(self, was: int, run, n: int, saturated: int, goal_sample=True) -> None:
        s = self.ctrl.state
        new = False
        if was != core.PHASE_FAULT and self.ctrl.phase == core.PHASE_FAULT:
            self.tripped(float(s[core.K_ERROR]), int(s[core.K_TRIP]))
        elif s[core.K_RECOVERIES] != self.core_recoveries:
            new = s[core.K_RECOVERIES] > self.core_recoveries  # not a reset of the core
            self.core_recoveries = s[core.K_RECOVERIES]
        chatter = s[core.K_CHATTERS] > self.core_chatters
        self.core_chatters = s[core.K_CHATTERS]
        if new:
            self.stats['recoveries'] += 1
            cfg = self.ctrl.config
            if chatter:
                self.message = (
                    f'recovered: the command reversed between the valve limits '
                    f'{cfg.chatter_reversals} times within {cfg.chatter_window * 1e3:g} ms '
                    f'(error {s[core.K_ERROR] * 1e6:+.1f} um: a knock, or answers held back '
                    'by a stall); reaching again'
                )
            else:
                self.message = (
                    f'recovered: a disturbance pushed the settled mover '
                    f'{s[core.K_ERROR] * 1e6:+.1f} um off the target (recovery_band '
                    f'{cfg.recovery_band * 1e6:g} um); '
                    + (
                        'reaching again'
                        if self.ctrl.phase == core.PHASE_REACHING
                        else 'holding on'
                    )
                )
        corrected = s[core.K_REACH_CORRECTED]
        if corrected > self.core_corrected:
            self.stats['corrected_reaches'] += int(corrected - self.core_corrected)
        if corrected > self.core_corrected and self.ctrl.phase != core.PHASE_FAULT:
            cfg = self.ctrl.config
            # the error where the correction was made (a compiled host reports after
            # its batch, when K_ERROR is the batch's last)
            ended = s[core.K_TARGET] - s[core.K_REACH_X_AT]
            self.message = (
                f'reach corrected ({corrected:.0f} of {cfg.reach_corrections}): the open-loop '
                f'reach ended {ended * 1e6:+.1f} um from the target, beyond '
                f'reach_correction_band {cfg.reach_correction_band * 1e6:g} um; S(x_r) '
                f'{s[core.K_REACH_DU]:+.3f} V, reaching again (the feed-forward table S does '
                'not fit this plant: measure it with calibrate)'
            )
        self.core_corrected = corrected  # a new target starts its count at 0
        self.stats['samples_answered'] += n
        self.stats['saturated_samples'] += saturated
        if run is not None and self.trajectory is run and run.after_step(self.ctrl):
            # at the reference's end the positioning law took over (after_step); its hold ended
            self.finished_trajectories.append(run.finish('done'))
            self.trajectory = None
        goal = self.goal
        if goal is not None and goal_sample:
            goal.add(float(s[core.K_ERROR]), self.ctrl.phase == core.PHASE_FOLLOWING)
            if goal.done:
                self.finished.append(goal.result)
                self.goal = None
