"""The nonlinear model of the paper's PAM rig (section 2.2, Fig. 2), compiled.

One set of numba kernels serves the node (one sample at a time), a single
offline run and a batch of runs, so a batch gives, run for run, the single-run
result. Units are SI. The state of one run is a float64 vector (layout ``S_*``)
plus a uint64 vector of two random streams: process noise (valve input,
supply) and measurement noise (pressure sensors), kept apart so that the
sample rate does not change the physics of a run.

Pieces and where they come from:
- valve: four effective areas Se14, Se12 (supply to muscle 1, 2) and Se45,
  Se23 (muscle 1, 2 to exhaust) as smooth (softplus) edges of the spool
  voltage, the spool a first-order lag of the command (~100 Hz);
- flow: an ideal gas through a converging nozzle, choked and unchoked,
  linearised very near pressure ratio 1 where the exact function's slope is
  infinite;
- pressure: the differentiated ideal-gas law with polytropic index n and the
  muscle volume changing with contraction;
- force: eq. (1) for each muscle, eps1 = x, eps2 = -x, plus the creep of the
  rubber (introduction, [11]): a stiffness creep_stiffness that relaxes with
  creep_time (a standard linear solid, state z), so that the pair is stiffer
  to a 2-10 Hz sinusoid (eq. 3's 0.4 MPa/mm) than to a static change (the
  +/-1.5 mm stroke of Fig. 5a), and optionally a second, slow element
  (slow_creep_stiffness, slow_creep_time; a two-term Prony series) whose force
  still drifts seconds after a move; motion: eq. (2);
- friction: Fig. 3 -- at a stop the guide holds while |F_app| <= F_s; moving,
  a Stribeck curve falls from F_s to the Coulomb level (``friction_model``
  0, the switch); or (1) the LuGre model (Canudas de Wit, Olsson, Astrom,
  Lischinsky 1995): the contact as bristles of stiffness sigma_0 and
  damping sigma_1, dz/dt = v - sigma_0 |v| z / g(v), F = sigma_0 z +
  sigma_1 dz/dt, with g the same Stribeck curve, so that below breakaway
  the guide deflects elastically (pre-sliding, with hysteresis) instead of
  holding rigidly.
Integration: second-order Runge-Kutta (Heun) at the fixed internal step, with
the friction regime frozen over a step and both friction events located
inside the step: a stop where v crosses zero, a breakaway where |F1 - F2|
crosses F_s. This keeps the stick-slip timing from depending on the step.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .params import INDEX

# --- parameter vector layout (see params.SPECS) ---
MASS = INDEX['mass']
DAMPING = INDEX['damping']
END_STOP = INDEX['end_stop']
A0 = INDEX['a0']
A1 = INDEX['a1']
B0 = INDEX['b0']
B1 = INDEX['b1']
B2 = INDEX['b2']
K_CREEP = INDEX['creep_stiffness']
T_CREEP = INDEX['creep_time']
K_CREEP_SLOW = INDEX['slow_creep_stiffness']
T_CREEP_SLOW = INDEX['slow_creep_time']
V_MUSCLE = INDEX['muscle_volume']
V_TUBE = INDEX['tube_volume']
DV_DEPS = INDEX['volume_per_contraction']
P_SUPPLY = INDEX['supply_pressure']
P_ATM = INDEX['atmospheric_pressure']
TEMP = INDEX['temperature']
R_GAS = INDEX['gas_constant']
KAPPA = INDEX['heat_capacity_ratio']
N_POLY = INDEX['polytropic_index']
R_LIN = INDEX['linear_flow_ratio']
A_MAX = INDEX['valve_max_area']
U_FULL = INDEX['valve_full_open_voltage']
EDGE_W = INDEX['valve_edge_width']
EX_RATIO = INDEX['valve_exhaust_ratio']
VALVE_BW = INDEX['valve_bandwidth']
U_LIMIT = INDEX['valve_voltage_limit']
F_COULOMB = INDEX['coulomb_friction']
F_STATIC = INDEX['static_friction']
V_STRIBECK = INDEX['stribeck_velocity']
V_STICK = INDEX['stick_velocity']
ENC_RES = INDEX['encoder_resolution']
P_RES = INDEX['pressure_resolution']
P_NOISE = INDEX['pressure_noise']
U_NOISE = INDEX['command_noise']
RIPPLE = INDEX['supply_ripple']
RIPPLE_BW = INDEX['supply_ripple_bandwidth']
NOISE_DT = INDEX['noise_interval']
TIME_STEP = INDEX['time_step']
FRICTION_MODEL = INDEX['friction_model']
SIGMA_0 = INDEX['bristle_stiffness']
SIGMA_1 = INDEX['bristle_damping']
VALVE_HYST = INDEX['valve_hysteresis']
VALVE_JUMP = INDEX['valve_stiction_jump']
FRICTION_SWITCH, FRICTION_LUGRE = 0, 1

# --- state vector layout ---
S_X = 0  # position [m]
S_V = 1  # velocity [m/s]
S_P1 = 2  # muscle 1 absolute pressure [Pa]
S_P2 = 3  # muscle 2 absolute pressure [Pa]
S_SPOOL = 4  # spool position in command units [V]
S_STUCK = 5  # 1.0 while the guide holds the mover (static friction)
S_TIME = 6  # simulated time [s]
S_U_NOISE = 7  # current valve input noise [V]
S_RIPPLE = 8  # current supply pressure deviation [Pa]
S_NOISE_PHASE = 9  # internal steps since the last noise draw
S_STEPS = 10  # internal steps since reset
S_U_CLAMPED = 11  # commands clamped or replaced since reset
S_CREEP = 12  # relaxed position z of the creep element [m]
S_F_EXT = 13  # external force on the mover [N] (a disturbance; 0 unless set)
S_BRISTLE = 14  # LuGre: mean bristle deflection z [m] (friction_model 1)
S_PLAY = 15  # the spool's target after its hysteresis band [V] (valve_hysteresis)
S_VALVE_IN = 16  # valve_stiction_jump: the last input [V],
S_VALVE_REF = 17  # the input where the spool stuck [V],
S_VALVE_DIR = 18  # the direction it last slipped (+1, -1; 0 none yet),
S_VALVE_STUCK = 19  # 1 while the spool sticks
S_CREEP_SLOW = 20  # relaxed position of the slow creep element [m] (slow_creep_stiffness)
S_F_CREEP_SLOW = 21  # its force on the mover over the current internal step [N]
N_STATE = 22

RNG_PROCESS = 0
RNG_MEASURE = 1

# --- random numbers: splitmix64 seeding, xorshift64* streams -----------------
_MASK = np.uint64(0xFFFFFFFFFFFFFFFF)


@numba.njit(cache=True)
def _splitmix64(z):
    z = (z + np.uint64(0x9E3779B97F4A7C15)) & _MASK
    z = ((z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)) & _MASK
    z = ((z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)) & _MASK
    return z ^ (z >> np.uint64(31))


@numba.njit(cache=True)
def seed_streams(rng, seed):
    """Two independent, non-zero xorshift states from one integer seed."""
    s = np.uint64(seed)
    for k in range(rng.shape[0]):
        s = _splitmix64(s + np.uint64(k))
        rng[k] = s if s != np.uint64(0) else np.uint64(0x2545F4914F6CDD1D)


@numba.njit(cache=True)
def _uniform(rng, k):
    x = rng[k]
    x ^= x >> np.uint64(12)
    x ^= (x << np.uint64(25)) & _MASK
    x ^= x >> np.uint64(27)
    rng[k] = x
    r = (x * np.uint64(0x2545F4914F6CDD1D)) & _MASK
    return (float(r >> np.uint64(11)) + 0.5) * (1.0 / 9007199254740992.0)


@numba.njit(cache=True)
def normal(rng, k):
    """A standard normal draw from stream k (Box-Muller; one of the pair)."""
    u1 = _uniform(rng, k)
    u2 = _uniform(rng, k)
    return math.sqrt(-2.0 * math.log(u1)) * math.cos(2.0 * math.pi * u2)


# --- physics ------------------------------------------------------------------
@numba.njit(cache=True)
def edge_area(p, s):
    """Effective area of a metering edge that opens for s > 0 [m^2].

    A softplus edge: leakage at the centre (softplus(0) = ln 2), a near-linear
    opening beyond about one edge width, full opening at valve_full_open_voltage.
    """
    w = p[EDGE_W]
    z = s / w
    soft = z + math.log1p(math.exp(-z)) if z > 0.0 else math.log1p(math.exp(z))
    area = p[A_MAX] * w * soft / p[U_FULL]
    return area if area < p[A_MAX] else p[A_MAX]


@numba.njit(cache=True)
def valve_areas(p, s):
    """(Se14, Se45, Se12, Se23) for spool position s [V]. u > 0 fills muscle 1."""
    open_pos = edge_area(p, s)
    open_neg = edge_area(p, -s)
    ex = p[EX_RATIO]
    return open_pos, ex * open_neg, open_neg, ex * open_pos


@numba.njit(cache=True)
def nozzle_flow(p, area, p_up, p_down):
    """Mass flow [kg/s] through a converging nozzle from p_up to p_down.

    Negative when p_down > p_up (the flow reverses). Choked below the critical
    pressure ratio, unchoked above; linearised in (1 - r) above linear_flow_ratio.
    """
    sign = 1.0
    if p_down > p_up:
        p_up, p_down = p_down, p_up
        sign = -1.0
    if area <= 0.0 or p_up <= 0.0:
        return 0.0
    k = p[KAPPA]
    rt = p[R_GAS] * p[TEMP]
    r = p_down / p_up
    r_crit = (2.0 / (k + 1.0)) ** (k / (k - 1.0))
    if r <= r_crit:
        psi = math.sqrt(k * (2.0 / (k + 1.0)) ** ((k + 1.0) / (k - 1.0)))
    else:
        r_lin = p[R_LIN]
        if r > r_lin:
            psi_lin = math.sqrt(
                2.0 * k / (k - 1.0) * (r_lin ** (2.0 / k) - r_lin ** ((k + 1.0) / k))
            )
            psi = psi_lin * (1.0 - r) / (1.0 - r_lin)
        else:
            psi = math.sqrt(2.0 * k / (k - 1.0) * (r ** (2.0 / k) - r ** ((k + 1.0) / k)))
    return sign * area * p_up * psi / math.sqrt(rt)


@numba.njit(cache=True)
def muscle_force(p, eps, pressure):
    """Eq. (1): pulling force of one muscle [N] at contraction eps [m], absolute pressure [Pa]."""
    g = pressure - p[P_ATM]
    return p[A1] * g + p[A0] + (p[B2] * g * g + p[B1] * g + p[B0]) * eps


@numba.njit(cache=True)
def held_force(st):
    """The forces held constant over an internal step [N]: the external force and the
    slow creep's (its relaxation time is seconds, the step tens of us)."""
    return st[S_F_EXT] + st[S_F_CREEP_SLOW]


