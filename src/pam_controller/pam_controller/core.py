"""The reaching/following controller of the paper (section 3, Fig. 9-11), compiled.

One numba kernel runs the controller for the node (one sample at a time, in
a few microseconds) and inside the offline closed-loop batch, so both give
the same numbers. Configuration lives in a float64 vector (layout ``C_*``),
the running state in another (``K_*``); the measured relations S, C_PV and D
are piecewise-linear tables (see ``tables``). SI units: m, s, Pa, V.

Structure (Fig. 11), per sample, e = x_r - x:
  reaching  (phase 1): u = S(x_r)                                  open loop
  following (phase 2): y   = Kp e - Kd v_f          PD, derivative on the
                                                    measurement, low-passed at f_d
                       p   = D(y) + I - Ka a_f      D = Compensator D (eq. 4);
                                                    I = Ki sum(e) Ts bypasses D
                                                    (holding a target, it rests
                                                    while |e| <= integral_band);
                                                    acceleration joins at the
                                                    pressure node
                       u   = S(x_r) + C_PV(p)       then saturated, with
                                                    conditional integration;
                                                    C_PV a gain, or a measured
                                                    table used at the operating
                                                    point S(x_r)
The conventional PID baseline uses the same kernel with D, C_PV, the
acceleration feedback, S and the reaching phase switched off: u = Kp e + I -
Kd v_f in volts.
Switch (Fig. 10): from reaching to following when i Ts >= reach_time after the
target change, i counted in samples, or earlier once |e| <= switch_band for
switch_count consecutive samples. Past reach_time, reaching goes on while the
mover still approaches x_r faster than reach_arrival_speed (up to
reach_time_max): the open loop ends a step some 6 % short and still moving,
and the following phase, saturated from tens of um with the mover sliding
towards home (valve centre), falls into a limit cycle with a fraction of a
millisecond of extra delay. Bumpless: at the switch the integrator is
set so that the first following output equals the last reaching output.
A reach that ends beyond reach_correction_band (S measured on another plant)
reaches again with S(x_r) corrected, up to reach_corrections times
(_corrects_reach); the paper's one reach is reach_corrections = 0.
"""

from __future__ import annotations

import numba
import numpy as np

# --- configuration vector layout ---
C_TS = 0  # sample period [s]
C_KP = 1  # proportional gain: [1] (proposed) or [V/m] (pid)
C_KI = 2  # integral gain: [Pa/(m s)] (proposed) or [V/(m s)] (pid)
C_KD = 3  # derivative gain: [s] (proposed) or [V s/m] (pid)
C_KA = 4  # acceleration feedback gain [Pa/(m/s^2)]
C_DERIV_POLE = 5  # exp(-2 pi f_d Ts): first-order low-pass of the derivative
C_ACCEL_POLE = 6  # exp(-2 pi f_a Ts): low-pass of the acceleration estimate
C_U_LIMIT = 7  # output saturation [V]
C_REACH_SAMPLES = 8  # samples of reaching after a target change
C_SWITCH_BAND = 9  # [m]; <= 0 disables the early switch
C_SWITCH_COUNT = 10  # consecutive samples inside the band
C_USE_FEEDFORWARD = 11  # 1: add S(x_r); reaching phase enabled
C_USE_COMPENSATOR = 12  # 1: PD through D, output through C_PV (proposed)
C_SAFE_VOLTAGE = 13  # command in IDLE and FAULT [V]
C_TRIP_ERROR = 14  # following error beyond which the loop trips [m]; <= 0 disables
C_TRIP_WINDOW = 15  # samples per window of the growing-oscillation check; 0 disables
C_TRIP_WINDOWS = 16  # consecutive growing windows that trip
C_TRIP_FLOOR = 17  # [m] window peaks below this never count as growing
C_KV_FF = 18  # tracking feed-forward: voltage per reference velocity [V/(m/s)] (measured)
C_KACC_FF = 19  # tracking feed-forward: voltage per reference acceleration [V/(m/s^2)]
C_KA_TRACK = 20  # factor on Ka while tracking: the sliding mover tolerates less than the stuck
C_RECOVER_BAND = 21  # [m] a settled loop knocked beyond this re-enters reaching; <= 0: off
C_KC_FF = 22  # tracking feed-forward: voltage per reference creep deflection x_ref - x_slow [V/m]
C_CREEP_POLE = 23  # exp(-Ts / creep_time): x_slow, the reference low-passed as the rubber relaxes
C_I_BAND = 24  # [m] holding a target, no integration while |e| <= this (0: always)
C_ARRIVAL_SPEED = 25  # [m/s] past reach_time, reaching goes on while the mover approaches x_r
#                       faster than this (0: the paper's fixed reach_time)
C_REACH_MAX_SAMPLES = 26  # samples of reaching at most, however the mover approaches
C_SLOW_POLE = 27  # exp(-Ts / ARRIVAL_SPEED_TIME): the mover's speed averaged for the switch
C_CHATTER_REVERSALS = 28  # saturated-command reversals (decaying count) that recover; 0: off
C_CHATTER_POLE = 29  # exp(-Ts / chatter_window): the reversal count's decay
C_KD_TRACK = 30  # factor on Kd while tracking: a sliding mover has little damping of its own
C_KI_TRACK = 31  # factor on Ki while tracking: the friction the reference's motion reverses
C_REACH_CORRECTIONS = 32  # corrected reaches a target at most (0: the paper's one reach)
C_REACH_CORRECT_BAND = 33  # [m] a reach that ends with |e| beyond this reaches again, corrected
N_CONFIG = 34

