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
    reach_arrival_speed: 5.0e-05
    reach_time_max: 1.8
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
      integral_band: 1.5e-07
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
      velocity_gain: 28.77
      acceleration_gain: 0.1548
      ka_scale: 0.25
      creep_gain: 219.7
      creep_time: 0.2
      kd_scale: 0.5
      ki_scale: 8.0
    answer_delay_tolerance: 1.0
    provenance:
      date: '2026-12-20T10:11:42+00:00'
      source: library simulator (config/plant.yaml)
      sample_rate_hz: 2000.0
      plan: "{dwell: 1.0, lead_in: 2, max_voltage: 1.5, motion_sines: [[0.25, 0.4], [0.5, 0.4],\n    [1.0,\
        \ 0.4], [2.0, 0.4], [3.0, 0.4], [5.0, 0.4], [8.0, 0.4], [12.0, 0.4], [20.0,\n      0.4]], position_limit:\
        \ 0.002, sine_amplitudes: [0.005, 0.01, 0.02, 0.03, 0.05],\n  sine_duration: 2.0, sine_frequencies:\
        \ [5.0, 10.0], sine_offsets: [-0.5, 0.0, 0.5],\n  step: 0.1, voltage_limit: 2.0}"
      fits: "{compensator: {dead_zone_pa: 1403.450036021588, dead_zone_stderr: 109.68359896019014,\n \
        \   points: 28, residual_rms_pa: 390.33368119951183, slope_pa_per_m: 401514343.27913547,\n   \
        \ slope_stderr: 7030475.089867126}, cpv: {fit_range_v: [-1.0, 1.0], gain_v_per_pa: 2.2149409538163987e-06,\n\
        \    points: 21, residual_rms_pa: 39635.44663848071, stderr: 7.180544035289193e-08},\n  feedforward:\
        \ {hysteresis_m: 3.552360000000005e-05, monotone_violation_m: 0.0, points: 21,\n    saturated_above_v:\
        \ 1.1, saturated_below_v: -1.1}, motion: {acceleration_gain_v_per_m_s2: 0.1547731611038934,\n\
        \    creep_gain_v_per_m: 219.68739556874414, creep_time_s: 0.2, frequencies_hz: [0.25,\n     \
        \ 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0], points: 37291, r2: 0.9945814390365098,\n    velocity_gain_v_per_m_s:\
        \ 28.765399673262976}}"
      warnings: none
      tuning: lowest mean max |e| (0.440 um over 15 runs at 2000 Hz) among 46 stable-checked gain sets;
        margin met (+1 sample, x1.5); the integral band 0.15 um took the mean of two looks from 0.560
        to 0.430 um
      tuning_rig_minutes: '119.3'
      tuning_start: "{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, proposed.integral_band: 0.0,\n\
        \  proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0}"
      tuning_settings: "{backoff: 0.8, cutoff_floor: 20.0, duration: 4.2, encoder_resolution: 1.0e-07,\
        \ hold_tolerance: 1.25e-07,\n  improvement: 0.02, integral_band_counts: [0.0, 1.5, 2.5, 4.5, 6.5],\
        \ ka_reference: 125000.0,\n  loop_delay: 0.0, margin_delay: 1.0, margin_gain: 1.5, max_backoffs:\
        \ 5, max_steps: 4,\n  max_trials: 100, nyquist_fraction: 0.6, refine_population: 6, refine_range:\
        \ 4.0,\n  refine_sigma: 0.3465735902799727, refine_trials: 30, residual_factor: 10.0, runs_per_target:\
        \ 3,\n  stable_limit: 5.0e-06, step_factor: 1.4142135623730951, step_time: 0.2, targets: [\n \
        \   -0.001, -0.0005, 0.0003, 0.0007, 0.001], window: [2.2, 4.2]}"
      tuning_trials: '[{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 1, offset_um: 0.0291,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        40000000000.0, proposed.kp: 4.0, residual_hz: 7.0, score_um: 0.8, stable: true, stage: start,
        steady_um: 0.0093, trips: 0, vibration_um: 0.6933, worst_um: 1.2}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 2, offset_um: 0.0352, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz:
        8.5, score_um: 0.92, stable: true, stage: margin, steady_um: 0.0127, trips: 0, vibration_um: 0.7867,
        worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 3, offset_um: 0.0191,
        probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        40000000000.0, proposed.kp: 4.0, residual_hz: 14.0, score_um: 0.6667, stable: true, stage: margin,
        steady_um: 0.0067, trips: 0, vibration_um: 0.6067, worst_um: 0.9}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 4, offset_um: 0.0247, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569, residual_hz:
        8.0, score_um: 0.74, stable: true, stage: kp, steady_um: 0.0067, trips: 0, vibration_um: 0.6533,
        worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 5, offset_um: 0.035,
        probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        56569000000.0, proposed.kp: 5.6569, residual_hz: 11.0, score_um: 0.96, stable: true, stage: margin,
        steady_um: 0.0097, trips: 0, vibration_um: 0.8567, worst_um: 1.3}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 6, offset_um: 1033.6378, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569, residual_hz:
        18.0, score_um: 237.88, stable: false, stage: margin, steady_um: 236.1046, trips: 4, vibration_um:
        4.3433, worst_um: 1041.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 7, offset_um:
        0.0263, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        28284000000.0, proposed.kp: 2.8284, residual_hz: 4.0, score_um: 0.7267, stable: true, stage: kp,
        steady_um: 0.013, trips: 0, vibration_um: 0.64, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 8, offset_um: 0.0318, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka:
        0.0, proposed.kd: 0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 6.0, score_um:
        0.9, stable: true, stage: margin, steady_um: 0.0151, trips: 0, vibration_um: 0.7967, worst_um:
        1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 9, offset_um: 0.0179, probe:
        gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        28284000000.0, proposed.kp: 2.8284, residual_hz: 10.5, score_um: 0.64, stable: true, stage: margin,
        steady_um: 0.0059, trips: 0, vibration_um: 0.58, worst_um: 0.8}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 10, offset_um: 0.0537, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 20000000000.0, proposed.kp: 2.0, residual_hz:
        4.5, score_um: 0.8667, stable: true, stage: kp, steady_um: 0.0209, trips: 0, vibration_um: 0.59,
        worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 11, offset_um: 0.0336,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        40000000000.0, proposed.kp: 2.8284, residual_hz: 6.0, score_um: 0.76, stable: true, stage: ki,
        steady_um: 0.0115, trips: 0, vibration_um: 0.61, worst_um: 1.1}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 12, offset_um: 0.0449, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 20000000000.0, proposed.kp: 2.8284, residual_hz:
        5.0, score_um: 0.78, stable: true, stage: ki, steady_um: 0.0129, trips: 0, vibration_um: 0.5633,
        worst_um: 1.1}, {acceleration_cutoff: 40.0, derivative_cutoff: 40.0, index: 13, offset_um: 0.0362,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        28284000000.0, proposed.kp: 2.8284, residual_hz: 6.5, score_um: 1.02, stable: true, stage: f_d,
        steady_um: 0.0089, trips: 0, vibration_um: 0.88, worst_um: 1.4}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 14, offset_um: 0.0228, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki: 28284000000.0, proposed.kp: 2.8284,
        residual_hz: 3.5, score_um: 0.66, stable: true, stage: kd, steady_um: 0.0126, trips: 0, vibration_um:
        0.5, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 15, offset_um:
        688.6904, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.21213,
        proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 5.0, score_um: 255.7133, stable:
        false, stage: margin, steady_um: 255.0126, trips: 7, vibration_um: 0.9133, worst_um: 688.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 16, offset_um: 1508.5383, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki: 28284000000.0, proposed.kp: 2.8284,
        residual_hz: 2.0, score_um: 1048.18, stable: false, stage: margin, steady_um: 1046.7798, trips:
        15, vibration_um: 3.4433, worst_um: 1511.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 17, offset_um: 0.0357, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd:
        0.10607, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 4.5, score_um: 0.8533,
        stable: true, stage: kd, steady_um: 0.0132, trips: 0, vibration_um: 0.6567, worst_um: 1.3}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 18, offset_um: 0.0489, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 125000.0, proposed.kd: 0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284,
        residual_hz: 3.5, score_um: 0.5267, stable: true, stage: ka, steady_um: 0.0128, trips: 0, vibration_um:
        0.4167, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 19, offset_um:
        0.0396, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 125000.0, proposed.kd:
        0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 4.0, score_um: 0.8, stable:
        true, stage: margin, steady_um: 0.0155, trips: 0, vibration_um: 0.6267, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 20, offset_um: 0.0161, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 125000.0, proposed.kd: 0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284,
        residual_hz: 7.0, score_um: 0.4733, stable: true, stage: margin, steady_um: 0.0064, trips: 0,
        vibration_um: 0.3933, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        21, offset_um: 0.0265, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 176780.0, proposed.kd:
        0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 4.5, score_um: 0.4733, stable:
        true, stage: ka, steady_um: 0.013, trips: 0, vibration_um: 0.3733, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 22, offset_um: 689.7786, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 176780.0, proposed.kd: 0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284,
        residual_hz: 3.5, score_um: 92.4667, stable: false, stage: margin, steady_um: 91.8889, trips:
        2, vibration_um: 0.6733, worst_um: 690.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 23, offset_um: 1508.4721, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka:
        176780.0, proposed.kd: 0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 166.5,
        score_um: 814.66, stable: false, stage: margin, steady_um: 811.1676, trips: 9, vibration_um: 5.2567,
        worst_um: 1511.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 24, offset_um:
        0.0414, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 88388.0, proposed.kd: 0.15,
        proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 3.5, score_um: 0.62, stable: true,
        stage: ka, steady_um: 0.0095, trips: 0, vibration_um: 0.49, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 25, offset_um: 688.6682, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 271800.0, proposed.kd: 0.2106, proposed.ki: 32490000000.0, proposed.kp: 5.213,
        residual_hz: 4.5, score_um: 46.2867, stable: false, stage: cma, steady_um: 45.9161, trips: 1,
        vibration_um: 0.3833, worst_um: 688.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 26, offset_um: 0.0357, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 118600.0,
        proposed.kd: 0.2085, proposed.ki: 20160000000.0, proposed.kp: 5.403, residual_hz: 4.5, score_um:
        0.54, stable: true, stage: cma, steady_um: 0.0111, trips: 0, vibration_um: 0.4, worst_um: 0.8},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 27, offset_um: 0.0283, probe: nominal,
        proposed.integral_band: 0.0, proposed.ka: 206900.0, proposed.kd: 0.1577, proposed.ki: 32610000000.0,
        proposed.kp: 2.729, residual_hz: 3.5, score_um: 0.4667, stable: true, stage: cma, steady_um: 0.0116,
        trips: 0, vibration_um: 0.36, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 28, offset_um: 0.0235, probe: nominal, proposed.integral_band: 0.0, proposed.ka:
        140300.0, proposed.kd: 0.1749, proposed.ki: 29500000000.0, proposed.kp: 3.682, residual_hz: 3.5,
        score_um: 0.5267, stable: true, stage: cma, steady_um: 0.0138, trips: 0, vibration_um: 0.4367,
        worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 29, offset_um: 0.0308,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 92970.0, proposed.kd: 0.1672, proposed.ki:
        26340000000.0, proposed.kp: 4.747, residual_hz: 4.0, score_um: 0.5867, stable: true, stage: cma,
        steady_um: 0.0135, trips: 0, vibration_um: 0.42, worst_um: 0.9}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 30, offset_um: 0.0582, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 96650.0, proposed.kd: 0.2024, proposed.ki: 35480000000.0, proposed.kp: 1.168,
        residual_hz: 3.5, score_um: 0.5467, stable: true, stage: cma, steady_um: 0.0144, trips: 0, vibration_um:
        0.4133, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 31, offset_um:
        0.0287, probe: validation, proposed.integral_band: 0.0, proposed.ka: 206900.0, proposed.kd: 0.1577,
        proposed.ki: 32610000000.0, proposed.kp: 2.729, residual_hz: 4.5, score_um: 0.5, stable: true,
        stage: cma, steady_um: 0.012, trips: 0, vibration_um: 0.39, worst_um: 0.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 32, offset_um: 0.0287, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 125000.0, proposed.kd: 0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284,
        residual_hz: 4.0, score_um: 0.5933, stable: true, stage: cma, steady_um: 0.0103, trips: 0, vibration_um:
        0.4733, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 33, offset_um:
        989.6001, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 206900.0, proposed.kd:
        0.1577, proposed.ki: 32610000000.0, proposed.kp: 2.729, residual_hz: 1.5, score_um: 670.56, stable:
        false, stage: margin, steady_um: 670.0062, trips: 14, vibration_um: 1.2533, worst_um: 990.7},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 34, offset_um: 1508.7224, probe:
        gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 206900.0, proposed.kd: 0.1577, proposed.ki:
        32610000000.0, proposed.kp: 2.729, residual_hz: 167.0, score_um: 966.1533, stable: false, stage:
        margin, steady_um: 958.9796, trips: 12, vibration_um: 8.07, worst_um: 1511.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 35, offset_um: 0.0535, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 261600.0, proposed.kd: 0.2353, proposed.ki: 21820000000.0, proposed.kp: 3.293,
        residual_hz: 3.0, score_um: 0.4733, stable: true, stage: cma, steady_um: 0.0173, trips: 0, vibration_um:
        0.3633, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 36, offset_um:
        0.0244, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 180600.0, proposed.kd: 0.1568,
        proposed.ki: 42790000000.0, proposed.kp: 4.683, residual_hz: 4.5, score_um: 0.5333, stable: true,
        stage: cma, steady_um: 0.0115, trips: 0, vibration_um: 0.4267, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 37, offset_um: 0.0412, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 114900.0, proposed.kd: 0.2236, proposed.ki: 17120000000.0, proposed.kp: 2.421,
        residual_hz: 3.0, score_um: 0.5067, stable: true, stage: cma, steady_um: 0.0148, trips: 0, vibration_um:
        0.3767, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 38, offset_um:
        0.0238, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 161400.0, proposed.kd: 0.2042,
        proposed.ki: 39650000000.0, proposed.kp: 4.891, residual_hz: 5.5, score_um: 0.3933, stable: true,
        stage: cma, steady_um: 0.0057, trips: 0, vibration_um: 0.33, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 39, offset_um: 0.0432, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 101900.0, proposed.kd: 0.208, proposed.ki: 29000000000.0, proposed.kp: 1.476,
        residual_hz: 3.0, score_um: 0.5467, stable: true, stage: cma, steady_um: 0.0125, trips: 0, vibration_um:
        0.3833, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 40, offset_um:
        0.0399, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 110200.0, proposed.kd: 0.2191,
        proposed.ki: 30940000000.0, proposed.kp: 2.465, residual_hz: 3.5, score_um: 0.6267, stable: true,
        stage: cma, steady_um: 0.0174, trips: 0, vibration_um: 0.4667, worst_um: 0.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 41, offset_um: 0.0176, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 161400.0, proposed.kd: 0.2042, proposed.ki: 39650000000.0, proposed.kp: 4.891,
        residual_hz: 4.5, score_um: 0.5533, stable: true, stage: cma, steady_um: 0.0077, trips: 0, vibration_um:
        0.46, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 42, offset_um:
        989.6099, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 161400.0, proposed.kd:
        0.2042, proposed.ki: 39650000000.0, proposed.kp: 4.891, residual_hz: 6.0, score_um: 585.6867,
        stable: false, stage: margin, steady_um: 584.8664, trips: 12, vibration_um: 1.56, worst_um: 990.7},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 43, offset_um: 1508.6668, probe:
        gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 161400.0, proposed.kd: 0.2042, proposed.ki:
        39650000000.0, proposed.kp: 4.891, residual_hz: 0.5, score_um: 1048.2133, stable: false, stage:
        margin, steady_um: 1046.4481, trips: 15, vibration_um: 4.4167, worst_um: 1511.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 44, offset_um: 0.0296, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 211200.0, proposed.kd: 0.2348, proposed.ki: 28290000000.0, proposed.kp: 5.104,
        residual_hz: 4.5, score_um: 0.3133, stable: true, stage: cma, steady_um: 0.0054, trips: 0, vibration_um:
        0.2367, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 45, offset_um:
        0.025, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 201100.0, proposed.kd: 0.1669,
        proposed.ki: 20220000000.0, proposed.kp: 4.181, residual_hz: 3.5, score_um: 0.4267, stable: true,
        stage: cma, steady_um: 0.0109, trips: 0, vibration_um: 0.3067, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 46, offset_um: 0.0369, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 197100.0, proposed.kd: 0.291, proposed.ki: 20570000000.0, proposed.kp: 3.278,
        residual_hz: 3.0, score_um: 0.4867, stable: true, stage: cma, steady_um: 0.0123, trips: 0, vibration_um:
        0.3467, worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 47, offset_um:
        989.6715, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 312400.0, proposed.kd: 0.3506,
        proposed.ki: 15560000000.0, proposed.kp: 3.991, residual_hz: 2.5, score_um: 631.88, stable: false,
        stage: cma, steady_um: 631.2843, trips: 12, vibration_um: 1.59, worst_um: 990.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 48, offset_um: 0.035, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 137300.0, proposed.kd: 0.2671, proposed.ki: 20110000000.0, proposed.kp: 4.622,
        residual_hz: 4.0, score_um: 0.46, stable: true, stage: cma, steady_um: 0.0108, trips: 0, vibration_um:
        0.3533, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 49, offset_um:
        0.033, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 252900.0, proposed.kd: 0.1876,
        proposed.ki: 26440000000.0, proposed.kp: 3.073, residual_hz: 3.5, score_um: 0.48, stable: true,
        stage: cma, steady_um: 0.014, trips: 0, vibration_um: 0.37, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 50, offset_um: 0.0396, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 211200.0, proposed.kd: 0.2348, proposed.ki: 28290000000.0, proposed.kp: 5.104,
        residual_hz: 5.0, score_um: 0.5467, stable: true, stage: cma, steady_um: 0.012, trips: 0, vibration_um:
        0.4267, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 51, offset_um:
        989.635, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 211200.0, proposed.kd:
        0.2348, proposed.ki: 28290000000.0, proposed.kp: 5.104, residual_hz: 0.5, score_um: 689.56, stable:
        false, stage: margin, steady_um: 689.1183, trips: 15, vibration_um: 1.0767, worst_um: 990.7},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 52, offset_um: 1508.593, probe:
        gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 211200.0, proposed.kd: 0.2348, proposed.ki:
        28290000000.0, proposed.kp: 5.104, residual_hz: 0.5, score_um: 1048.1667, stable: false, stage:
        margin, steady_um: 1046.2847, trips: 15, vibration_um: 4.8533, worst_um: 1511.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 53, offset_um: 0.0679, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 206500.0, proposed.kd: 0.1509, proposed.ki: 12890000000.0, proposed.kp: 3.963,
        residual_hz: 4.5, score_um: 0.52, stable: true, stage: cma, steady_um: 0.0233, trips: 0, vibration_um:
        0.3967, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 54, offset_um:
        0.04, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 222400.0, proposed.kd: 0.1657,
        proposed.ki: 24180000000.0, proposed.kp: 4.559, residual_hz: 3.5, score_um: 0.4067, stable: true,
        stage: cma, steady_um: 0.012, trips: 0, vibration_um: 0.3333, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 55, offset_um: 988.4386, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 278400.0, proposed.kd: 0.3242, proposed.ki: 18980000000.0, proposed.kp: 4.784,
        residual_hz: 3.5, score_um: 190.76, stable: false, stage: cma, steady_um: 190.3653, trips: 4,
        vibration_um: 0.5433, worst_um: 988.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 56, offset_um: 0.0329, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 116800.0,
        proposed.kd: 0.3328, proposed.ki: 14930000000.0, proposed.kp: 4.067, residual_hz: 3.5, score_um:
        0.5067, stable: true, stage: cma, steady_um: 0.0119, trips: 0, vibration_um: 0.3967, worst_um:
        0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 57, offset_um: 0.0378, probe:
        nominal, proposed.integral_band: 0.0, proposed.ka: 144000.0, proposed.kd: 0.2167, proposed.ki:
        35320000000.0, proposed.kp: 4.616, residual_hz: 4.0, score_um: 0.5, stable: true, stage: cma,
        steady_um: 0.0121, trips: 0, vibration_um: 0.3933, worst_um: 0.7}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 58, offset_um: 0.046, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 130900.0, proposed.kd: 0.229, proposed.ki: 22950000000.0, proposed.kp: 4.461,
        residual_hz: 4.5, score_um: 0.42, stable: true, stage: cma, steady_um: 0.0105, trips: 0, vibration_um:
        0.3267, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 59, offset_um:
        0.0372, probe: validation, proposed.integral_band: 0.0, proposed.ka: 222400.0, proposed.kd: 0.1657,
        proposed.ki: 24180000000.0, proposed.kp: 4.559, residual_hz: 4.5, score_um: 0.4467, stable: true,
        stage: cma, steady_um: 0.0118, trips: 0, vibration_um: 0.3733, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 60, offset_um: 989.5168, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 222400.0, proposed.kd: 0.1657, proposed.ki: 24180000000.0, proposed.kp: 4.559,
        residual_hz: 5.5, score_um: 269.42, stable: false, stage: margin, steady_um: 268.9298, trips:
        6, vibration_um: 0.6533, worst_um: 990.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 61, offset_um: 1508.701, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka:
        222400.0, proposed.kd: 0.1657, proposed.ki: 24180000000.0, proposed.kp: 4.559, residual_hz: 167.0,
        score_um: 961.7267, stable: false, stage: margin, steady_um: 958.8521, trips: 12, vibration_um:
        4.41, worst_um: 1511.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 62, offset_um:
        0.0341, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 153300.0, proposed.kd: 0.1506,
        proposed.ki: 21500000000.0, proposed.kp: 5.19, residual_hz: 4.5, score_um: 0.5867, stable: true,
        stage: cma, steady_um: 0.0115, trips: 0, vibration_um: 0.4567, worst_um: 0.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 63, offset_um: 989.5257, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 217200.0, proposed.kd: 0.3031, proposed.ki: 37220000000.0, proposed.kp: 3.399,
        residual_hz: 3.5, score_um: 651.4867, stable: false, stage: cma, steady_um: 650.7201, trips: 13,
        vibration_um: 1.71, worst_um: 990.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        64, offset_um: 0.0445, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 98190.0, proposed.kd:
        0.132, proposed.ki: 23870000000.0, proposed.kp: 4.803, residual_hz: 4.0, score_um: 0.66, stable:
        true, stage: cma, steady_um: 0.0169, trips: 0, vibration_um: 0.4867, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 65, offset_um: 0.0401, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 221100.0, proposed.kd: 0.2078, proposed.ki: 18970000000.0, proposed.kp: 8.188,
        residual_hz: 6.5, score_um: 0.3933, stable: true, stage: cma, steady_um: 0.0161, trips: 0, vibration_um:
        0.33, worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 66, offset_um:
        0.0507, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 151700.0, proposed.kd: 0.1357,
        proposed.ki: 19300000000.0, proposed.kp: 4.185, residual_hz: 4.5, score_um: 0.4067, stable: true,
        stage: cma, steady_um: 0.0132, trips: 0, vibration_um: 0.32, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 67, offset_um: 0.034, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 190100.0, proposed.kd: 0.2647, proposed.ki: 22340000000.0, proposed.kp: 4.908,
        residual_hz: 4.5, score_um: 0.3467, stable: true, stage: cma, steady_um: 0.0079, trips: 0, vibration_um:
        0.2667, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 68, offset_um:
        0.0313, probe: validation, proposed.integral_band: 0.0, proposed.ka: 190100.0, proposed.kd: 0.2647,
        proposed.ki: 22340000000.0, proposed.kp: 4.908, residual_hz: 6.0, score_um: 0.4, stable: true,
        stage: cma, steady_um: 0.0089, trips: 0, vibration_um: 0.3467, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 69, offset_um: 989.6455, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 190100.0, proposed.kd: 0.2647, proposed.ki: 22340000000.0, proposed.kp: 4.908,
        residual_hz: 3.5, score_um: 670.3333, stable: false, stage: margin, steady_um: 669.911, trips:
        14, vibration_um: 1.1133, worst_um: 990.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 70, offset_um: 1508.6802, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka:
        190100.0, proposed.kd: 0.2647, proposed.ki: 22340000000.0, proposed.kp: 4.908, residual_hz: 0.5,
        score_um: 1048.1533, stable: false, stage: margin, steady_um: 1046.4275, trips: 15, vibration_um:
        4.3833, worst_um: 1511.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 71, offset_um:
        0.1, probe: nominal, proposed.integral_band: 1.5e-07, proposed.ka: 125000.0, proposed.kd: 0.15,
        proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 3.0, score_um: 0.44, stable: true,
        stage: band, steady_um: 0.0448, trips: 0, vibration_um: 0.3333, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 72, offset_um: 0.1, probe: validation, proposed.integral_band:
        1.5e-07, proposed.ka: 125000.0, proposed.kd: 0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284,
        residual_hz: 3.5, score_um: 0.42, stable: true, stage: band, steady_um: 0.0525, trips: 0, vibration_um:
        0.3, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 73, offset_um:
        0.2, probe: nominal, proposed.integral_band: 2.5e-07, proposed.ka: 125000.0, proposed.kd: 0.15,
        proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 2.5, score_um: 0.3533, stable: true,
        stage: band, steady_um: 0.1309, trips: 0, vibration_um: 0.2, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 74, offset_um: 0.4, probe: nominal, proposed.integral_band:
        4.5e-07, proposed.ka: 125000.0, proposed.kd: 0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284,
        residual_hz: 1.0, score_um: 0.3467, stable: true, stage: band, steady_um: 0.2306, trips: 0, vibration_um:
        0.1367, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 75, offset_um:
        0.6, probe: nominal, proposed.integral_band: 6.5e-07, proposed.ka: 125000.0, proposed.kd: 0.15,
        proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 0.5, score_um: 0.38, stable: true,
        stage: band, steady_um: 0.2628, trips: 0, vibration_um: 0.1167, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 76, offset_um: 0.1, probe: extra_delay=1, proposed.integral_band:
        1.5e-07, proposed.ka: 125000.0, proposed.kd: 0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284,
        residual_hz: 3.5, score_um: 0.58, stable: true, stage: margin, steady_um: 0.0435, trips: 0, vibration_um:
        0.45, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 77, offset_um:
        0.1, probe: gain_scale=1.5, proposed.integral_band: 1.5e-07, proposed.ka: 125000.0, proposed.kd:
        0.15, proposed.ki: 28284000000.0, proposed.kp: 2.8284, residual_hz: 7.5, score_um: 0.3467, stable:
        true, stage: margin, steady_um: 0.0369, trips: 0, vibration_um: 0.29, worst_um: 0.7}]'
      tuning_tracking: 'tracking trial ka_scale=0.5 kd_scale=1: worst RMS 1.94 um; tracking trial ka_scale=0.5
        kd_scale=0.5: worst RMS 1.14 um; tracking trial ka_scale=0.25 kd_scale=0.5: worst RMS 1.04 um;
        tracking trial ka_scale=0.25 kd_scale=0.5 ki_scale=4: worst RMS 0.83 um; tracking trial ka_scale=0.25
        kd_scale=0.5 ki_scale=8: worst RMS 0.80 um; tracking margin (+1 sample of delay) ka_scale=0.25
        kd_scale=0.5 ki_scale=8: worst RMS 0.93 um'