@numba.njit(cache=True)
def applied_force(p, x, p1, p2, z, f_ext):
    """F1(eps1, P1) - F2(eps2, P2) with eps1 = x, eps2 = -x [N], eq. (2), the
    creep force of the pair, -K_c (x - z), and an external force on the mover
    (a disturbance, 0 unless one is set)."""
    f = muscle_force(p, x, p1) - muscle_force(p, -x, p2) - p[K_CREEP] * (x - z)
    return f + f_ext if f_ext != 0.0 else f


@numba.njit(cache=True)
def pressure_rates(p, x, v, p1, p2, spool, supply):
    """dP1/dt, dP2/dt [Pa/s]: differentiated ideal-gas law, polytropic."""
    se14, se45, se12, se23 = valve_areas(p, spool)
    m1 = nozzle_flow(p, se14, supply, p1) - nozzle_flow(p, se45, p1, p[P_ATM])
    m2 = nozzle_flow(p, se12, supply, p2) - nozzle_flow(p, se23, p2, p[P_ATM])
    base = p[V_MUSCLE] + p[V_TUBE]
    dv = p[DV_DEPS]
    vol1 = base + dv * x  # muscle 1 contracts by x and grows
    vol2 = base - dv * x
    n = p[N_POLY]
    rt = p[R_GAS] * p[TEMP]
    dp1 = n / vol1 * (rt * m1 - p1 * dv * v)
    dp2 = n / vol2 * (rt * m2 + p2 * dv * v)
    return dp1, dp2


