"""The parameters of driver_node, in one place (pam_common.schema), no rclpy."""

from __future__ import annotations

from pam_common.hosting import host_params
from pam_common.schema import Param, Schema

DRIVER_SCHEMA = Schema(
    'driver_node',
    (
        Param('port', str, '/tmp/pam_board', '', 'serial port of the I/O board'),
        Param('baud', int, 1000000, 'baud', 'baud rate of the serial port', 9600, 12000000),
        Param(
            'rate',
            float,
            1000.0,
            'Hz',
            'board sample rate (sent to the board; a board that samples at another rate '
            'latches a fault naming both)',
            1.0,
            20000.0,
        ),
        Param(
            'autostart',
            bool,
            True,
            '',
            'configure (retrying every second until the port opens) '
            'and activate at start, so `ros2 run` alone drives the rig; false: wait for the '
            'lifecycle transitions',
        ),
        Param(
            'board_watchdog',
            float,
            0.1,
            's',
            "the board's own watchdog: no valid command for this long puts its valve safe",
            0.001,
            10.0,
        ),
        Param(
            'board_silence',
            float,
            0.01,
            's',
            'no valid sample from the board for this long (and at least 5 periods): the '
            'driver sends the safe command (the board watchdog acts on its own after '
            'board_watchdog); 10 ms rides out the stalls of a 2-core machine at 10 kHz',
            0.0001,
            10.0,
        ),
        Param(
            'command_hold_after',
            int,
            3,
            'samples',
            'external: once this many samples have gone without a newer answer (a stalled '
            'controller), the board takes the last command\'s hold voltage '
            '(ValveCommand.hold_voltage) until the next command; 0: the last command holds',
            0,
            100000,
        ),
        Param(
            'board_fault_time',
            float,
            0.2,
            's',
            'hosted, while moving: no valid sample from the board for this long latches '
            'the controller\'s FAULT (as encoder_fault_time does for controller_node); a '
            'shorter silence is ridden out, the valve held safe meanwhile',
            0.001,
            60.0,
        ),
        Param(
            'command_timeout',
            float,
            0.05,
            's',
            'no valid command for this long -> safe state (the driver\'s watchdog)',
            0.0005,
            10.0,
        ),
        Param(
            'safe_mode',
            str,
            'hold',
            '',
            'the safe valve state: hold (valve centred) or vent (vent valve open)',
            choices=('hold', 'vent'),
        ),
        Param(
            'voltage_limit',
            float,
            2.0,
            'V',
            'command limit, relative to the valve centre',
            0.01,
            5.0,
        ),
        Param(
            'position_min',
            float,
            -1.3e-3,
            'm',
            'soft limit: beyond it a fault latches',
            -0.05,
            0.05,
        ),
        Param(
            'position_max',
            float,
            1.3e-3,
            'm',
            'soft limit: beyond it a fault latches',
            -0.05,
            0.05,
        ),
        Param(
            'pressure_max',
            float,
            5.5e5,
            'Pa',
            'pressure limit (absolute): above it a fault latches',
            1.0e5,
            2.0e6,
        ),
        Param(
            'encoder.resolution',
            float,
            1.0e-7,
            'm/count',
            'size of one encoder count',
            1.0e-10,
            1.0e-3,
        ),
        Param('encoder.sign', int, 1, '', '+1 or -1: which way the counts go up', -1, 1),
        Param(
            'encoder.zero_offset', int, 0, 'counts', 'the reading at x = 0', -(2**31), 2**31 - 1
        ),
        Param(
            'pressure_1.gain',
            float,
            2.5e5,
            'Pa/V',
            'sensor 1 (1-5 V for 0..1 MPa absolute)',
            1.0,
            1.0e8,
        ),
        Param('pressure_1.offset', float, -2.5e5, 'Pa', 'sensor 1 reading at 0 V', -1.0e7, 1.0e7),
        Param('pressure_2.gain', float, 2.5e5, 'Pa/V', 'sensor 2', 1.0, 1.0e8),
        Param('pressure_2.offset', float, -2.5e5, 'Pa', 'sensor 2 reading at 0 V', -1.0e7, 1.0e7),
        Param(
            'valve.centre', float, 5.0, 'V', 'absolute DAC voltage of the valve centre', 0.1, 9.9
        ),
        Param('frame_id', str, 'pam_encoder', '', 'frame of the encoder samples'),
        Param(
            'hosted_loop',
            str,
            'compiled',
            '',
            'hosted: compiled: the board link (read, decode, limits, the control law, the '
            'command frame) in one numba function off the interpreter lock '
            '(pam_driver.compiled_link), trajectories included; Python only where a request, '
            'a stamped target or a limit needs it; interpreted: every sample in Python',
            choices=('compiled', 'interpreted'),
        ),
    )
    + host_params(),
    free_prefixes=('hosted.',),
)
