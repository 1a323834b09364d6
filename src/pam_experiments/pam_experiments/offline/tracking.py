"""The tracking protocol offline: the compiled sim and controller in one kernel,
no clock (a library of the tracking CLI, the design procedure and the tests).

``run_case`` plays one case (pam_experiments.protocols.tracking: the approach
from home, the hold at the start, the reference, the hold at the end) with
the tracking controller ('track': pam_controller.core.track) or the
positioning controller fed a stream of targets ('stream'); ``run_protocol``
every case with the tracking controller, the PID baseline and the stream.
"""

from __future__ import annotations

import numba
import numpy as np

from pam_controller import core
from pam_controller.config import default_config_file, load_config
from pam_controller.trajectory import Limits, TrajectorySpec, build_reference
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
from pam_sim import model as plant_model
from pam_sim.params import steps_per_period


@numba.njit(cache=True)
def _run(
    p, n_sub, cfg, s_x, s_u, d_x, d_p, cpv_p, cpv_u, home, ap_x, ap_v, ap_a, ref_x, ref_v,
    ref_a, n_pre, n_hold, mode, stream_every, seed, x_meas, u_out,
):  # fmt: skip
    st = np.zeros(plant_model.N_STATE)
    rng = np.zeros(2, dtype=np.uint64)
    plant_model.reset(p, st, rng, home, 0.0, seed)
    cs = np.zeros(core.N_STATE)
    core.set_target(cfg, cs, home, s_x, s_u)
    n_ap = ap_x.shape[0]  # the approach from home to the start (tracked, not judged)
    n_ref = ref_x.shape[0]
    res = p[plant_model.ENC_RES]
    for k in range(n_pre + n_ref + n_hold):
        j = k - n_pre
        if k < n_ap:
            core.track(cfg, cs, ap_x[k], ap_v[k], ap_a[k], s_x, s_u)
        elif k == n_ap and n_ap > 0:
            core.end_tracking(cfg, cs, s_x, s_u)
        if 0 <= j < n_ref:
            if mode == 0:
                core.track(cfg, cs, ref_x[j], ref_v[j], ref_a[j], s_x, s_u)
            elif j % stream_every == 0:
                core.set_target(cfg, cs, ref_x[j], s_x, s_u)
        elif j == n_ref:
            if mode == 0:
                core.end_tracking(cfg, cs, s_x, s_u)
            else:
                core.set_target(cfg, cs, ref_x[n_ref - 1], s_x, s_u)
        x = plant_model.encoder_counts(p, st) * res
        u = core.step(cfg, cs, x, s_x, s_u, d_x, d_p, cpv_p, cpv_u)
        x_meas[k] = x
        u_out[k] = u
        plant_model.advance(p, st, rng, u, n_sub)
    return cs[core.K_PHASE]


def run_case(plant, config, case: str, spec: TrajectorySpec, rate: float, mode: str, seed=0):
    """One case with one controller: mode 'track' or 'stream'."""
    period = 1.0 / rate
    start, limits = start_of(case), Limits.of(config)
    ref = build_reference(spec, rate, start, limits)
    approach = approach_spec(start, limits)
    ap = build_reference(approach, rate, HOME, limits) if approach else None
    ap_x, ap_v, ap_a = (ap.x, ap.v, ap.a) if ap else (np.zeros(0),) * 3
    n_pre = ap_x.size + int(round(PRE_HOLD * rate))
    n = n_pre + ref.x.size + ref.hold
    x_meas, u = np.zeros(n), np.zeros(n)
    phase = _run(
        plant.vector(), steps_per_period(plant, period), config.vector(period),
        *config.tables(), HOME, ap_x, ap_v, ap_a, ref.x, ref.v, ref.a, n_pre, ref.hold,
        0 if mode == 'track' else 1, max(1, int(round(rate / STREAM_RATE))), int(seed),
        x_meas, u,
    )  # fmt: skip
    before = np.concatenate([ap_x, np.full(n_pre - ap_x.size, start)])
    x_ref = np.concatenate([before, ref.x, np.full(ref.hold, ref.x[-1])])
    return judge(
        case, spec, rate, x_ref, x_meas, n_pre, ref.x.size, ref.lead_in,
        bool(phase == core.PHASE_FAULT),
    )  # fmt: skip


def run_protocol(plant, rate, config_file=None, cases=None, seed=0) -> list[TrackingResult]:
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
            r = run_case(plant, cfg, case, spec, rate, mode, seed)
            r.variant = variant
            out.append(r)
    return out
