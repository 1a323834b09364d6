# Controller parameters measured by the design procedure of the paper
# (section 3.2): S from the static x-u staircase (Fig. 5a), C_PV from P1-P2 vs u
# (Fig. 5b, 13), Compensator D from the amplitude relation (Fig. 8, eq. 3-4).
# Kp, Ki, Kd, f_d and Ka by its closed-loop trials (steps 2.1 and 3) where
# provenance.tuning says so. Written by pam_controller calibrate; SI units.
controller_node:
  ros__parameters:
    sample_rate: 5000.0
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
      kp: 15.72
      ki: 52020000000.0
      kd: 0.112
      ka: 193300.0
      integral_band: 1.5e-07
    tables:
      feedforward_position:
      - -0.001420298
      - -0.001389384
      - -0.00134261
      - -0.001277393
      - -0.00117965
      - -0.001041063
      - -0.0008633746
      - -0.0006502792
      - -0.0004319233
      - -0.0002146338
      - 2.282e-08
      - 0.0002143212
      - 0.0004314667
      - 0.0006507078
      - 0.000864039
      - 0.00103956
      - 0.001179489
      - 0.001276915
      - 0.001343163
      - 0.001388272
      - 0.001419336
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
      cpv_gain: 2.21492e-06
      compensator_band: 1.0e-07
      compensator_slope: 401631000.0
      compensator_step: 1402.5
      compensator_span: 0.00142
    design_rates:
    - 5000.0
    tracking:
      velocity_gain: 28.76
      acceleration_gain: 0.1507
      ka_scale: 0.25
      creep_gain: 219.2
      creep_time: 0.2
      kd_scale: 0.5
      ki_scale: 4.0
    answer_delay_tolerance: 1.0
    provenance:
      date: '2026-12-24T19:43:01+00:00'
      source: library simulator (config/plant.yaml)
      sample_rate_hz: 5000.0
      plan: "{dwell: 1.0, lead_in: 2, max_voltage: 1.5, motion_sines: [[0.25, 0.4], [0.5, 0.4],\n    [1.0,\
        \ 0.4], [2.0, 0.4], [3.0, 0.4], [5.0, 0.4], [8.0, 0.4], [12.0, 0.4], [20.0,\n      0.4]], position_limit:\
        \ 0.002, sine_amplitudes: [0.005, 0.01, 0.02, 0.03, 0.05],\n  sine_duration: 2.0, sine_frequencies:\
        \ [5.0, 10.0], sine_offsets: [-0.5, 0.0, 0.5],\n  step: 0.1, voltage_limit: 2.0}"
      fits: "{compensator: {dead_zone_pa: 1402.542393468109, dead_zone_stderr: 109.75464577026428,\n \
        \   points: 28, residual_rms_pa: 390.5596972816404, slope_pa_per_m: 401631064.15539193,\n    slope_stderr:\
        \ 7034393.379031118}, cpv: {fit_range_v: [-1.0, 1.0], gain_v_per_pa: 2.2149206930099096e-06,\n\
        \    points: 21, residual_rms_pa: 39632.95496984393, stderr: 7.179961276051522e-08},\n  feedforward:\
        \ {hysteresis_m: 3.551600000000003e-05, monotone_violation_m: 0.0, points: 21,\n    saturated_above_v:\
        \ 1.1, saturated_below_v: -1.1}, motion: {acceleration_gain_v_per_m_s2: 0.15068852181626724,\n\
        \    creep_gain_v_per_m: 219.24347373286898, creep_time_s: 0.2, frequencies_hz: [0.25,\n     \
        \ 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0], points: 93224, r2: 0.9947528594124604,\n    velocity_gain_v_per_m_s:\
        \ 28.755731336709633}}"
      warnings: none
      tuning: lowest mean max |e| (0.344 um over 25 runs at 5000 Hz) among 45 stable-checked gain sets;
        margin met (+1 sample, x1.5); the CMA-ES refinement took the mean from 0.512 to 0.396 um; the
        integral band 0.15 um took the mean of two looks from 0.396 to 0.354 um
      tuning_rig_minutes: '170.5'
      rig_minutes_per_rate: '179.3'
      tuning_start: "{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, proposed.integral_band: 0.0,\n\
        \  proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0}"
      tuning_settings: "{backoff: 0.8, cutoff_floor: 20.0, duration: 4.2, encoder_resolution: 1.0e-07,\
        \ forced_residual_factor: 1.5,\n  hold_tolerance: 1.25e-07, improvement: 0.02, integral_band_counts:\
        \ [0.0, 1.5, 2.5,\n    4.5, 6.5], ka_reference: 125000.0, loop_delay: 0.0, margin_delay: 1.0,\
        \ margin_gain: 1.5,\n  max_backoffs: 5, max_rig_minutes: 0.0, max_steps: 4, max_trials: 100, nyquist_fraction:\
        \ 0.6,\n  refine_population: 6, refine_range: 4.0, refine_sigma: 0.3465735902799727, refine_trials:\
        \ 30,\n  residual_factor: 10.0, return_time: 2.0, runs_per_target: 5, stable_limit: 5.0e-06,\n\
        \  start: null, start_name: Table 1's gains, step_factor: 1.4142135623730951, step_time: 0.2,\n\
        \  targets: [-0.001, -0.0005, 0.0003, 0.0007, 0.001], window: [2.2, 4.2]}"
      tuning_trials: '[{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 1, offset_um: 0.0325,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        40000000000.0, proposed.kp: 4.0, residual_hz: 6.5, score_um: 0.74, stable: true, stage: start,
        steady_um: 0.0108, trips: 0, vibration_um: 0.59, worst_um: 1.0}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 2, offset_um: 0.0313, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz:
        6.5, score_um: 0.804, stable: true, stage: margin, steady_um: 0.0122, trips: 0, vibration_um:
        0.678, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 3, offset_um:
        0.0151, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15,
        proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz: 12.5, score_um: 0.624, stable: true,
        stage: margin, steady_um: 0.0059, trips: 0, vibration_um: 0.556, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 4, offset_um: 0.0263, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569, residual_hz:
        8.0, score_um: 0.716, stable: true, stage: kp, steady_um: 0.0061, trips: 0, vibration_um: 0.624,
        worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 5, offset_um: 0.0228,
        probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        56569000000.0, proposed.kp: 5.6569, residual_hz: 8.5, score_um: 0.808, stable: true, stage: margin,
        steady_um: 0.0086, trips: 0, vibration_um: 0.712, worst_um: 1.1}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 6, offset_um: 0.0112, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569, residual_hz:
        15.5, score_um: 0.688, stable: true, stage: margin, steady_um: 0.0043, trips: 0, vibration_um:
        0.63, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 7, offset_um:
        0.0287, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        80000000000.0, proposed.kp: 8.0, residual_hz: 10.5, score_um: 0.728, stable: true, stage: kp,
        steady_um: 0.0089, trips: 0, vibration_um: 0.67, worst_um: 1.0}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 8, offset_um: 0.0174, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 80000000000.0, proposed.kp: 5.6569, residual_hz:
        8.5, score_um: 0.78, stable: true, stage: ki, steady_um: 0.0079, trips: 0, vibration_um: 0.68,
        worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 9, offset_um: 0.0157,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        40000000000.0, proposed.kp: 5.6569, residual_hz: 7.5, score_um: 0.76, stable: true, stage: ki,
        steady_um: 0.0072, trips: 0, vibration_um: 0.642, worst_um: 1.2}, {acceleration_cutoff: 80.0,
        derivative_cutoff: 80.0, index: 10, offset_um: 0.0238, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569, residual_hz:
        11.0, score_um: 0.88, stable: true, stage: f_d, steady_um: 0.0086, trips: 0, vibration_um: 0.782,
        worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 11, offset_um: 0.0233,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki:
        56569000000.0, proposed.kp: 5.6569, residual_hz: 7.5, score_um: 0.68, stable: true, stage: kd,
        steady_um: 0.0073, trips: 0, vibration_um: 0.596, worst_um: 1.4}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 12, offset_um: 0.0229, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki: 56569000000.0, proposed.kp: 5.6569,
        residual_hz: 8.5, score_um: 0.692, stable: true, stage: margin, steady_um: 0.0075, trips: 0, vibration_um:
        0.592, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 13, offset_um:
        1497.6681, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd:
        0.21213, proposed.ki: 56569000000.0, proposed.kp: 5.6569, residual_hz: 10.0, score_um: 685.556,
        stable: false, stage: margin, steady_um: 682.332, trips: 25, vibration_um: 9.508, worst_um: 1509.9},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 14, offset_um: 0.0199, probe: nominal,
        proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.10607, proposed.ki: 56569000000.0,
        proposed.kp: 5.6569, residual_hz: 8.5, score_um: 0.872, stable: true, stage: kd, steady_um: 0.0067,
        trips: 0, vibration_um: 0.77, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 15, offset_um: 0.027, probe: nominal, proposed.integral_band: 0.0, proposed.ka:
        125000.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569, residual_hz: 5.5,
        score_um: 0.512, stable: true, stage: ka, steady_um: 0.0077, trips: 0, vibration_um: 0.42, worst_um:
        0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 16, offset_um: 0.0228, probe:
        extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 125000.0, proposed.kd: 0.15, proposed.ki:
        56569000000.0, proposed.kp: 5.6569, residual_hz: 6.5, score_um: 0.616, stable: true, stage: margin,
        steady_um: 0.0084, trips: 0, vibration_um: 0.49, worst_um: 1.4}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 17, offset_um: 0.0163, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 125000.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569,
        residual_hz: 10.0, score_um: 0.496, stable: true, stage: margin, steady_um: 0.0047, trips: 0,
        vibration_um: 0.44, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        18, offset_um: 0.0204, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 176780.0, proposed.kd:
        0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569, residual_hz: 5.0, score_um: 0.44, stable:
        true, stage: ka, steady_um: 0.0061, trips: 0, vibration_um: 0.362, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 19, offset_um: 0.0226, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 176780.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569,
        residual_hz: 5.0, score_um: 0.572, stable: true, stage: margin, steady_um: 0.0086, trips: 0, vibration_um:
        0.48, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 20, offset_um:
        0.3383, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 176780.0, proposed.kd:
        0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569, residual_hz: 187.0, score_um: 0.668, stable:
        false, stage: margin, steady_um: 0.018, trips: 0, vibration_um: 0.61, worst_um: 7.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 21, offset_um: 0.0221, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 88388.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569,
        residual_hz: 6.0, score_um: 0.552, stable: true, stage: ka, steady_um: 0.0078, trips: 0, vibration_um:
        0.458, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 22, offset_um:
        0.0167, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 271800.0, proposed.kd: 0.2106,
        proposed.ki: 64980000000.0, proposed.kp: 10.43, residual_hz: 6.5, score_um: 0.38, stable: true,
        stage: cma, steady_um: 0.006, trips: 0, vibration_um: 0.302, worst_um: 0.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 23, offset_um: 0.0333, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 118600.0, proposed.kd: 0.2085, proposed.ki: 40320000000.0, proposed.kp: 10.81,
        residual_hz: 8.0, score_um: 0.46, stable: true, stage: cma, steady_um: 0.0088, trips: 0, vibration_um:
        0.376, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 24, offset_um:
        0.0293, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 206900.0, proposed.kd: 0.1577,
        proposed.ki: 65220000000.0, proposed.kp: 5.458, residual_hz: 5.0, score_um: 0.48, stable: true,
        stage: cma, steady_um: 0.0086, trips: 0, vibration_um: 0.396, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 25, offset_um: 0.0233, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 140300.0, proposed.kd: 0.1749, proposed.ki: 59010000000.0, proposed.kp: 7.364,
        residual_hz: 6.5, score_um: 0.528, stable: true, stage: cma, steady_um: 0.0091, trips: 0, vibration_um:
        0.422, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 26, offset_um:
        0.0186, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 92970.0, proposed.kd: 0.1672,
        proposed.ki: 52690000000.0, proposed.kp: 9.494, residual_hz: 8.5, score_um: 0.528, stable: true,
        stage: cma, steady_um: 0.0058, trips: 0, vibration_um: 0.448, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 27, offset_um: 0.0293, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 96650.0, proposed.kd: 0.2024, proposed.ki: 70950000000.0, proposed.kp: 2.335,
        residual_hz: 4.5, score_um: 0.596, stable: true, stage: cma, steady_um: 0.0085, trips: 0, vibration_um:
        0.49, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 28, offset_um:
        0.0216, probe: validation, proposed.integral_band: 0.0, proposed.ka: 271800.0, proposed.kd: 0.2106,
        proposed.ki: 64980000000.0, proposed.kp: 10.43, residual_hz: 7.5, score_um: 0.392, stable: true,
        stage: cma, steady_um: 0.005, trips: 0, vibration_um: 0.324, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 29, offset_um: 0.0222, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 125000.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569,
        residual_hz: 6.0, score_um: 0.508, stable: true, stage: cma, steady_um: 0.0067, trips: 0, vibration_um:
        0.434, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 30, offset_um:
        689.8064, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 271800.0, proposed.kd:
        0.2106, proposed.ki: 64980000000.0, proposed.kp: 10.43, residual_hz: 7.5, score_um: 122.34, stable:
        false, stage: margin, steady_um: 121.7938, trips: 5, vibration_um: 0.876, worst_um: 690.4}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 31, offset_um: 1038.063, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 271800.0, proposed.kd: 0.2106, proposed.ki: 64980000000.0, proposed.kp: 10.43,
        residual_hz: 189.0, score_um: 446.992, stable: false, stage: margin, steady_um: 443.1538, trips:
        25, vibration_um: 5.95, worst_um: 1040.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 32, offset_um: 0.0146, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 193300.0,
        proposed.kd: 0.112, proposed.ki: 52020000000.0, proposed.kp: 15.72, residual_hz: 10.5, score_um:
        0.396, stable: true, stage: cma, steady_um: 0.004, trips: 0, vibration_um: 0.342, worst_um: 0.7},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 33, offset_um: 0.0154, probe: nominal,
        proposed.integral_band: 0.0, proposed.ka: 246600.0, proposed.kd: 0.2187, proposed.ki: 70200000000.0,
        proposed.kp: 8.347, residual_hz: 7.0, score_um: 0.404, stable: true, stage: cma, steady_um: 0.0066,
        trips: 0, vibration_um: 0.342, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 34, offset_um: 0.0168, probe: nominal, proposed.integral_band: 0.0, proposed.ka:
        89980.0, proposed.kd: 0.1212, proposed.ki: 34500000000.0, proposed.kp: 9.034, residual_hz: 9.5,
        score_um: 0.492, stable: true, stage: cma, steady_um: 0.0053, trips: 0, vibration_um: 0.444, worst_um:
        0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 35, offset_um: 0.0229, probe:
        nominal, proposed.integral_band: 0.0, proposed.ka: 239100.0, proposed.kd: 0.2337, proposed.ki:
        51460000000.0, proposed.kp: 9.203, residual_hz: 6.0, score_um: 0.46, stable: true, stage: cma,
        steady_um: 0.0074, trips: 0, vibration_um: 0.368, worst_um: 0.8}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 36, offset_um: 0.023, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 118300.0, proposed.kd: 0.08892, proposed.ki: 34230000000.0, proposed.kp: 4.451,
        residual_hz: 4.5, score_um: 0.548, stable: true, stage: cma, steady_um: 0.0096, trips: 0, vibration_um:
        0.452, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 37, offset_um:
        0.0192, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 143400.0, proposed.kd: 0.1404,
        proposed.ki: 36100000000.0, proposed.kp: 6.017, residual_hz: 6.5, score_um: 0.52, stable: true,
        stage: cma, steady_um: 0.0062, trips: 0, vibration_um: 0.416, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 38, offset_um: 0.0143, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 193300.0, proposed.kd: 0.112, proposed.ki: 52020000000.0, proposed.kp: 15.72,
        residual_hz: 10.0, score_um: 0.396, stable: true, stage: cma, steady_um: 0.0037, trips: 0, vibration_um:
        0.374, worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 39, offset_um:
        0.0246, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 193300.0, proposed.kd:
        0.112, proposed.ki: 52020000000.0, proposed.kp: 15.72, residual_hz: 11.5, score_um: 0.496, stable:
        true, stage: margin, steady_um: 0.005, trips: 0, vibration_um: 0.452, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 40, offset_um: 0.0166, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 193300.0, proposed.kd: 0.112, proposed.ki: 52020000000.0, proposed.kp: 15.72,
        residual_hz: 15.5, score_um: 0.44, stable: true, stage: margin, steady_um: 0.0052, trips: 0, vibration_um:
        0.402, worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 41, offset_um:
        0.018, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 195100.0, proposed.kd: 0.1762,
        proposed.ki: 106900000000.0, proposed.kp: 11.55, residual_hz: 8.5, score_um: 0.436, stable: true,
        stage: cma, steady_um: 0.0053, trips: 0, vibration_um: 0.39, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 42, offset_um: 0.0184, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 134000.0, proposed.kd: 0.1457, proposed.ki: 69970000000.0, proposed.kp: 13.55,
        residual_hz: 10.0, score_um: 0.504, stable: true, stage: cma, steady_um: 0.0045, trips: 0, vibration_um:
        0.45, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 43, offset_um:
        0.0159, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 268500.0, proposed.kd: 0.1221,
        proposed.ki: 65290000000.0, proposed.kp: 12.51, residual_hz: 8.0, score_um: 0.396, stable: true,
        stage: cma, steady_um: 0.0042, trips: 0, vibration_um: 0.344, worst_um: 0.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 44, offset_um: 0.0177, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 194800.0, proposed.kd: 0.09672, proposed.ki: 90220000000.0, proposed.kp: 8.954,
        residual_hz: 7.0, score_um: 0.46, stable: true, stage: cma, steady_um: 0.0057, trips: 0, vibration_um:
        0.402, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 45, offset_um:
        0.0205, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 192600.0, proposed.kd: 0.2136,
        proposed.ki: 55890000000.0, proposed.kp: 14.23, residual_hz: 9.5, score_um: 0.372, stable: true,
        stage: cma, steady_um: 0.0054, trips: 0, vibration_um: 0.328, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 46, offset_um: 0.0147, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 168700.0, proposed.kd: 0.09358, proposed.ki: 42570000000.0, proposed.kp: 18.86,
        residual_hz: 12.5, score_um: 0.528, stable: true, stage: cma, steady_um: 0.0063, trips: 0, vibration_um:
        0.478, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 47, offset_um:
        0.0125, probe: validation, proposed.integral_band: 0.0, proposed.ka: 192600.0, proposed.kd: 0.2136,
        proposed.ki: 55890000000.0, proposed.kp: 14.23, residual_hz: 10.0, score_um: 0.42, stable: true,
        stage: cma, steady_um: 0.0039, trips: 0, vibration_um: 0.366, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 48, offset_um: 0.0098, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 196900.0, proposed.kd: 0.1042, proposed.ki: 63670000000.0, proposed.kp: 13.06,
        residual_hz: 8.5, score_um: 0.464, stable: true, stage: cma, steady_um: 0.004, trips: 0, vibration_um:
        0.392, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 49, offset_um:
        989.5067, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 450300.0, proposed.kd: 0.198,
        proposed.ki: 123500000000.0, proposed.kp: 7.806, residual_hz: 0.5, score_um: 689.688, stable:
        false, stage: cma, steady_um: 688.4082, trips: 25, vibration_um: 4.524, worst_um: 990.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 50, offset_um: 0.0252, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 216100.0, proposed.kd: 0.1371, proposed.ki: 45120000000.0, proposed.kp: 6.42,
        residual_hz: 4.5, score_um: 0.4, stable: true, stage: cma, steady_um: 0.0089, trips: 0, vibration_um:
        0.31, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 51, offset_um:
        0.0222, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 255300.0, proposed.kd: 0.1626,
        proposed.ki: 75740000000.0, proposed.kp: 7.329, residual_hz: 6.0, score_um: 0.464, stable: true,
        stage: cma, steady_um: 0.0052, trips: 0, vibration_um: 0.394, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 52, offset_um: 688.9599, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 350900.0, proposed.kd: 0.1633, proposed.ki: 65260000000.0, proposed.kp: 7.229,
        residual_hz: 5.5, score_um: 122.264, stable: false, stage: cma, steady_um: 121.7355, trips: 5,
        vibration_um: 0.974, worst_um: 690.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 53, offset_um: 0.0125, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 117000.0,
        proposed.kd: 0.2753, proposed.ki: 67420000000.0, proposed.kp: 15.8, residual_hz: 12.5, score_um:
        0.496, stable: true, stage: cma, steady_um: 0.0045, trips: 0, vibration_um: 0.428, worst_um: 0.7},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 54, offset_um: 0.0178, probe: nominal,
        proposed.integral_band: 0.0, proposed.ka: 191000.0, proposed.kd: 0.2101, proposed.ki: 70430000000.0,
        proposed.kp: 13.16, residual_hz: 8.5, score_um: 0.496, stable: true, stage: cma, steady_um: 0.005,
        trips: 0, vibration_um: 0.42, worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 55, offset_um: 0.021, probe: nominal, proposed.integral_band: 0.0, proposed.ka:
        98920.0, proposed.kd: 0.08528, proposed.ki: 81290000000.0, proposed.kp: 5.367, residual_hz: 6.5,
        score_um: 0.648, stable: true, stage: cma, steady_um: 0.0065, trips: 0, vibration_um: 0.572, worst_um:
        1.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 56, offset_um: 0.0227, probe:
        nominal, proposed.integral_band: 0.0, proposed.ka: 125500.0, proposed.kd: 0.2291, proposed.ki:
        58920000000.0, proposed.kp: 7.558, residual_hz: 6.5, score_um: 0.556, stable: true, stage: cma,
        steady_um: 0.0085, trips: 0, vibration_um: 0.468, worst_um: 0.8}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 57, offset_um: 0.0321, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 166300.0, proposed.kd: 0.1135, proposed.ki: 51920000000.0, proposed.kp: 4.683,
        residual_hz: 5.0, score_um: 0.548, stable: true, stage: cma, steady_um: 0.011, trips: 0, vibration_um:
        0.458, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 58, offset_um:
        0.019, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 201400.0, proposed.kd: 0.1329,
        proposed.ki: 43390000000.0, proposed.kp: 3.564, residual_hz: 4.5, score_um: 0.508, stable: true,
        stage: cma, steady_um: 0.0103, trips: 0, vibration_um: 0.416, worst_um: 0.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 59, offset_um: 0.0332, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 157400.0, proposed.kd: 0.218, proposed.ki: 39690000000.0, proposed.kp: 3.787,
        residual_hz: 4.5, score_um: 0.464, stable: true, stage: cma, steady_um: 0.008, trips: 0, vibration_um:
        0.382, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 60, offset_um:
        0.1, probe: nominal, proposed.integral_band: 1.5e-07, proposed.ka: 193300.0, proposed.kd: 0.112,
        proposed.ki: 52020000000.0, proposed.kp: 15.72, residual_hz: 9.5, score_um: 0.344, stable: true,
        stage: band, steady_um: 0.0377, trips: 0, vibration_um: 0.272, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 61, offset_um: 0.1, probe: validation, proposed.integral_band:
        1.5e-07, proposed.ka: 193300.0, proposed.kd: 0.112, proposed.ki: 52020000000.0, proposed.kp: 15.72,
        residual_hz: 10.0, score_um: 0.364, stable: true, stage: band, steady_um: 0.0291, trips: 0, vibration_um:
        0.306, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 62, offset_um:
        0.2, probe: nominal, proposed.integral_band: 2.5e-07, proposed.ka: 193300.0, proposed.kd: 0.112,
        proposed.ki: 52020000000.0, proposed.kp: 15.72, residual_hz: 10.0, score_um: 0.272, stable: true,
        stage: band, steady_um: 0.1191, trips: 0, vibration_um: 0.158, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 63, offset_um: 0.3889, probe: nominal, proposed.integral_band:
        4.5e-07, proposed.ka: 193300.0, proposed.kd: 0.112, proposed.ki: 52020000000.0, proposed.kp: 15.72,
        residual_hz: 8.0, score_um: 0.304, stable: true, stage: band, steady_um: 0.1594, trips: 0, vibration_um:
        0.19, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 64, offset_um:
        0.6, probe: nominal, proposed.integral_band: 6.5e-07, proposed.ka: 193300.0, proposed.kd: 0.112,
        proposed.ki: 52020000000.0, proposed.kp: 15.72, residual_hz: 6.5, score_um: 0.416, stable: true,
        stage: band, steady_um: 0.2489, trips: 0, vibration_um: 0.202, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 65, offset_um: 0.1, probe: extra_delay=1, proposed.integral_band:
        1.5e-07, proposed.ka: 193300.0, proposed.kd: 0.112, proposed.ki: 52020000000.0, proposed.kp: 15.72,
        residual_hz: 11.5, score_um: 0.444, stable: true, stage: margin, steady_um: 0.0219, trips: 0,
        vibration_um: 0.394, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        66, offset_um: 0.1, probe: gain_scale=1.5, proposed.integral_band: 1.5e-07, proposed.ka: 193300.0,
        proposed.kd: 0.112, proposed.ki: 52020000000.0, proposed.kp: 15.72, residual_hz: 15.5, score_um:
        0.352, stable: true, stage: margin, steady_um: 0.0292, trips: 0, vibration_um: 0.314, worst_um:
        0.5}]'
      tuning_tracking: 'tracking trial ka_scale=0.5 kd_scale=1: worst RMS 0.59 um; tracking trial ka_scale=0.5
        kd_scale=0.5: worst RMS 0.53 um; tracking trial ka_scale=0.25 kd_scale=0.5: worst RMS 0.46 um;
        tracking trial ka_scale=0.25 kd_scale=0.5 ki_scale=4: worst RMS 0.45 um; tracking trial ka_scale=0.25
        kd_scale=0.5 ki_scale=8: worst RMS 0.45 um; tracking margin (+1 sample of delay) ka_scale=0.25
        kd_scale=0.5 ki_scale=4: worst RMS 0.47 um'