REACH_SLOPE_RANGE = 5.0  # a corrected reach trusts a plant's slope within this factor of S's
REACH_CORRECTION_TIME = 0.5  # share of reach_time a corrected reach runs (then the arrival rule)
ARRIVAL_SPEED_TIME = 0.02  # [s] the speed the switch reads is the encoder's, averaged over this

TRIP_NONE = 0
TRIP_ERROR = 1  # |e| beyond C_TRIP_ERROR in the following phase
TRIP_GROWING = 2  # the error oscillated above the floor, not decaying, C_TRIP_WINDOWS windows
# the command kept reversing between the valve's limits (chatter) for C_TRIP_WINDOWS
# windows after its one chatter recovery (or with the recovery off): an unstable loop
# whose error the mass filters below the floor (x4 feedback at 10 kHz: 187 Hz, 7.8 um)
TRIP_CHATTER = 3
CHATTER_TRIP_REVERSALS = 2  # reversals (the decaying count) that chatter, the recovery off
# what _chattered asks of the following phase
CHATTER_NONE = 0  # carry on
CHATTER_RECOVER = 1  # re-enter reaching from where the mover is (the one recovery)
CHATTER_TRIP = 2  # latch FAULT (TRIP_CHATTER)
TRIP_DECAY = 0.9  # a window peak below this fraction of the last one counts as decaying

# --- state vector layout ---
K_PHASE = 0  # 0 idle, 1 reaching, 2 following, 3 fault (= ControllerState.PHASE_*)
K_TARGET = 1  # x_r [m]
K_INTEGRAL = 2  # integrator output [Pa] (proposed) or [V] (pid)
K_X_PREV = 3  # last measured position [m]
K_V_FILT = 4  # low-passed velocity [m/s]
K_A_FILT = 5  # low-passed acceleration [m/s^2]
K_HAS_PREV = 6  # 1 once a sample was seen
K_SAMPLES_IN_PHASE = 7
K_BAND_COUNT = 8
K_U_FF = 9  # S(x_r) [V]
K_U_FB = 10  # C_PV(p) or the PID output [V]
K_P_PD = 11  # D(y) [Pa]
K_P_I = 12  # = K_INTEGRAL, as published [Pa]
K_P_A = 13  # Ka a_f [Pa]
K_U = 14  # the command, after saturation [V]
K_SATURATED = 15
K_ERROR = 16  # x_r - x [m]
K_TRIP = 17  # why the loop tripped (TRIP_*), 0 when it did not
K_TRIP_PEAK = 18  # max e in the current window [m]
K_TRIP_LAST_PEAK = 19  # oscillation amplitude of the last complete window [m]
K_TRIP_COUNT = 20  # samples in the current window
K_TRIP_GROWING = 21  # consecutive growing windows
K_TRIP_ARMED = 22  # 1 once |e| was within the limit since the target changed
K_TRIP_LOW = 23  # min e in the current window [m]
K_TRACKING = 24  # 1 while x_r follows a trajectory (track), 0 when it holds a target
K_V_REF = 25  # the reference's velocity while tracking [m/s] (0 when holding)
K_A_REF = 26  # the reference's acceleration while tracking [m/s^2] (0 when holding)
K_HOLD_SETTLE = 27  # >0 while the mover stops after a trajectory (1 + samples since its end)
K_SETTLED = 28  # 1 once the following phase held |e| within switch_band for switch_count
K_RECOVERIES = 29  # disturbances recovered from (the knock recovery), since the reset
K_X_SLOW = 30  # the reference low-passed at the creep time [m] (the creep feed-forward)
K_CREEP_ON = 31  # 1 while the creep feed-forward acts (tracking, and its decay after)
K_U_S = 32  # S(x_r) [V], the static part of K_U_FF
K_V_SLOW = 33  # the mover's speed averaged over ARRIVAL_SPEED_TIME [m/s] (the switch's)
K_CHATTER = 34  # reversals of the saturated command, decaying over chatter_window
K_LAST_SAT_SIGN = 35  # sign of the last saturated command (0: none since the reset)
K_CHATTERS = 36  # chatter recoveries (of K_RECOVERIES), since the reset
K_CHATTER_SPENT = 37  # 1 after a chatter recovery, until the loop settles (or a new target)
K_CHATTER_RUN = 38  # samples the command has chattered since its recovery was spent (the trip's)
K_REACH_LEFT = 39  # |e| the reaching phase left this target with [m] (-1: not yet)
K_REACH_CORRECTED = 40  # corrected reaches spent on this target
K_REACH_X_AT = 41  # the position the last correction was made at [m]
K_REACH_DU = 42  # the last correction of the open-loop command [V]
N_STATE = 43

