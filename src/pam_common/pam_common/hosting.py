"""A controller hosted inside the node that owns the I/O (ros2_control's idea), no rclpy.

The sim and the driver run the real-time loop themselves and call a
controller on every sample, in their own loop thread, with no topic in
between. They depend on this interface only: the controller is found by
name through the Python entry-point group ``pam.hosted_controllers`` (what
pluginlib does for ros2_control), so pam_sim and pam_driver import nothing
of pam_controller.

Threading contract: ``on_sample`` runs in the host's loop thread and never
blocks; everything that comes from users (targets, goals, parameters,
services) arrives in the executor thread, and the controller hands it to
the loop through a lock-free queue that ``on_sample`` drains.
"""

from __future__ import annotations

import abc
import threading
import time
from dataclasses import dataclass
from importlib.metadata import entry_points

import numpy as np

from . import realtime
from .blocks import (
    PARTS,
    RF_P1,
    RF_P2,
    RF_PARTS,
    RF_POSITION,
    RF_VOLTAGE,
    RI_COUNTS,
    RI_SEQ,
    RI_STAMP,
    BlockBuilder,
)
from .schema import Param

__all__ = [
    'GROUP',
    'PARTS',
    'CompiledLaw',
    'HostedOutlet',
    'HostedController',
    'available',
    'host_params',
    'load',
    'start_hosted',
]

GROUP = 'pam.hosted_controllers'


@dataclass
class CompiledLaw:
    """A control law a host's compiled loop calls without the interpreter:
    ``u = step(cfg, state, x, *tables)``, a numba function, and the indices
    of ``state`` the host reads (``parts``: PARTS order); after every step the
    loop calls ``monitor(*monitor_arrays, state)`` (a numba function: a goal's
    settle window), which returns 1 when the host must hand over to Python.
    Around every step, ``before(*reference_arrays, cfg, state, tables[0],
    tables[1])`` and, after the monitor, ``after(...)`` with the same
    arguments (numba functions: a trajectory's reference for the sample, then
    its figures; ``after`` returns 1 when the host must hand over)."""

    step: object
    cfg: object
    state: object
    tables: tuple
    part_index: object
    phase_index: int
    watch_index: int  # a count whose change the host reports at once (knock recoveries)
    saturated_index: int
    monitor: object
    monitor_arrays: tuple
    before: object
    after: object
    reference_arrays: tuple

    def kernel_args(self) -> tuple:
        """The law as a host kernel takes it, in this order: step, cfg, state, the six
        tables, part_index, phase_index, watch_index, saturated_index, monitor, the
        four monitor arrays, before, after and the three reference arrays
        (pam_sim.compiled_loop, pam_driver.compiled_link)."""
        return (
            self.step,
            self.cfg,
            self.state,
            *self.tables,
            self.part_index,
            self.phase_index,
            self.watch_index,
            self.saturated_index,
            self.monitor,
            *self.monitor_arrays,
            self.before,
            self.after,
            *self.reference_arrays,
        )

    def copy(self) -> CompiledLaw:
        return CompiledLaw(
            self.step,
            self.cfg.copy(),
            self.state.copy(),
            tuple(t.copy() for t in self.tables),
            self.part_index,
            self.phase_index,
            self.watch_index,
            self.saturated_index,
            self.monitor,
            tuple(a.copy() for a in self.monitor_arrays),
            self.before,
            self.after,
            tuple(a.copy() for a in self.reference_arrays),
        )


