# Parameters of pam_controller's controller_node: the reaching/following
# controller of the paper (section 3, Fig. 9-11). SI units (REP 103); the
# paper's values in its own units are in the comments.
# The tables S, C_PV and D are measured relations (section 3.2), not a model.
# These were measured on the default simulated plant (config/plant.yaml) by
# the open-loop staircase of u, 1 s dwell per 0.05 V, up and down, averaged.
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
      ka: 0.0                  # [Pa/(m/s^2)] acceleration feedback at the pressure node
    tables:
      # Feed-forward element S (Fig. 5a inverted): position [m] -> voltage [V]
      feedforward_position: [-1.05796e-03, -1.04865e-03, -1.03896e-03, -1.02697e-03, -1.01294e-03, -9.94279e-04, -9.73043e-04, -9.49098e-04, -9.18735e-04, -8.82890e-04, -8.39136e-04, -7.87826e-04, -7.28149e-04, -6.63606e-04, -5.91463e-04, -5.13611e-04, -4.35923e-04, -3.58771e-04, -2.84436e-04, -2.10837e-04, -1.39238e-04, -6.97301e-05, 5.12349e-08, 6.96754e-05, 1.39254e-04, 2.10861e-04, 2.84425e-04, 3.58788e-04, 4.35918e-04, 5.13602e-04, 5.91450e-04, 6.63607e-04, 7.28150e-04, 7.87780e-04, 8.39147e-04, 8.82888e-04, 9.18735e-04, 9.49101e-04, 9.73044e-04, 9.94279e-04, 1.01294e-03, 1.02697e-03, 1.03909e-03, 1.04865e-03, 1.05795e-03]
      feedforward_voltage: [-1.100, -1.050, -1.000, -0.950, -0.900, -0.850, -0.800, -0.750, -0.700, -0.650, -0.600, -0.550, -0.500, -0.450, -0.400, -0.350, -0.300, -0.250, -0.200, -0.150, -0.100, -0.050, 0.000, 0.050, 0.100, 0.150, 0.200, 0.250, 0.300, 0.350, 0.400, 0.450, 0.500, 0.550, 0.600, 0.650, 0.700, 0.750, 0.800, 0.850, 0.900, 0.950, 1.000, 1.050, 1.100]
      # C_PV (Fig. 13): linearised pressure-to-voltage gain [V/Pa]
      # (least squares of P1-P2 against u over |u| <= 0.9 V: 0.483 MPa/V)
      cpv_gain: 2.07e-6
      # Compensator D (eq. 4): inside +/-band slope (step/band + slope),
      # outside slope with the dead-zone step; paper: 0.4 MPa/mm, 0.002 MPa, 0.1 um
      compensator_band: 1.0e-7   # [m]   (0.0001 mm)
      compensator_slope: 4.0e+8  # [Pa/m] (0.4 MPa/mm)
      compensator_step: 2000.0   # [Pa]  (0.002 MPa)
      compensator_span: 1.0e-3   # [m] end of the table (linear beyond)