PHASE_IDLE = 0
PHASE_REACHING = 1
PHASE_FOLLOWING = 2
PHASE_FAULT = 3


@numba.njit(cache=True)
def _segment(xs, x):
    """The table segment [i, i + 1] that holds x (an end segment beyond the ends)."""
    i = np.searchsorted(xs, x) - 1
    if i < 0:
        return 0
    return min(i, xs.shape[0] - 2)


@numba.njit(cache=True)
def pwl(xs, ys, x):
    """Piecewise-linear interpolation, extrapolated linearly beyond both ends."""
    if xs.shape[0] == 1:
        return ys[0]
    i = _segment(xs, x)
    x0 = xs[i]
    return ys[i] + (ys[i + 1] - ys[i]) * (x - x0) / (xs[i + 1] - x0)


@numba.njit(cache=True)
def pwl_slope(xs, ys, x):
    """The slope of ``pwl`` at x (of its end segments beyond the ends)."""
    if xs.shape[0] == 1:
        return 0.0
    i = _segment(xs, x)
    return (ys[i + 1] - ys[i]) / (xs[i + 1] - xs[i])


@numba.njit(cache=True)
def odd_pwl(xs, ys, x):
    """An odd function given on x >= 0 by a table that starts at (0, 0)."""
    if x >= 0.0:
        return pwl(xs, ys, x)
    return -pwl(xs, ys, -x)


@numba.njit(cache=True)
def reset(cs):
    for k in range(N_STATE):
        cs[k] = 0.0


@numba.njit(cache=True)
def set_target(cfg, cs, target, s_x, s_u):
    """A new x_r: reaching phase (or straight to following for the PID baseline)."""
    cs[K_TARGET] = target
    cs[K_TRACKING] = 0.0
    cs[K_V_REF] = 0.0
    cs[K_A_REF] = 0.0
    cs[K_SAMPLES_IN_PHASE] = 0.0
    cs[K_BAND_COUNT] = 0.0
    cs[K_TRIP_ARMED] = 0.0
    cs[K_TRIP_PEAK] = 0.0
    cs[K_TRIP_LAST_PEAK] = 0.0
    cs[K_TRIP_COUNT] = 0.0
    cs[K_TRIP_GROWING] = 0.0
    cs[K_HOLD_SETTLE] = 0.0
    cs[K_SETTLED] = 0.0
    cs[K_CREEP_ON] = 0.0  # positioning: the reaching phase and the integrator take the creep
    cs[K_CHATTER] = 0.0
    cs[K_LAST_SAT_SIGN] = 0.0
    cs[K_CHATTER_SPENT] = 0.0
    cs[K_CHATTER_RUN] = 0.0
    cs[K_REACH_LEFT] = -1.0
    cs[K_REACH_CORRECTED] = 0.0
    if cfg[C_USE_FEEDFORWARD] > 0.5:
        cs[K_U_FF] = pwl(s_x, s_u, target)
        cs[K_PHASE] = PHASE_REACHING
    else:
        cs[K_U_FF] = 0.0
        cs[K_PHASE] = PHASE_FOLLOWING


@numba.njit(cache=True)
def _creep_share(cfg, cs, x_r):
    """x_slow one sample further towards x_r (the rubber relaxing), and the creep
    feed-forward Kc (x_r - x_slow) that it leaves."""
    cs[K_X_SLOW] = cfg[C_CREEP_POLE] * cs[K_X_SLOW] + (1.0 - cfg[C_CREEP_POLE]) * x_r
    return cfg[C_KC_FF] * (x_r - cs[K_X_SLOW])