class HostedController(abc.ABC):
    """What a host calls. Construct with (node, sample_rate, config_file, variant)."""

    safe_voltage: float = 0.0
    variant: str = ''

    @abc.abstractmethod
    def on_sample(self, stamp_ns: int, position: float) -> float | None:
        """The command [V] answering this sample, or None for a stale sample."""

    @abc.abstractmethod
    def parts(self, out) -> None:
        """Write the loop's parts of the last sample into ``out`` (a float array, PARTS order)."""

    @abc.abstractmethod
    def publish_state(self, header, position: float) -> None:
        """Publish /pam/controller_state for the last sample (the host decimates)."""

    @abc.abstractmethod
    def fault(self, message: str) -> None:
        """Latch FAULT from the host (e.g. its source of samples went silent while moving)."""

    @property
    @abc.abstractmethod
    def moving(self) -> bool:
        """True while a motion is under way (a gap in the samples is then a fault)."""

    @property
    @abc.abstractmethod
    def faulted(self) -> bool:
        """True while FAULT is latched (the host faults it once, not every sample)."""

    @abc.abstractmethod
    def set_host_clear_fault(self, clear) -> None:
        """The host's own fault latch joins the controller's ``~/clear_fault``.

        One node has one ``~/clear_fault``: the hosted controller's. ``clear()``
        is called first on every request and returns (cleared, message): False
        keeps both faults with the host's reason; a host with no latched fault
        returns (True, '')."""

    # --- a compiled loop (optional: a controller without it runs in the interpreted loop) ---
    def prepare_compiled(self) -> tuple[CompiledLaw, int] | None:
        """Apply what users sent, then (the law, the first sample stamp [ns] the
        compiled loop must leave to ``on_sample``: a target due at it), or None
        where only ``on_sample`` may answer (a controller with no compiled law)."""
        return None

    def after_compiled(
        self, n: int, last_stamp_ns: int, phase_before: float | None, saturated: int
    ) -> None:
        """The bookkeeping of ``n`` samples the compiled loop answered; ``phase_before``:
        the phase before the last one when it changed it (or a watched count), else None."""
        raise NotImplementedError

    def set_attention(self, raise_flag) -> None:
        """``raise_flag()`` is called (from any thread) when a user's request is queued,
        so that a compiled loop returns to apply it."""
        return None


class HostedOutlet:
    """What a host publishes of its hosted loop, one definition for sim_node and
    driver_node: every sample into SampleBlocks on /pam/samples, and every
    ``live_every``-th sample on the live topics (``publish_live(stamp_ns, seq,
    counts, p1, p2)``, the host's, returns the EncoderSample it sent) with the
    controller's state. Fed sample by sample from the loop thread (``sample``),
    or in rows (``rows``: a SampleRing's, from a thread of its own that
    ``start_ring`` runs, so that a compiled loop never waits for a publish)."""

    def __init__(self, controller, block: BlockBuilder, live_every: int, pub_block, publish_live):
        self.controller, self.block, self.live_every = controller, block, int(live_every)
        self.pub_block, self.publish_live = pub_block, publish_live
        self.thread = None

    def sample(self, seq, stamp_ns, counts, position, p1, p2, voltage, latency) -> None:
        block = self.block.record(
            self.controller, seq, stamp_ns, counts, position, p1, p2, voltage, latency
        )
        if block is not None:
            self.pub_block.publish(block)
        if seq % self.live_every == 0:
            msg = self.publish_live(stamp_ns, seq, counts, p1, p2)
            self.controller.publish_state(msg.header, position)

    def rows(self, ints, floats, latency) -> None:
        """Consecutive samples as SampleRing rows, ``latency`` per row [s]."""
        seq = ints[:, RI_SEQ]
        for block in self.block.add_rows(
            seq,
            ints[:, RI_STAMP],
            ints[:, RI_COUNTS],
            floats[:, RF_POSITION],
            floats[:, RF_P1],
            floats[:, RF_P2],
            floats[:, RF_VOLTAGE],
            floats[:, RF_PARTS:],
            latency,
        ):
            self.pub_block.publish(block)
        for i in np.flatnonzero(seq % self.live_every == 0):
            msg = self.publish_live(
                int(ints[i, RI_STAMP]),
                int(seq[i]),
                int(ints[i, RI_COUNTS]),
                float(floats[i, RF_P1]),
                float(floats[i, RF_P2]),
            )
            self.controller.publish_state(msg.header, float(floats[i, RF_POSITION]))

    def start_ring(self, take, period: float, running) -> None:
        """Publish what ``take()`` hands out (it calls ``rows`` itself) every
        block or live period, in a normal thread, while ``running()``."""

        def loop():
            while running():
                time.sleep(min(self.block.size, self.live_every) * period)
                try:
                    take()
                except Exception:  # the context went down under us at shutdown
                    if running():
                        raise
                    return

        self.thread = threading.Thread(target=loop, name='hosted_outlet', daemon=True)
        self.thread.start()

    def flush(self) -> None:
        """The last, partly filled block (at shutdown)."""
        tail = self.block.take()
        if tail is not None:
            self.pub_block.publish(tail)


