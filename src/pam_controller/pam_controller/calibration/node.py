"""calibrate: measure S, C_PV and Compensator D through the topics and write a controller file.

    ros2 run pam_controller calibrate --ros-args -p output:=config/calibrated.yaml \
        -p source:="rig 2"

On a rig or the sim alike (run it instead of controller_node): answers every
/pam/encoder sample with the next command of the paper's open-loop
experiments (plan.py), inside the plan's voltage and position limits, with
progress on the log. On a limit, a fault or an interrupt it stops, commands
the safe valve state (0 V) and keeps what it measured: the complete
experiments are saved (npz) and fitted if they suffice. The same plan on the
library simulator: ``make calibrate`` (pam_experiments.cli.calibrate).

It answers one source of samples: a sample that is not the next of the
stream it follows (a second sim or driver on /pam/encoder in this ROS
domain, or one that restarted) is ignored and counted. It stops, as on a
fault, when the valve stops acting on its answers (``command_ack_timeout``:
no sample shows a command of calibrate applied) or when a trial's mover does
not move at all (trials.TrialPlayer: commands that do not act), so that no
gain is judged on a mover that was never controlled.
"""

from __future__ import annotations

import dataclasses
import gc
import math
import sys
import threading
import time
from pathlib import Path

import rclpy
from rclpy.node import Node
from sensor_msgs.msg import FluidPressure

from pam_common import realtime, topics
from pam_common.node import PAM_QOS, declare, release, ros_init, spin_once
from pam_common.sample_path import TopicReader, share_interpreter_quickly
from pam_common.schema import Param, Schema, SchemaError
from pam_common.stamps import ns_of
from pam_msgs.msg import EncoderSample, ValveCommand

from ..applied import AnswerDelay, AppliedWatch, LateAnswers, SampleStream, SourceRate
from ..config import default_config_file, load_config
from .design import save_measurements, write_controller_file
from .plan import QUICK, CalibrationPlan, PlanPlayer
from .trials import TrackingTrialPlayer, TrialPlayer, tracking_trial_seconds
from .tuning import (
    TRACKING_TRIALS,
    TuningSettings,
    make_tuning_hook,
    rig_budget,
    search_start,
    tracking_rig_seconds,
)

CALIBRATE_SCHEMA = Schema(
    'calibrate',
    (
        Param(
            'output',
            str,
            'results/calibration/controller.yaml',
            '',
            'the controller file to write',
        ),
        Param(
            'report', str, 'results/calibration', '', 'folder of the report (figures); empty: none'
        ),
        Param('sample_rate', float, 1000.0, 'Hz', 'rate of /pam/encoder', 1.0, 20000.0),
        Param('quick', bool, False, '', 'a shorter plan'),
        Param('voltage_limit', float, 2.0, 'V', 'no experiment commands beyond', 0.01, 10.0),
        Param(
            'position_limit',
            float,
            2.0e-3,
            'm',
            'a measured |x| beyond this stops the procedure',
            1e-5,
            0.05,
        ),
        Param(
            'source', str, 'graph', '', 'what was calibrated, for the provenance (e.g. "rig 2")'
        ),
        Param(
            'encoder_timeout',
            float,
            1.0,
            's',
            'wall time without a sample (after the first) that stops the procedure',
            0.01,
            600.0,
        ),
        Param(
            'command_ack_timeout',
            float,
            1.0,
            's',
            'sample time in which some sample must show a command of calibrate applied '
            '(EncoderSample.applied_sequence) while it commands (at the start: at least 2 s); '
            'else it stops (the valve does not act on its answers)',
            0.001,
            60.0,
        ),
        Param(
            'plan_answer_lag',
            float,
            0.025,
            's',
            'an open-loop experiment whose answers reach the valve later than this (a '
            'stalled host) is measured again, up to 3 times (then kept, with a warning)',
            0.0,
            1.0,
        ),
        # --- the closed-loop trials after the open-loop experiments (steps 2.1 and 3) ---
        Param('tune', bool, True, '', 'tune Kp, Ki, f_d, Kd, Ka in closed-loop trials'),
        Param(
            'max_trials', int, 40, '', 'the trial budget (the rig time is logged first)', 3, 1000
        ),
        Param('trial_runs', int, 1, '', 'runs per target in each trial', 1, 20),
        Param(
            'max_rig_minutes',
            float,
            15.0,
            'min',
            'rig time of the whole procedure per rate: the open-loop plan, the trials '
            '(each: the targets x trial_runs runs of ~6.2 s with the return home) and '
            'the tracking trials; caps max_trials (logged before the trials); 0: no cap',
            0.0,
            1000.0,
        ),
        Param(
            'start_from',
            str,
            'installed',
            '',
            "where the gain search starts: 'installed' (the design installed for "
            "sample_rate, as controller_node picks it), 'paper' (Table 1's gains: the "
            'cold search, about 100 trials to reach the installed designs) or the path of '
            'a controller file',
        ),
        Param(
            'refine_trials',
            int,
            12,
            '',
            'after the line searches: CMA-ES trials over the gains together (each ~31 s '
            'of rig time per trial run; 0: none); within max_trials',
            0,
            1000,
        ),
        Param(
            'tracking_trials',
            bool,
            True,
            '',
            'after the gains: the tracking trials (two moves, a ramp, two sines; at most 7 x '
            '~31 s of rig time) that choose tracking.ka_scale, tracking.kd_scale and '
            'tracking.ki_scale',
        ),
        Param(
            'trial_targets',
            list,
            [-1.0e-3, -0.5e-3, 0.3e-3, 0.7e-3, 1.0e-3],
            'm',
            'the targets of each closed-loop trial (inside the working range)',
            -0.01,
            0.01,
            min_len=1,
        ),
        Param(
            'margin_delay',
            int,
            1,
            'samples',
            'extra command delay the chosen gains must tolerate',
            0,
            100,
        ),
        Param(
            'margin_gain',
            float,
            1.5,
            '',
            'factor on the feedback part the chosen gains must tolerate',
            1.0,
            10.0,
        ),
        Param(
            'hold_tolerance',
            float,
            TuningSettings.hold_tolerance,
            'm',
            "every trial run's hold offset (|mean error|) an integral band may cost (0: no band)",
            0.0,
            1.0e-5,
        ),
        Param(
            'home',
            float,
            0.0,
            'm',
            'where every trial run starts from (it returns there first)',
            -0.01,
            0.01,
        ),
        *realtime.params(),
    ),
)


