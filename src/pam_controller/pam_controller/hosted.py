"""The paper's controller hosted inside the node that owns the I/O (rclpy for its interface).

Registered as the hosted controller ``paper`` (entry-point group
``pam.hosted_controllers``, see pam_common.hosting): sim_node and
driver_node with ``controller:=hosted`` call ``on_sample`` in their own
sample loop, at the plant's or board's rate, and send the command at once.
Users see the same interface as with controller_node (/pam/target,
``move_to``, /pam/controller_state, ``~/clear_fault``, run-time gains as
``hosted.<name>`` parameters of the host, diagnostics); what they send is
queued to the loop thread without a lock (pam_controller.interface).
"""

from __future__ import annotations

import numpy as np
from rclpy.parameter import Parameter

from pam_common.hosting import CompiledLaw, HostedController
from pam_common.node import descriptor
from pam_common.schema import read_parameter_file

from . import core
from .config import ConfigError, check_design_rate, default_config_file, load_config_dict
from .goals import goal_arrays, goal_monitor
from .interface import ControllerInterface, controller_values
from .loop import ControllerLoop
from .schema import CONTROLLER_SCHEMA, DYNAMIC_PREFIXES, NODE_ONLY
from .settle import SettleWindow
from .trajectory import idle_trajectory_arrays, trajectory_after_step, trajectory_before_step

PREFIX = 'hosted.'
# the state's entries in pam_common.blocks.PARTS order (what parts() writes)
PART_INDEX = np.array(
    [core.K_PHASE, core.K_TARGET, core.K_ERROR, core.K_U_FF, core.K_U_FB, core.K_P_PD, core.K_P_I]
    + [core.K_P_A],
    dtype=np.int64,
)


class PaperController(HostedController):
    def __init__(self, node, sample_rate: float, config_file: str = '', variant: str = ''):
        source = config_file or str(default_config_file(sample_rate))
        values = controller_values(read_parameter_file(source, 'controller_node'), source)
        values.pop('config_file', None)
        if variant:
            values['variant'] = variant
        # the run-time tunables become parameters of the host, 'hosted.<name>'
        overrides = getattr(node, '_parameter_overrides', {}) or {}
        for p in CONTROLLER_SCHEMA:
            if p.name.startswith(DYNAMIC_PREFIXES) and values.get(p.name) is not None:
                value = values[p.name]
                if p.type is list:
                    value = [float(v) for v in value]
                elif p.type is float:
                    value = float(value)
                    given = overrides.get(PREFIX + p.name)
                    if given is not None and given.type_ == Parameter.Type.INTEGER:
                        # -p hosted.proposed.kp:=4 meant 4.0
                        overrides[PREFIX + p.name] = Parameter(
                            PREFIX + p.name, Parameter.Type.DOUBLE, float(given.value)
                        )
                node.declare_parameter(PREFIX + p.name, value, descriptor(p))
                if PREFIX + p.name in overrides:
                    values[p.name] = node.get_parameter(PREFIX + p.name).value
        bad = [
            n[len(PREFIX) :]
            for n in overrides
            if n.startswith(PREFIX)
            and not (
                n[len(PREFIX) :] in CONTROLLER_SCHEMA
                and n[len(PREFIX) :].startswith(DYNAMIC_PREFIXES)
            )
        ]
        if bad:
            raise ConfigError(CONTROLLER_SCHEMA.unknown_message(bad, 'hosted: '))
        try:
            validated = CONTROLLER_SCHEMA.validate(values)
        except ValueError as exc:
            raise ConfigError(f'{source}: {exc}') from None
        config = load_config_dict(
            {k: v for k, v in validated.items() if v is not None and k not in NODE_ONLY}
        )
        allow = node.has_parameter('allow_other_rate') and bool(
            node.get_parameter('allow_other_rate').value
        )
        check_design_rate(node, config, sample_rate, allow)
        self.loop = ControllerLoop(config, 1.0 / sample_rate)
        self.ui = ControllerInterface(
            node, self.loop, sample_rate, validated, hosted=True, prefix=PREFIX
        )
        self.safe_voltage = config.safe_voltage
        self.variant = config.variant
        self.source = source
        idle = SettleWindow(1)
        self.no_goal = (*goal_arrays(False, 0, 0.0), idle.ints, idle.floats)
        self.no_trajectory = idle_trajectory_arrays()

    def on_sample(self, stamp_ns: int, position: float):
        self.ui.drain()
        return self.loop.on_sample(stamp_ns, position)

    def parts(self, out) -> None:
        out[:] = self.loop.ctrl.state[PART_INDEX]

    def prepare_compiled(self):
        self.ui.drain()
        until = self.loop.compiled_until()
        ctrl, goal, run = self.loop.ctrl, self.loop.goal, self.loop.trajectory
        monitored = (
            (goal.ints, goal.floats, goal.window.ints, goal.window.floats)
            if goal is not None
            else self.no_goal
        )
        # read afresh every time: a re-configuration replaces the arrays
        law = CompiledLaw(
            core.step,
            ctrl._cfg,
            ctrl.state,
            tuple(ctrl._tables),
            PART_INDEX,
            core.K_PHASE,
            core.K_RECOVERIES,
            core.K_SATURATED,
            goal_monitor,
            monitored,
            trajectory_before_step,
            trajectory_after_step,
            run.kernel_arrays() if run is not None else self.no_trajectory,
        )
        return law, until

    def after_compiled(self, n, last_stamp_ns, phase_before, saturated) -> None:
        self.loop.after_compiled(n, last_stamp_ns, phase_before, saturated)

    def set_attention(self, raise_flag) -> None:
        self.ui.attention = raise_flag

    def publish_state(self, header, position: float) -> None:
        self.ui.publish_state(header, position)

    def fault(self, message: str) -> None:
        self.loop.fault(message)

    @property
    def faulted(self) -> bool:
        return self.loop.ctrl.phase == core.PHASE_FAULT

    @property
    def moving(self) -> bool:
        return self.loop.ctrl.moving

    def set_host_clear_fault(self, clear) -> None:
        self.ui.host_clear_fault = clear

    def diagnostics(self, extra=None):
        return self.ui.diagnostics(extra)