@numba.njit(cache=True)
def track(cfg, cs, x_ref, v_ref, a_ref, s_x, s_u):
    """Tracking (the paper's future work): x_r moves every sample along a
    reference; the feed-forward is the inverse of the valve-to-position
    dynamics identified open loop (calibration.fitting.fit_motion_feedforward):
    S(x_ref), the static map, plus Kc (x_ref - x_slow), the stiffer pair a
    motion sees before the rubber relaxes (x_slow: the reference low-passed at
    the creep time), plus Kv v_ref + Kacc a_ref; the following-phase law acts
    throughout, with no reaching phase. Call before ``step`` on every sample of
    a trajectory; ``end_tracking`` at its end leaves the loop holding the last
    x_ref as after a positioning move."""
    if cs[K_TRACKING] < 0.5 and cs[K_CREEP_ON] < 0.5:
        cs[K_X_SLOW] = x_ref  # a trajectory starts where the mover has been held
    creep = _creep_share(cfg, cs, x_ref)
    cs[K_TARGET] = x_ref
    cs[K_V_REF] = v_ref
    cs[K_A_REF] = a_ref
    if cfg[C_USE_FEEDFORWARD] > 0.5:
        cs[K_U_S] = pwl(s_x, s_u, x_ref)
        cs[K_U_FF] = cs[K_U_S] + creep + cfg[C_KV_FF] * v_ref + cfg[C_KACC_FF] * a_ref
        cs[K_CREEP_ON] = 1.0
    else:
        cs[K_U_FF] = 0.0
    phase = int(cs[K_PHASE])
    if phase == PHASE_IDLE or phase == PHASE_REACHING:
        cs[K_PHASE] = PHASE_FOLLOWING
        cs[K_SAMPLES_IN_PHASE] = 0.0
    if cs[K_TRACKING] < 0.5:
        cs[K_TRACKING] = 1.0
        cs[K_TRIP_ARMED] = 0.0
        cs[K_HOLD_SETTLE] = 0.0
        cs[K_REACH_LEFT] = -1.0


@numba.njit(cache=True)
def end_tracking(cfg, cs, s_x, s_u):
    """The reference stopped: hold its last x_r with the positioning law's
    feed-forward S(x_r). A sine ends at its full speed: until the mover has
    stopped (reach_time, and |e| within switch_band for switch_count samples)
    the sliding mover's Ka share stays (full Ka on a sliding mover sustains a
    limit cycle of tens of um at 1 kHz) and the oscillation trip waits (the
    |e| limit guards meanwhile); then both are the positioning hold's."""
    cs[K_TRACKING] = 0.0
    cs[K_HOLD_SETTLE] = 1.0  # counts the samples since the end
    cs[K_BAND_COUNT] = 0.0
    cs[K_V_REF] = 0.0
    cs[K_A_REF] = 0.0
    if cfg[C_USE_FEEDFORWARD] > 0.5:
        cs[K_U_S] = pwl(s_x, s_u, cs[K_TARGET])
        cs[K_U_FF] = cs[K_U_S] + cfg[C_KC_FF] * (cs[K_TARGET] - cs[K_X_SLOW])
    cs[K_TRIP_COUNT] = 0.0
    cs[K_TRIP_GROWING] = 0.0
    cs[K_TRIP_LAST_PEAK] = 0.0


@numba.njit(cache=True)
def _pressure_node(cfg, cs, e, d_x, d_p):
    """PD (through D for the proposed controller) and acceleration parts of p."""
    # the derivative acts on the measurement (no kick at a target step); while
    # tracking, on the velocity error: on the measurement alone it would brake the
    # motion the reference asks for (Kd v_ref / Kp of steady lag)
    # while tracking the mover slides (Coulomb, little damping of its own) and takes
    # less derivative and acceleration feedback than when stuck, with a command
    # delay most of all (and while it stops after the trajectory's end): the
    # proposed controller's shares of Kd and Ka there are calibrate's tracking trials'
    sliding = cs[K_TRACKING] > 0.5 or cs[K_HOLD_SETTLE] > 0.0
    proposed = cfg[C_USE_COMPENSATOR] > 0.5
    kd = cfg[C_KD] * (cfg[C_KD_TRACK] if sliding and proposed else 1.0)
    y = cfg[C_KP] * e - kd * (cs[K_V_FILT] - cs[K_V_REF])
    if proposed:
        p_pd = odd_pwl(d_x, d_p, y)
        # likewise the intended acceleration is spared
        ka = cfg[C_KA] * (cfg[C_KA_TRACK] if sliding else 1.0)
        p_a = ka * (cs[K_A_FILT] - cs[K_A_REF])
    else:
        p_pd = y
        p_a = 0.0
    return p_pd, p_a


