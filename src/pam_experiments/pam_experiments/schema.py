"""The parameters of the experiment runners (pam_common.schema), no rclpy."""

from __future__ import annotations

from pam_common import paper
from pam_common.schema import Param, Schema
from pam_experiments.protocols.tracking import CASES as TRACKING_CASES
from pam_experiments.protocols.tracking import PRE_HOLD as TRACKING_PRE_HOLD
from pam_experiments.protocols.tracking import STREAM_RATE as TRACKING_STREAM_RATE

# every experiment runner's handshake with the recorders (experiment_io)
MIN_RECORDERS = Param(
    'min_recorders',
    int,
    0,
    '',
    'wait until this many recorders hold the events before starting and exiting',
    0,
    100,
)


CLEAR_FAULT_SERVICE = Param(
    'clear_fault_service',
    str,
    '',
    '',
    'the controller\'s ~/clear_fault: a run that ends in FAULT is recorded as it is, and '
    'the fault cleared before the next ("" : a FAULT ends the protocol, with its reason)',
)


def describe_nodes(default: list) -> Param:
    return Param(
        'describe_nodes',
        list,
        default,
        '',
        'nodes whose parameters are recorded with the experiment',
        item=str,
    )


RUNNER_SCHEMA = Schema(
    'positioning_runner',
    (
        Param(
            'targets',
            list,
            list(paper.TABLE2_TARGETS),
            'm',
            'targets, in order (Table 2)',
            -0.05,
            0.05,
            min_len=1,
        ),
        Param('runs_per_target', int, 20, '', 'runs per target (paper: 20)', 1, 100000),
        Param('run_length', float, paper.RUN_LENGTH, 's', 'length of a run', 0.01, 3600.0),
        Param(
            'step_time', float, paper.STEP_TIME, 's', 'the step, after the run start', 0.0, 3600.0
        ),
        Param(
            'window',
            list,
            list(paper.WINDOW),
            's',
            'the figure window after the run start',
            0.0,
            3600.0,
            min_len=2,
        ),
        Param(
            'start_position',
            float,
            paper.START_POSITION,
            'm',
            'where each run starts',
            -0.05,
            0.05,
        ),
        Param('seed_base', int, 0, '', 'seed of the first run (run k: seed_base + k)', 0, 2**62),
        Param(
            'reset_service',
            str,
            '/sim_node/reset',
            '',
            'plant reset service; "" on a rig (then settle_time is waited)',
        ),
        CLEAR_FAULT_SERVICE,
        Param(
            'settle_time',
            float,
            3.0,
            's',
            'on a rig: time at the start position before each run',
            0.0,
            3600.0,
        ),
        MIN_RECORDERS,
        describe_nodes(['sim_node', 'controller_node']),
    ),
)

TRACKING_RUNNER_SCHEMA = Schema(
    'tracking_runner',
    (
        Param(
            'cases',
            list,
            list(TRACKING_CASES),
            '',
            'the tracking protocol\'s cases, in order (pam_experiments.protocols.tracking)',
            min_len=1,
            item=str,
        ),
        Param('runs_per_case', int, 1, '', 'runs of each case', 1, 10000),
        Param(
            'mode',
            str,
            'trajectory',
            '',
            'trajectory: each case a follow_trajectory goal (the tracking controller, or '
            'the PID following the same reference); stream: the reference as a stream of '
            'targets on /pam/target (the positioning controller)',
            choices=('trajectory', 'stream'),
        ),
        Param(
            'variant_label',
            str,
            'tracking',
            '',
            'the name of this variant in the events and the table',
        ),
        Param(
            'stream_rate',
            float,
            TRACKING_STREAM_RATE,
            'Hz',
            'stream mode: targets per second',
            0.1,
            1000.0,
        ),
        Param(
            'pre_hold',
            float,
            TRACKING_PRE_HOLD,
            's',
            'held at the start before each case',
            0.0,
            60.0,
        ),  # fmt: skip
        Param(
            'controller_config',
            str,
            '',
            '',
            'the controller file whose tracking limits the references are built with '
            '("" : the installed 1 kHz design; the limits are the same in every shipped file)',
        ),
        Param(
            'reset_service',
            str,
            '/sim_node/reset',
            '',
            'plant reset service (at rest at home with the run\'s seed before each case); '
            '"" on a rig',
        ),
        CLEAR_FAULT_SERVICE,
        Param('seed_base', int, 0, '', 'seed of the first run (sim)', 0, 2**62),
        MIN_RECORDERS,
        describe_nodes(['sim_node']),
    ),
)
