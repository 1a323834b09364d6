"""The tracking protocol offline: the compiled sim and controller in one kernel,
no clock (a library of the tracking CLI, the design procedure and the tests);
the kernel is positioning's (offline.closed_loop), told the case as a program.

``run_case`` plays one case (pam_experiments.protocols.tracking: the approach
from home, the hold at the start, the reference, the hold at the end) with
the tracking controller ('track': pam_controller.core.track) or the
positioning controller fed a stream of targets ('stream'); ``run_protocol``
every case with the tracking controller, the PID baseline and the stream.
"""

from __future__ import annotations

import numpy as np

from pam_controller import core
from pam_controller.config import default_config_file, load_config
from pam_controller.trajectory import Limits, TrajectorySpec, build_reference
from pam_experiments.offline.closed_loop import (
    OP_END_TRACKING,
    OP_SET_TARGET,
    OP_TRACK,
    closed_loop,
    make_probe,
)
from pam_experiments.protocols.tracking import (
    CASES,
    HOME,
    PRE_HOLD,
    STREAM_RATE,
    TrackingResult,
    approach_spec,
    judge,
    start_of,
)
from pam_sim.params import steps_per_period


def program(ap, ref, n_pre: int, mode: str, stream_every: int):
    """The case as closed_loop's per-sample program: the approach tracked, its
    end, the hold; then the reference tracked ('track') or sent as a target every
    ``stream_every`` samples ('stream'); the end of it; the hold."""
    n_ap, n_ref = ap[0].size, ref.x.size
    n = n_pre + n_ref + ref.hold
    ops = np.zeros(n, dtype=np.int64)
    x, v, a = np.zeros(n), np.zeros(n), np.zeros(n)
    ops[:n_ap] = OP_TRACK
    x[:n_ap], v[:n_ap], a[:n_ap] = ap
    if n_ap:
        ops[n_ap] |= OP_END_TRACKING
    body = slice(n_pre, n_pre + n_ref)
    if mode == 'track':
        ops[body] |= OP_TRACK
        x[body], v[body], a[body] = ref.x, ref.v, ref.a
        if n_pre + n_ref < n:
            ops[n_pre + n_ref] |= OP_END_TRACKING
    else:
        streamed = np.arange(n_pre, n_pre + n_ref, stream_every)
        ops[streamed] |= OP_SET_TARGET
        x[streamed] = ref.x[streamed - n_pre]
        if n_pre + n_ref < n:
            ops[n_pre + n_ref] |= OP_SET_TARGET
            x[n_pre + n_ref] = ref.x[-1]
    return ops, x, v, a


def run_case(
    plant,
    config,
    case: str,
    spec: TrajectorySpec,
    rate: float,
    mode: str,
    seed=0,
    extra_delay: float = 0.0,
):
    """One case with one controller: mode 'track' or 'stream'; ``extra_delay``: the
    answer that many samples late (a fraction: that part of a period, as through
    the topics; offline.closed_loop.make_probe)."""
    period = 1.0 / rate
    start, limits = start_of(case, spec), Limits.of(config)
    ref = build_reference(spec, rate, start, limits)
    approach = approach_spec(start, limits)
    ap = build_reference(approach, rate, HOME, limits) if approach else None
    ap_x, ap_v, ap_a = (ap.x, ap.v, ap.a) if ap else (np.zeros(0),) * 3
    n_pre = ap_x.size + int(round(PRE_HOLD * rate))
    n = n_pre + ref.x.size + ref.hold
    x_meas, u = np.zeros(n), np.zeros(n)
    ops, rx, rv, ra = program(
        (ap_x, ap_v, ap_a), ref, n_pre, mode, max(1, int(round(rate / STREAM_RATE)))
    )
    _, _, _, phase, _, _ = closed_loop(
        plant.vector(), steps_per_period(plant, period), config.vector(period),
        *config.tables(), HOME, int(seed), n, 0.0, -1, ops, rx, rv, ra,
        make_probe(period, extra_delay), 0, 0, 0, np.zeros((1, 5)), x_meas, u,
    )  # fmt: skip
    before = np.concatenate([ap_x, np.full(n_pre - ap_x.size, start)])
    x_ref = np.concatenate([before, ref.x, np.full(ref.hold, ref.x[-1])])
    return judge(
        case, spec, rate, x_ref, x_meas, n_pre, ref.x.size, ref.lead_in,
        bool(phase == core.PHASE_FAULT),
    )  # fmt: skip


def run_protocol(
    plant, rate, config_file=None, cases=None, seed=0, extra_delay: float = 0.0
) -> list[TrackingResult]:
    tracking_cfg = load_config(config_file or default_config_file(rate), 'proposed')
    pid_cfg = load_config(config_file or default_config_file(rate), 'pid')
    out = []
    for case in cases or CASES:
        spec = CASES[case]
        for variant, cfg, mode in (
            ('tracking', tracking_cfg, 'track'),
            ('pid', pid_cfg, 'track'),
            ('positioning', tracking_cfg, 'stream'),
        ):
            r = run_case(plant, cfg, case, spec, rate, mode, seed, extra_delay)
            r.variant = variant
            out.append(r)
    return out