@numba.njit(cache=True)
def _following_error_trips(cfg, cs, e):
    """True when the following phase must trip: |e| beyond the limit, or an
    oscillation whose amplitude (half the peak-to-peak of e in a window) stays
    above the floor without decaying, window after window: an unstable loop or a
    limit cycle, caught before it reaches the limit. A slow one-sided approach
    (an integrator removing what the reaching phase left) is no oscillation."""
    a = abs(e)
    limit = cfg[C_TRIP_ERROR]
    if limit > 0.0:
        # armed once the error came within the limit after a target change: a
        # PID step, or what the reaching phase left, starts outside it
        if a <= limit:
            cs[K_TRIP_ARMED] = 1.0
        elif cs[K_TRIP_ARMED] > 0.5:
            cs[K_TRIP] = TRIP_ERROR
            return True
    if cs[K_HOLD_SETTLE] > 0.0:
        # stopping after a trajectory: over once reach_time passed and |e| stayed
        # within switch_band for switch_count samples (the reaching phase's test)
        cs[K_HOLD_SETTLE] += 1.0
        band = cfg[C_SWITCH_BAND]
        if band > 0.0 and a <= band:
            cs[K_BAND_COUNT] += 1.0
        else:
            cs[K_BAND_COUNT] = 0.0
        if cs[K_HOLD_SETTLE] > cfg[C_REACH_SAMPLES] and (
            band <= 0.0 or cs[K_BAND_COUNT] >= cfg[C_SWITCH_COUNT]
        ):
            cs[K_HOLD_SETTLE] = 0.0
        return False
    window = cfg[C_TRIP_WINDOW]
    if window <= 0.0 or cs[K_TRACKING] > 0.5:
        # tracking a sine the error oscillates by design: the |e| limit alone guards it
        return False
    if cs[K_TRIP_COUNT] == 0.0 or e > cs[K_TRIP_PEAK]:
        cs[K_TRIP_PEAK] = e
    if cs[K_TRIP_COUNT] == 0.0 or e < cs[K_TRIP_LOW]:
        cs[K_TRIP_LOW] = e
    cs[K_TRIP_COUNT] += 1.0
    if cs[K_TRIP_COUNT] >= window:
        amplitude = 0.5 * (cs[K_TRIP_PEAK] - cs[K_TRIP_LOW])
        if amplitude > cfg[C_TRIP_FLOOR] and amplitude > TRIP_DECAY * cs[K_TRIP_LAST_PEAK]:
            cs[K_TRIP_GROWING] += 1.0
        else:
            cs[K_TRIP_GROWING] = 0.0
        cs[K_TRIP_LAST_PEAK] = amplitude
        cs[K_TRIP_COUNT] = 0.0
        if cs[K_TRIP_GROWING] >= cfg[C_TRIP_WINDOWS]:
            cs[K_TRIP] = TRIP_GROWING
            return True
    return False


@numba.njit(cache=True)
def _knocked(cfg, cs, e):
    """True when a settled loop is pushed beyond C_RECOVER_BAND: a disturbance
    (a knock, a stall of the host), not a new target. The loop counts as settled
    once |e| stayed within switch_band for switch_count samples of the following
    phase (the reaching phase's own test); a loop that never settles (unstable,
    a limit cycle) is left to the trips. One recovery per settling: a second
    departure before the loop settled again trips as before."""
    band = cfg[C_RECOVER_BAND]
    if band <= 0.0 or cs[K_TRACKING] > 0.5 or cs[K_HOLD_SETTLE] > 0.0:
        return False
    a = abs(e)
    if cs[K_SETTLED] < 0.5:
        if a <= cfg[C_SWITCH_BAND]:
            cs[K_BAND_COUNT] += 1.0
            if cs[K_BAND_COUNT] >= cfg[C_SWITCH_COUNT]:
                cs[K_SETTLED] = 1.0
        else:
            cs[K_BAND_COUNT] = 0.0
        return False
    return a > band