@numba.njit(cache=True)
def friction_magnitude(p, speed):
    """Fig. 3(b): dynamic friction falling from F_s to the Coulomb level [N]."""
    fc = p[F_COULOMB]
    z = speed / p[V_STRIBECK]
    return fc + (p[F_STATIC] - fc) * math.exp(-z * z)


@numba.njit(cache=True)
def _acceleration(p, x, v, p1, p2, z, direction, f_ext):
    f_app = applied_force(p, x, p1, p2, z, f_ext)
    return (f_app - p[DAMPING] * v - direction * friction_magnitude(p, abs(v))) / p[MASS]


@numba.njit(cache=True)
def _draw_process_noise(p, st, rng):
    st[S_U_NOISE] = p[U_NOISE] * normal(rng, RNG_PROCESS)
    # supply fluctuation: first-order (Ornstein-Uhlenbeck) process on the noise clock
    a = math.exp(-2.0 * math.pi * p[RIPPLE_BW] * p[NOISE_DT])
    st[S_RIPPLE] = a * st[S_RIPPLE] + math.sqrt(1.0 - a * a) * p[RIPPLE] * normal(rng, RNG_PROCESS)


@numba.njit(cache=True)
def _spool_after(p, spool, u, h):
    """Exact first-order spool lag over a time h."""
    return spool + (1.0 - math.exp(-2.0 * math.pi * p[VALVE_BW] * h)) * (u - spool)


