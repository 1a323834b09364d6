"""The parameters of the recorder and of the positioning runner (pam_common.schema), no rclpy."""

from __future__ import annotations

from pam_common import paper
from pam_common.schema import Param, Schema

RECORDER_SCHEMA = Schema(
    'recorder',
    (
        Param('bag', str, '', '', 'path of the new bag (a folder); required'),
        Param(
            'storage', str, 'mcap', '', 'the bag\'s storage plugin', choices=('mcap', 'sqlite3')
        ),
        Param(
            'compression',
            str,
            'zstd',
            '',
            'mcap chunk compression (zstd, as ros2 bag\'s '
            'zstd presets) or none; sqlite3 bags are not compressed',
            choices=('zstd', 'none'),
        ),
    ),
)

RUNNER_SCHEMA = Schema(
    'positioning',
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
        Param(
            'settle_time',
            float,
            3.0,
            's',
            'on a rig: time at the start position before each run',
            0.0,
            3600.0,
        ),
        Param(
            'min_recorders',
            int,
            0,
            '',
            'wait until this many subscribers listen to the events before starting',
            0,
            100,
        ),
        Param(
            'describe_nodes',
            list,
            ['sim_node', 'controller_node'],
            '',
            'nodes whose parameters are recorded with the experiment',
            item=str,
        ),
    ),
)