@numba.njit(cache=True)
def _chattered(cfg, cs):
    """CHATTER_RECOVER when the command has reversed between the valve's limits
    C_CHATTER_REVERSALS times within about chatter_window (a decaying count, fed by
    the last command): the following phase oscillating at a few hundred Hz, as it
    does when a stall of the host or its link holds the answers back by several
    samples (the derivative and acceleration feedback then push in phase with the
    motion). Slow bang-bang (a saturated limit cycle of a few Hz) never counts. One
    recovery per settling (or per target): a loop that chatters again before it
    settled is unstable, not stalled: CHATTER_TRIP (TRIP_CHATTER) once it has chattered
    for the oscillation trip's time (C_TRIP_WINDOWS x C_TRIP_WINDOW), which its
    error may never show (the mass filters a 187 Hz chatter to a few um). With the
    recovery off, CHATTER_TRIP_REVERSALS chatter. CHATTER_NONE otherwise."""
    cs[K_CHATTER] *= cfg[C_CHATTER_POLE]
    if cs[K_SATURATED] > 0.5:
        sign = 1.0 if cs[K_U] > 0.0 else -1.0
        if cs[K_LAST_SAT_SIGN] != 0.0 and sign != cs[K_LAST_SAT_SIGN]:
            cs[K_CHATTER] += 1.0
        cs[K_LAST_SAT_SIGN] = sign
    if cs[K_SETTLED] > 0.5:
        cs[K_CHATTER_SPENT] = 0.0
    if cs[K_TRACKING] > 0.5 or cs[K_HOLD_SETTLE] > 0.0:
        cs[K_CHATTER_RUN] = 0.0
        return CHATTER_NONE
    n = cfg[C_CHATTER_REVERSALS]
    if n > 0.0 and cs[K_CHATTER_SPENT] < 0.5:
        cs[K_CHATTER_RUN] = 0.0
        if cs[K_CHATTER] < n - 0.5:
            return CHATTER_NONE
        cs[K_CHATTER_SPENT] = 1.0
        return CHATTER_RECOVER
    threshold = n if n > 0.0 else CHATTER_TRIP_REVERSALS
    if cs[K_CHATTER] >= threshold - 0.5:
        cs[K_CHATTER_RUN] += 1.0
    else:
        cs[K_CHATTER_RUN] = 0.0
    run = cfg[C_TRIP_WINDOW] * cfg[C_TRIP_WINDOWS]
    if run > 0.0 and cs[K_CHATTER_RUN] >= run:
        cs[K_TRIP] = TRIP_CHATTER
        return CHATTER_TRIP
    return CHATTER_NONE


@numba.njit(cache=True)
def _count_recovery(cs):
    """A recovery counted; settling is counted afresh and the trips re-arm."""
    cs[K_RECOVERIES] += 1.0
    cs[K_SETTLED] = 0.0
    cs[K_BAND_COUNT] = 0.0
    cs[K_TRIP_ARMED] = 0.0  # the error trip re-arms once |e| is back within its limit
    cs[K_TRIP_PEAK] = 0.0
    cs[K_TRIP_LAST_PEAK] = 0.0
    cs[K_TRIP_COUNT] = 0.0
    cs[K_TRIP_GROWING] = 0.0


@numba.njit(cache=True)
def _reach_again(cfg, cs, u_ff):
    """A recovery: the paper's switch, as on a new target (section 3.2): the
    open-loop reaching phase from where the mover is, then following again; the
    trips re-arm afresh. Returns the command."""
    _count_recovery(cs)
    cs[K_CHATTER] = 0.0
    cs[K_LAST_SAT_SIGN] = 0.0
    cs[K_CHATTER_RUN] = 0.0
    cs[K_PHASE] = PHASE_REACHING
    cs[K_SAMPLES_IN_PHASE] = 0.0
    cs[K_U_FB] = 0.0
    cs[K_P_PD] = 0.0
    cs[K_P_A] = 0.0
    cs[K_P_I] = 0.0
    lim = cfg[C_U_LIMIT]
    u = min(max(u_ff, -lim), lim)
    cs[K_SATURATED] = 1.0 if abs(u_ff) > lim else 0.0
    cs[K_U] = u
    return u


@numba.njit(cache=True)
def _still_arriving(cfg, cs, e):
    """True while the open-loop reaching phase still carries the mover towards
    x_r faster than C_ARRIVAL_SPEED (and has not run C_REACH_MAX_SAMPLES): the
    following phase then starts from a mover that has (nearly) arrived."""
    speed = cfg[C_ARRIVAL_SPEED]
    if speed <= 0.0 or cs[K_SAMPLES_IN_PHASE] >= cfg[C_REACH_MAX_SAMPLES]:
        return False
    return e * cs[K_V_SLOW] > 0.0 and abs(cs[K_V_SLOW]) > speed