@numba.njit(cache=True)
def _stuck_part(p, st, u, supply, h):
    """Integrate a held mover for h: pressures (Heun) and spool move, x does not."""
    x, p1, p2, spool0 = st[S_X], st[S_P1], st[S_P2], st[S_SPOOL]
    spool1 = _spool_after(p, spool0, u, h)
    d1a, d2a = pressure_rates(p, x, 0.0, p1, p2, spool0, supply)
    d1b, d2b = pressure_rates(p, x, 0.0, p1 + h * d1a, p2 + h * d2a, spool1, supply)
    st[S_P1] = p1 + 0.5 * h * (d1a + d1b)
    st[S_P2] = p2 + 0.5 * h * (d2a + d2b)
    st[S_SPOOL] = spool1
    st[S_CREEP] = x + (st[S_CREEP] - x) * math.exp(-h / p[T_CREEP])  # exact: x is held
    st[S_V] = 0.0


_LAST_FRACTION = 1.0 - 1e-9  # of a step: a stop found at its very end


@numba.njit(cache=True)
def _slip_part(p, st, u, supply, h, to_stop):
    """Integrate a moving mover for h (Heun, friction direction frozen).

    Returns the fraction of h after which the velocity reaches zero (1.0 if it
    does not), leaving the state untouched then: the caller integrates up to the
    stop with to_stop=True, which ends the part at v = 0.
    """
    x, v, p1, p2, spool0, z = st[S_X], st[S_V], st[S_P1], st[S_P2], st[S_SPOOL], st[S_CREEP]
    f_ext = held_force(st)
    spool1 = _spool_after(p, spool0, u, h)
    # friction opposes v, or, breaking away from rest, the applied force
    if v != 0.0:
        direction = 1.0 if v > 0.0 else -1.0
    else:
        direction = 1.0 if applied_force(p, x, p1, p2, z, f_ext) > 0.0 else -1.0
    dv_a = _acceleration(p, x, v, p1, p2, z, direction, f_ext)
    d1a, d2a = pressure_rates(p, x, v, p1, p2, spool0, supply)
    tau = p[T_CREEP]
    dz_a = (x - z) / tau
    xb = x + h * v
    vb = v + h * dv_a
    zb = z + h * dz_a
    d1b, d2b = pressure_rates(p, xb, vb, p1 + h * d1a, p2 + h * d2a, spool1, supply)
    dv_b = _acceleration(p, xb, vb, p1 + h * d1a, p2 + h * d2a, zb, direction, f_ext)
    v_new = v + 0.5 * h * (dv_a + dv_b)
    if to_stop:
        v_new = 0.0
    elif v_new * direction <= p[V_STICK]:
        # the stop lies inside the step, always: a fraction of 1 or more is no stop
        # to the callers, and this part leaves the state as it was, so the mover,
        # its pressures and its spool would stay frozen for good while the time
        # went on (a mover that ends the step slower than the stick velocity but
        # not yet reversed, interpolated to zero, once gave fractions > 1)
        v0, v1 = v * direction, v_new * direction
        if v0 <= 0.0:
            return 0.0
        if v1 <= 0.0:
            frac = v0 / (v0 - v1)  # the velocity crosses zero inside the step
        else:
            frac = max(0.0, (v0 - p[V_STICK]) / (v0 - v1))  # it passes the stick velocity
        return min(frac, _LAST_FRACTION)
    x_new = x + 0.5 * h * (v + v_new)
    end = p[END_STOP]
    if x_new > end or x_new < -end:
        x_new = end if x_new > 0.0 else -end
        v_new = 0.0
    st[S_X] = x_new
    st[S_V] = v_new
    st[S_P1] = p1 + 0.5 * h * (d1a + d1b)
    st[S_P2] = p2 + 0.5 * h * (d2a + d2b)
    st[S_SPOOL] = spool1
    st[S_CREEP] = z + 0.5 * h * (dz_a + (xb - zb) / tau)
    return 1.0


