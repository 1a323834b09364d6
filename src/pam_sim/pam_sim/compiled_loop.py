"""The hosted real-time loop compiled and off the interpreter lock (no rclpy).

In Python, every sample of a hosted 10 kHz loop waits for the interpreter
lock, which the executor thread holds for up to the 0.2 ms switch interval;
that alone kept 2 % of the samples late (docs/realtime.md). Here the wait
(``clock_nanosleep`` to the absolute due time), the plant's step, the
sensors and the control law run in one numba function that releases the
lock (``nogil``), so the loop thread, under SCHED_FIFO, wakes and answers
whatever the Python threads do. Every sample goes into a ring that a
normal thread turns into SampleBlocks and live topics.

The kernel computes the samples that need nothing but the plant and the
law, and returns to Python when Python has something to do: a user's
request (the host raises ``flags[ATTENTION]``), a target due at a stamp, a
reset, a change of phase (the switch, a trip), a knock recovered, a goal
ended (the law's ``monitor``), a trajectory's hold ended (the law's
``after``; its reference for each sample is the law's ``before``), or
``flags[STOP]``. It
calls the same kernels in the same order as pam_sim.loop.SimLoop.sample, so
a run gives the same numbers sample for sample (tests/test_compiled_loop.py).

The control law comes from the hosted controller (``compiled_law()`` of
pam_common.hosting), as a numba function and its arrays: pam_sim imports
nothing of pam_controller.
"""

from __future__ import annotations

import time

import numba
import numpy as np

from pam_common.blocks import (
    N_PARTS,
    RF_P1,
    RF_P2,
    RF_PARTS,
    RF_POSITION,
    RF_VOLTAGE,
    RI_COUNTS,
    RI_DUE,
    RI_READY,
    RI_SEQ,
    RI_STAMP,
    RI_WAKE,
    SampleRing,
)
from pam_common.compiled_os import monotonic_ns, sleep_until_ns

from . import model
from .loop import SimLoop
from .plant import Plant

# flags the other threads raise
ATTENTION, STOP = 0, 1
# what the kernel reports beside its count of samples
OUT_PHASE_BEFORE, OUT_SATURATED, OUT_CHANGED = 0, 1, 2


# Compiled afresh in every process (about 2 s at start-up), never cached: it takes the
# law's kernels as arguments, and numba keys a cached overload on the dispatcher
# objects, which differ in every process (numba/numba#2956). Cached, every start
# compiled again all the same and appended an overload to the index, whose next
# rewrite could fail (ReferenceError: underlying object has vanished) and end the node.
@numba.njit(nogil=True, cache=False)
def run_samples(
    p,
    st,
    rng,
    n_steps,
    resolution,
    hold,
    law,
    cfg,
    cs,
    t0,
    t1,
    t2,
    t3,
    t4,
    t5,
    part_index,
    phase_k,
    watch_k,
    saturated_k,
    monitor,
    m0,
    m1,
    m2,
    m3,
    before,
    after,
    r0,
    r1,
    r2,
    sequence,
    epoch_ns,
    index0,
    period_ns,
    due0_ns,
    stop_stamp_ns,
    n_max,
    realtime,
    flags,
    ring_i,
    ring_f,
    head,
    out,
    ts,
):
    """Compute up to ``n_max`` samples from sample index ``index0`` (stamp
    ``epoch_ns + index * period_ns``, due at ``due0_ns + index * period_ns``
    on CLOCK_MONOTONIC when ``realtime``); ``sequence``: the last sample's.
    Stops before a sample stamped ``stop_stamp_ns`` or later, when a flag
    is raised, after a sample whose phase or ``cs[watch_k]`` changed
    (``out[OUT_PHASE_BEFORE]``: the phase before it) and after one that made
    ``monitor(m0, m1, m2, m3, cs)`` return non-zero (a goal ended). ``hold[0]``: the command
    held since the last sample. Returns the number of samples computed."""
    size = ring_i.shape[0]
    n = 0
    while n < n_max:
        if flags[ATTENTION] != 0 or flags[STOP] != 0:
            break
        index = index0 + n
        stamp = epoch_ns + index * period_ns
        if stamp >= stop_stamp_ns:
            break
        due = due0_ns + index * period_ns
        wake = 0
        if realtime:
            wake = monotonic_ns(ts)
            if wake < due:
                sleep_until_ns(ts, due)
                wake = monotonic_ns(ts)
        # pam_sim.loop.SimLoop.sample, in its order
        if sequence > 0:
            model.advance(p, st, rng, hold[0], n_steps)
        sequence += 1
        counts = model.encoder_counts(p, st)
        p1 = model.measure_pressure(p, st, rng, 1)
        p2 = model.measure_pressure(p, st, rng, 2)
        x = counts * resolution
        before(r0, r1, r2, cfg, cs, t0, t1)  # a trajectory's reference for this sample
        was, watched = cs[phase_k], cs[watch_k]
        u = law(cfg, cs, x, t0, t1, t2, t3, t4, t5)
        hold[0] = u
        ready = monotonic_ns(ts) if realtime else 0
        row = head[0] % size
        ring_i[row, RI_SEQ] = sequence
        ring_i[row, RI_STAMP] = stamp
        ring_i[row, RI_COUNTS] = counts
        ring_i[row, RI_DUE] = due
        ring_i[row, RI_WAKE] = wake
        ring_i[row, RI_READY] = ready
        ring_f[row, RF_POSITION] = x
        ring_f[row, RF_P1] = p1
        ring_f[row, RF_P2] = p2
        ring_f[row, RF_VOLTAGE] = u
        if cs[saturated_k] > 0.5:
            out[OUT_SATURATED] += 1
        ended = monitor(m0, m1, m2, m3, cs)  # a goal's sample, after the step
        ended |= after(r0, r1, r2, cfg, cs, t0, t1)  # a trajectory's
        # the parts as the interpreted host reads them: after the sample's bookkeeping
        # (at a reference's end the positioning feed-forward has taken over)
        for j in range(N_PARTS):
            ring_f[row, RF_PARTS + j] = cs[part_index[j]]
        head[0] += 1
        n += 1
        if cs[phase_k] != was or cs[watch_k] != watched:
            out[OUT_PHASE_BEFORE] = was
            out[OUT_CHANGED] = 1.0
            break
        if ended != 0:
            break
    return n