@numba.njit(cache=True)
def _corrects_reach(cfg, cs, e, x_now, s_x, s_u):
    """True when the reach ended beyond C_REACH_CORRECT_BAND with a correction
    left: S(x_r) was measured on another plant (or the plant has changed since),
    and the following phase, tuned for the last tens of um, would start from
    hundreds (bumpless, its integrator loaded with the PD of that error, it
    overshoots into the trip). The open-loop command moves by S'(x_r) e, the
    error read through the table's own slope (after a first correction, through
    the slope the plant showed for it), and the reaching phase runs again from
    where the mover is for REACH_CORRECTION_TIME of reach_time, then as long as
    the mover still arrives (the arrival rule)."""
    if (
        cs[K_REACH_CORRECTED] >= cfg[C_REACH_CORRECTIONS]
        or abs(e) <= cfg[C_REACH_CORRECT_BAND]
        or cs[K_TRACKING] > 0.5
    ):
        return False
    slope = pwl_slope(s_x, s_u, cs[K_TARGET])
    if cs[K_REACH_CORRECTED] > 0.5:
        # the secant: the slope the plant showed for the last correction, where it
        # moved the way the table says (within REACH_SLOPE_RANGE of the table's)
        moved = x_now - cs[K_REACH_X_AT]
        if moved * cs[K_REACH_DU] * slope > 0.0:
            seen = cs[K_REACH_DU] / moved
            slope = min(max(seen, slope / REACH_SLOPE_RANGE), slope * REACH_SLOPE_RANGE)
    du = slope * e
    cs[K_REACH_X_AT] = x_now
    cs[K_REACH_DU] = du
    cs[K_U_FF] += du
    cs[K_U_S] += du
    cs[K_REACH_CORRECTED] += 1.0
    # a correction is a short move: half of reach_time, then the arrival rule
    cs[K_SAMPLES_IN_PHASE] = (1.0 - REACH_CORRECTION_TIME) * cfg[C_REACH_SAMPLES]
    cs[K_BAND_COUNT] = 0.0
    return True


@numba.njit(cache=True, nogil=True)
def hold_voltage(cfg, cs, cpv_p, cpv_u):
    """What the valve should hold when the answers stop coming (a stalled
    controller, its executor holding on): in the following phase the last step's
    feed-forward and integral, without its PD, compensation and acceleration parts,
    which answer an error of that instant (held for tens of ms they push the mover
    microns off); otherwise the command itself (open-loop reaching, idle, FAULT's
    safe command). Call after step(). Limited as the command is."""
    if int(cs[K_PHASE]) != PHASE_FOLLOWING:
        return cs[K_U]
    if cfg[C_USE_COMPENSATOR] > 0.5:
        u = pwl(cpv_p, cpv_u, pwl(cpv_u, cpv_p, cs[K_U_FF]) + cs[K_INTEGRAL])
    else:
        u = cs[K_U_FF] + cs[K_INTEGRAL]
    lim = cfg[C_U_LIMIT]
    return min(max(u, -lim), lim)


