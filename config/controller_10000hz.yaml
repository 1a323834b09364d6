# Controller parameters measured by the design procedure of the paper
# (section 3.2): S from the static x-u staircase (Fig. 5a), C_PV from P1-P2 vs u
# (Fig. 5b, 13), Compensator D from the amplitude relation (Fig. 8, eq. 3-4).
# Kp, Ki, Kd, f_d and Ka by its closed-loop trials (steps 2.1 and 3) where
# provenance.tuning says so. Written by pam_controller calibrate; SI units.
controller_node:
  ros__parameters:
    sample_rate: 10000.0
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
      kp: 6.261
      ki: 48120000000.0
      kd: 0.1805
      ka: 164000.0
      integral_band: 1.5e-07
    tables:
      feedforward_position:
      - -0.001420298
      - -0.001389384
      - -0.00134261
      - -0.001277393
      - -0.00117965
      - -0.001041063
      - -0.0008633745
      - -0.0006502793
      - -0.0004319232
      - -0.0002146339
      - 2.282e-08
      - 0.000214321
      - 0.0004314667
      - 0.0006507078
      - 0.0008640389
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
      compensator_slope: 401630000.0
      compensator_step: 1407.2
      compensator_span: 0.00142
    design_rates:
    - 10000.0
    tracking:
      velocity_gain: 28.75
      acceleration_gain: 0.1494
      ka_scale: 0.25
      creep_gain: 219.1
      creep_time: 0.2
      kd_scale: 0.5
      ki_scale: 8.0
    answer_delay_tolerance: 1.0
    provenance:
      date: '2026-12-20T10:11:43+00:00'
      source: library simulator (config/plant.yaml)
      sample_rate_hz: 10000.0
      plan: "{dwell: 1.0, lead_in: 2, max_voltage: 1.5, motion_sines: [[0.25, 0.4], [0.5, 0.4],\n    [1.0,\
        \ 0.4], [2.0, 0.4], [3.0, 0.4], [5.0, 0.4], [8.0, 0.4], [12.0, 0.4], [20.0,\n      0.4]], position_limit:\
        \ 0.002, sine_amplitudes: [0.005, 0.01, 0.02, 0.03, 0.05],\n  sine_duration: 2.0, sine_frequencies:\
        \ [5.0, 10.0], sine_offsets: [-0.5, 0.0, 0.5],\n  step: 0.1, voltage_limit: 2.0}"
      fits: "{compensator: {dead_zone_pa: 1407.206172342197, dead_zone_stderr: 110.16951081762437,\n \
        \   points: 28, residual_rms_pa: 392.0277079360668, slope_pa_per_m: 401630000.6651887,\n    slope_stderr:\
        \ 7060936.57342364}, cpv: {fit_range_v: [-1.0, 1.0], gain_v_per_pa: 2.2149198902308716e-06,\n\
        \    points: 21, residual_rms_pa: 39632.10555694362, stderr: 7.179802190709976e-08},\n  feedforward:\
        \ {hysteresis_m: 3.551334000000001e-05, monotone_violation_m: 0.0, points: 21,\n    saturated_above_v:\
        \ 1.1, saturated_below_v: -1.1}, motion: {acceleration_gain_v_per_m_s2: 0.1493567951312187,\n\
        \    creep_gain_v_per_m: 219.09122762483585, creep_time_s: 0.2, frequencies_hz: [0.25,\n     \
        \ 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0], points: 186459, r2: 0.994810591432481,\n    velocity_gain_v_per_m_s:\
        \ 28.753050865842592}}"
      warnings: none
      tuning: lowest mean max |e| (0.180 um over 15 runs at 10000 Hz) among 45 stable-checked gain sets;
        margin met (+1 sample, x1.5); the CMA-ES refinement took the mean from 0.447 to 0.420 um; the
        integral band 0.15 um took the mean of two looks from 0.427 to 0.277 um
      tuning_rig_minutes: '108.5'
      tuning_start: "{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, proposed.integral_band: 0.0,\n\
        \  proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0}"
      tuning_settings: "{backoff: 0.8, cutoff_floor: 20.0, duration: 4.2, encoder_resolution: 1.0e-07,\
        \ hold_tolerance: 1.25e-07,\n  improvement: 0.02, integral_band_counts: [0.0, 1.5, 2.5, 4.5, 6.5],\
        \ ka_reference: 125000.0,\n  loop_delay: 0.0, margin_delay: 1.0, margin_gain: 1.5, max_backoffs:\
        \ 5, max_steps: 4,\n  max_trials: 100, nyquist_fraction: 0.6, refine_population: 6, refine_range:\
        \ 4.0,\n  refine_sigma: 0.3465735902799727, refine_trials: 30, residual_factor: 10.0, runs_per_target:\
        \ 3,\n  stable_limit: 5.0e-06, step_factor: 1.4142135623730951, step_time: 0.2, targets: [\n \
        \   -0.001, -0.0005, 0.0003, 0.0007, 0.001], window: [2.2, 4.2]}"
      tuning_trials: '[{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 1, offset_um: 0.0557,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        40000000000.0, proposed.kp: 4.0, residual_hz: 6.0, score_um: 0.7667, stable: true, stage: start,
        steady_um: 0.0177, trips: 0, vibration_um: 0.6667, worst_um: 1.0}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 2, offset_um: 0.0236, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz:
        6.5, score_um: 0.7067, stable: true, stage: margin, steady_um: 0.0096, trips: 0, vibration_um:
        0.6267, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 3, offset_um:
        0.0257, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15,
        proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz: 11.0, score_um: 0.6933, stable: true,
        stage: margin, steady_um: 0.008, trips: 0, vibration_um: 0.6067, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 4, offset_um: 0.015, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 5.6569, residual_hz:
        7.5, score_um: 0.78, stable: true, stage: kp, steady_um: 0.0067, trips: 0, vibration_um: 0.65,
        worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 5, offset_um: 0.0323,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        28284000000.0, proposed.kp: 2.8284, residual_hz: 3.5, score_um: 0.7867, stable: true, stage: kp,
        steady_um: 0.0108, trips: 0, vibration_um: 0.5967, worst_um: 1.1}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 6, offset_um: 0.0195, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz:
        6.0, score_um: 0.7267, stable: true, stage: ki, steady_um: 0.009, trips: 0, vibration_um: 0.6233,
        worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 7, offset_um: 0.0225,
        probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        56569000000.0, proposed.kp: 4.0, residual_hz: 6.5, score_um: 0.78, stable: true, stage: margin,
        steady_um: 0.0114, trips: 0, vibration_um: 0.67, worst_um: 1.2}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 8, offset_um: 0.0172, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz:
        12.0, score_um: 0.6533, stable: true, stage: margin, steady_um: 0.0057, trips: 0, vibration_um:
        0.5967, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 9, offset_um:
        0.0249, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        80000000000.0, proposed.kp: 4.0, residual_hz: 7.0, score_um: 0.7733, stable: true, stage: ki,
        steady_um: 0.0079, trips: 0, vibration_um: 0.6933, worst_um: 1.0}, {acceleration_cutoff: 60.0,
        derivative_cutoff: 60.0, index: 10, offset_um: 0.0243, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz:
        8.0, score_um: 0.9933, stable: true, stage: f_d, steady_um: 0.0095, trips: 0, vibration_um: 0.8467,
        worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 11, offset_um: 0.0296,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki:
        56569000000.0, proposed.kp: 4.0, residual_hz: 6.5, score_um: 0.6067, stable: true, stage: kd,
        steady_um: 0.0126, trips: 0, vibration_um: 0.53, worst_um: 0.8}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 12, offset_um: 0.0218, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz:
        6.5, score_um: 0.6333, stable: true, stage: margin, steady_um: 0.0068, trips: 0, vibration_um:
        0.5367, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 13, offset_um:
        1479.3976, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd:
        0.21213, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 7.0, score_um: 846.14, stable:
        false, stage: margin, steady_um: 830.5129, trips: 13, vibration_um: 76.17, worst_um: 1510.5},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 14, offset_um: 0.0319, probe: nominal,
        proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.10607, proposed.ki: 56569000000.0,
        proposed.kp: 4.0, residual_hz: 6.5, score_um: 0.76, stable: true, stage: kd, steady_um: 0.0128,
        trips: 0, vibration_um: 0.6767, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 15, offset_um: 0.0233, probe: nominal, proposed.integral_band: 0.0, proposed.ka:
        125000.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 4.0, score_um:
        0.5, stable: true, stage: ka, steady_um: 0.009, trips: 0, vibration_um: 0.3933, worst_um: 0.7},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 16, offset_um: 0.0282, probe: extra_delay=1,
        proposed.integral_band: 0.0, proposed.ka: 125000.0, proposed.kd: 0.15, proposed.ki: 56569000000.0,
        proposed.kp: 4.0, residual_hz: 4.5, score_um: 0.5133, stable: true, stage: margin, steady_um:
        0.0073, trips: 0, vibration_um: 0.4433, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 17, offset_um: 0.0138, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka:
        125000.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 8.5, score_um:
        0.3467, stable: true, stage: margin, steady_um: 0.0037, trips: 0, vibration_um: 0.2767, worst_um:
        0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 18, offset_um: 0.0268, probe:
        nominal, proposed.integral_band: 0.0, proposed.ka: 176780.0, proposed.kd: 0.15, proposed.ki: 56569000000.0,
        proposed.kp: 4.0, residual_hz: 3.5, score_um: 0.4467, stable: true, stage: ka, steady_um: 0.0079,
        trips: 0, vibration_um: 0.3567, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 19, offset_um: 0.0078, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka:
        176780.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 4.0, score_um:
        0.4467, stable: true, stage: margin, steady_um: 0.0031, trips: 0, vibration_um: 0.38, worst_um:
        0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 20, offset_um: 0.0178, probe:
        gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 176780.0, proposed.kd: 0.15, proposed.ki:
        56569000000.0, proposed.kp: 4.0, residual_hz: 8.0, score_um: 0.4333, stable: true, stage: margin,
        steady_um: 0.0058, trips: 0, vibration_um: 0.39, worst_um: 0.6}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 21, offset_um: 0.0184, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 250000.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz:
        4.5, score_um: 0.4267, stable: true, stage: ka, steady_um: 0.0063, trips: 0, vibration_um: 0.3433,
        worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 22, offset_um: 0.0105,
        probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 250000.0, proposed.kd: 0.15, proposed.ki:
        56569000000.0, proposed.kp: 4.0, residual_hz: 3.5, score_um: 0.4467, stable: true, stage: margin,
        steady_um: 0.0048, trips: 0, vibration_um: 0.4167, worst_um: 0.7}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 23, offset_um: 2.9816, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 250000.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz:
        202.0, score_um: 12.7533, stable: false, stage: margin, steady_um: 0.6095, trips: 0, vibration_um:
        11.5833, worst_um: 42.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 24, offset_um:
        2.5243, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 384300.0, proposed.kd: 0.2106,
        proposed.ki: 64980000000.0, proposed.kp: 7.372, residual_hz: 203.5, score_um: 7.3, stable: false,
        stage: cma, steady_um: 0.4996, trips: 0, vibration_um: 6.86, worst_um: 20.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 25, offset_um: 0.0256, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 167700.0, proposed.kd: 0.2085, proposed.ki: 40320000000.0, proposed.kp: 7.641,
        residual_hz: 6.0, score_um: 0.48, stable: true, stage: cma, steady_um: 0.0069, trips: 0, vibration_um:
        0.3567, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 26, offset_um:
        0.0158, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 292600.0, proposed.kd: 0.1577,
        proposed.ki: 65220000000.0, proposed.kp: 3.859, residual_hz: 3.5, score_um: 0.3133, stable: true,
        stage: cma, steady_um: 0.0059, trips: 0, vibration_um: 0.2567, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 27, offset_um: 0.0117, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 198400.0, proposed.kd: 0.1749, proposed.ki: 59010000000.0, proposed.kp: 5.207,
        residual_hz: 4.5, score_um: 0.3733, stable: true, stage: cma, steady_um: 0.004, trips: 0, vibration_um:
        0.3033, worst_um: 0.5}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 28, offset_um:
        0.0236, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 131500.0, proposed.kd: 0.1672,
        proposed.ki: 52690000000.0, proposed.kp: 6.713, residual_hz: 6.0, score_um: 0.5467, stable: true,
        stage: cma, steady_um: 0.0085, trips: 0, vibration_um: 0.4333, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 29, offset_um: 0.0213, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 136700.0, proposed.kd: 0.2024, proposed.ki: 70950000000.0, proposed.kp: 1.651,
        residual_hz: 4.0, score_um: 0.5667, stable: true, stage: cma, steady_um: 0.0086, trips: 0, vibration_um:
        0.4367, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 30, offset_um:
        0.2316, probe: validation, proposed.integral_band: 0.0, proposed.ka: 292600.0, proposed.kd: 0.1577,
        proposed.ki: 65220000000.0, proposed.kp: 3.859, residual_hz: 204.0, score_um: 0.7933, stable:
        false, stage: cma, steady_um: 0.0228, trips: 0, vibration_um: 0.72, worst_um: 6.3}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 31, offset_um: 0.0193, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 176780.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz:
        4.0, score_um: 0.4533, stable: true, stage: cma, steady_um: 0.006, trips: 0, vibration_um: 0.3967,
        worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 32, offset_um: 4.6785,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 331000.0, proposed.kd: 0.3035, proposed.ki:
        64900000000.0, proposed.kp: 5.56, residual_hz: 193.0, score_um: 15.58, stable: false, stage: cma,
        steady_um: 1.7174, trips: 0, vibration_um: 14.1767, worst_um: 33.8}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 33, offset_um: 0.0125, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 297900.0, proposed.kd: 0.1217, proposed.ki: 53300000000.0, proposed.kp: 7.067,
        residual_hz: 4.5, score_um: 0.3467, stable: true, stage: cma, steady_um: 0.006, trips: 0, vibration_um:
        0.2867, worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 34, offset_um:
        0.0272, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 134200.0, proposed.kd: 0.2944,
        proposed.ki: 61770000000.0, proposed.kp: 4.146, residual_hz: 4.5, score_um: 0.4067, stable: true,
        stage: cma, steady_um: 0.008, trips: 0, vibration_um: 0.3133, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 35, offset_um: 0.0207, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 251400.0, proposed.kd: 0.1443, proposed.ki: 58430000000.0, proposed.kp: 8.503,
        residual_hz: 5.0, score_um: 0.3867, stable: true, stage: cma, steady_um: 0.007, trips: 0, vibration_um:
        0.33, worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 36, offset_um:
        0.0148, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 125400.0, proposed.kd: 0.1801,
        proposed.ki: 103400000000.0, proposed.kp: 3.043, residual_hz: 5.0, score_um: 0.6133, stable: true,
        stage: cma, steady_um: 0.0057, trips: 0, vibration_um: 0.5033, worst_um: 1.1}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 37, offset_um: 0.0161, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 146300.0, proposed.kd: 0.1735, proposed.ki: 80260000000.0, proposed.kp: 4.851,
        residual_hz: 5.0, score_um: 0.48, stable: true, stage: cma, steady_um: 0.0061, trips: 0, vibration_um:
        0.39, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 38, offset_um:
        0.02, probe: validation, proposed.integral_band: 0.0, proposed.ka: 297900.0, proposed.kd: 0.1217,
        proposed.ki: 53300000000.0, proposed.kp: 7.067, residual_hz: 4.5, score_um: 0.3467, stable: true,
        stage: cma, steady_um: 0.0092, trips: 0, vibration_um: 0.2833, worst_um: 0.5}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 39, offset_um: 0.0267, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 297900.0, proposed.kd: 0.1217, proposed.ki: 53300000000.0, proposed.kp: 7.067,
        residual_hz: 6.0, score_um: 0.4467, stable: true, stage: margin, steady_um: 0.0096, trips: 0,
        vibration_um: 0.3733, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        40, offset_um: 0.8168, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 297900.0,
        proposed.kd: 0.1217, proposed.ki: 53300000000.0, proposed.kp: 7.067, residual_hz: 207.0, score_um:
        9.02, stable: false, stage: margin, steady_um: 0.374, trips: 0, vibration_um: 8.28, worst_um:
        17.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 41, offset_um: 0.022, probe:
        nominal, proposed.integral_band: 0.0, proposed.ka: 135300.0, proposed.kd: 0.1404, proposed.ki:
        73050000000.0, proposed.kp: 6.219, residual_hz: 6.0, score_um: 0.5467, stable: true, stage: cma,
        steady_um: 0.009, trips: 0, vibration_um: 0.4833, worst_um: 0.8}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 42, offset_um: 0.0096, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 159200.0, proposed.kd: 0.2118, proposed.ki: 70150000000.0, proposed.kp: 5.345,
        residual_hz: 5.0, score_um: 0.4933, stable: true, stage: cma, steady_um: 0.003, trips: 0, vibration_um:
        0.4067, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 43, offset_um:
        0.018, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 210000.0, proposed.kd: 0.1607,
        proposed.ki: 68880000000.0, proposed.kp: 7.832, residual_hz: 6.0, score_um: 0.46, stable: true,
        stage: cma, steady_um: 0.0079, trips: 0, vibration_um: 0.3833, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 44, offset_um: 0.0167, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 161600.0, proposed.kd: 0.1979, proposed.ki: 75900000000.0, proposed.kp: 11.51,
        residual_hz: 8.0, score_um: 0.4667, stable: true, stage: cma, steady_um: 0.0072, trips: 0, vibration_um:
        0.4067, worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 45, offset_um:
        0.0166, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 202600.0, proposed.kd: 0.1504,
        proposed.ki: 98220000000.0, proposed.kp: 6.035, residual_hz: 5.5, score_um: 0.4667, stable: true,
        stage: cma, steady_um: 0.0056, trips: 0, vibration_um: 0.4, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 46, offset_um: 0.0226, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 164000.0, proposed.kd: 0.1805, proposed.ki: 48120000000.0, proposed.kp: 6.261,
        residual_hz: 5.0, score_um: 0.42, stable: true, stage: cma, steady_um: 0.0074, trips: 0, vibration_um:
        0.36, worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 47, offset_um:
        0.0208, probe: validation, proposed.integral_band: 0.0, proposed.ka: 164000.0, proposed.kd: 0.1805,
        proposed.ki: 48120000000.0, proposed.kp: 6.261, residual_hz: 6.0, score_um: 0.4333, stable: true,
        stage: cma, steady_um: 0.0093, trips: 0, vibration_um: 0.34, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 48, offset_um: 0.0193, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 164000.0, proposed.kd: 0.1805, proposed.ki: 48120000000.0, proposed.kp: 6.261,
        residual_hz: 5.0, score_um: 0.5067, stable: true, stage: margin, steady_um: 0.0062, trips: 0,
        vibration_um: 0.41, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        49, offset_um: 0.0151, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 164000.0,
        proposed.kd: 0.1805, proposed.ki: 48120000000.0, proposed.kp: 6.261, residual_hz: 9.0, score_um:
        0.3733, stable: true, stage: margin, steady_um: 0.0055, trips: 0, vibration_um: 0.3167, worst_um:
        0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 50, offset_um: 0.0095, probe:
        nominal, proposed.integral_band: 0.0, proposed.ka: 133000.0, proposed.kd: 0.2088, proposed.ki:
        72940000000.0, proposed.kp: 7.672, residual_hz: 6.0, score_um: 0.3267, stable: true, stage: cma,
        steady_um: 0.0028, trips: 0, vibration_um: 0.2767, worst_um: 0.8}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 51, offset_um: 0.0226, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 201700.0, proposed.kd: 0.2126, proposed.ki: 54960000000.0, proposed.kp: 6.599,
        residual_hz: 4.0, score_um: 0.44, stable: true, stage: cma, steady_um: 0.0083, trips: 0, vibration_um:
        0.3467, worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 52, offset_um:
        0.017, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 221000.0, proposed.kd: 0.172,
        proposed.ki: 54780000000.0, proposed.kp: 11.66, residual_hz: 6.5, score_um: 0.4133, stable: true,
        stage: cma, steady_um: 0.0065, trips: 0, vibration_um: 0.33, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 53, offset_um: 0.0227, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 148100.0, proposed.kd: 0.09998, proposed.ki: 56740000000.0, proposed.kp: 8.66,
        residual_hz: 6.5, score_um: 0.5467, stable: true, stage: cma, steady_um: 0.0098, trips: 0, vibration_um:
        0.4633, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 54, offset_um:
        0.0171, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 232400.0, proposed.kd: 0.1454,
        proposed.ki: 42400000000.0, proposed.kp: 5.446, residual_hz: 3.5, score_um: 0.38, stable: true,
        stage: cma, steady_um: 0.0073, trips: 0, vibration_um: 0.2933, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 55, offset_um: 0.0252, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 183100.0, proposed.kd: 0.1305, proposed.ki: 51820000000.0, proposed.kp: 6.286,
        residual_hz: 4.5, score_um: 0.46, stable: true, stage: cma, steady_um: 0.0083, trips: 0, vibration_um:
        0.37, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 56, offset_um:
        0.0121, probe: validation, proposed.integral_band: 0.0, proposed.ka: 133000.0, proposed.kd: 0.2088,
        proposed.ki: 72940000000.0, proposed.kp: 7.672, residual_hz: 6.5, score_um: 0.5333, stable: true,
        stage: cma, steady_um: 0.0045, trips: 0, vibration_um: 0.4533, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 57, offset_um: 0.0214, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 182100.0, proposed.kd: 0.2107, proposed.ki: 48390000000.0, proposed.kp: 5.555,
        residual_hz: 3.5, score_um: 0.4, stable: true, stage: cma, steady_um: 0.0079, trips: 0, vibration_um:
        0.31, worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 58, offset_um:
        0.0237, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 375300.0, proposed.kd: 0.1446,
        proposed.ki: 34300000000.0, proposed.kp: 5.658, residual_hz: 3.5, score_um: 0.3333, stable: true,
        stage: cma, steady_um: 0.0082, trips: 0, vibration_um: 0.2533, worst_um: 0.5}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 59, offset_um: 0.0142, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 143800.0, proposed.kd: 0.2077, proposed.ki: 42720000000.0, proposed.kp: 7.602,
        residual_hz: 6.5, score_um: 0.4667, stable: true, stage: cma, steady_um: 0.0049, trips: 0, vibration_um:
        0.3567, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 60, offset_um:
        0.014, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 258900.0, proposed.kd: 0.2315,
        proposed.ki: 73860000000.0, proposed.kp: 4.76, residual_hz: 4.5, score_um: 0.42, stable: true,
        stage: cma, steady_um: 0.0056, trips: 0, vibration_um: 0.3667, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 61, offset_um: 0.025, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 157500.0, proposed.kd: 0.1917, proposed.ki: 43530000000.0, proposed.kp: 5.041,
        residual_hz: 4.5, score_um: 0.5, stable: true, stage: cma, steady_um: 0.0089, trips: 0, vibration_um:
        0.4133, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 62, offset_um:
        0.0226, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 274500.0, proposed.kd: 0.1577,
        proposed.ki: 53680000000.0, proposed.kp: 5.34, residual_hz: 4.0, score_um: 0.3733, stable: true,
        stage: cma, steady_um: 0.0069, trips: 0, vibration_um: 0.3, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 63, offset_um: 0.2988, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 375300.0, proposed.kd: 0.1446, proposed.ki: 34300000000.0, proposed.kp: 5.658,
        residual_hz: 208.0, score_um: 0.6867, stable: false, stage: cma, steady_um: 0.0274, trips: 0,
        vibration_um: 0.5967, worst_um: 6.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        64, offset_um: 0.1, probe: nominal, proposed.integral_band: 1.5e-07, proposed.ka: 164000.0, proposed.kd:
        0.1805, proposed.ki: 48120000000.0, proposed.kp: 6.261, residual_hz: 3.5, score_um: 0.18, stable:
        true, stage: band, steady_um: 0.0849, trips: 0, vibration_um: 0.09, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 65, offset_um: 0.1, probe: validation, proposed.integral_band:
        1.5e-07, proposed.ka: 164000.0, proposed.kd: 0.1805, proposed.ki: 48120000000.0, proposed.kp:
        6.261, residual_hz: 4.0, score_um: 0.3733, stable: true, stage: band, steady_um: 0.0699, trips:
        0, vibration_um: 0.23, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 66, offset_um: 0.2, probe: nominal, proposed.integral_band: 2.5e-07, proposed.ka: 164000.0,
        proposed.kd: 0.1805, proposed.ki: 48120000000.0, proposed.kp: 6.261, residual_hz: 0.0, score_um:
        0.1467, stable: true, stage: band, steady_um: 0.1467, trips: 0, vibration_um: 0.0, worst_um: 0.2},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 67, offset_um: 0.4, probe: nominal,
        proposed.integral_band: 4.5e-07, proposed.ka: 164000.0, proposed.kd: 0.1805, proposed.ki: 48120000000.0,
        proposed.kp: 6.261, residual_hz: 0.5, score_um: 0.2467, stable: true, stage: band, steady_um:
        0.2219, trips: 0, vibration_um: 0.04, worst_um: 0.5}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 68, offset_um: 0.6, probe: nominal, proposed.integral_band: 6.5e-07, proposed.ka:
        164000.0, proposed.kd: 0.1805, proposed.ki: 48120000000.0, proposed.kp: 6.261, residual_hz: 3.5,
        score_um: 0.3267, stable: true, stage: band, steady_um: 0.3063, trips: 0, vibration_um: 0.0267,
        worst_um: 0.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 69, offset_um: 0.1,
        probe: extra_delay=1, proposed.integral_band: 1.5e-07, proposed.ka: 164000.0, proposed.kd: 0.1805,
        proposed.ki: 48120000000.0, proposed.kp: 6.261, residual_hz: 6.0, score_um: 0.3067, stable: true,
        stage: margin, steady_um: 0.0346, trips: 0, vibration_um: 0.2333, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 70, offset_um: 0.1, probe: gain_scale=1.5, proposed.integral_band:
        1.5e-07, proposed.ka: 164000.0, proposed.kd: 0.1805, proposed.ki: 48120000000.0, proposed.kp:
        6.261, residual_hz: 8.5, score_um: 0.3067, stable: true, stage: margin, steady_um: 0.05, trips:
        0, vibration_um: 0.2267, worst_um: 0.5}]'
      tuning_tracking: 'tracking trial ka_scale=0.5 kd_scale=1: worst RMS 1.56 um; tracking trial ka_scale=0.5
        kd_scale=0.5: worst RMS 0.72 um; tracking trial ka_scale=0.25 kd_scale=0.5: worst RMS 0.64 um;
        tracking trial ka_scale=0.25 kd_scale=0.5 ki_scale=4: worst RMS 0.56 um; tracking trial ka_scale=0.25
        kd_scale=0.5 ki_scale=8: worst RMS 0.54 um; tracking margin (+1 sample of delay) ka_scale=0.25
        kd_scale=0.5 ki_scale=8: worst RMS 0.55 um'