class GraphTrials:
    """A TrialRunner through the topics: each trial is played by the node's
    sample callback (TrialPlayer) while the tuner waits in its own thread."""

    def __init__(self, node, settings):
        self.node = node
        self.s = settings

    def __call__(self, config, rate, targets, seeds, extra_delay=0, gain_scale=1.0):
        player = TrialPlayer(
            config, rate, targets, self.s, extra_delay, gain_scale, home=self.node.home
        )
        return self._play(player).metrics()

    def tracking(self, config, rate, extra_delay=0.0):
        """The tracking trials (tune_tracking's runner): moves, a ramp, sines."""
        player = TrackingTrialPlayer(
            config, rate, TRACKING_TRIALS, home=self.node.home, extra_delay=extra_delay
        )
        return self._play(player).results()

    def _play(self, player):
        # between trials (the valve at 0 V, the mover at rest) the collector takes what
        # the fits and the tuner made, and it is frozen: no full collection in a trial
        gc.collect()
        gc.freeze()
        self.node.trial = player
        while not player.finished:
            if self.node.aborted:
                player.stop()
                break
            time.sleep(0.05)
        self.node.trial = None
        if player.stalled:
            self.node.abort(player.stalled)
        return player


class CalibrateNode(Node):
    def __init__(self):
        super().__init__('calibrate')
        p = declare(self, CALIBRATE_SCHEMA)
        self.values = p
        g = p.__getitem__
        kw = dict(QUICK) if g('quick') else {}
        self.plan = CalibrationPlan(
            voltage_limit=float(g('voltage_limit')),
            position_limit=float(g('position_limit')),
            **kw,
        )
        self.rate = float(g('sample_rate'))
        # where the gain search starts, checked before the plan: a bad file is refused at
        # start-up, not after minutes of rig time (the installed design for the rate, as
        # controller_node picks it)
        start, start_name = search_start(g('start_from'), self.rate)
        self.tuning = TuningSettings(
            max_trials=g('max_trials'),
            runs_per_target=g('trial_runs'),
            refine_trials=g('refine_trials'),
            targets=tuple(float(t) for t in g('trial_targets')),
            margin_delay=g('margin_delay'),
            margin_gain=g('margin_gain'),
            hold_tolerance=g('hold_tolerance'),
            max_rig_minutes=g('max_rig_minutes'),  # the whole procedure's, per rate
            start=start,
            start_name=start_name,
        )
        if g('tune'):  # a rig-time cap that leaves no trials is refused now, not after the plan
            installed = load_config(default_config_file(self.rate))
            tracking = (
                tracking_rig_seconds(tracking_trial_seconds, installed, [self.rate])
                if g('tracking_trials')
                else 0.0
            )
            rig_budget(self.tuning, self.plan.duration(), tracking)
        self.player = PlanPlayer(self.plan, self.rate)
        self.pressures = ({}, {})  # P1, P2 by sample stamp
        self.resolution = None
        # the answer delay of this loop, as the valve saw it over the trials' samples
        self.answer_delay = AnswerDelay(0.0, 1)
        # does the valve act on the answers? (the same watch as controller_node's); until
        # the first answer shows, discovery may still be matching calibrate's publisher
        # with the valve's reader (a few hundred ms): the start has 2 s
        ack = g('command_ack_timeout')
        self.applied = AppliedWatch(round(ack * self.rate), round(max(ack, 2.0) * self.rate))
        self.late = LateAnswers(max(1, round(g('plan_answer_lag') * self.rate)))
        # one stream of samples is answered (a gap up to the encoder timeout)
        self.stream = SampleStream(max(10, round(g('encoder_timeout') * self.rate)))
        # at the rate it was started for: the plan's timing and the trials' law are per sample
        self.source_rate = SourceRate(round(1e9 / self.rate))
        self.pub = self.create_publisher(ValveCommand, topics.VALVE_COMMAND, PAM_QOS)
        # Every sample, in order, answered in a thread of its own configured as
        # ros2_control configures its update thread: through rclpy's executor
        # (about 270 us a message here, three messages a sample) the answers fell a
        # second behind at 1 kHz in real time and the valve refused every one as
        # stale. The pressures are the open-loop plan's (S, C_PV, D) only.
        self.rt_report = realtime.ThreadReport(self.get_logger())
        rt = realtime.ThreadConfig.from_params(p)
        self.reader = TopicReader(
            self, 'sample_path', rt, on_start=lambda: self.rt_report.configured('sample path', rt)
        )
        self.reader.add(EncoderSample, topics.ENCODER, PAM_QOS, self.on_sample)
        for k, topic in ((1, topics.PRESSURE_1), (2, topics.PRESSURE_2)):
            self.reader.add(FluidPressure, topic, PAM_QOS, lambda m, k=k: self.on_p(k, m))
        self.p_lock = threading.Lock()
        self.keep_pressures = True
        self.last_report = -1
        self.last_sample_wall = None
        self.trial = None  # the closed-loop trial being played (tuning)
        self.aborted = False
        self.abort_reason = ''
        self.home = float(g('home'))
        self.create_timer(0.1, self.watch_encoder)
        self.done = rclpy.task.Future()
        self.get_logger().info(
            f'calibrate: {len(self.player.experiments)} experiments, '
            f'{self.plan.duration():.0f} s of rig time at {self.rate:g} Hz'
        )

    def on_p(self, which, msg):
        if not self.keep_pressures:
            return
        key = (msg.header.stamp.sec, msg.header.stamp.nanosec)
        with self.p_lock:
            # a dict of tuples of numbers only: the collector stops tracking it, and a
            # full collection does not walk the plan's 30 000 samples
            self.pressures[which - 1][key] = msg.fluid_pressure

    def start(self):
        share_interpreter_quickly()  # the sample path waits for the interpreter <= 50 us
        self.reader.start()

    def stop(self):
        self.reader.stop()

    def trials_delay(self) -> float:
        """The answer delay the trials ran with [samples]: the answers' p99 whole
        periods late, plus the period in which they came. Not the p99.9: on a
        2-core host a stall of 50-100 ms every few seconds puts the p99.9 at tens
        of samples (89 at 1 kHz here), which no design tolerates and which the
        trials did not run with but for those moments; the tail is logged."""
        d = self.answer_delay
        if d.n:
            self.get_logger().info(
                f'tuning: answers late over {d.n} trial samples: p50 {d.percentile(0.5)}, '
                f'p99 {d.percentile(0.99)}, p99.9 {d.percentile(0.999)}, max {max(d.counts)} '
                'periods'
            )
        return d.percentile(0.99) + 1.0

    def abort(self, reason: str):
        """Stop the trials (the tuner stops) with the safe valve command."""
        if not self.aborted:
            self.abort_reason = reason
            self.get_logger().error(f'calibrate: the closed-loop trials stop: {reason}')
        self.aborted = True
        self.pub.publish(ValveCommand(voltage=0.0, source=self.get_fully_qualified_name()))

    def stop_plan(self, reason: str):
        self.player.stop(reason)
        self.pub.publish(ValveCommand(voltage=0.0, source=self.get_fully_qualified_name()))
        if not self.done.done():
            self.done.set_result(False)

    def watch_encoder(self):
        limit = self.values['encoder_timeout']
        if self.last_sample_wall is None or time.monotonic() - self.last_sample_wall <= limit:
            return
        reason = f'no encoder sample for {limit:g} s (fault)'
        if self.stream.refused:
            reason += f'; {self.stream.refused} samples of another stream ignored, the last: '
            reason += self.stream.last_refused
        self.halt(reason)

    def halt(self, reason: str):
        """Stop what is running (the plan or the trials), safe, with the reason."""
        if self.trial is not None:
            self.abort(reason)
        if not self.player.finished:
            self.stop_plan(reason)

    def follows_the_stream(self, msg: EncoderSample) -> bool:
        if self.stream.take(msg.sequence):
            return True
        self.get_logger().warn(
            f'calibrate: ignored {self.stream.refused} encoder samples, the last: '
            f'{self.stream.last_refused}',
            throttle_duration_sec=2.0,
        )
        return False

    def commands_act(self, msg: EncoderSample) -> bool:
        """False (and the procedure stops) when no sample has shown a command of
        calibrate applied for ``command_ack_timeout``."""
        commanding = not self.player.finished or self.trial is not None
        lag = self.applied.check(msg.sequence, msg.applied_sequence, commanding)
        if not lag:
            return True
        self.halt(
            f'the valve does not act on the answers: sample {msg.sequence} shows the '
            f'command answering sample {msg.applied_sequence} applied, {lag} samples ago '
            '(refused by the sim or driver: another source owns the valve, or the answers '
            'are stale; see its /diagnostics)'
        )
        return False

    def on_sample(self, msg: EncoderSample):
        if not self.follows_the_stream(msg):
            return
        self.last_sample_wall = time.monotonic()
        if not math.isfinite(msg.position):
            # a faulty source: nothing it measures now can go into a table or a score
            self.halt(
                f'the encoder sample {msg.sequence} is {msg.position!r}, not a finite '
                'position: its source is faulty'
            )
            self._answer(msg, 0.0)
            return
        self.resolution = msg.resolution
        if self.source_rate.add(msg.sequence, ns_of(msg.header.stamp)):
            rate = self.source_rate.measured_rate
            self.halt(
                self.source_rate.reason(
                    f'calibrate runs at {self.rate:g} Hz (sample_rate: its plan and trials are '
                    'per sample)',
                    f'start it with -p sample_rate:={rate:.0f}, or the source at {self.rate:g} Hz',
                )
            )
            return
        if self.trial is not None:
            self.answer_delay.add(msg.sequence, msg.applied_sequence)
        if not self.commands_act(msg):
            return
        if self.player.finished:
            # after the open-loop plan: a closed-loop trial, or the safe command between them
            trial = self.trial
            u = trial.command(msg.position) if trial is not None else 0.0
            self._answer(msg, u)
            return
        self.check_plan_lag(msg)
        u = self.player.command(msg.position, (msg.header.stamp.sec, msg.header.stamp.nanosec))
        self._answer(msg, u)
        pct = int(100 * self.player.progress())
        if pct // 10 != self.last_report // 10:
            self.last_report = pct
            self.get_logger().info(
                f'calibrate: {pct} % ({self.player.k}/{len(self.player.experiments)} experiments)'
            )
        if self.player.finished and not self.done.done():
            self.done.set_result(True)

    def check_plan_lag(self, msg: EncoderSample):
        """An answer of the open-loop plan that reached the valve late (a stall of
        this host: the samples queued, the answers to them came late or were refused
        as stale) spoils the experiment: it is measured again."""
        lag = self.late.check(msg.sequence, msg.applied_sequence)
        if not lag:
            return
        reason = (
            f'at sample {msg.sequence} the valve held the answer to sample '
            f'{msg.applied_sequence}, {lag} samples late (limit {self.late.limit})'
        )
        name = self.player.experiments[self.player.k].name
        if self.player.repeat(reason):
            self.get_logger().warn(f'calibrate: measuring "{name}" again: {reason}')
        else:
            self.get_logger().warn(
                f'calibrate: "{name}" measured {self.player.max_repeats + 1} times with a late '
                f'answer; kept as it is: {reason}',
                throttle_duration_sec=5.0,
            )

    def _answer(self, msg, u):
        cmd = ValveCommand(
            voltage=float(u),
            answered_stamp=msg.header.stamp,
            answered_sequence=msg.sequence,
            source=self.get_fully_qualified_name(),
        )
        cmd.header.stamp = msg.header.stamp
        self.pub.publish(cmd)


