# Controller parameters measured by the design procedure of the paper
# (section 3.2): S from the static x-u staircase (Fig. 5a), C_PV from P1-P2 vs u
# (Fig. 5b, 13), Compensator D from the amplitude relation (Fig. 8, eq. 3-4).
# Kp, Ki, Kd, f_d and Ka by its closed-loop trials (steps 2.1 and 3) where
# provenance.tuning says so. Written by pam_controller calibrate; SI units.
controller_node:
  ros__parameters:
    sample_rate: 500.0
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
    derivative_cutoff: 150.0
    acceleration_cutoff: 150.0
    pid:
      kp: 1200.0
      ki: 30000.0
      kd: 5.0
    proposed:
      kp: 1.448
      ki: 14480000000.0
      kd: 0.0768
      ka: 62500.0
      integral_band: 1.5e-07
    tables:
      feedforward_position:
      - -0.001420299
      - -0.001389382
      - -0.001342605
      - -0.001277393
      - -0.001179651
      - -0.001041062
      - -0.0008633766
      - -0.0006502796
      - -0.0004319234
      - -0.0002146306
      - 2.3e-08
      - 0.0002143246
      - 0.0004314658
      - 0.0006507084
      - 0.0008640402
      - 0.001039557
      - 0.001179489
      - 0.001276913
      - 0.001343163
      - 0.001388272
      - 0.001419333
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
      cpv_gain: 2.21498e-06
      compensator_band: 1.0e-07
      compensator_slope: 402219000.0
      compensator_step: 1397.2
      compensator_span: 0.00142
    design_rates:
    - 500.0
    tracking:
      velocity_gain: 28.85
      acceleration_gain: 0.1775
      ka_scale: 0.25
      creep_gain: 221.8
      creep_time: 0.2
      kd_scale: 0.5
      ki_scale: 8.0
    answer_delay_tolerance: 1.0
    provenance:
      date: '2026-12-20T10:09:35+00:00'
      source: library simulator (config/plant.yaml)
      sample_rate_hz: 500.0
      plan: "{dwell: 1.0, lead_in: 2, max_voltage: 1.5, motion_sines: [[0.25, 0.4], [0.5, 0.4],\n    [1.0,\
        \ 0.4], [2.0, 0.4], [3.0, 0.4], [5.0, 0.4], [8.0, 0.4], [12.0, 0.4], [20.0,\n      0.4]], position_limit:\
        \ 0.002, sine_amplitudes: [0.005, 0.01, 0.02, 0.03, 0.05],\n  sine_duration: 2.0, sine_frequencies:\
        \ [5.0, 10.0], sine_offsets: [-0.5, 0.0, 0.5],\n  step: 0.1, voltage_limit: 2.0}"
      fits: "{compensator: {dead_zone_pa: 1397.24753147694, dead_zone_stderr: 106.6290313804131,\n   \
        \ points: 28, residual_rms_pa: 379.42695419433466, slope_pa_per_m: 402218995.5424972,\n    slope_stderr:\
        \ 6838067.657302921}, cpv: {fit_range_v: [-1.0, 1.0], gain_v_per_pa: 2.2149807119479607e-06,\n\
        \    points: 21, residual_rms_pa: 39627.73329371381, stderr: 7.179404382750881e-08},\n  feedforward:\
        \ {hysteresis_m: 3.5563600000000027e-05, monotone_violation_m: 0.0, points: 21,\n    saturated_above_v:\
        \ 1.1, saturated_below_v: -1.1}, motion: {acceleration_gain_v_per_m_s2: 0.17746566509492112,\n\
        \    creep_gain_v_per_m: 221.84637934065415, creep_time_s: 0.2, frequencies_hz: [0.25,\n     \
        \ 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0], points: 9316, r2: 0.9938142148918492,\n    velocity_gain_v_per_m_s:\
        \ 28.847686472564178}}"
      warnings: none
      tuning: lowest mean max |e| (0.633 um over 15 runs at 500 Hz) among 50 stable-checked gain sets;
        margin met (+1 sample, x1.5); Table 1's gains lacked the margin here and were scaled by 0.8^3
        before the search; the integral band 0.15 um took the mean of two looks from 0.987 to 0.823 um
      tuning_rig_minutes: '102.3'
      tuning_start: "{acceleration_cutoff: 150.0, derivative_cutoff: 150.0, proposed.integral_band: 0.0,\n\
        \  proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0}"
      tuning_settings: "{backoff: 0.8, cutoff_floor: 20.0, duration: 4.2, encoder_resolution: 1.0e-07,\
        \ hold_tolerance: 1.25e-07,\n  improvement: 0.02, integral_band_counts: [0.0, 1.5, 2.5, 4.5, 6.5],\
        \ ka_reference: 125000.0,\n  loop_delay: 0.0, margin_delay: 1.0, margin_gain: 1.5, max_backoffs:\
        \ 5, max_steps: 4,\n  max_trials: 100, nyquist_fraction: 0.6, refine_population: 6, refine_range:\
        \ 4.0,\n  refine_sigma: 0.3465735902799727, refine_trials: 30, residual_factor: 10.0, runs_per_target:\
        \ 3,\n  stable_limit: 5.0e-06, step_factor: 1.4142135623730951, step_time: 0.2, targets: [\n \
        \   -0.001, -0.0005, 0.0003, 0.0007, 0.001], window: [2.2, 4.2]}"
      tuning_trials: '[{acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 1, offset_um: 689.8259,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        40000000000.0, proposed.kp: 4.0, residual_hz: 8.5, score_um: 275.1467, stable: false, stage: start,
        steady_um: 274.3735, trips: 8, vibration_um: 1.1, worst_um: 690.5}, {acceleration_cutoff: 150.0,
        derivative_cutoff: 150.0, index: 2, offset_um: 0.0313, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0, proposed.kp: 3.2, residual_hz:
        7.0, score_um: 1.08, stable: true, stage: backoff, steady_um: 0.0112, trips: 0, vibration_um:
        0.9733, worst_um: 1.9}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 3, offset_um:
        989.5696, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.12,
        proposed.ki: 32000000000.0, proposed.kp: 3.2, residual_hz: 0.5, score_um: 689.5733, stable: false,
        stage: margin, steady_um: 689.0726, trips: 15, vibration_um: 1.3267, worst_um: 990.6}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 4, offset_um: 1508.5339, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0, proposed.kp: 3.2, residual_hz:
        0.5, score_um: 1048.1067, stable: false, stage: margin, steady_um: 1046.8336, trips: 15, vibration_um:
        3.24, worst_um: 1511.2}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 5, offset_um:
        0.0875, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki:
        25600000000.0, proposed.kp: 2.56, residual_hz: 6.5, score_um: 1.1933, stable: true, stage: backoff,
        steady_um: 0.0246, trips: 0, vibration_um: 1.0567, worst_um: 1.7}, {acceleration_cutoff: 150.0,
        derivative_cutoff: 150.0, index: 6, offset_um: 688.8809, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz:
        8.5, score_um: 237.02, stable: false, stage: margin, steady_um: 235.703, trips: 6, vibration_um:
        1.5033, worst_um: 690.7}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 7, offset_um:
        1039.1854, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd:
        0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz: 14.0, score_um: 316.88, stable:
        false, stage: margin, steady_um: 315.619, trips: 6, vibration_um: 1.7933, worst_um: 1041.3}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 8, offset_um: 0.0587, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 20480000000.0, proposed.kp: 2.048, residual_hz:
        6.5, score_um: 1.0933, stable: true, stage: backoff, steady_um: 0.0225, trips: 0, vibration_um:
        0.91, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 9, offset_um:
        0.0733, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.0768,
        proposed.ki: 20480000000.0, proposed.kp: 2.048, residual_hz: 6.5, score_um: 1.7267, stable: true,
        stage: margin, steady_um: 0.0278, trips: 0, vibration_um: 1.4867, worst_um: 2.4}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 10, offset_um: 0.0303, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 20480000000.0, proposed.kp: 2.048, residual_hz:
        11.5, score_um: 1.12, stable: true, stage: margin, steady_um: 0.0117, trips: 0, vibration_um:
        1.03, worst_um: 1.7}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 11, offset_um:
        0.0563, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki:
        28963000000.0, proposed.kp: 2.8963, residual_hz: 8.0, score_um: 1.26, stable: true, stage: kp,
        steady_um: 0.0173, trips: 0, vibration_um: 1.1567, worst_um: 1.7}, {acceleration_cutoff: 150.0,
        derivative_cutoff: 150.0, index: 12, offset_um: 0.0362, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz:
        3.5, score_um: 1.0, stable: true, stage: kp, steady_um: 0.0142, trips: 0, vibration_um: 0.79,
        worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 13, offset_um: 0.0987,
        probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki:
        14482000000.0, proposed.kp: 1.4482, residual_hz: 6.5, score_um: 1.7267, stable: true, stage: margin,
        steady_um: 0.0381, trips: 0, vibration_um: 1.4133, worst_um: 2.1}, {acceleration_cutoff: 150.0,
        derivative_cutoff: 150.0, index: 14, offset_um: 0.0563, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz:
        9.5, score_um: 1.08, stable: true, stage: margin, steady_um: 0.0133, trips: 0, vibration_um: 0.8967,
        worst_um: 1.6}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 15, offset_um: 0.0684,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki:
        10240000000.0, proposed.kp: 1.024, residual_hz: 3.5, score_um: 1.2733, stable: true, stage: kp,
        steady_um: 0.0253, trips: 0, vibration_um: 1.04, worst_um: 1.6}, {acceleration_cutoff: 150.0,
        derivative_cutoff: 150.0, index: 16, offset_um: 0.045, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 20480000000.0, proposed.kp: 1.4482, residual_hz:
        3.5, score_um: 1.24, stable: true, stage: ki, steady_um: 0.0236, trips: 0, vibration_um: 1.04,
        worst_um: 1.8}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 17, offset_um: 0.0885,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki:
        10240000000.0, proposed.kp: 1.4482, residual_hz: 4.5, score_um: 1.2933, stable: true, stage: ki,
        steady_um: 0.0254, trips: 0, vibration_um: 1.0433, worst_um: 1.7}, {acceleration_cutoff: 35.0,
        derivative_cutoff: 35.0, index: 18, offset_um: 0.0446, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz:
        4.5, score_um: 1.3333, stable: true, stage: f_d, steady_um: 0.0178, trips: 0, vibration_um: 1.1167,
        worst_um: 1.7}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 19, offset_um: 0.116,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.10861, proposed.ki:
        14482000000.0, proposed.kp: 1.4482, residual_hz: 4.5, score_um: 1.1333, stable: true, stage: kd,
        steady_um: 0.0315, trips: 0, vibration_um: 0.9633, worst_um: 1.5}, {acceleration_cutoff: 150.0,
        derivative_cutoff: 150.0, index: 20, offset_um: 0.0466, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.054306, proposed.ki: 14482000000.0, proposed.kp: 1.4482,
        residual_hz: 4.5, score_um: 1.2933, stable: true, stage: kd, steady_um: 0.0198, trips: 0, vibration_um:
        1.06, worst_um: 1.8}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 21, offset_um:
        0.0545, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 125000.0, proposed.kd: 0.0768,
        proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz: 3.5, score_um: 0.9, stable: true,
        stage: ka, steady_um: 0.0235, trips: 0, vibration_um: 0.7567, worst_um: 1.3}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 22, offset_um: 989.4922, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 125000.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482,
        residual_hz: 4.0, score_um: 632.24, stable: false, stage: margin, steady_um: 631.2838, trips:
        12, vibration_um: 1.8533, worst_um: 990.7}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0,
        index: 23, offset_um: 1508.6963, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka:
        125000.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz: 0.5,
        score_um: 1048.24, stable: false, stage: margin, steady_um: 1046.7964, trips: 15, vibration_um:
        3.3367, worst_um: 1511.2}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 24, offset_um:
        0.0717, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 62500.0, proposed.kd: 0.0768,
        proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz: 4.0, score_um: 0.86, stable: true,
        stage: ka, steady_um: 0.0206, trips: 0, vibration_um: 0.67, worst_um: 1.4}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 25, offset_um: 0.0532, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 62500.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482,
        residual_hz: 5.5, score_um: 1.6267, stable: true, stage: margin, steady_um: 0.0253, trips: 0,
        vibration_um: 1.4067, worst_um: 2.2}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index:
        26, offset_um: 0.0447, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 62500.0,
        proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz: 8.5, score_um:
        1.08, stable: true, stage: margin, steady_um: 0.0157, trips: 0, vibration_um: 0.9367, worst_um:
        1.4}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 27, offset_um: 0.0556, probe:
        nominal, proposed.integral_band: 0.0, proposed.ka: 88388.0, proposed.kd: 0.0768, proposed.ki:
        14482000000.0, proposed.kp: 1.4482, residual_hz: 4.5, score_um: 1.18, stable: true, stage: ka,
        steady_um: 0.0277, trips: 0, vibration_um: 0.91, worst_um: 1.5}, {acceleration_cutoff: 150.0,
        derivative_cutoff: 150.0, index: 28, offset_um: 0.0727, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 44194.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482,
        residual_hz: 3.5, score_um: 1.1867, stable: true, stage: ka, steady_um: 0.0234, trips: 0, vibration_um:
        0.9667, worst_um: 1.6}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 29, offset_um:
        0.0499, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 135900.0, proposed.kd: 0.1078,
        proposed.ki: 16640000000.0, proposed.kp: 2.669, residual_hz: 6.5, score_um: 0.96, stable: true,
        stage: cma, steady_um: 0.0177, trips: 0, vibration_um: 0.7767, worst_um: 1.4}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 30, offset_um: 0.0834, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 59310.0, proposed.kd: 0.1067, proposed.ki: 10320000000.0, proposed.kp: 2.766,
        residual_hz: 5.0, score_um: 1.02, stable: true, stage: cma, steady_um: 0.0288, trips: 0, vibration_um:
        0.86, worst_um: 1.4}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 31, offset_um:
        0.0772, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 103500.0, proposed.kd: 0.08073,
        proposed.ki: 16700000000.0, proposed.kp: 1.397, residual_hz: 4.5, score_um: 0.98, stable: true,
        stage: cma, steady_um: 0.0302, trips: 0, vibration_um: 0.8167, worst_um: 1.5}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 32, offset_um: 0.0714, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 70160.0, proposed.kd: 0.08957, proposed.ki: 15110000000.0, proposed.kp: 1.885,
        residual_hz: 5.0, score_um: 1.1933, stable: true, stage: cma, steady_um: 0.0246, trips: 0, vibration_um:
        0.9633, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 33, offset_um:
        0.079, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 46490.0, proposed.kd: 0.0856,
        proposed.ki: 13490000000.0, proposed.kp: 2.431, residual_hz: 4.5, score_um: 1.1933, stable: true,
        stage: cma, steady_um: 0.0242, trips: 0, vibration_um: 0.9167, worst_um: 1.4}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 34, offset_um: 0.0465, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 48330.0, proposed.kd: 0.1036, proposed.ki: 18160000000.0, proposed.kp: 0.5978,
        residual_hz: 4.0, score_um: 1.16, stable: true, stage: cma, steady_um: 0.0216, trips: 0, vibration_um:
        0.9733, worst_um: 1.4}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 35, offset_um:
        989.6356, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 168900.0, proposed.kd: 0.1458,
        proposed.ki: 20900000000.0, proposed.kp: 1.025, residual_hz: 0.5, score_um: 689.6733, stable:
        false, stage: cma, steady_um: 689.1326, trips: 15, vibration_um: 1.2233, worst_um: 990.7}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 36, offset_um: 0.1366, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 151600.0, proposed.kd: 0.05572, proposed.ki: 12430000000.0, proposed.kp: 1.472,
        residual_hz: 3.0, score_um: 0.8733, stable: true, stage: cma, steady_um: 0.0189, trips: 0, vibration_um:
        0.69, worst_um: 1.3}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 37, offset_um:
        989.6075, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 79060.0, proposed.kd: 0.1814,
        proposed.ki: 23390000000.0, proposed.kp: 2.368, residual_hz: 0.5, score_um: 690.16, stable: false,
        stage: cma, steady_um: 689.5312, trips: 15, vibration_um: 1.59, worst_um: 990.7}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 38, offset_um: 0.0514, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 182200.0, proposed.kd: 0.06252, proposed.ki: 16140000000.0, proposed.kp: 1.868,
        residual_hz: 3.5, score_um: 0.88, stable: true, stage: cma, steady_um: 0.0186, trips: 0, vibration_um:
        0.72, worst_um: 1.3}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 39, offset_um:
        0.0339, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 37990.0, proposed.kd: 0.09644,
        proposed.ki: 30470000000.0, proposed.kp: 1.854, residual_hz: 5.0, score_um: 1.18, stable: true,
        stage: cma, steady_um: 0.0163, trips: 0, vibration_um: 0.9933, worst_um: 1.6}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 40, offset_um: 0.0754, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 73660.0, proposed.kd: 0.08675, proposed.ki: 24680000000.0, proposed.kp: 2.202,
        residual_hz: 5.5, score_um: 1.18, stable: true, stage: cma, steady_um: 0.0249, trips: 0, vibration_um:
        1.0133, worst_um: 1.6}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 41, offset_um:
        0.0463, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 91600.0, proposed.kd: 0.0621,
        proposed.ki: 13090000000.0, proposed.kp: 2.782, residual_hz: 4.5, score_um: 1.1733, stable: true,
        stage: cma, steady_um: 0.0186, trips: 0, vibration_um: 0.9167, worst_um: 1.7}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 42, offset_um: 0.0479, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 103800.0, proposed.kd: 0.04921, proposed.ki: 20290000000.0, proposed.kp: 1.863,
        residual_hz: 4.0, score_um: 1.1333, stable: true, stage: cma, steady_um: 0.0184, trips: 0, vibration_um:
        0.8367, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 43, offset_um:
        0.0724, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 160400.0, proposed.kd: 0.08034,
        proposed.ki: 13540000000.0, proposed.kp: 1.839, residual_hz: 4.5, score_um: 0.9667, stable: true,
        stage: cma, steady_um: 0.0249, trips: 0, vibration_um: 0.8133, worst_um: 1.3}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 44, offset_um: 0.0332, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 93010.0, proposed.kd: 0.1042, proposed.ki: 17370000000.0, proposed.kp: 1.874,
        residual_hz: 3.5, score_um: 0.9733, stable: true, stage: cma, steady_um: 0.0154, trips: 0, vibration_um:
        0.8, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 45, offset_um:
        0.0651, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 137400.0, proposed.kd: 0.04003,
        proposed.ki: 12380000000.0, proposed.kp: 1.792, residual_hz: 4.5, score_um: 1.0333, stable: true,
        stage: cma, steady_um: 0.0226, trips: 0, vibration_um: 0.9, worst_um: 1.6}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 46, offset_um: 989.6007, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 211300.0, proposed.kd: 0.05809, proposed.ki: 26120000000.0, proposed.kp: 1.352,
        residual_hz: 2.5, score_um: 670.9067, stable: false, stage: cma, steady_um: 670.1248, trips: 14,
        vibration_um: 1.6567, worst_um: 990.7}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0,
        index: 47, offset_um: 0.0476, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 133600.0,
        proposed.kd: 0.09123, proposed.ki: 19510000000.0, proposed.kp: 1.654, residual_hz: 4.5, score_um:
        1.0733, stable: true, stage: cma, steady_um: 0.0232, trips: 0, vibration_um: 0.8667, worst_um:
        1.4}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 48, offset_um: 0.1168, probe:
        nominal, proposed.integral_band: 0.0, proposed.ka: 164200.0, proposed.kd: 0.06068, proposed.ki:
        6457000000.0, proposed.kp: 1.905, residual_hz: 3.5, score_um: 0.8867, stable: true, stage: cma,
        steady_um: 0.043, trips: 0, vibration_um: 0.6533, worst_um: 1.4}, {acceleration_cutoff: 150.0,
        derivative_cutoff: 150.0, index: 49, offset_um: 0.0847, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 92530.0, proposed.kd: 0.1033, proposed.ki: 12330000000.0, proposed.kp: 1.043,
        residual_hz: 3.5, score_um: 1.0333, stable: true, stage: cma, steady_um: 0.0241, trips: 0, vibration_um:
        0.85, worst_um: 1.4}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 50, offset_um:
        0.0562, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 110800.0, proposed.kd: 0.07491,
        proposed.ki: 10230000000.0, proposed.kp: 1.445, residual_hz: 3.5, score_um: 0.9267, stable: true,
        stage: cma, steady_um: 0.0199, trips: 0, vibration_um: 0.73, worst_um: 1.5}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 51, offset_um: 0.0789, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 129800.0, proposed.kd: 0.09141, proposed.ki: 8557000000.0, proposed.kp: 1.367,
        residual_hz: 3.0, score_um: 0.9067, stable: true, stage: cma, steady_um: 0.0234, trips: 0, vibration_um:
        0.6633, worst_um: 1.6}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 52, offset_um:
        0.0577, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 61870.0, proposed.kd: 0.08743,
        proposed.ki: 16920000000.0, proposed.kp: 3.106, residual_hz: 6.5, score_um: 1.1533, stable: true,
        stage: cma, steady_um: 0.024, trips: 0, vibration_um: 0.8733, worst_um: 1.6}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 53, offset_um: 0.0299, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 80670.0, proposed.kd: 0.04853, proposed.ki: 18150000000.0, proposed.kp: 2.794,
        residual_hz: 6.0, score_um: 1.08, stable: true, stage: cma, steady_um: 0.015, trips: 0, vibration_um:
        0.89, worst_um: 1.6}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 54, offset_um:
        0.1052, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 139400.0, proposed.kd: 0.0348,
        proposed.ki: 10060000000.0, proposed.kp: 1.069, residual_hz: 3.0, score_um: 1.1, stable: true,
        stage: cma, steady_um: 0.0313, trips: 0, vibration_um: 0.7867, worst_um: 1.4}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 55, offset_um: 0.1041, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 84700.0, proposed.kd: 0.07117, proposed.ki: 8759000000.0, proposed.kp: 1.915,
        residual_hz: 5.0, score_um: 1.16, stable: true, stage: cma, steady_um: 0.0372, trips: 0, vibration_um:
        0.8633, worst_um: 1.4}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 56, offset_um:
        0.0774, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 71730.0, proposed.kd: 0.09318,
        proposed.ki: 6847000000.0, proposed.kp: 1.48, residual_hz: 4.0, score_um: 1.1067, stable: true,
        stage: cma, steady_um: 0.0362, trips: 0, vibration_um: 0.8033, worst_um: 1.5}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 57, offset_um: 0.1227, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 73730.0, proposed.kd: 0.06135, proposed.ki: 6660000000.0, proposed.kp: 0.9029,
        residual_hz: 3.5, score_um: 1.02, stable: true, stage: cma, steady_um: 0.0348, trips: 0, vibration_um:
        0.7833, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 58, offset_um:
        0.1175, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 117700.0, proposed.kd: 0.04754,
        proposed.ki: 5672000000.0, proposed.kp: 1.627, residual_hz: 3.5, score_um: 0.9133, stable: true,
        stage: cma, steady_um: 0.0353, trips: 0, vibration_um: 0.7333, worst_um: 1.5}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 59, offset_um: 0.0615, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 62500.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482,
        residual_hz: 5.0, score_um: 1.1133, stable: true, stage: band, steady_um: 0.0196, trips: 0, vibration_um:
        0.88, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 60, offset_um:
        0.1, probe: nominal, proposed.integral_band: 1.5e-07, proposed.ka: 62500.0, proposed.kd: 0.0768,
        proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz: 3.5, score_um: 0.6333, stable: true,
        stage: band, steady_um: 0.0294, trips: 0, vibration_um: 0.5, worst_um: 1.3}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 61, offset_um: 0.1, probe: validation, proposed.integral_band:
        1.5e-07, proposed.ka: 62500.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482,
        residual_hz: 5.0, score_um: 1.0133, stable: true, stage: band, steady_um: 0.0236, trips: 0, vibration_um:
        0.8267, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 62, offset_um:
        0.2, probe: nominal, proposed.integral_band: 2.5e-07, proposed.ka: 62500.0, proposed.kd: 0.0768,
        proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz: 4.0, score_um: 0.52, stable: true,
        stage: band, steady_um: 0.065, trips: 0, vibration_um: 0.3767, worst_um: 1.4}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 63, offset_um: 0.4, probe: nominal, proposed.integral_band:
        4.5e-07, proposed.ka: 62500.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482,
        residual_hz: 3.5, score_um: 0.4933, stable: true, stage: band, steady_um: 0.1653, trips: 0, vibration_um:
        0.3067, worst_um: 1.4}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 64, offset_um:
        0.6, probe: nominal, proposed.integral_band: 6.5e-07, proposed.ka: 62500.0, proposed.kd: 0.0768,
        proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz: 2.5, score_um: 0.64, stable: true,
        stage: band, steady_um: 0.2904, trips: 0, vibration_um: 0.3633, worst_um: 1.9}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 65, offset_um: 0.1144, probe: extra_delay=1, proposed.integral_band:
        1.5e-07, proposed.ka: 62500.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482,
        residual_hz: 4.5, score_um: 1.5867, stable: true, stage: margin, steady_um: 0.0318, trips: 0,
        vibration_um: 1.3833, worst_um: 2.4}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index:
        66, offset_um: 0.1, probe: gain_scale=1.5, proposed.integral_band: 1.5e-07, proposed.ka: 62500.0,
        proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz: 8.5, score_um:
        0.76, stable: true, stage: margin, steady_um: 0.0342, trips: 0, vibration_um: 0.63, worst_um:
        1.3}]'
      tuning_tracking: 'tracking trial ka_scale=0.5 kd_scale=1: worst RMS 3.39 um; tracking trial ka_scale=0.5
        kd_scale=0.5: worst RMS 1.83 um; tracking trial ka_scale=0.25 kd_scale=0.5: worst RMS 1.77 um;
        tracking trial ka_scale=0.25 kd_scale=0.5 ki_scale=4: worst RMS 1.31 um; tracking trial ka_scale=0.25
        kd_scale=0.5 ki_scale=8: worst RMS 1.14 um; tracking margin (+1 sample of delay) ka_scale=0.25
        kd_scale=0.5 ki_scale=8: worst RMS 1.80 um'