@numba.njit(cache=True)
def _stop(p, st, u, supply, h, frac):
    """The velocity crosses zero after frac * h: move up to the stop, then hold
    (or carry on the other way if the force exceeds F_s) for the rest."""
    if frac > 1e-6:
        _slip_part(p, st, u, supply, frac * h, True)
    st[S_V] = 0.0
    f = applied_force(p, st[S_X], st[S_P1], st[S_P2], st[S_CREEP], held_force(st))
    if abs(f) <= p[F_STATIC]:
        st[S_STUCK] = 1.0
        _stuck_part(p, st, u, supply, (1.0 - frac) * h)
    elif _slip_part(p, st, u, supply, (1.0 - frac) * h, False) < 1.0:
        # F_s is exceeded but too little to get the mover going within the
        # step: it is held for the rest of it (the pressures must go on).
        st[S_STUCK] = 1.0
        _stuck_part(p, st, u, supply, (1.0 - frac) * h)


@numba.njit(cache=True)
def lugre_friction(p, v, z):
    """LuGre: (the friction force on the guide [N], dz/dt [m/s]) at velocity v and
    bristle deflection z; at steady sliding the force is g(v) sgn(v), the Stribeck
    curve of the switch model, and a deflection below g / sigma_0 is elastic."""
    g = friction_magnitude(p, abs(v))
    dz = v - p[SIGMA_0] * abs(v) * z / g
    return p[SIGMA_0] * z + p[SIGMA_1] * dz, dz


