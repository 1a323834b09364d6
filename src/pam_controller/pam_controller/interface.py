"""The controller's interface to its users on a node (rclpy).

/pam/target, the ``move_to`` action, /pam/controller_state, ``~/clear_fault``,
run-time gains and tables (parameters), controller diagnostics: wired onto
whatever node hosts the loop (controller_node over topics, or a node beside
the I/O), so that users see one interface in every mode. The per-sample work
is pam_controller.loop; this class turns messages into its calls.
"""

from __future__ import annotations

import collections

import numpy as np
from diagnostic_msgs.msg import DiagnosticStatus
from rcl_interfaces.msg import SetParametersResult
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.task import Future
from std_srvs.srv import Trigger

from pam_common import topics
from pam_common.node import PAM_QOS, TARGET_QOS, TARGET_QOS_DEEP, diagnostics
from pam_common.stamps import ns_of
from pam_msgs.action import FollowTrajectory, MoveTo
from pam_msgs.msg import ControllerState, PositionTarget, Trajectory

from . import core
from .config import ConfigError, load_config_dict
from .goals import GoalTracker, goal_settings
from .loop import ControllerLoop
from .schema import CONTROLLER_SCHEMA, DYNAMIC_PREFIXES, NODE_ONLY
from .trajectory import TrajectorySpec


