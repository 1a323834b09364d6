"""tracking_runner: the tracking protocol through the graph.

    ros2 run pam_experiments tracking_runner --ros-args -p use_sim_time:=true \
        [-p cases:="['sine_100um_1Hz']"] [-p mode:=stream -p variant_label:=positioning]

For every case (pam_experiments.protocols.tracking) and run, as offline: the
plant at rest at home (0) with the run's seed and the controller restarted
there, at one given sample (on the sim; a rig has reset_service ""), the
approach to the case's start (a slow point-to-point goal, held pre_hold),
then the reference: a follow_trajectory goal
(mode trajectory: the tracking controller, or the PID of a pid graph,
following it), or the same reference as a stream of targets on /pam/target
(mode stream: the positioning controller). A case that trips, in the
approach or in the reference, is recorded as faulted and cleared through
clear_fault_service before the next. Events (case_start,
trajectory_start with the spec and limits, case_end with the action's
result) and the parameters go to the recorder, which the bag analysis
(tracking_protocol.runs_from_bag) reads; the schedule is clocked by the
sample stamps, so it runs alike in lockstep and in real time.
"""

from __future__ import annotations

import math
import sys
import time

from rclpy.action import ActionClient
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from std_srvs.srv import Trigger

from pam_common import topics
from pam_common.node import declare, spin_once
from pam_common.stamps import ns_from_seconds, seconds_of, stamp_of
from pam_common.topics import FOLLOW_TRAJECTORY
from pam_controller.config import default_config_file, load_config
from pam_controller.trajectory import Limits, build_reference
from pam_experiments.experiment_io import ExperimentRecord, run_runner
from pam_experiments.protocols.tracking import (
    CASES,
    HOME,
    approach_spec,
    check_cases,
    hold_of,
    spec_record,
    start_of,
)
from pam_experiments.schema import TRACKING_RUNNER_SCHEMA
from pam_msgs.action import FollowTrajectory
from pam_msgs.msg import ControllerState, EncoderSample, PositionTarget, Trajectory
from pam_msgs.srv import ResetPlant

REFERENCE_RATE = 1000.0  # [Hz] the stream mode's reference (targets are picked from it)
ARM_DELAY = 0.5  # [s] of sample time between arming a reset and its sample (stalls included)
# [s] of sample time a streamed target is sent ahead of its stamp: a hosted
# lockstep graph runs up to 10x real time, and the runner sees its samples on
# the 100 Hz live topics, so its view of the sample time lags by up to tenths
# of a second (0.25 s was not enough: targets came late and applied late)
STREAM_LEAD = 1.0


STREAM_QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
NEWEST_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE)


def _time(t: float):
    return stamp_of(ns_from_seconds(t))


def trajectory_msg(spec) -> Trajectory:
    msg = Trajectory()
    for key, value in spec_record(spec).items():
        if isinstance(value, tuple | list):
            value = [float(v) for v in value]
        elif not isinstance(value, str):
            value = float(value)  # the specs write 4 for 4.0 cycles
        setattr(msg, key, value)
    return msg


