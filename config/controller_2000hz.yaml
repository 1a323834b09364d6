# Controller parameters measured by the design procedure of the paper
# (section 3.2): S from the static x-u staircase (Fig. 5a), C_PV from P1-P2 vs u
# (Fig. 5b, 13), Compensator D from the amplitude relation (Fig. 8, eq. 3-4).
# Kp, Ki, Kd, f_d and Ka by its closed-loop trials (steps 2.1 and 3) where
# provenance.tuning says so. Written by pam_controller calibrate; SI units.
controller_node:
  ros__parameters:
    sample_rate: 2000.0
    variant: proposed
    position_min: -0.001
    position_max: 0.001
    voltage_limit: 2.0
    safe_voltage: 0.0
    encoder_timeout_periods: 20
    reach_time: 0.6
    switch_band: 2.0e-06
    switch_count: 50
    derivative_cutoff: 300.0
    acceleration_cutoff: 300.0
    pid:
      kp: 1200.0
      ki: 30000.0
      kd: 5.0
    proposed:
      kp: 2.828
      ki: 28280000000.0
      kd: 0.15
      ka: 125000.0
    tables:
      feedforward_position:
      - -0.001420298
      - -0.001389384
      - -0.001342609
      - -0.001277393
      - -0.00117965
      - -0.001041063
      - -0.0008633749
      - -0.0006502797
      - -0.0004319232
      - -0.000214633
      - 2.275e-08
      - 0.000214322
      - 0.0004314664
      - 0.0006507082
      - 0.0008640392
      - 0.001039559
      - 0.001179489
      - 0.001276915
      - 0.001343163
      - 0.001388272
      - 0.001419335
      feedforward_voltage:
      - -1.0
      - -0.9
      - -0.8
      - -0.7
      - -0.6
      - -0.5
      - -0.4
      - -0.3
      - -0.2
      - -0.1
      - 0.0
      - 0.1
      - 0.2
      - 0.3
      - 0.4
      - 0.5
      - 0.6
      - 0.7
      - 0.8
      - 0.9
      - 1.0
      cpv_gain: 2.21494e-06
      compensator_band: 1.0e-07
      compensator_slope: 401514000.0
      compensator_step: 1403.5
      compensator_span: 0.00142
    design_rates:
    - 2000.0
    tracking:
      velocity_gain: 56.39
      acceleration_gain: -2.092
      ka_scale: 0.25
    provenance:
      date: '2026-12-15T04:56:10+00:00'
      source: library simulator (config/plant.yaml)
      sample_rate_hz: 2000.0
      plan: "{dwell: 1.0, lead_in: 2, max_voltage: 1.5, motion_sines: [[0.25, 0.4], [0.5, 0.4],\n    [1.0,\
        \ 0.4]], position_limit: 0.002, sine_amplitudes: [0.005, 0.01, 0.02, 0.03,\n    0.05], sine_duration:\
        \ 2.0, sine_frequencies: [5.0, 10.0], sine_offsets: [-0.5,\n    0.0, 0.5], step: 0.1, voltage_limit:\
        \ 2.0}"
      fits: "{compensator: {dead_zone_pa: 1403.450036021588, dead_zone_stderr: 109.68359896019015,\n \
        \   points: 28, residual_rms_pa: 390.33368119951194, slope_pa_per_m: 401514343.27913547,\n   \
        \ slope_stderr: 7030475.089867126}, cpv: {fit_range_v: [-1.0, 1.0], gain_v_per_pa: 2.2149409538163987e-06,\n\
        \    points: 21, residual_rms_pa: 39635.44663848072, stderr: 7.180544035289193e-08},\n  feedforward:\
        \ {hysteresis_m: 3.552360000000005e-05, monotone_violation_m: 0.0, points: 21,\n    saturated_above_v:\
        \ 1.1, saturated_below_v: -1.1}, motion: {acceleration_gain_v_per_m_s2: -2.0924936381539525,\n\
        \    points: 27820, r2: 0.9393703402896965, velocity_gain_v_per_m_s: 56.39152700254333}}"
      warnings: none
      tuning: lowest mean max |e| (0.527 um over 15 runs at 2000 Hz) among 12 stable-checked gain sets;
        margin met (+1 sample, x1.5)
      tuning_start: "{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, proposed.ka: 0.0, proposed.kd:\
        \ 0.15,\n  proposed.ki: 40000000000.0, proposed.kp: 4.0}"
      tuning_settings: "{backoff: 0.8, cutoff_floor: 20.0, duration: 4.2, improvement: 0.02, ka_reference:\
        \ 125000.0,\n  margin_delay: 1, margin_gain: 1.5, max_backoffs: 5, max_steps: 4, max_trials: 60,\n\
        \  nyquist_fraction: 0.6, residual_factor: 10.0, runs_per_target: 3, stable_limit: 5.0e-06,\n\
        \  step_factor: 1.4142135623730951, step_time: 0.2, targets: [-0.001, -0.0005, 0.0003,\n    0.0007,\
        \ 0.001], window: [2.2, 4.2]}"
      tuning_trials: '[{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 1, probe: nominal,
        proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz:
        7.0, score_um: 0.8, stable: true, stage: start, steady_um: 0.0093, trips: 0, vibration_um: 0.6933,
        worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 2, probe: extra_delay=1,
        proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz:
        7.0, score_um: 1.02, stable: true, stage: margin, steady_um: 0.0177, trips: 0, vibration_um: 0.88,
        worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 3, probe: gain_scale=1.5,
        proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz:
        13.0, score_um: 0.48, stable: true, stage: margin, steady_um: 0.0048, trips: 0, vibration_um:
        0.45, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 4, probe:
        nominal, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569,
        residual_hz: 8.0, score_um: 0.74, stable: true, stage: kp, steady_um: 0.0067, trips: 0, vibration_um:
        0.6533, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 5, probe:
        extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569,
        residual_hz: 11.0, score_um: 1.04, stable: true, stage: margin, steady_um: 0.0085, trips: 0, vibration_um:
        0.85, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 6, probe:
        gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp:
        5.6569, residual_hz: 18.0, score_um: 356.62, stable: false, stage: margin, steady_um: 354.1744,
        trips: 2, vibration_um: 6.25, worst_um: 1041.4}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 7, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 28284000000.0,
        proposed.kp: 2.8284, residual_hz: 4.0, score_um: 0.7267, stable: true, stage: kp, steady_um: 0.013,
        trips: 0, vibration_um: 0.64, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 8, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 28284000000.0,
        proposed.kp: 2.8284, residual_hz: 6.0, score_um: 0.8, stable: true, stage: margin, steady_um:
        0.0098, trips: 0, vibration_um: 0.71, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 9, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 28284000000.0,
        proposed.kp: 2.8284, residual_hz: 10.5, score_um: 0.7, stable: true, stage: margin, steady_um:
        0.0076, trips: 0, vibration_um: 0.64, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 10, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 20000000000.0,
        proposed.kp: 2.0, residual_hz: 4.5, score_um: 0.8667, stable: true, stage: kp, steady_um: 0.0209,
        trips: 0, vibration_um: 0.59, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 11, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0,
        proposed.kp: 2.8284, residual_hz: 6.0, score_um: 0.76, stable: true, stage: ki, steady_um: 0.0115,
        trips: 0, vibration_um: 0.61, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 12, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 20000000000.0,
        proposed.kp: 2.8284, residual_hz: 5.0, score_um: 0.78, stable: true, stage: ki, steady_um: 0.0129,
        trips: 0, vibration_um: 0.5633, worst_um: 1.1}, {acceleration_cutoff: 40.0, derivative_cutoff:
        40.0, index: 13, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 28284000000.0,
        proposed.kp: 2.8284, residual_hz: 6.5, score_um: 1.02, stable: true, stage: f_d, steady_um: 0.0089,
        trips: 0, vibration_um: 0.88, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 14, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki: 28284000000.0,
        proposed.kp: 2.8284, residual_hz: 3.5, score_um: 0.66, stable: true, stage: kd, steady_um: 0.0126,
        trips: 0, vibration_um: 0.5, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 15, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki: 28284000000.0,
        proposed.kp: 2.8284, residual_hz: 4.5, score_um: 236.34, stable: false, stage: margin, steady_um:
        235.6891, trips: 2, vibration_um: 0.89, worst_um: 688.5}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 16, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki:
        28284000000.0, proposed.kp: 2.8284, residual_hz: 0.5, score_um: 1048.68, stable: false, stage:
        margin, steady_um: 1046.8068, trips: 5, vibration_um: 3.64, worst_um: 1511.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 17, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.10607,
        proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 4.5, score_um: 0.8533, stable: true,
        stage: kd, steady_um: 0.0132, trips: 0, vibration_um: 0.6567, worst_um: 1.3}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 18, probe: nominal, proposed.ka: 125000.0, proposed.kd:
        0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 3.5, score_um: 0.5267, stable:
        true, stage: ka, steady_um: 0.0128, trips: 0, vibration_um: 0.4167, worst_um: 0.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 19, probe: extra_delay=1, proposed.ka: 125000.0, proposed.kd:
        0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 3.5, score_um: 0.76, stable:
        true, stage: margin, steady_um: 0.0192, trips: 0, vibration_um: 0.63, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 20, probe: gain_scale=1.5, proposed.ka: 125000.0, proposed.kd:
        0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 5.0, score_um: 0.34, stable:
        true, stage: margin, steady_um: 0.0052, trips: 0, vibration_um: 0.29, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 21, probe: nominal, proposed.ka: 176780.0, proposed.kd:
        0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 4.5, score_um: 0.4733, stable:
        true, stage: ka, steady_um: 0.013, trips: 0, vibration_um: 0.3733, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 22, probe: extra_delay=1, proposed.ka: 176780.0, proposed.kd:
        0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 3.5, score_um: 138.68, stable:
        false, stage: margin, steady_um: 137.9672, trips: 1, vibration_um: 0.94, worst_um: 690.4}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 23, probe: gain_scale=1.5, proposed.ka: 176780.0, proposed.kd:
        0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 166.5, score_um: 814.78, stable:
        false, stage: margin, steady_um: 811.1096, trips: 3, vibration_um: 5.1, worst_um: 1511.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 24, probe: nominal, proposed.ka: 88388.0, proposed.kd:
        0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 3.5, score_um: 0.62, stable:
        true, stage: ka, steady_um: 0.0095, trips: 0, vibration_um: 0.49, worst_um: 0.9}]'
      tuning_tracking: 'tracking trial ka_scale=1: worst RMS 26.63 um; tracking trial ka_scale=0.5: worst
        RMS 4.64 um; tracking trial ka_scale=0.25: worst RMS 4.50 um; tracking trial ka_scale=0: worst
        RMS 19.55 um'