def run(argv):
    if not ros_init('calibrate', argv):
        return 2
    try:
        node = CalibrateNode()
    except (SchemaError, ValueError) as exc:
        print(f'calibrate: refusing to start: {exc}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    # what start-up built is permanent: out of the collector's reach, so that a full
    # collection (50-100 ms in this process, numba and scipy loaded) cannot stall the
    # sample path (pam_common.node.run_node does the same for the other nodes)
    gc.collect()
    gc.freeze()
    node.start()
    interrupted = ''
    try:
        rclpy.spin_until_future_complete(node, node.done)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        interrupted = 'interrupted'
    # safe valve state, whatever happened
    if rclpy.ok():
        node.pub.publish(ValveCommand(voltage=0.0, source=node.get_fully_qualified_name()))
    player = node.player
    stopped = player.stopped or interrupted
    for line in player.repeated:
        print(f'calibrate: measured again after a late answer: {line}')
    # let the last pressure samples arrive before joining them
    end = time.monotonic() + 0.5
    try:
        while time.monotonic() < end:
            spin_once(node, 0.05)
    except rclpy.executors.ExternalShutdownException:
        pass  # a signal: the samples already in are kept
    with node.p_lock:
        node.keep_pressures = False  # the trials need none
        p1, p2 = node.pressures
        pressures = {k: (p1.get(k, math.nan), p2.get(k, math.nan)) for k in p1.keys() | p2.keys()}
        p1.clear()
        p2.clear()
    recs = player.recordings(pressures)
    v = node.values
    out, report, source = v['output'], v['report'], v['source']
    resolution = node.resolution or 1e-7
    Path(out).parent.mkdir(parents=True, exist_ok=True)
    save_measurements(str(Path(out).with_suffix('.measurements.npz')), recs)
    if stopped:
        print(
            f'calibrate: stopped ({stopped}); {len(recs)} complete experiments kept in '
            f'{Path(out).with_suffix(".measurements.npz")}',
            file=sys.stderr,
        )
    hook = None
    if v['tune'] and not stopped and rclpy.ok():
        # the integral band is tried in counts of the encoder the samples report
        settings = dataclasses.replace(node.tuning, encoder_resolution=resolution)
        log = node.get_logger()
        trials = GraphTrials(node, settings)
        hook = make_tuning_hook(
            trials,
            [player.rate],
            settings,
            log.info,
            tracking_runner=trials.tracking if v['tracking_trials'] else None,
            loop_delay=node.trials_delay,
            plan_seconds=player.plan.duration(),
            tracking_seconds=(
                (lambda config, rate: tracking_trial_seconds(config, rate, node.home))
                if v['tracking_trials']
                else None
            ),
        )
    result = {}

    def design():
        result['code'] = write_controller_file(
            recs, player.plan, player.rate, resolution, source, out, report, stopped, tune=hook
        )

    # the tuner runs in its own thread, the sample path answers the samples of its
    # trials, and this one spins the timers (the encoder watch)
    worker = threading.Thread(target=design, name='calibrate-design')
    worker.start()
    executor = rclpy.executors.SingleThreadedExecutor()
    executor.add_node(node)
    try:
        while worker.is_alive():
            if rclpy.ok():
                spin_once(executor, 0.05)
            else:
                worker.join(0.05)
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        node.aborted = True
        stopped = stopped or 'interrupted during the closed-loop trials'
        worker.join()
    node.stop()
    if rclpy.ok():
        node.pub.publish(ValveCommand(voltage=0.0, source=node.get_fully_qualified_name()))
    release(node, executor)
    rclpy.try_shutdown()
    code = result.get('code', 3)
    if node.abort_reason:
        print(f'calibrate: the closed-loop trials stopped: {node.abort_reason}', file=sys.stderr)
    if node.aborted and not code:
        code = 4  # the file was written from what the trials saw before they stopped
    return code if not stopped or code else 4


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if '--offline' in argv:
        print(
            'calibrate: the offline procedure is pam_experiments.cli.calibrate '
            '(make calibrate ARGS="...")',
            file=sys.stderr,
        )
        return 2
    if '-h' in argv or '--help' in argv:
        print(__doc__.strip())
        print()
        print(CALIBRATE_SCHEMA.listing())
        return 0
    if any(a.startswith('--describe-parameters') for a in argv):
        print(CALIBRATE_SCHEMA.listing())
        return 0
    return run(argv)


if __name__ == '__main__':
    sys.exit(main())
