"""The parameters of controller_node and of a controller file, in one place (no rclpy).

A controller file (config/controller.yaml, or one written by calibrate) is
the ``controller_node: ros__parameters:`` of this schema; the offline
commands read it through the same schema, so a mistyped key is refused
everywhere, naming the nearest valid one. Gains and tables may change at
run time (``dynamic``); the rest is fixed at start-up. SI units; the gain
units chosen for the paper's Table 1 are explained in pam_controller.config.
"""

from __future__ import annotations

from pam_common import realtime
from pam_common.schema import ABSENT, REQUIRED, Param, Schema

VARIANTS = ('pid', 'proposed', 'proposed_linear_d')

NODE_ONLY = (
    'config_file',
    'sample_rate',
    'lockstep_encoder_timeout',
    'allow_other_rate',
    'command_ack_timeout',
    'late_sample_limit',
    'encoder_fault_time',
    'answer_delay_tolerance',
    'state_rate',
    *(p.name for p in realtime.params()),
)


def _gain(name, default, unit, high, desc):
    return Param(name, float, default, unit, desc, 0.0, high, read_only=False)


CONTROLLER_SCHEMA = Schema(
    'controller_node',
    (
        # --- the node ---
        Param(
            'config_file',
            str,
            '',
            '',
            'controller file to take the values from (empty: the installed design '
            'for sample_rate, else the nearest rate\'s)',
        ),
        Param(
            'sample_rate',
            float,
            1000.0,
            'Hz',
            'encoder sample rate the controller is discretised for (the source\'s rate)',
            1.0,
            20000.0,
        ),
        Param(
            'lockstep_encoder_timeout',
            float,
            2.0,
            's',
            'with use_sim_time (lockstep): wall time without a sample before FAULT',
            0.01,
            60.0,
        ),
        Param(
            'allow_other_rate',
            bool,
            False,
            '',
            'run a controller file at a sample_rate below the rates it was designed for '
            '(design_rates) with a warning instead of refusing to start (faster than '
            'designed it runs, said on the log)',
        ),
        Param(
            'command_ack_timeout',
            float,
            0.1,
            's',
            'while moving: FAULT when the valve executor has applied none of this '
            'controller\'s commands for this long (EncoderSample.applied_sequence), '
            'counted in the answers it sent (one a sample), so that a stall of the '
            'transport with nothing answered is not counted; 0: off',
            0.0,
            10.0,
        ),
        Param(
            'late_sample_limit',
            float,
            0.02,
            's',
            'real time: a sample that arrives this much later than the least-delayed of '
            'the last 2 s (a transport backlog) is stepped but not answered (the '
            'executor would refuse the answer as stale, command_max_age) and counts as '
            'no sample for encoder_fault_time; judged while no node publishes /clock; 0: off',
            0.0,
            10.0,
        ),
        Param(
            'state_rate',
            float,
            100.0,
            'Hz',
            '/pam/controller_state at most this often and at every change of phase '
            '(at or above sample_rate: with every answer); every sample\'s x, u and x_r '
            'are in /pam/encoder and /pam/valve_command',
            1.0,
            20000.0,
        ),
        Param(
            'encoder_fault_time',
            float,
            0.5,
            's',
            'real time, while moving: no encoder sample for this long latches FAULT; a '
            'shorter gap beyond encoder_timeout_periods (a stall of the host or the '
            'transport: tens of ms on a loaded 2-core PC, 333 ms when a participant joins '
            "and Fast DDS's shared-memory health check holds the traffic) is reported and "
            "ridden out, the valve held by the host (its own command watchdog makes it safe)",
            0.001,
            60.0,
        ),
        Param(
            'answer_delay_tolerance',
            float,
            1.0,
            'samples',
            'the constant answer delay this design was checked stable at (the design '
            "procedure's loop delay plus its delay margin: 0 + 1 for the hosted designs, "
            '0.5 + 1 for controller_1000hz_half_sample.yaml); '
            'real time: a warning and a WARN diagnostic when the p90 of the measured '
            'answer delay (EncoderSample.applied_sequence) reaches it (a loop that slow, '
            'not a rare late answer, through which the valve holds)',
            0.0,
            100.0,
        ),
        # real time (not lockstep): the sample path's thread, as ros2_control's update thread
        *realtime.params(),
        # --- the controller (Fig. 9-11) ---
        Param(
            'design_rates',
            list,
            ABSENT,
            'Hz',
            'the sample rates the gains and filters were designed and margin-checked for '
            '(written by calibrate --rate); absent: not recorded (a warning)',
            1.0,
            20000.0,
        ),
        Param(
            'variant',
            str,
            'proposed',
            '',
            'proposed (Fig. 11), pid (the conventional baseline) '
            'or proposed_linear_d (Compensator D linearised, Fig. 14)',
            choices=VARIANTS,
        ),
        Param(
            'position_min',
            float,
            -1.0e-3,
            'm',
            'working range: targets below are rejected',
            -0.05,
            0.05,
        ),
        Param(
            'position_max',
            float,
            1.0e-3,
            'm',
            'working range: targets above are rejected',
            -0.05,
            0.05,
        ),
        Param(
            'voltage_limit',
            float,
            2.0,
            'V',
            'output saturation (anti-windup by conditional integration)',
            0.01,
            10.0,
        ),
        Param(
            'safe_voltage',
            float,
            0.0,
            'V',
            'command in IDLE and FAULT (valve centre)',
            -10.0,
            10.0,
        ),
        Param(
            'encoder_timeout_periods',
            int,
            20,
            'samples',
            'no encoder sample for this many periods (wall time): a gap, reported '
            '(encoder_gaps); while moving it latches FAULT once it lasts encoder_fault_time',
            1,
            1000000,
        ),
        Param(
            'reach_time',
            float,
            0.6,
            's',
            'reaching phase length after a target change (Fig. 10: i Ts >= reach_time)',
            0.0,
            60.0,
        ),
        Param(
            'reach_arrival_speed',
            float,
            5.0e-5,
            'm/s',
            'past reach_time, reaching goes on while the mover still approaches x_r faster '
            'than this (its speed averaged over 20 ms), up to reach_time_max: the following '
            'phase starts from a mover that has arrived, not from one sliding tens of um '
            'short (0: the paper\'s fixed reach_time)',
            0.0,
            1.0,
        ),
        Param(
            'reach_time_max',
            float,
            1.8,
            's',
            'the longest reaching phase, however the mover still approaches (>= reach_time)',
            0.0,
            600.0,
        ),
        Param(
            'reach_corrections',
            int,
            3,
            'reaches',
            'a reaching phase that ends with |e| beyond reach_correction_band reaches again '
            'from where the mover is, its open-loop command S(x_r) corrected by the slope of S '
            'times that error (S measured on another plant, or the plant changed since), at '
            'most this many times a target; 0: the paper\'s one reach',
            0,
            10,
        ),
        Param(
            'reach_correction_band',
            float,
            7.0e-5,
            'm',
            'the |e| beyond which a reaching phase reaches again (reach_corrections); '
            'the following phase starts beyond it only after the last correction (the '
            "default plant's reach ends 1-58 um off)",
            1.0e-6,
            1.0e-2,
        ),
        Param(
            'switch_band',
            float,
            2.0e-6,
            'm',
            'switch to following earlier once |e| <= band for switch_count samples; 0 disables',
            0.0,
            1.0e-2,
        ),
        Param(
            'switch_count',
            int,
            50,
            'samples',
            'consecutive samples inside switch_band',
            1,
            1000000,
        ),
        Param(
            'derivative_cutoff',
            float,
            300.0,
            'Hz',
            'f_d, low-pass of the derivative (paper 3.2: f_d = 300 Hz)',
            0.1,
            1.0e5,
        ),
        Param(
            'acceleration_cutoff',
            float,
            300.0,
            'Hz',
            'low-pass of the acceleration estimate',
            0.1,
            1.0e5,
        ),
        # --- the following-error trip (every mode: it is in the control law) ---
        Param(
            'following_error_limit',
            float,
            1.0e-4,
            'm',
            'in the following phase, |e| beyond '
            'this latches FAULT and the safe command (0 disables)',
            0.0,
            1.0e-2,
        ),
        Param(
            'oscillation_window',
            float,
            0.05,
            's',
            'window of the oscillation trip',
            1.0e-3,
            10.0,
        ),
        Param(
            'oscillation_windows',
            int,
            6,
            '',
            'this many windows in a row whose oscillation (half the peak-to-peak of e) is '
            'above oscillation_floor and not 10 % below the last latch FAULT (0 disables)',
            0,
            1000,
        ),
        Param(
            'oscillation_floor',
            float,
            1.0e-5,
            'm',
            'oscillations below this never count (stick-slip hunting of a few um is not a fault)',
            0.0,
            1.0e-2,
        ),
        Param(
            'recovery_band',
            float,
            2.0e-5,
            'm',
            'knock recovery: a settled loop (|e| within switch_band for switch_count samples) '
            'pushed beyond this re-enters the reaching phase from where the mover is (the '
            'PID rides it out), instead of tripping at following_error_limit; once per '
            'settling (0 disables)',
            0.0,
            1.0e-2,
        ),
        Param(
            'chatter_reversals',
            int,
            2,
            'reversals',
            'chatter recovery: the command reversing between the valve limits this many '
            'times within about chatter_window (an oscillation of a few hundred Hz, as a '
            'stall of the host or its link of several samples sets off) re-enters the '
            'reaching phase from where the mover is, instead of oscillating to the trip '
            '(the PID rides it out; 0 disables it); chatter again before the loop settled '
            'latches FAULT after oscillation_windows x oscillation_window (with 0: 2 reversals)',
            0,
            1000,
        ),
        Param(
            'chatter_window',
            float,
            0.02,
            's',
            'the time over which chatter_reversals count (a decaying count)',
            1.0e-4,
            1.0,
        ),
        # --- gains (Table 1) ---
        _gain('pid.kp', 1200.0, 'V/m', 1e12, 'PID baseline: proportional gain (1.2 V/mm)'),
        _gain('pid.ki', 3.0e4, 'V/(m s)', 1e14, 'PID baseline: integral gain (30 V/(mm s))'),
        _gain('pid.kd', 5.0, 'V s/m', 1e9, 'PID baseline: derivative gain (0.005 V s/mm)'),
        _gain('proposed.kp', 4.0, '1', 1e12, 'proposed: proportional gain into Compensator D'),
        _gain(
            'proposed.ki',
            4.0e10,
            'Pa/(m s)',
            1e14,
            'proposed: integral gain, bypasses D (40 MPa/(mm s))',
        ),
        _gain('proposed.kd', 0.15, 's', 1e9, 'proposed: derivative gain into Compensator D'),
        _gain(
            'proposed.ka',
            0.0,
            'Pa/(m/s^2)',
            1e9,
            'proposed: acceleration feedback at the pressure node (step 3 of 3.2)',
        ),
        Param(
            'proposed.integral_band',
            float,
            0.0,
            'm',
            'proposed: while holding a target, the integrator stops inside this |e| (a few '
            'encoder counts): integral action against stiction hunts, the mover slipping '
            'past the target each time the integral breaks it away; 0 = always integrate '
            '(the paper), chosen by calibrate',
            0.0,
            1.0e-5,
            read_only=False,
        ),
        # --- tracking (the paper's future work): feed-forward and limits ---
        _gain(
            'tracking.velocity_gain',
            0.0,
            'V/(m/s)',
            1e6,
            'tracking feed-forward: valve voltage per reference velocity, identified open loop '
            'by calibrate (sinusoids of 0.25-20 Hz); 0: none',
        ),
        _gain(
            'tracking.creep_gain',
            0.0,
            'V/m',
            1e6,
            'tracking feed-forward: valve voltage per metre of the reference beyond its '
            'low-passed self (the muscles are stiffer to a motion than to a static offset: '
            'rubber creep); identified with the velocity gain; 0: none',
        ),
        Param(
            'tracking.creep_time',
            float,
            0.2,
            's',
            'time constant of that low-pass (the creep relaxation), identified with it',
            1e-3,
            100.0,
            read_only=False,
        ),
        Param(
            'tracking.acceleration_gain',
            float,
            0.0,
            'V/(m/s^2)',
            'tracking feed-forward: valve voltage per reference acceleration (measured with '
            'the velocity gain); 0: none',
            -1e4,
            1e4,
            read_only=False,
        ),
        _gain(
            'tracking.max_velocity', 0.01, 'm/s', 1.0, 'a trajectory faster than this is refused'
        ),
        _gain(
            'tracking.max_acceleration',
            0.2,
            'm/s^2',
            100.0,
            'a trajectory accelerating more than this is refused',
        ),
        _gain(
            'tracking.max_jerk',
            10.0,
            'm/s^3',
            1e5,
            'point-to-point and ramp corners are limited to this jerk',
        ),
        _gain('tracking.max_duration', 600.0, 's', 86400.0, 'a longer trajectory is refused'),
        Param(
            'tracking.ka_scale',
            float,
            0.5,
            '',
            'factor on proposed.ka while tracking (chosen by calibrate\'s tracking trials: '
            'the sliding mover takes less acceleration feedback than the stuck one)',
            0.0,
            1.0,
            read_only=False,
        ),
        Param(
            'tracking.kd_scale',
            float,
            1.0,
            '',
            'factor on proposed.kd while tracking (chosen by calibrate\'s tracking trials: '
            'with a command delay the sliding mover may take less derivative feedback)',
            0.0,
            1.0,
            read_only=False,
        ),
        Param(
            'tracking.ki_scale',
            float,
            1.0,
            '',
            'factor on proposed.ki while tracking (chosen by calibrate\'s tracking trials: '
            'the integral takes up the friction each reversal of the reference flips)',
            0.0,
            10.0,
            read_only=False,
        ),
        # --- the measured relations (section 3.2) ---
        Param(
            'tables.feedforward_position',
            list,
            REQUIRED,
            'm',
            'S (Fig. 5a inverted): positions, increasing',
            min_len=2,
            read_only=False,
        ),
        Param(
            'tables.feedforward_voltage',
            list,
            REQUIRED,
            'V',
            'S: the voltage at each position, increasing',
            min_len=2,
            read_only=False,
        ),
        Param(
            'tables.cpv_gain',
            float,
            ABSENT,
            'V/Pa',
            'C_PV (Fig. 13) as a gain; or give the cpv_pressure/cpv_voltage table',
            1e-9,
            1e-2,
            read_only=False,
        ),
        Param(
            'tables.cpv_pressure',
            list,
            ABSENT,
            'Pa',
            'C_PV as a table: P1-P2, increasing',
            min_len=2,
            read_only=False,
        ),
        Param(
            'tables.cpv_voltage',
            list,
            ABSENT,
            'V',
            'C_PV as a table: u at each P1-P2',
            min_len=2,
            read_only=False,
        ),
        Param(
            'tables.compensator_band',
            float,
            ABSENT,
            'm',
            'Compensator D (eq. 4): the inner band '
            '(0.0001 mm); or give the compensator_input/output table',
            1e-12,
            1e-3,
            read_only=False,
        ),
        Param(
            'tables.compensator_slope',
            float,
            ABSENT,
            'Pa/m',
            'D: outer slope (0.4 MPa/mm)',
            1e3,
            1e12,
            read_only=False,
        ),
        Param(
            'tables.compensator_step',
            float,
            ABSENT,
            'Pa',
            'D: the dead-zone step (0.002 MPa)',
            0.0,
            1e6,
            read_only=False,
        ),
        Param(
            'tables.compensator_span',
            float,
            1.0e-3,
            'm',
            'D: end of the table (linear beyond)',
            1e-5,
            1e-1,
            read_only=False,
        ),
        Param(
            'tables.compensator_input',
            list,
            ABSENT,
            'm',
            'D as a table on |y| >= 0, from 0',
            min_len=2,
            read_only=False,
        ),
        Param(
            'tables.compensator_output',
            list,
            ABSENT,
            'Pa',
            'D as a table: P1-P2 at each input, from 0',
            min_len=2,
            read_only=False,
        ),
    ),
    free_prefixes=('provenance.',),
)

DYNAMIC_PREFIXES = ('pid.', 'proposed.', 'tables.', 'tracking.')
