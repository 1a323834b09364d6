"""The parameters of sim_node, in one place (pam_common.schema), no rclpy.

The plant.* parameters come from the plant's own table (params.SPECS: unit,
physical range, description) with config/plant.yaml's values as defaults.
"""

from __future__ import annotations

import functools

from pam_common.hosting import host_params
from pam_common.schema import Param, Schema

from .params import SPECS, PlantParams

NODE_PARAMS = (
    Param(
        'rate',
        float,
        1000.0,
        'Hz',
        'sample rate of /pam/encoder and /pam/pressure_*',
        1.0,
        20000.0,
    ),
    Param(
        'clock_mode',
        str,
        'lockstep',
        '',
        'lockstep: publishes /clock, computes the next '
        'sample once the answer came; realtime: paced by the wall clock',
        choices=('lockstep', 'realtime'),
    ),
    Param(
        'command_hold_after',
        int,
        3,
        'samples',
        'external: once this many samples have gone without a newer answer, the valve '
        'takes the last command\'s hold voltage (ValveCommand.hold_voltage: the law\'s '
        'feed-forward and integral) instead of that one answer; 0: the last command holds',
        0,
        100000,
    ),
    Param(
        'lockstep_timeout',
        float,
        0.5,
        's',
        'lockstep: wall time to wait for the answer to a sample before stepping on (counted)',
        0.001,
        60.0,
        read_only=False,
    ),
    # below the publishers' history (PAM_QOS, 1000): a reliable writer keeps only
    # that many samples for a reader that has not taken them yet
    Param(
        'lockstep_max_lead',
        int,
        500,
        'samples',
        'lockstep: how far the sim may run ahead '
        'of a recorder that reports its progress on /pam/recorder/progress (0: never wait); '
        'keep it below the topics\' history depth (1000)',
        0,
        1000000,
    ),
    Param(
        'recorder_timeout',
        float,
        5.0,
        's',
        'lockstep: wall time to wait for the recorder before stepping on',
        0.01,
        600.0,
    ),
    Param(
        'clock_rate',
        float,
        100.0,
        'Hz',
        'lockstep: /clock messages per second of sim time at most (0: one per sample); '
        'the other nodes\' timers tick at this resolution, samples and commands carry '
        'their exact stamps',
        0.0,
        1.0e6,
    ),
    Param('seed', int, 1, '', 'noise seed of the first run', 0, 2**62),
    Param(
        'initial_position',
        float,
        1.0e-6,
        'm',
        'mover position at start (paper: 1 um)',
        -0.01,
        0.01,
    ),
    Param('frame_id', str, 'pam_encoder', '', 'frame of the encoder samples'),
    Param(
        'lockstep_speed',
        float,
        10.0,
        'x real time',
        'hosted lockstep: the most sim time per '
        'wall time (0: no limit), so the runner\'s stamped messages come first',
        0.0,
        1.0e6,
    ),
    Param(
        'spin_wait',
        float,
        0.0,
        's',
        'realtime: spend the last part of each wait spinning '
        'instead of sleeping (sleep wakes 50-100 us late here; spinning costs a core)',
        0.0,
        0.01,
    ),
    Param(
        'hosted_loop',
        str,
        'compiled',
        '',
        'hosted realtime: compiled: the wait, the plant and the control law in one numba '
        'function off the interpreter lock (pam_sim.compiled_loop), Python only where a '
        'request or a stamped target needs it (trajectories stay in it); interpreted: every '
        'sample in Python',
        choices=('compiled', 'interpreted'),
    ),
    Param(
        'plant_file',
        str,
        '',
        '',
        'YAML file with the plant parameters; empty: the plant.* parameters',
    ),
)


@functools.lru_cache(maxsize=1)
def sim_schema() -> Schema:
    defaults = PlantParams.default().as_dict()
    plant = tuple(
        Param(f'plant.{s.name}', float, defaults[s.name], s.unit, s.description, s.low, s.high)
        for s in SPECS
    )
    return Schema('sim_node', NODE_PARAMS + host_params() + plant, free_prefixes=('hosted.',))