class TrackingRunner(Node):
    def __init__(self):
        super().__init__('tracking_runner')
        self.values = declare(self, TRACKING_RUNNER_SCHEMA)
        v = self.values
        self.cases = check_cases(v['cases'])
        config = load_config(v['controller_config'] or default_config_file(), 'proposed')
        self.limits = Limits.of(config)
        self.record = ExperimentRecord(self, v['min_recorders'])
        # deep enough for the streamed targets in flight (STREAM_LEAD x stream_rate)
        self.pub_target = self.create_publisher(PositionTarget, topics.TARGET, STREAM_QOS)
        # the newest only: a queue of them made the runner's sample time lag
        # half a second behind a lockstep graph running at 10x real time
        self.create_subscription(EncoderSample, topics.ENCODER, self.on_sample, NEWEST_QOS)
        self.create_subscription(
            ControllerState, topics.CONTROLLER_STATE, self.on_state, NEWEST_QOS
        )
        self.action = ActionClient(self, FollowTrajectory, FOLLOW_TRAJECTORY)
        name = v['reset_service']
        self.reset = self.create_client(ResetPlant, name) if name else None
        name = v['clear_fault_service']
        self.clear = self.create_client(Trigger, name) if name else None
        self.t = None  # the newest sample time
        self.state = None

    def on_sample(self, msg):
        self.t = seconds_of(msg.header.stamp)

    def on_state(self, msg):
        self.state = msg

    # --- waiting, by the wall clock for the graph and by the samples for the plan ---
    def spin_until(self, condition, timeout: float, what: str):
        deadline = time.monotonic() + timeout
        while not condition():
            if time.monotonic() > deadline:
                s = self.state
                seen = (
                    ''
                    if s is None
                    else f' (the controller: phase {s.phase}, target {s.target * 1e3:.4f} mm, '
                    f'{s.message!r})'
                )
                raise RuntimeError(f'no {what} within {timeout:g} s{seen}')
            spin_once(self, 0.01)

    def wait_sample_time(self, seconds: float, timeout: float):
        until = self.t + seconds
        self.spin_until(lambda: self.t >= until, timeout, f'{seconds:g} s of samples')

    def call(self, client, request, what):
        future = client.call_async(request)
        self.spin_until(future.done, 30.0, what)
        return future.result()

    def start(self):
        v = self.values
        if self.reset is not None and not self.reset.wait_for_service(timeout_sec=30.0):
            raise RuntimeError(f'reset service {v["reset_service"]} is not available')
        # stream mode too: the approach to a case's start is a trajectory
        if not self.action.wait_for_server(timeout_sec=30.0):
            raise RuntimeError(f'no {FOLLOW_TRAJECTORY} action server within 30 s')
        if not self.record.wait_for_subscribers(30.0, self.pub_target):
            raise RuntimeError(
                'within 30 s, no controller subscribed to /pam/target or fewer than '
                f'{self.record.min_recorders} recorder(s) to /pam/experiment/events'
            )
        self.spin_until(lambda: self.t is not None and self.state is not None, 30.0, 'samples')
        protocol = {
            k: v[k]
            for k in ('cases', 'runs_per_case', 'mode', 'variant_label', 'stream_rate', 'pre_hold')
        }
        protocol['limits'] = self.limits.__dict__
        self.record.describe({'tracking_protocol': protocol}, v['describe_nodes'])
        self.record.handshake()

    # --- the protocol ---
    def run(self) -> bool:
        v = self.values
        n = len(self.cases) * v['runs_per_case']
        index = 0
        wall = time.monotonic()
        for case in self.cases:
            for run in range(v['runs_per_case']):
                seed = v['seed_base'] + index
                result = self.run_case(case, run, seed)
                index += 1
                rms = result['rms_error']
                rms = '' if rms is None else f', RMS {rms * 1e6:.2f} um'
                self.get_logger().info(
                    f'case {index}/{n} done ({case}, run {run}): {result["message"]}{rms}; '
                    f'{time.monotonic() - wall:.0f} s so far'
                )
                if 'fault' in result['message']:
                    if self.clear is None:
                        self.get_logger().error('the case tripped and no clear_fault_service')
                        return False
                    self.call(self.clear, Trigger.Request(), 'clear_fault answer')
        self.record.event('done', self.t)
        return True

    def run_case(self, case: str, run: int, seed: int) -> dict:
        v = self.values
        spec, start = CASES[case], start_of(case)
        label = dict(case=case, run=run, variant=v['variant_label'])
        self.record.event('case_start', self.t, seed=seed, **label)
        t_home = None
        if self.reset is not None:
            t_home = t0 = self.restart_at(HOME, seed)  # at rest at home, the run's seed
            # a stream is stamped from the restart on: no need to see it settle
            phases = (ControllerState.PHASE_FOLLOWING,) + (
                (ControllerState.PHASE_REACHING,) if v['mode'] == 'stream' else ()
            )
            self.spin_until(
                lambda: self.t >= t0 and self.state.target == HOME and self.state.phase in phases,
                30.0,
                'the controller restarted at home',
            )
        hold = v['pre_hold']
        away = self.reset is None and abs(self.state.position - start) > 1e-6
        approach = approach_spec(start, self.limits, hold, always=away)  # a rig: from anywhere
        if approach is not None:
            result = self.follow(approach)  # held there pre_hold by its hold_time
            if not result['success']:
                # a trip on the way to the start is a faulted run (no reference
                # was followed): recorded, cleared by run(), and the protocol goes on
                result = dict(result, message=f'{result["message"]} (in the approach)')
                self.record.event('case_end', self.t, approach=True, **label, **result)
                return result
            t0 = self.t + (STREAM_LEAD if v['mode'] == 'stream' else 0.0)
        elif v['mode'] == 'stream' and t_home is not None and t_home + hold > self.t + 0.5:
            # stamped from the restart: the stream begins pre_hold after it, at
            # the very sample the offline kernel begins it (the open-loop reaching
            # phases it strings together depend on the state the hold left)
            t0 = t_home + hold
        else:
            self.wait_sample_time(hold, 60.0 + 10.0 * hold)
            # a stream starts a lead ahead: its targets are stamped with their samples
            t0 = self.t + (STREAM_LEAD if v['mode'] == 'stream' else 0.0)
        self.record.event(
            'trajectory_start',
            t0,
            spec=spec_record(spec),
            start=start,
            limits=self.limits.__dict__,
            mode=v['mode'],
            **label,
        )
        if v['mode'] == 'trajectory':
            result = self.follow(spec)
        else:
            result = self.stream(spec, start, t0)
        self.record.event('case_end', self.t, **label, **result)
        return result

    def restart_at(self, start: float, seed: int) -> float:
        """The sim: plant at rest at the start with the run's seed, and the
        controller restarted there, at one given sample (as the positioning
        runner arms a run): a reset under a holding controller would be a jump
        its following-error trip catches. Returns that sample's time."""
        delay = ARM_DELAY
        for _ in range(5):
            t0 = round((self.t + delay) * 1000.0) / 1000.0
            stamp = _time(t0)
            request = ResetPlant.Request(position=start, seed=seed, at=stamp)
            future = self.reset.call_async(request)
            target = PositionTarget(position=start, restart=True)
            target.header.stamp = stamp
            self.pub_target.publish(target)
            self.spin_until(future.done, 30.0, 'reset answer')
            reply = future.result()
            if reply.success:
                return t0
            if not reply.late:
                raise RuntimeError(f'reset refused: {reply.message}')
            delay *= 2.0  # a stall: arm it again, further ahead
        raise RuntimeError('the reset came late five times')

    def follow(self, spec) -> dict:
        sent = self.action.send_goal_async(FollowTrajectory.Goal(trajectory=trajectory_msg(spec)))
        self.spin_until(sent.done, 30.0, 'goal acceptance')
        handle = sent.result()
        if not handle.accepted:
            raise RuntimeError(
                'the follow_trajectory goal was not accepted (the controller: '
                f'{self.state.message!r}, phase {self.state.phase})'
            )
        done = handle.get_result_async()
        ref = build_reference(spec, REFERENCE_RATE, 0.0, self.limits)
        # sample time may run slower than the wall clock (lockstep, stalls)
        self.spin_until(done.done, 120.0 + 20.0 * (ref.duration + hold_of(spec)), 'result')
        r = done.result().result
        return dict(
            success=bool(r.success),
            message=r.message,
            rms_error=r.rms_error,
            max_error=r.max_error,
            final_error=r.final_error,
            settle_time=r.settle_time,
            duration=r.duration,
        )

    def stream(self, spec, start, t0: float) -> dict:
        """The reference as targets at stream_rate from sample time t0, the
        last one (the end) at t0 + its duration. Each is stamped with its
        sample (the controller applies it there, as the offline kernel does)
        and sent STREAM_LEAD ahead: only a few are in flight at once, and the
        runner's own timing (it sees the 100 Hz live samples when hosted, and
        a lockstep graph runs up to 10x real time) does not move them."""
        ref = build_reference(spec, REFERENCE_RATE, start, self.limits)
        every = 1.0 / self.values['stream_rate']
        n = int(math.ceil(ref.duration / every - 1e-9))  # then the end at t0 + duration
        timeout = 120.0 + 20.0 * (ref.duration + hold_of(spec))
        deadline = time.monotonic() + timeout
        for k in range(n + 1):
            at = t0 + k * every if k < n else t0 + ref.duration
            i = min(int(round(k * every * REFERENCE_RATE)), ref.x.size - 1) if k < n else -1
            self.spin_until(lambda a=at: self.t >= a - STREAM_LEAD, timeout, 'the samples')
            target = PositionTarget(position=float(ref.x[i]))
            target.header.stamp = _time(at)
            self.pub_target.publish(target)
            if time.monotonic() > deadline:
                raise RuntimeError(f'the stream did not end within {timeout:g} s')
        self.spin_until(lambda: self.t >= t0 + ref.duration + hold_of(spec), timeout, 'the hold')
        fault = self.state.phase == ControllerState.PHASE_FAULT
        return dict(
            success=not fault,
            message=f'fault: {self.state.message}' if fault else 'done',
            rms_error=None,  # judged from the bag (the runner sees 100 Hz at most)
            duration=ref.duration,
        )


def main(args=None):
    return run_runner(
        'tracking_runner', TRACKING_RUNNER_SCHEMA, TrackingRunner, TrackingRunner.run, args
    )


if __name__ == '__main__':
    sys.exit(main())
