"""positioning_runner: run the paper's positioning protocol through the graph.

    ros2 run pam_experiments positioning_runner --ros-args -p runs_per_target:=20

For each run: command the start position, reset the simulated plant there
with the run's seed (on a rig, with reset_service "", wait settle_time
instead), step to the target at step_time, end at run_length. Time is the
stamp of the encoder samples, so the schedule is the same in lockstep, in
real time and on the rig. Events (run start, step, end) go to
/pam/experiment/events and the parameters of the experiment and of the
nodes to /pam/experiment/parameters, both as JSON, for the recorder and the
analysis. The schedule is pam_experiments.protocol; this node only wires it.
"""

from __future__ import annotations

import math
import sys
import time

import rclpy
from rclpy.node import Node
from std_srvs.srv import Trigger

from pam_common import topics
from pam_common.node import TARGET_QOS, declare
from pam_experiments.experiment_io import ExperimentRecord, run_runner
from pam_experiments.protocols.positioning import Protocol, RunSequencer
from pam_experiments.schema import RUNNER_SCHEMA
from pam_msgs.msg import ControllerState, EncoderSample, PositionTarget
from pam_msgs.srv import ResetPlant


def _stamp(msg) -> float:
    return msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9


FRESH_QOS = TARGET_QOS  # reliable, keep last 10