@numba.njit(cache=True)
def _lugre_rates(p, x, v, zb, p1, p2, zc, f_ext):
    f_fric, dzb = lugre_friction(p, v, zb)
    acc = (applied_force(p, x, p1, p2, zc, f_ext) - p[DAMPING] * v - f_fric) / p[MASS]
    return acc, dzb


@numba.njit(cache=True)
def _lugre_part(p, st, u, supply, h):
    """One Heun step of the mover, the bristles, the pressures and the creep under
    LuGre friction (a smooth model: no event to locate)."""
    x, v, zb, p1, p2 = st[S_X], st[S_V], st[S_BRISTLE], st[S_P1], st[S_P2]
    zc, spool0, f_ext = st[S_CREEP], st[S_SPOOL], held_force(st)
    spool1 = _spool_after(p, spool0, u, h)
    tau = p[T_CREEP]
    acc_a, dzb_a = _lugre_rates(p, x, v, zb, p1, p2, zc, f_ext)
    d1a, d2a = pressure_rates(p, x, v, p1, p2, spool0, supply)
    dzc_a = (x - zc) / tau
    xb, vb, zbb = x + h * v, v + h * acc_a, zb + h * dzb_a
    p1b, p2b, zcb = p1 + h * d1a, p2 + h * d2a, zc + h * dzc_a
    acc_b, dzb_b = _lugre_rates(p, xb, vb, zbb, p1b, p2b, zcb, f_ext)
    d1b, d2b = pressure_rates(p, xb, vb, p1b, p2b, spool1, supply)
    v_new = v + 0.5 * h * (acc_a + acc_b)
    x_new = x + 0.5 * h * (v + v_new)
    end = p[END_STOP]
    if x_new > end or x_new < -end:
        x_new = end if x_new > 0.0 else -end
        v_new = 0.0
    st[S_X], st[S_V] = x_new, v_new
    st[S_BRISTLE] = zb + 0.5 * h * (dzb_a + dzb_b)
    st[S_P1], st[S_P2] = p1 + 0.5 * h * (d1a + d1b), p2 + 0.5 * h * (d2a + d2b)
    st[S_SPOOL] = spool1
    st[S_CREEP] = zc + 0.5 * h * (dzc_a + (xb - zcb) / tau)
    st[S_STUCK] = 1.0 if abs(v_new) <= p[V_STICK] else 0.0


@numba.njit(cache=True)
def _lugre_step(p, st, u, supply, h):
    """The bristle equation is stiff while sliding (its rate sigma_0 |v| / g):
    sub-steps keep that rate times the step below 0.25, so Heun stays stable."""
    rate = p[SIGMA_0] * abs(st[S_V]) / friction_magnitude(p, abs(st[S_V]))
    n = max(1, int(math.ceil(rate * h / 0.25)))
    for _ in range(n):
        _lugre_part(p, st, u, supply, h / n)


@numba.njit(cache=True)
def valve_stiction(p, st, u):
    """The spool's stiction, the two-parameter model of Choudhury, Thornhill and
    Shah ("Modelling valve stiction", Control Eng. Practice 13, 2005), S =
    valve_hysteresis, J = valve_stiction_jump: the spool sticks where its input
    stops or turns back; it breaks away once the input has moved by S the other
    way (by J the same way) and then jumps by J; sliding, it follows the input
    (S - J) / 2 behind. J = 0 is the play of valve_play."""
    band, jump = p[VALVE_HYST], p[VALVE_JUMP]
    du = u - st[S_VALVE_IN]
    st[S_VALVE_IN] = u
    direction = st[S_VALVE_DIR]
    if st[S_VALVE_STUCK] == 0.0 and (du == 0.0 or du * direction < 0.0):
        st[S_VALVE_STUCK] = 1.0  # stopped or turned: stuck where the input was
        st[S_VALVE_REF] = u - du
    if st[S_VALVE_STUCK] != 0.0:
        travel = u - st[S_VALVE_REF]
        way = 1.0 if travel > 0.0 else -1.0
        # from rest at reset the spool sits mid-band: half the band to either side
        need = 0.5 * band if direction == 0.0 else (jump if way == direction else band)
        if du != 0.0 and abs(travel) > need:
            st[S_VALVE_STUCK] = 0.0
            st[S_VALVE_DIR] = way
            st[S_PLAY] = u - way * 0.5 * (band - jump)
    else:
        st[S_PLAY] = u - direction * 0.5 * (band - jump)
    return st[S_PLAY]