@numba.njit(cache=True)
def step(cfg, cs, x, s_x, s_u, d_x, d_p, cpv_p, cpv_u):
    """One sample: measured position x [m] in, valve command [V] out."""
    ts = cfg[C_TS]
    # velocity and acceleration estimates from the encoder (the only sensor)
    if cs[K_HAS_PREV] < 0.5:
        cs[K_X_PREV] = x
        cs[K_HAS_PREV] = 1.0
    ad = cfg[C_DERIV_POLE]
    v_new = ad * cs[K_V_FILT] + (1.0 - ad) * (x - cs[K_X_PREV]) / ts
    aa = cfg[C_ACCEL_POLE]
    cs[K_A_FILT] = aa * cs[K_A_FILT] + (1.0 - aa) * (v_new - cs[K_V_FILT]) / ts
    sp = cfg[C_SLOW_POLE]
    cs[K_V_SLOW] = sp * cs[K_V_SLOW] + (1.0 - sp) * (x - cs[K_X_PREV]) / ts
    cs[K_V_FILT] = v_new
    cs[K_X_PREV] = x

    phase = int(cs[K_PHASE])
    e = cs[K_TARGET] - x
    cs[K_ERROR] = e
    if phase == PHASE_IDLE or phase == PHASE_FAULT:
        u = cfg[C_SAFE_VOLTAGE]
        cs[K_U] = u
        cs[K_U_FB] = 0.0
        cs[K_SATURATED] = 0.0
        return u

    if cs[K_CREEP_ON] > 0.5 and cs[K_TRACKING] < 0.5:
        # held after a trajectory: the rubber goes on relaxing towards x_r, so its
        # share of the feed-forward decays with it (dropped at once, it would knock
        # the mover by Kc (x_r - x_slow) / S' of a move's end)
        cs[K_U_FF] = cs[K_U_S] + _creep_share(cfg, cs, cs[K_TARGET])
        if abs(cs[K_TARGET] - cs[K_X_SLOW]) < 1e-10:
            cs[K_CREEP_ON] = 0.0
    compensated = cfg[C_USE_COMPENSATOR] > 0.5
    u_ff = cs[K_U_FF]
    if phase == PHASE_REACHING:
        cs[K_SAMPLES_IN_PHASE] += 1.0
        band = cfg[C_SWITCH_BAND]
        if band > 0.0 and abs(e) <= band:
            cs[K_BAND_COUNT] += 1.0
        else:
            cs[K_BAND_COUNT] = 0.0
        switch = (
            cs[K_SAMPLES_IN_PHASE] >= cfg[C_REACH_SAMPLES] and not _still_arriving(cfg, cs, e)
        ) or (band > 0.0 and cs[K_BAND_COUNT] >= cfg[C_SWITCH_COUNT])
        if switch and _corrects_reach(cfg, cs, e, x, s_x, s_u):
            switch = False
            u_ff = cs[K_U_FF]
        if switch:
            # bumpless: the integrator takes up what PD and acceleration add now
            p_pd, p_a = _pressure_node(cfg, cs, e, d_x, d_p)
            cs[K_INTEGRAL] = -(p_pd - p_a) - cfg[C_KI] * e * ts
            if cs[K_REACH_LEFT] < 0.0:  # the target's own reach, not a recovery's
                cs[K_REACH_LEFT] = abs(e)
            cs[K_PHASE] = PHASE_FOLLOWING
            cs[K_SAMPLES_IN_PHASE] = 0.0
            cs[K_BAND_COUNT] = 0.0  # settling is counted afresh in the following phase
            phase = PHASE_FOLLOWING
        else:
            cs[K_U_FB] = 0.0
            cs[K_P_PD] = 0.0
            cs[K_P_A] = 0.0
            cs[K_P_I] = 0.0
            u = u_ff
            lim = cfg[C_U_LIMIT]
            cs[K_SATURATED] = 1.0 if abs(u) > lim else 0.0
            u = min(max(u, -lim), lim)
            cs[K_U] = u
            return u

    # following phase (Fig. 11)
    cs[K_SAMPLES_IN_PHASE] += 1.0
    chatter = CHATTER_NONE
    if cfg[C_USE_FEEDFORWARD] > 0.5:
        if _knocked(cfg, cs, e):
            return _reach_again(cfg, cs, u_ff)
        chatter = _chattered(cfg, cs)
        if chatter == CHATTER_RECOVER:
            cs[K_CHATTERS] += 1.0
            return _reach_again(cfg, cs, u_ff)
    elif _knocked(cfg, cs, e):
        # the PID baseline has no reaching phase: it rides the knock out
        _count_recovery(cs)
    if chatter == CHATTER_TRIP or _following_error_trips(cfg, cs, e):
        # an industrial servo's following-error trip: latch FAULT, safe command
        cs[K_PHASE] = PHASE_FAULT
        u = cfg[C_SAFE_VOLTAGE]
        cs[K_U] = u
        cs[K_U_FB] = 0.0
        cs[K_SATURATED] = 0.0
        return u
    p_pd, p_a = _pressure_node(cfg, cs, e, d_x, d_p)
    # integral dead band: integral action against stiction hunts (the integral
    # winds until the mover breaks away, slips past the target by the Stribeck
    # gap and sticks, then winds back; Armstrong-Helouvry, Dupont, Canudas de
    # Wit 1994, Automatica 30(7)): while holding, the integral rests within the band
    e_i = e
    if cs[K_TRACKING] < 0.5 and abs(e) <= cfg[C_I_BAND]:
        e_i = 0.0
    # while tracking, the integral takes up the friction each reversal of the motion
    # flips (the feed-forward has no friction term): the proposed controller's
    # share of Ki there is calibrate's tracking trials'
    ki = cfg[C_KI] * (cfg[C_KI_TRACK] if cs[K_TRACKING] > 0.5 and compensated else 1.0)
    integral = cs[K_INTEGRAL] + ki * e_i * ts
    node = p_pd + integral - p_a
    if compensated:
        # C_PV at the operating point: u = U(U^-1(S(x_r)) + p), U the measured
        # pressure-difference -> voltage relation; a gain is the 2-point table
        # through the origin, for which this is u_ff + C_PV p exactly.
        u = pwl(cpv_p, cpv_u, pwl(cpv_u, cpv_p, u_ff) + node)
        u_fb = u - u_ff
    else:
        u_fb = node
        u = u_ff + u_fb
    lim = cfg[C_U_LIMIT]
    saturated = abs(u) > lim
    if saturated:
        u = lim if u > 0.0 else -lim
        # conditional integration: keep the new integral only if it pulls out
        if (integral - cs[K_INTEGRAL]) * u < 0.0:
            cs[K_INTEGRAL] = integral
    else:
        cs[K_INTEGRAL] = integral
    cs[K_P_PD] = p_pd
    cs[K_P_I] = cs[K_INTEGRAL]
    cs[K_P_A] = p_a
    cs[K_U_FB] = u_fb
    cs[K_SATURATED] = 1.0 if saturated else 0.0
    cs[K_U] = u
    return u