class ControllerInterface:
    """``hosted``: the loop runs in another thread (beside the I/O); what users send
    is then queued (lock-free) and applied by ``drain`` at the loop's next sample,
    and finished goals are handed back on a timer. ``prefix``: the controller's
    parameters on the host node ('hosted.')."""

    def __init__(
        self,
        node,
        loop: ControllerLoop,
        sample_rate: float,
        values: dict,
        hosted: bool = False,
        prefix: str = '',
    ):
        self.node, self.loop, self.rate = node, loop, sample_rate
        self.values = dict(values)  # the validated parameters (flat)
        self.hosted, self.prefix = hosted, prefix
        self.inbox = collections.deque()
        self.attention = None  # hosted: the host's compiled loop wants to know (set_attention)
        self.pub_state = node.create_publisher(ControllerState, topics.CONTROLLER_STATE, PAM_QOS)
        self.source = node.get_fully_qualified_name()  # ControllerState.source
        # deep: a client may send stamped targets ahead (a stream, a schedule), and
        # a burst beyond the depth would drop the oldest unread ones
        node.create_subscription(PositionTarget, topics.TARGET, self.on_target, TARGET_QOS_DEEP)
        node.create_service(Trigger, '~/clear_fault', self.on_clear_fault)
        node.add_on_set_parameters_callback(self.on_set_parameters)
        self.action = ActionServer(
            node,
            MoveTo,
            topics.MOVE_TO,
            execute_callback=self.execute_goal,
            goal_callback=self.on_goal,
            cancel_callback=lambda _: CancelResponse.ACCEPT,
            handle_accepted_callback=lambda handle: handle.execute(),
        )
        self.handles = {}  # GoalTracker -> (goal handle, Future)
        node.create_subscription(Trajectory, topics.TRAJECTORY, self.on_trajectory, TARGET_QOS)
        self.trajectory_action = ActionServer(
            node,
            FollowTrajectory,
            topics.FOLLOW_TRAJECTORY,
            execute_callback=self.execute_trajectory,
            goal_callback=self.on_trajectory_goal,
            cancel_callback=lambda _: CancelResponse.ACCEPT,
            handle_accepted_callback=lambda handle: handle.execute(),
        )
        self.trajectory_handles = {}  # TrajectoryRun -> (goal handle, Future)
        self.position = 0.0  # the last measured position (the start of a new trajectory)
        self.states_published = 0  # ControllerState.sequence
        self.frame_id = 'pam_encoder'  # of the last sample
        self.clear_fault_check = None  # () -> reason the fault must stay, or ''
        self.host_clear_fault = None  # hosted: () -> (cleared, message) of the host's latch
        # hosted: the goals in flight are looked at 100 times a second, and only
        # while there are any (an idle executor leaves the loop thread the
        # interpreter: 100 wake-ups a second cost the 10 kHz loop 4.6 % of its
        # samples within the period)
        self.goal_timer = node.create_timer(0.01, self.resolve_goals) if hosted else None
        if self.goal_timer is not None:
            self.goal_timer.cancel()
        # the loop's trips and recoveries already in the node's log (logged from the
        # diagnostics timer, never from the sample path)
        self.logged_trips = self.logged_recoveries = self.logged_corrected = 0

    def _do(self, fn) -> None:
        """Run fn in the loop's thread: now, or at the hosted loop's next sample."""
        if self.hosted:
            self.inbox.append(fn)
            if self.attention is not None:
                self.attention()  # a compiled loop returns to drain it
        else:
            fn()

    def drain(self) -> None:
        """Hosted: apply what users sent since the last sample (the loop thread calls it)."""
        inbox = self.inbox
        while inbox:
            inbox.popleft()()

    # --- parameters ---
    def on_set_parameters(self, params):
        n = len(self.prefix)
        mine = [
            p
            for p in params
            if p.name.startswith(self.prefix) and p.name[n:].startswith(DYNAMIC_PREFIXES)
        ]
        if not mine:
            return SetParametersResult(successful=True)
        values = dict(self.values)
        values.update({p.name[n:]: p.value for p in mine})
        try:
            config = load_config_dict(
                {k: v for k, v in values.items() if v is not None and k not in NODE_ONLY}
            )
            ctrl = self.loop.ctrl
            if ctrl.moving and any(
                not np.array_equal(a, b)
                for a, b in zip(config.tables(), ctrl.config.tables(), strict=True)
            ):
                raise ConfigError(
                    'the tables S, C_PV and D may not change during a motion '
                    f'(phase {ctrl.phase_name}); wait until idle'
                )
        except ConfigError as exc:
            return SetParametersResult(successful=False, reason=str(exc))
        self._do(lambda: self._configure(config))
        self.values = values
        return SetParametersResult(successful=True)

    def _configure(self, config):
        try:
            self.loop.ctrl.configure(config)
        except ConfigError as exc:  # the motion began in between: keep the old one
            self.loop.message = f'parameters not applied: {exc}'

    # --- targets ---
    def on_target(self, msg: PositionTarget):
        if self.hosted:
            reason = self.loop.ctrl.config.check_target(msg.position)
            if reason:
                self.loop._refuse('target', reason)
                self.node.get_logger().warn(self.loop.message)
                return
            stamp, position, restart = ns_of(msg.header.stamp), msg.position, msg.restart
            self._do(lambda: self.loop.offer_target(stamp, position, restart))
            return
        reason, when = self.loop.offer_target(ns_of(msg.header.stamp), msg.position, msg.restart)
        log = self.node.get_logger()
        if reason:
            log.warn(self.loop.message)
        elif when == 'late':
            log.warn(
                f'target stamped {ns_of(msg.header.stamp) * 1e-9:.6f} s came after the '
                f'sample of {self.loop.last_stamp_ns * 1e-9:.6f} s: applied late'
            )
        elif when == 'scheduled':
            log.info(
                f'target {msg.position:+.6g} m scheduled for the sample stamped '
                f'{ns_of(msg.header.stamp) * 1e-9:.6f} s (the newest is '
                f'{self.loop.last_stamp_ns * 1e-9:.6f} s)'
            )
        self.resolve_goals()

    # --- the action ---
    # A goal is accepted, then checked: a refused one is aborted at once with the
    # reason in the result's message. (A GoalResponse.REJECT carries no reason: the
    # client would see accepted=False and nothing else.)
    def on_goal(self, goal):
        return GoalResponse.ACCEPT

    async def execute_goal(self, handle):
        g = handle.request
        reason = self.loop.check_goal(g.target_position, g.tolerance, g.settle_time, g.timeout)
        if reason:
            self.node.get_logger().warn(self.loop.message)
            handle.abort()
            return MoveTo.Result(
                settled=False,
                max_abs_error=float('nan'),
                final_error=float('nan'),
                message=f'refused: {reason}',
            )
        tolerance, settle, timeout = goal_settings(g.tolerance, g.settle_time, g.timeout)
        tracker = GoalTracker(
            g.target_position,
            tolerance,
            max(1, round(settle * self.rate)),
            max(1, round(timeout * self.rate)),
        )
        r = await self._run(handle, tracker, self.handles, self.loop.start_goal, 'settled')
        return MoveTo.Result(
            max_abs_error=r.max_abs_error,
            final_error=r.final_error,
            settled=r.settled,
            elapsed=r.samples / self.rate,
            message=r.message,
        )

    async def _run(self, handle, owner, handles, start, success: str):
        """Start ``owner`` (a goal or a trajectory run) in the loop, wait for its
        result, and end the action handle by its outcome; the result."""
        done = Future()
        handles[owner] = (handle, done)
        self._do(lambda: start(owner))
        if not self.hosted:
            self.resolve_goals()
        elif self.goal_timer.is_canceled():
            self.goal_timer.reset()
        await done
        r = owner.result
        if r.outcome == success:
            handle.succeed()
        elif r.outcome == 'canceled':
            handle.canceled()
        else:
            handle.abort()
        return r

    def resolve_goals(self):
        """Hand finished goals to their action handles; publish due feedback."""
        self.resolve_trajectories()
        goal = self.loop.goal
        if goal is not None and goal in self.handles:
            handle = self.handles[goal][0]
            if handle.is_cancel_requested:
                self._do(lambda: self.loop.end_goal('canceled'))
            elif goal.feedback_due:
                goal.feedback_sent()
                handle.publish_feedback(
                    MoveTo.Feedback(
                        error=float(self.loop.ctrl.state[core.K_ERROR]),
                        window_max_abs_error=goal.window.max_abs_error,
                        phase=self.loop.ctrl.phase,
                        elapsed=goal.window.count / self.rate,
                    )
                )
        _hand_over(self.loop.finished, self.handles)
        if self.goal_timer is not None and not (self.handles or self.trajectory_handles):
            self.goal_timer.cancel()  # none in flight: reset by the next

    # --- trajectories ---
    def _make_run(self, msg):
        """A TrajectoryRun from the mover's last position, or the reason it is refused."""
        try:
            return self.loop.make_run(TrajectorySpec.from_msg(msg), self.position), ''
        except ValueError as exc:
            reason = self.loop.refuse_trajectory(str(exc))
            self.node.get_logger().warn(self.loop.message)
            return None, reason

    def on_trajectory(self, msg: Trajectory):
        run, _ = self._make_run(msg)
        if run is not None:
            self._do(lambda: self.loop.start_trajectory(run))

    def on_trajectory_goal(self, goal):
        return GoalResponse.ACCEPT  # checked in execute_trajectory, refused with the reason

    async def execute_trajectory(self, handle):
        run, reason = self._make_run(handle.request.trajectory)
        if run is None:
            handle.abort()
            return FollowTrajectory.Result(
                success=False,
                rms_error=float('nan'),
                max_error=float('nan'),
                final_error=float('nan'),
                settle_time=-1.0,
                message=f'refused: {reason}',
            )
        r = await self._run(
            handle, run, self.trajectory_handles, self.loop.start_trajectory, 'done'
        )
        return FollowTrajectory.Result(
            success=r.success,
            rms_error=r.rms_error,
            max_error=r.max_error,
            final_error=r.final_error,
            settle_time=r.settle_time,
            duration=r.duration,
            message=r.message,
        )

    def resolve_trajectories(self):
        run = self.loop.trajectory
        if run is not None and run in self.trajectory_handles:
            handle = self.trajectory_handles[run][0]
            if handle.is_cancel_requested:
                self._do(lambda: self.loop.end_trajectory('canceled'))
            elif run.feedback_due:
                run.feedback_due = False
                handle.publish_feedback(
                    FollowTrajectory.Feedback(
                        error=run.last_error,
                        rms_error=run.rms,
                        max_error=run.max_abs,
                        progress=run.progress,
                    )
                )
        _hand_over(self.loop.finished_trajectories, self.trajectory_handles)

    # --- state, faults, diagnostics ---
    def publish_state(self, header, position: float):
        self.position, self.frame_id = position, header.frame_id
        parts = self.loop.ctrl.parts()
        st = self.loop.stats
        self.states_published += 1
        s = ControllerState(
            sequence=self.states_published,
            phase=parts['phase'],
            variant=self.loop.ctrl.config.variant,
            target=parts['target'],
            position=position,
            error=parts['error'],
            pressure_pd=parts['pressure_pd'],
            pressure_integral=parts['pressure_integral'],
            pressure_acceleration=parts['pressure_acceleration'],
            voltage_feedforward=parts['voltage_feedforward'],
            voltage_feedback=parts['voltage_feedback'],
            voltage=parts['voltage'],
            saturated=parts['saturated'],
            samples_answered=st['samples_answered'],
            stale_samples=st['stale_samples'],
            rejected_targets=st['rejected_targets'],
            message=self.loop.message,
            source=self.source,
        )
        s.header = header
        self.pub_state.publish(s)

    def on_clear_fault(self, request, response):
        host = ''
        if self.host_clear_fault is not None:
            cleared, host = self.host_clear_fault()
            if not cleared:
                response.success, response.message = False, f'{host}; fault kept'
                return response
        if self.loop.ctrl.phase != core.PHASE_FAULT:
            response.success = True
            response.message = f'{host}; no controller fault' if host else 'no fault'
            return response
        reason = self.clear_fault_check() if self.clear_fault_check else ''
        if reason:
            response.success, response.message = False, f'{reason}; fault kept'
            return response
        self._do(self.loop.clear_fault)
        response.success = True
        response.message = f'{host}; ' if host else ''
        response.message += 'fault cleared; idle, waiting for a target'
        return response

    def log_events(self) -> None:
        """Put the loop's trips and recoveries since the last call into the node's log:
        a user watching the terminal sees why the valve went safe (the state topic and
        /diagnostics carry it too). A FAULT the host latched itself (a lost port, an
        unacknowledged command) is logged where it is raised."""
        st, log = self.loop.stats, self.node.get_logger()
        trips, recoveries = st['trips'], st['recoveries']
        if trips > self.logged_trips:
            message = self.loop.message if self.loop.message.startswith('FAULT') else ''
            log.error(message or f'FAULT: the loop tripped ({trips - self.logged_trips} trip(s))')
        if recoveries > self.logged_recoveries:
            n = recoveries - self.logged_recoveries
            last = self.loop.message if self.loop.message.startswith('recovered') else ''
            log.warn(
                (last or 'recovered')
                + (f' ({n} recoveries since the last report)' if n > 1 else '')
            )
        corrected = st['corrected_reaches']
        if corrected > self.logged_corrected:
            last = self.loop.message if self.loop.message.startswith('reach corrected') else ''
            log.warn(last or f'{corrected - self.logged_corrected} corrected reach(es)')
        self.logged_trips, self.logged_recoveries = trips, recoveries
        self.logged_corrected = corrected

    def diagnostics(self, extra: dict | None = None, warning: str = ''):
        """The loop's DiagnosticStatus; ``warning``: the host's, WARN unless worse."""
        self.log_events()
        ctrl = self.loop.ctrl
        values = dict(
            self.loop.stats,
            phase=ctrl.phase_name,
            variant=ctrl.config.variant,
            target_m=ctrl.target,
            **(extra or {}),
        )
        level = DiagnosticStatus.OK
        if ctrl.phase == core.PHASE_FAULT:
            level = DiagnosticStatus.ERROR
        elif self.loop.message or warning:
            level = DiagnosticStatus.WARN
        return diagnostics(
            self.node,
            'pam_controller: loop',
            level,
            self.loop.message or warning or ctrl.phase_name,
            values,
        )


def _hand_over(finished, handles) -> None:
    """Finished results (a deque the loop fills) to the futures their action
    handles await; ``handles`` maps a goal or run (whose .result it is) to
    (goal handle, Future)."""
    while finished:
        result = finished.popleft()
        for owner, (_, future) in list(handles.items()):
            if owner.result is result:
                del handles[owner]
                if not future.done():
                    future.set_result(result.outcome)


def controller_values(file_values: dict, where: str) -> dict:
    """A controller file's flat values, refused if it has an unknown key."""
    bad = CONTROLLER_SCHEMA.unknown(file_values)
    if bad:
        raise ConfigError(CONTROLLER_SCHEMA.unknown_message(bad, f'{where}: '))
    return file_values