@numba.njit(cache=True)
def valve_play(p, st, u):
    """The spool's hysteresis as play (backlash): what the spool goes to stays put
    while the command moves within a band of width valve_hysteresis around it, and
    is dragged along by the band's edge beyond (the spool's own friction against
    its position loop; FESTO gives the MPYE's hysteresis as at most 0.4 % of the
    stroke). A loop with an integrator hunts through such a band."""
    half = 0.5 * p[VALVE_HYST]
    if half <= 0.0:
        return u
    if p[VALVE_JUMP] > 0.0:
        return valve_stiction(p, st, u)
    y = st[S_PLAY]
    if u > y + half:
        y = u - half
    elif u < y - half:
        y = u + half
    st[S_PLAY] = y
    return y


@numba.njit(cache=True)
def step(p, st, rng, u_cmd):
    """Advance one internal step with valve command u_cmd [V] (already clamped).

    The events of Fig. 3 are located inside the step, so that the result does
    not depend on where the step boundaries fall: a breakaway happens where
    |F1 - F2| crosses F_s, a stop where v crosses zero.
    """
    h = p[TIME_STEP]
    if st[S_NOISE_PHASE] <= 0.0:
        _draw_process_noise(p, st, rng)
        st[S_NOISE_PHASE] = int(p[NOISE_DT] / h + 0.5)
    st[S_NOISE_PHASE] -= 1.0
    u = valve_play(p, st, u_cmd + st[S_U_NOISE])
    supply = p[P_SUPPLY] + st[S_RIPPLE]
    if p[K_CREEP_SLOW] > 0.0:
        # the slow creep relaxes towards x, exactly for x held over the step; its
        # force is held over the step (an error of K v h, micro-newtons)
        zs = st[S_X] + (st[S_CREEP_SLOW] - st[S_X]) * math.exp(-h / p[T_CREEP_SLOW])
        st[S_CREEP_SLOW] = zs
        st[S_F_CREEP_SLOW] = -p[K_CREEP_SLOW] * (st[S_X] - zs)
    if p[FRICTION_MODEL] == FRICTION_LUGRE:
        _lugre_step(p, st, u, supply, h)
        st[S_TIME] += h
        st[S_STEPS] += 1.0
        return
    fs = p[F_STATIC]

    if st[S_STUCK] > 0.5:
        f0 = applied_force(p, st[S_X], st[S_P1], st[S_P2], st[S_CREEP], held_force(st))
        p1, p2, spool, z = st[S_P1], st[S_P2], st[S_SPOOL], st[S_CREEP]
        _stuck_part(p, st, u, supply, h)
        f1 = applied_force(p, st[S_X], st[S_P1], st[S_P2], st[S_CREEP], held_force(st))
        if abs(f1) > fs:
            # breakaway inside the step: hold until |F| reaches F_s, then slip
            target = fs if f1 > 0.0 else -fs
            frac = (target - f0) / (f1 - f0) if abs(f0) < fs and f1 != f0 else 0.0
            frac = min(max(frac, 0.0), 1.0)
            st[S_P1], st[S_P2], st[S_SPOOL], st[S_CREEP] = p1, p2, spool, z
            if frac > 0.0:
                _stuck_part(p, st, u, supply, frac * h)
            st[S_STUCK] = 0.0
            rest = _slip_part(p, st, u, supply, (1.0 - frac) * h, False)
            if rest < 1.0:
                _stop(p, st, u, supply, (1.0 - frac) * h, rest)
    else:
        x, v, p1, p2, spool, z = st[S_X], st[S_V], st[S_P1], st[S_P2], st[S_SPOOL], st[S_CREEP]
        frac = _slip_part(p, st, u, supply, h, False)
        if frac < 1.0:
            st[S_X], st[S_V], st[S_P1], st[S_P2], st[S_SPOOL], st[S_CREEP] = x, v, p1, p2, spool, z
            _stop(p, st, u, supply, h, frac)
    st[S_TIME] += h
    st[S_STEPS] += 1.0


