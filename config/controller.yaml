# Parameters of pam_controller's controller_node: the reaching/following
# controller of the paper (section 3, Fig. 9-11). SI units (REP 103); the
# paper's values in its own units are in the comments.
# The tables S, C_PV and D are measured relations (section 3.2), not a model.
# These were measured on the default simulated plant (config/plant.yaml) by
# `make calibrate` (pam_controller calibrate --offline: staircase of u in
# 0.1 V stairs of 1 s, up and down; sinusoids at -0.5/0/+0.5 V, 5 and 10 Hz,
# 5-50 mV); the full provenance is in the file that command writes.
# Compensator D keeps the paper's eq. (4), which the measurement confirms (below).
controller_node:
  ros__parameters:
    sample_rate: 1000.0         # [Hz] encoder rate the controller is discretised for (the source's rate)
    variant: "proposed"        # "proposed", "pid" (conventional baseline) or "proposed_linear_d"
    position_min: -1.0e-3      # [m] working range: targets outside it are rejected
    position_max: 1.0e-3       # [m]
    voltage_limit: 2.0         # [V] output saturation (anti-windup by conditional integration)
    safe_voltage: 0.0          # [V] command in IDLE and FAULT (valve centre)
    encoder_timeout_periods: 20  # [samples] no encoder sample for this many periods -> FAULT
    reach_time: 0.6            # [s] reaching phase length after a target change (Fig. 10: i Ts >= reach_time)
    switch_band: 2.0e-6        # [m] switch earlier once |e| <= band for switch_count samples; 0 disables
    switch_count: 50           # [samples]
    derivative_cutoff: 300.0   # [Hz] f_d, low-pass of the derivative (paper 3.2)
    acceleration_cutoff: 300.0 # [Hz] low-pass of the acceleration estimate
    pid:                       # conventional PID baseline, u = Kp e + Ki int(e) - Kd v   (Table 1)
      kp: 1200.0               # [V/m]       (1.2 V/mm)
      ki: 3.0e+4               # [V/(m s)]   (30 V/(mm s))
      kd: 5.0                  # [V s/m]     (0.005 V s/mm)
    proposed:                  # Fig. 11 (Table 1)
      kp: 4.0                  # [1]         (4: position amplitude per error)
      ki: 4.0e+10              # [Pa/(m s)]  (40 MPa/(mm s)), bypasses D
      kd: 0.15                 # [s]         (0.15)
      ka: 1.25e+5              # [Pa/(m/s^2)] acceleration feedback at the pressure node (step 3 of 3.2,
                               # tuned on the sim: 1.25e5 takes ~0.3 um off Table 2; at 1 kHz 1.5e5 had a
                               # 20 um excursion in 140 runs and 2e5 is unstable)
    tables:
      # Feed-forward element S (Fig. 5a inverted): position [m] -> voltage [V]
      # (up and down branches averaged; fitted monotone)
      feedforward_position: [-1.42030e-03, -1.38938e-03, -1.34261e-03, -1.27739e-03, -1.17965e-03, -1.04106e-03, -8.63375e-04, -6.50280e-04, -4.31923e-04, -2.14632e-04, 2.26000e-08, 2.14323e-04, 4.31466e-04, 6.50709e-04, 8.64039e-04, 1.03956e-03, 1.17949e-03, 1.27691e-03, 1.34316e-03, 1.38827e-03, 1.41934e-03]
      feedforward_voltage: [-1.000, -0.900, -0.800, -0.700, -0.600, -0.500, -0.400, -0.300, -0.200, -0.100, 0.000, 0.100, 0.200, 0.300, 0.400, 0.500, 0.600, 0.700, 0.800, 0.900, 1.000]
      # C_PV (Fig. 13): linearised pressure-to-voltage gain [V/Pa]
      # (least squares of P1-P2 against u over |u| <= 1 V: 0.451 MPa/V)
      cpv_gain: 2.21490e-06
      # Compensator D (eq. 4): inside +/-band slope (step/band + slope),
      # outside slope with the dead-zone step. The paper's eq. (4): 0.4 MPa/mm,
      # 0.002 MPa, 0.1 um. The sinusoids measure 0.402 MPa/mm and
      # 0.0014 MPa here; the measured dead zone is below the pressure that
      # overcomes the guide's friction (a1 x F_c = 0.002 MPa), and with it 3 of
      # 120 runs at +/-1 mm reach 1.0-1.4 um against none with 0.002 (docs/plant.md).
      compensator_band: 1.0e-7   # [m]   (0.0001 mm)
      compensator_slope: 4.0e+8  # [Pa/m] (0.4 MPa/mm)
      compensator_step: 2000.0   # [Pa]  (0.002 MPa)
      compensator_span: 1.420e-03   # [m] end of the table (linear beyond)