class CompiledHostedLoop:
    """The kernel's arguments for one SimLoop and its hosted controller: what
    changes between calls (the law's arrays after a re-configuration, the
    sequence) is read afresh on every call."""

    def __init__(self, sim, ring: SampleRing, realtime: bool):
        self.sim, self.ring, self.realtime = sim, ring, realtime
        self.flags = np.zeros(2, dtype=np.int64)
        self.out = np.zeros(3)
        self.hold = np.zeros(1)
        self.ts = np.zeros(2, dtype=np.int64)

    @property
    def stopped_on_change(self) -> bool:
        """The last run stopped after a sample that changed the phase or the watched count."""
        return bool(self.out[OUT_CHANGED])

    def run(
        self,
        law,
        epoch_ns: int,
        index0: int,
        due0_ns: int,
        stop_stamp_ns: int,
        n_max: int,
    ) -> int:
        sim, plant, ring = self.sim, self.sim.plant, self.ring
        self.hold[0] = sim.command
        self.out[:] = 0.0
        n = run_samples(
            plant._p,
            plant.state,
            plant.rng,
            plant._n,
            plant.params.encoder_resolution,
            self.hold,
            *law.kernel_args(),
            sim.sequence,
            epoch_ns,
            index0,
            sim.period_ns,
            due0_ns,
            stop_stamp_ns,
            n_max,
            self.realtime,
            self.flags,
            ring.ints,
            ring.floats,
            ring.head,
            self.out,
            self.ts,
        )
        if n:
            last = ring.ints[(int(ring.head[0]) - 1) % ring.ints.shape[0]]
            sim.sequence = int(last[RI_SEQ])
            sim.time_ns = int(last[RI_STAMP])
            sim.counts = int(last[RI_COUNTS])
            row = ring.floats[(int(ring.head[0]) - 1) % ring.ints.shape[0]]
            sim.p1, sim.p2 = float(row[RF_P1]), float(row[RF_P2])
            sim.command = float(self.hold[0])
        return n

    def serve(
        self,
        controller,
        epoch_ns: int,
        due0_ns: int,
        keep_going=lambda: True,
        index: int = 0,
        end_index: int = 2**62,
    ) -> int:
        """Answer samples from ``index`` on while ``keep_going()``: in the kernel where
        the law alone answers, one in Python (``sim.sample``) where the controller or a
        reset needs it (a target due at its stamp). Sample k is
        stamped ``epoch_ns + k * period`` and, in real time, due at ``due0_ns + k *
        period`` on CLOCK_MONOTONIC. Returns the next sample's index."""
        sim, flags, period_ns = self.sim, self.flags, self.sim.period_ns
        n_max = max(1, round(1e9 / period_ns))  # back to Python at least every second
        parts = np.zeros(N_PARTS)
        resolution = sim.plant.params.encoder_resolution
        while index < end_index and keep_going() and not flags[STOP]:
            flags[ATTENTION] = 0  # before the drain: a request after it stops the kernel
            prepared = controller.prepare_compiled()
            stamp = epoch_ns + index * period_ns
            reset = sim.pending_reset
            stop = reset[0] if reset is not None else 2**63 - 1
            if prepared is not None:
                law, until = prepared
                stop = min(stop, until)
                if stamp < stop:
                    n = self.run(
                        law, epoch_ns, index, due0_ns, stop, min(n_max, end_index - index)
                    )
                    index += n
                    if n:
                        controller.after_compiled(
                            n,
                            sim.time_ns,
                            self.out[OUT_PHASE_BEFORE] if self.stopped_on_change else None,
                            int(self.out[OUT_SATURATED]),
                        )
                    if n or flags[ATTENTION] or flags[STOP]:
                        continue
            due_ns = wake = ready = 0
            if self.realtime:
                due_ns = due0_ns + index * period_ns
                now = time.monotonic_ns()
                if now < due_ns:
                    time.sleep((due_ns - now) * 1e-9)
                wake = time.monotonic_ns()
            u = sim.sample(stamp)
            if self.realtime:
                ready = time.monotonic_ns()
            controller.parts(parts)
            self.ring.write(
                (sim.sequence, stamp, sim.counts, due_ns, wake, ready),
                (
                    sim.counts * resolution,
                    sim.p1,
                    sim.p2,
                    sim.command if u is None else u,
                    *parts,
                ),
            )
            index += 1
        return index


def warm_up(sim, law) -> None:
    """Load the kernel now (numba's cache), not in somebody's real-time loop: two
    samples on a scratch plant and a copy of the law."""
    scratch = SimLoop(Plant(sim.plant.params, sim.plant.period), sim.period_ns)
    loop = CompiledHostedLoop(scratch, SampleRing(4), realtime=False)
    loop.run(law.copy(), 0, 0, time.monotonic_ns(), 2**62, 2)