class PositioningRunner(Node):
    def __init__(self):
        super().__init__('positioning_runner')
        self.values = declare(self, RUNNER_SCHEMA)
        g = self.values.__getitem__
        self.protocol = Protocol(
            targets=tuple(g('targets')),
            runs_per_target=int(g('runs_per_target')),
            run_length=float(g('run_length')),
            step_time=float(g('step_time')),
            window=tuple(g('window')),
            start_position=float(g('start_position')),
            seed_base=int(g('seed_base')),
        )
        self.sequencer = RunSequencer(self.protocol)
        self.reset_name = g('reset_service')
        self.settle_time = float(g('settle_time'))
        # [s] of sample time between arming a run and its start: enough for the
        # reset request and the stamped targets to arrive first, stalls included
        self.arm_delay = 0.5
        self.reset_future = None

        self.pub_target = self.create_publisher(PositionTarget, topics.TARGET, 10)
        self.record = ExperimentRecord(self, g('min_recorders'))
        # shallow on purpose: the schedule needs the newest sample time, not every
        # sample; a deep queue made the runner lag seconds behind a free-running
        # lockstep graph while it started, and arm its runs in the past
        self.create_subscription(EncoderSample, topics.ENCODER, self.on_sample, FRESH_QOS)
        # the controller's own account of its target: a target is only taken as
        # sent once the controller shows it (discovery can lose the first ones)
        self.create_subscription(
            ControllerState, topics.CONTROLLER_STATE, self.on_state, FRESH_QOS
        )
        self.controller_target = None
        self.rejected = None  # the controller's count of refused targets as the runs begin
        self.controller_phase, self.controller_message = None, ''
        # (sample time, reason) of the controller's last fall into FAULT: a run that
        # saw one says so in its run_end event (the report counts it)
        self.fault_since = None
        name = g('clear_fault_service')
        self.clear = self.create_client(Trigger, name) if name else None
        self.clearing = None  # the clear_fault call in flight
        self.awaiting = None  # (target, wall time to publish it again)
        self.step_check = None  # (sample time by which the step must show, run)
        self.reset = self.create_client(ResetPlant, self.reset_name) if self.reset_name else None
        self.pending = None  # sample time at which the armed run starts
        self.wall_start = time.monotonic()
        self.done = rclpy.task.Future()
        self.described = False
        # the schedule waits for start(): its handshake spins the node, and a run
        # begun before the recorders receive the samples is missing from the bag
        self.started = False

    # --- parameters of the experiment and the nodes, recorded once ---
    def describe(self):
        fields = (
            'targets',
            'runs_per_target',
            'run_length',
            'step_time',
            'window',
            'start_position',
            'seed_base',
        )
        protocol = {k: getattr(self.protocol, k) for k in fields}
        record = self.record.describe({'protocol': protocol}, self.values['describe_nodes'])
        self.described = True
        for name, params in record.items():
            # a controller_node's working range: a target beyond it would be refused
            if not isinstance(params, dict) or 'position_max' not in params:
                continue
            low, high = params.get('position_min', -math.inf), params['position_max']
            bad = [t for t in self.protocol.targets if not low <= t <= high]
            if bad:
                raise ValueError(
                    f'targets {bad} m outside the working range [{low:g}, {high:g}] m of '
                    f'{name} (its position_min, position_max): accepted targets within it'
                )

    def event(self, kind: str, t: float, run=None, **extra):
        if run is not None:
            extra.update(run=run.index, target=run.target, seed=run.seed)
        self.record.event(kind, t, **extra)

    # --- the schedule, clocked by the samples ---
    def on_state(self, msg: ControllerState):
        self.controller_target = msg.target
        if self.rejected is None or not self.started:
            # the count when the runs begin: a refusal of somebody else's target before
            # them is not the protocol's
            self.rejected = msg.rejected_targets
        elif msg.rejected_targets > self.rejected and not self.done.done():
            # the only one sending targets here: a refused run would measure nothing
            run = self.sequencer.current
            reason = msg.message or (
                f'its refusals rose to {msg.rejected_targets} (run '
                f'{run.index if run else "-"}, target {run.target if run else "-"} m)'
            )
            self.get_logger().error(
                f'the controller refused a target of the protocol: {reason}; the '
                'protocol ends here (targets within the controller\'s working range are '
                'accepted)'
            )
            self.done.set_result(False)
            return
        if (
            msg.phase == ControllerState.PHASE_FAULT
            and self.controller_phase != ControllerState.PHASE_FAULT
        ):
            self.fault_since = (_stamp(msg), msg.message)
        self.controller_phase, self.controller_message = msg.phase, msg.message
        if self.step_check is not None and _stamp(msg) >= self.step_check[0]:
            due, run = self.step_check
            self.step_check = None
            if msg.target != run.target:
                self.get_logger().warn(
                    f'run {run.index}: the stamped step did not arrive in time; '
                    'sent again (the step is late in this run)'
                )
                self.pub_target.publish(PositionTarget(position=run.target))

    def arm(self, t: float, delay: float | None = None):
        """Schedule the run from sample time t. On the sim: the plant reset, the
        controller restart and the step all at given sample times, so that a
        lockstep run repeats exactly; on a rig: the run starts after
        settle_time at the start position."""
        run = self.sequencer.current
        if self.reset is None:
            t0 = t + self.settle_time
        else:
            t0 = round((t + (self.arm_delay if delay is None else delay)) * 1000.0) / 1000.0
            start = PositionTarget(position=self.protocol.start_position, restart=True)
            start.header.stamp.sec, start.header.stamp.nanosec = divmod(
                int(round(t0 * 1e9)), 1_000_000_000
            )
            req = ResetPlant.Request(position=self.protocol.start_position, seed=run.seed)
            req.at = start.header.stamp
            self.reset_future = self.reset.call_async(req)
            self.pub_target.publish(start)
        step = PositionTarget(position=run.target)
        step.header.stamp.sec, step.header.stamp.nanosec = divmod(
            int(round((t0 + self.protocol.step_time) * 1e9)), 1_000_000_000
        )
        self.pub_target.publish(step)
        self.step_check = (t0 + self.protocol.step_time + 0.05, run)
        self.pending = t0

    def on_sample(self, msg: EncoderSample):
        if not self.started:
            return
        t = _stamp(msg)
        if self.awaiting is not None:
            # the start target must have reached the controller before the run is armed
            target, retry = self.awaiting
            if self.controller_phase == ControllerState.PHASE_FAULT:
                self.clear_fault()
                return
            self.clearing = None
            if self.controller_target != target:
                if time.monotonic() > retry:
                    self.pub_target.publish(PositionTarget(position=target))
                    self.awaiting = (target, time.monotonic() + 0.1)
                return
            self.awaiting = None
            self.arm(t)
            return
        if self.pending is not None:
            if (
                self.reset_future is not None
                and self.reset_future.done()
                and not self.reset_future.result().success
            ):
                result, self.reset_future = self.reset_future.result(), None
                message = result.message
                if result.late:
                    # The arming messages reached the graph after their sample
                    # (a stall). Arm the run again, later than the step already
                    # sent, whose stamp then falls before the new reset.
                    self.get_logger().warn(
                        f'run {self.sequencer.current.index}: {message}; armed again'
                    )
                    self.arm(t, self.protocol.step_time + self.arm_delay)
                    return
                self.get_logger().error(f'reset refused: {message}')
                self.done.set_result(False)
                return
            if t + 1e-9 < self.pending:
                return
            if self.reset_future is not None and not self.reset_future.done():
                return  # the run begins at t0 all the same, once the sim has answered
            t0, self.pending = self.pending, None
            if (
                self.reset is not None
                and abs(msg.position - self.protocol.start_position) > 0.5 * msg.resolution
            ):
                self.get_logger().warn(
                    f'run {self.sequencer.current.index}: the plant was at '
                    f'{msg.position * 1e6:.1f} um, not reset to the start, at '
                    f'{t0:.3f} s (the reset came late): this run will not repeat'
                )
            self.sequencer.begin(t0)
            self.event('run_start', t0, self.sequencer.current)
            return
        action = self.sequencer.update(t)
        if action is None:
            return
        kind, run = action
        if kind == 'start':
            # to the start position; the reset follows once the controller shows it. A
            # controller in FAULT (the last run tripped) would refuse it, which ends the
            # protocol: the fault is cleared first (on_sample's awaiting), then it is sent
            if self.controller_phase == ControllerState.PHASE_FAULT:
                self.awaiting = (self.protocol.start_position, time.monotonic())
                return
            self.pub_target.publish(PositionTarget(position=self.protocol.start_position))
            self.awaiting = (self.protocol.start_position, time.monotonic() + 0.1)
        elif kind == 'step':
            self.event('step', t, run)  # the target itself went out stamped at the start
        elif kind == 'end':
            since = self.fault_since
            fault = since[1] if since and since[0] >= self.sequencer.t_start - 1e-9 else ''
            self.event('run_end', t, run, fault=fault)
            n = len(self.sequencer.runs)
            done = run.index + 1
            wall = time.monotonic() - self.wall_start
            line = (
                f'run {done}/{n} done (target {run.target * 1e3:+.2f} mm)'
                + (f', in FAULT: {fault}' if fault else '')
                + f'; {wall:.0f} s so far, about {wall / done * (n - done):.0f} s left'
            )
            # one severity per call site: rclpy refuses a logger call that changes it
            if fault:
                self.get_logger().warn(line)
            else:
                self.get_logger().info(line)
        elif kind == 'done' and not self.done.done():
            self.event('done', t)  # once: samples keep coming until the runner exits
            self.done.set_result(True)

    def clear_fault(self):
        """The last run ended in FAULT (it is in the bag as it happened): clear it so
        that the next run starts, or end the protocol with the reason."""
        if self.clearing is not None and not self.clearing.done():
            return
        if self.clearing is not None and not self.clearing.result().success:
            self.get_logger().warn(f'clear_fault: {self.clearing.result().message}; again')
        if self.clear is None:
            self.get_logger().error(
                f'the controller is in FAULT ({self.controller_message}) and no '
                'clear_fault_service is set: the protocol ends here'
            )
            if not self.done.done():
                self.done.set_result(False)
            return
        if self.clearing is None:
            self.get_logger().warn(
                f'run {self.sequencer.current.index}: the controller is in FAULT '
                f'({self.controller_message}); clearing it for the next run'
            )
        self.clearing = self.clear.call_async(Trigger.Request())

    def start(self):
        """Wait for the graph, record the parameters, then let the samples drive."""
        if self.reset is not None and not self.reset.wait_for_service(timeout_sec=30.0):
            raise RuntimeError(f'reset service {self.reset_name} is not available')
        # a target lost to discovery would spoil a run: start once the
        # controller listens to the targets (and the recorders to the events)
        if not self.record.wait_for_subscribers(30.0, self.pub_target):
            raise RuntimeError(
                'within 30 s, no controller subscribed to /pam/target or fewer '
                f'than {self.record.min_recorders} recorder(s) to /pam/experiment/events'
            )
        self.describe()
        self.record.handshake()
        self.started, self.wall_start = True, time.monotonic()


def _until_done(node):
    rclpy.spin_until_future_complete(node, node.done)
    return node.done.result()


def main(args=None):
    return run_runner('positioning_runner', RUNNER_SCHEMA, PositioningRunner, _until_done, args)


if __name__ == '__main__':
    sys.exit(main())
