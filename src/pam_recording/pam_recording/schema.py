"""The recorder's parameters (pam_common.schema), no rclpy."""

from __future__ import annotations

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