def compiled_law_or_warn(controller, logger):
    """The hosted controller's compiled law, or None with the warning that the
    interpreted loop runs (a controller that offers none)."""
    prepared = controller.prepare_compiled()
    if prepared is None:
        logger.warn(
            f'hosted_loop compiled: the hosted controller {type(controller).__name__} '
            'offers no compiled law; the interpreted loop runs'
        )
        return None
    return prepared[0]


def available() -> list[str]:
    return sorted(ep.name for ep in entry_points(group=GROUP))


def load(name: str):
    """The hosted-controller class registered under ``name``; ValueError if none is."""
    found = [ep for ep in entry_points(group=GROUP) if ep.name == name]
    if not found:
        raise ValueError(
            f'no hosted controller {name!r} is installed (entry-point group '
            f'{GROUP}; installed: {available() or "none"}): install pam_controller'
        )
    return found[0].load()


def host_params() -> tuple:
    """The parameters of a node that executes valve commands and may host the
    controller (sim_node, driver_node): one definition for both schemas."""
    return (
        Param(
            'controller',
            str,
            'external',
            '',
            'external: controller_node answers over the '
            'topics; hosted: the controller runs inside this node\'s sample loop',
            choices=('external', 'hosted'),
        ),
        Param(
            'hosted_controller',
            str,
            'paper',
            '',
            'hosted: the controller\'s name in the entry-point group pam.hosted_controllers',
        ),
        Param(
            'variant',
            str,
            '',
            '',
            'hosted: the controller variant (empty: the file\'s)',
            choices=('', 'proposed', 'pid', 'proposed_linear_d'),
        ),
        Param(
            'controller_config',
            str,
            '',
            '',
            'hosted: the controller file (empty: the installed design for rate, else the '
            "fastest installed design below it)",
        ),
        Param(
            'allow_other_rate',
            bool,
            False,
            '',
            'hosted: run a controller file at a rate below the rates it was designed for '
            '(its design_rates), with a warning, instead of refusing to start (faster '
            'than designed it runs, said on the log)',
        ),
        Param(
            'block_period',
            float,
            0.01,
            's',
            'hosted: a SampleBlock on /pam/samples this often',
            1.0e-4,
            1.0,
        ),
        Param(
            'live_rate',
            float,
            100.0,
            'Hz',
            'hosted: the rate of the per-sample topics '
            '(/pam/encoder, pressures, controller state, /clock) for live viewers; every '
            'sample is in the blocks on /pam/samples',
            1.0,
            20000.0,
        ),
        Param(
            'command_source',
            str,
            '',
            '',
            'external: the only source (ValveCommand.source) '
            'the valve takes commands from; empty: the first that claims it',
        ),
        Param(
            'owner_timeout',
            float,
            1.0,
            's',
            'external: an owner silent this long gives the valve up',
            0.01,
            3600.0,
        ),
        Param(
            'command_max_age',
            float,
            0.02,
            's',
            'external: a command answering a sample older than this is refused as stale',
            1.0e-4,
            10.0,
        ),
        # real time: the loop thread (and the command path) as ros2_control's update thread
        *realtime.params(),
    )


def start_hosted(node, rate: float, params: dict, frame_id: str):
    """What a host node needs to run the controller in its loop, from its
    host_params(): (the controller, the block builder, live decimation)."""
    controller = load(params['hosted_controller'])(
        node, rate, params['controller_config'], params['variant']
    )
    block = BlockBuilder(max(1, round(params['block_period'] * rate)), 1.0 / rate, frame_id)
    block.variant = controller.variant
    live_every = max(1, round(rate / min(params['live_rate'], rate)))
    return controller, block, live_every
