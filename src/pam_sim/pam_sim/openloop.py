"""Open-loop runs of the simulated rig (paper section 2.3, Fig. 4-8), compiled (no rclpy).

``run_open_loop`` drives the model with a valve-voltage sequence sampled at
a rate and records what the rig's sensors would give (encoder counts, two
pressure sensors) as a ``pam_common.recording.Recording``. The experiments
themselves (staircases, sinusoids) and their analysis belong to the design
procedure: ``pam_controller.calibration.signals``.
"""

from __future__ import annotations

import numba
import numpy as np

from pam_common.recording import Recording

from . import model
from .params import PlantParams, steps_per_period

__all__ = ['Recording', 'run_open_loop']


# --- runner -------------------------------------------------------------------
@numba.njit(cache=True)
def _run(p, n_sub, u, x0, u0, seed, out):
    st = np.zeros(model.N_STATE)
    rng = np.zeros(2, dtype=np.uint64)
    model.reset(p, st, rng, x0, u0, seed)
    res = p[model.ENC_RES]
    for k in range(u.shape[0]):
        out[k, 0] = model.encoder_counts(p, st) * res
        out[k, 1] = model.measure_pressure(p, st, rng, 1)
        out[k, 2] = model.measure_pressure(p, st, rng, 2)
        out[k, 3] = st[model.S_X]
        model.advance(p, st, rng, u[k], n_sub)


def run_open_loop(
    params: PlantParams,
    u,
    rate: float,
    seed: int = 0,
    start_position: float = 0.0,
    start_voltage: float | None = None,
) -> Recording:
    """Drive the simulated rig with the voltage sequence u sampled at ``rate``.

    The plant starts at rest with its pressures settled for the first voltage
    (``start_voltage`` overrides), as a rig that sat there before the record.
    """
    u = np.ascontiguousarray(u, dtype=float)
    out = np.zeros((u.size, 4))
    u0 = float(u[0]) if start_voltage is None else float(start_voltage)
    _run(
        params.vector(),
        steps_per_period(params, 1.0 / rate),
        u,
        float(start_position),
        u0,
        int(seed),
        out,
    )
    return Recording(rate, u, out[:, 0], out[:, 1], out[:, 2], out[:, 3])