@numba.njit(cache=True)
def clamp_command(p, st, u):
    """The valve's input stage: non-finite -> 0 V (centre), else clamp to the range."""
    lim = p[U_LIMIT]
    if not math.isfinite(u):
        st[S_U_CLAMPED] += 1.0
        if math.isnan(u):
            return 0.0
        return lim if u > 0.0 else -lim
    if u > lim:
        st[S_U_CLAMPED] += 1.0
        return lim
    if u < -lim:
        st[S_U_CLAMPED] += 1.0
        return -lim
    return u


@numba.njit(cache=True)
def advance(p, st, rng, u_cmd, n_steps):
    """Hold command u_cmd [V] for n_steps internal steps."""
    u = clamp_command(p, st, u_cmd)
    for _ in range(n_steps):
        step(p, st, rng, u)


@numba.njit(cache=True)
def encoder_counts(p, st):
    """The encoder's reading of the true position [counts] (quantised)."""
    return int(math.floor(st[S_X] / p[ENC_RES] + 0.5))


@numba.njit(cache=True)
def measure_pressure(p, st, rng, which):
    """A pressure sensor reading [Pa abs]: noisy, quantised to its resolution."""
    value = st[S_P1] if which == 1 else st[S_P2]
    value += p[P_NOISE] * normal(rng, RNG_MEASURE)
    q = p[P_RES]
    if q > 0.0:
        value = math.floor(value / q + 0.5) * q
    return value


@numba.njit(cache=True)
def equilibrium_pressures(p, spool, supply):
    """Pressures where each muscle's in- and outflow balance at rest [Pa] (bisection)."""
    se14, se45, se12, se23 = valve_areas(p, spool)
    out = np.empty(2)
    for k in range(2):
        a_in = se14 if k == 0 else se12
        a_out = se45 if k == 0 else se23
        lo, hi = p[P_ATM], supply
        for _ in range(80):
            mid = 0.5 * (lo + hi)
            if nozzle_flow(p, a_in, supply, mid) - nozzle_flow(p, a_out, mid, p[P_ATM]) > 0.0:
                lo = mid
            else:
                hi = mid
        out[k] = 0.5 * (lo + hi)
    return out


@numba.njit(cache=True)
def reset(p, st, rng, x0, u0, seed):
    """At rest at x0 [m], spool at u0 [V], pressures balanced for u0 and held there.

    Starting from the valve's static pressures (not from a force balance) is
    what a rig does after it sat at u0; the mover is stuck at x0 and moves once
    the loop drives it.
    """
    for k in range(N_STATE):
        st[k] = 0.0
    seed_streams(rng, seed)
    pr = equilibrium_pressures(p, u0, p[P_SUPPLY])
    st[S_X] = x0
    st[S_CREEP] = x0  # relaxed
    st[S_CREEP_SLOW] = x0
    st[S_P1] = pr[0]
    st[S_P2] = pr[1]
    st[S_SPOOL] = u0
    st[S_PLAY] = u0
    st[S_VALVE_IN] = u0
    st[S_VALVE_REF] = u0
    st[S_VALVE_STUCK] = 1.0
    st[S_STUCK] = 1.0
