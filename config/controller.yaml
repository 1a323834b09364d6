# Controller parameters measured by the design procedure of the paper
# (section 3.2): S from the static x-u staircase (Fig. 5a), C_PV from P1-P2 vs u
# (Fig. 5b, 13), Compensator D from the amplitude relation (Fig. 8, eq. 3-4).
# Kp, Ki, Kd, f_d and Ka by its closed-loop trials (steps 2.1 and 3) where
# provenance.tuning says so. Written by pam_controller calibrate; SI units.
controller_node:
  ros__parameters:
    sample_rate: 1000.0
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
      kp: 2.263
      ki: 11310000000.0
      kd: 0.12
      ka: 125000.0
      integral_band: 1.5e-07
    tables:
      feedforward_position:
      - -0.001420298
      - -0.001389383
      - -0.001342608
      - -0.001277393
      - -0.001179651
      - -0.001041062
      - -0.0008633754
      - -0.0006502799
      - -0.0004319232
      - -0.0002146322
      - 2.26e-08
      - 0.0002143226
      - 0.0004314661
      - 0.0006507085
      - 0.0008640394
      - 0.001039558
      - 0.001179489
      - 0.001276914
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
      cpv_gain: 2.2149e-06
      compensator_band: 1.0e-07
      compensator_slope: 401976000.0
      compensator_step: 1396.3
      compensator_span: 0.00142
    design_rates:
    - 1000.0
    tracking:
      velocity_gain: 28.79
      acceleration_gain: 0.1619
      ka_scale: 0.25
      creep_gain: 220.4
      creep_time: 0.2
      kd_scale: 0.5
      ki_scale: 8.0
    answer_delay_tolerance: 1.0
    provenance:
      date: '2026-12-20T10:08:34+00:00'
      source: library simulator (config/plant.yaml)
      sample_rate_hz: 1000.0
      plan: "{dwell: 1.0, lead_in: 2, max_voltage: 1.5, motion_sines: [[0.25, 0.4], [0.5, 0.4],\n    [1.0,\
        \ 0.4], [2.0, 0.4], [3.0, 0.4], [5.0, 0.4], [8.0, 0.4], [12.0, 0.4], [20.0,\n      0.4]], position_limit:\
        \ 0.002, sine_amplitudes: [0.005, 0.01, 0.02, 0.03, 0.05],\n  sine_duration: 2.0, sine_frequencies:\
        \ [5.0, 10.0], sine_offsets: [-0.5, 0.0, 0.5],\n  step: 0.1, voltage_limit: 2.0}"
      fits: "{compensator: {dead_zone_pa: 1396.3413399976216, dead_zone_stderr: 109.01468570759786,\n\
        \    points: 28, residual_rms_pa: 387.7721313680955, slope_pa_per_m: 401976449.7781887,\n    slope_stderr:\
        \ 6988694.589383439}, cpv: {fit_range_v: [-1.0, 1.0], gain_v_per_pa: 2.2149036436373067e-06,\n\
        \    points: 21, residual_rms_pa: 39632.09434123066, stderr: 7.179694830562779e-08},\n  feedforward:\
        \ {hysteresis_m: 3.553720000000002e-05, monotone_violation_m: 0.0, points: 21,\n    saturated_above_v:\
        \ 1.1, saturated_below_v: -1.1}, motion: {acceleration_gain_v_per_m_s2: 0.1619134478736619,\n\
        \    creep_gain_v_per_m: 220.41847374522612, creep_time_s: 0.2, frequencies_hz: [0.25,\n     \
        \ 0.5, 1.0, 2.0, 3.0, 5.0, 8.0, 12.0, 20.0], points: 18642, r2: 0.9943111626557947,\n    velocity_gain_v_per_m_s:\
        \ 28.78664307437418}}"
      warnings: none
      tuning: lowest mean max |e| (0.587 um over 15 runs at 1000 Hz) among 49 stable-checked gain sets;
        margin met (+1 sample, x1.5); Table 1's gains lacked the margin here and were scaled by 0.8^1
        before the search; the integral band 0.15 um took the mean of two looks from 0.630 to 0.540 um
      tuning_rig_minutes: '114.7'
      tuning_start: "{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, proposed.integral_band: 0.0,\n\
        \  proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0}"
      tuning_settings: "{backoff: 0.8, cutoff_floor: 20.0, duration: 4.2, encoder_resolution: 1.0e-07,\
        \ hold_tolerance: 1.25e-07,\n  improvement: 0.02, integral_band_counts: [0.0, 1.5, 2.5, 4.5, 6.5],\
        \ ka_reference: 125000.0,\n  loop_delay: 0.0, margin_delay: 1.0, margin_gain: 1.5, max_backoffs:\
        \ 5, max_steps: 4,\n  max_trials: 100, nyquist_fraction: 0.6, refine_population: 6, refine_range:\
        \ 4.0,\n  refine_sigma: 0.3465735902799727, refine_trials: 30, residual_factor: 10.0, runs_per_target:\
        \ 3,\n  stable_limit: 5.0e-06, step_factor: 1.4142135623730951, step_time: 0.2, targets: [\n \
        \   -0.001, -0.0005, 0.0003, 0.0007, 0.001], window: [2.2, 4.2]}"
      tuning_trials: '[{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 1, offset_um: 0.0436,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        40000000000.0, proposed.kp: 4.0, residual_hz: 8.0, score_um: 0.8667, stable: true, stage: start,
        steady_um: 0.0117, trips: 0, vibration_um: 0.7733, worst_um: 1.3}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 2, offset_um: 989.0445, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz:
        4.5, score_um: 558.0333, stable: false, stage: margin, steady_um: 557.3916, trips: 13, vibration_um:
        1.5233, worst_um: 990.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 3, offset_um:
        1508.4131, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd:
        0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz: 2.0, score_um: 1048.3133, stable:
        false, stage: margin, steady_um: 1046.6711, trips: 15, vibration_um: 3.6733, worst_um: 1511.2},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 4, offset_um: 0.0273, probe: nominal,
        proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0,
        proposed.kp: 3.2, residual_hz: 5.5, score_um: 0.9533, stable: true, stage: backoff, steady_um:
        0.0121, trips: 0, vibration_um: 0.7767, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 5, offset_um: 0.0218, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka:
        0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0, proposed.kp: 3.2, residual_hz: 7.0, score_um:
        1.1733, stable: true, stage: margin, steady_um: 0.0105, trips: 0, vibration_um: 1.0267, worst_um:
        1.5}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 6, offset_um: 0.0206, probe:
        gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki:
        32000000000.0, proposed.kp: 3.2, residual_hz: 13.5, score_um: 0.8, stable: true, stage: margin,
        steady_um: 0.0067, trips: 0, vibration_um: 0.7267, worst_um: 1.1}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 7, offset_um: 0.0178, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 45255000000.0, proposed.kp: 4.5255, residual_hz:
        8.0, score_um: 0.9467, stable: true, stage: kp, steady_um: 0.0086, trips: 0, vibration_um: 0.76,
        worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 8, offset_um: 0.0489,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki:
        22627000000.0, proposed.kp: 2.2627, residual_hz: 5.0, score_um: 0.8933, stable: true, stage: kp,
        steady_um: 0.017, trips: 0, vibration_um: 0.7333, worst_um: 1.3}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 9, offset_um: 0.0501, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 22627000000.0, proposed.kp: 2.2627, residual_hz:
        5.0, score_um: 1.1267, stable: true, stage: margin, steady_um: 0.0219, trips: 0, vibration_um:
        0.9467, worst_um: 1.5}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 10, offset_um:
        0.0349, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.12,
        proposed.ki: 22627000000.0, proposed.kp: 2.2627, residual_hz: 10.0, score_um: 0.7867, stable:
        true, stage: margin, steady_um: 0.009, trips: 0, vibration_um: 0.68, worst_um: 1.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 11, offset_um: 0.0484, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 16000000000.0, proposed.kp: 1.6, residual_hz:
        3.5, score_um: 0.88, stable: true, stage: kp, steady_um: 0.0194, trips: 0, vibration_um: 0.71,
        worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 12, offset_um: 0.0315,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki:
        32000000000.0, proposed.kp: 2.2627, residual_hz: 4.5, score_um: 0.9267, stable: true, stage: ki,
        steady_um: 0.0165, trips: 0, vibration_um: 0.82, worst_um: 1.1}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 13, offset_um: 0.0481, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 16000000000.0, proposed.kp: 2.2627, residual_hz:
        3.5, score_um: 0.7533, stable: true, stage: ki, steady_um: 0.0155, trips: 0, vibration_um: 0.6233,
        worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 14, offset_um: 0.0497,
        probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki:
        16000000000.0, proposed.kp: 2.2627, residual_hz: 4.5, score_um: 1.14, stable: true, stage: margin,
        steady_um: 0.0269, trips: 0, vibration_um: 0.9433, worst_um: 1.5}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 15, offset_um: 0.034, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 16000000000.0, proposed.kp: 2.2627, residual_hz:
        12.5, score_um: 0.8867, stable: true, stage: margin, steady_um: 0.0111, trips: 0, vibration_um:
        0.7667, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 16, offset_um:
        0.1056, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki:
        11314000000.0, proposed.kp: 2.2627, residual_hz: 4.5, score_um: 0.7067, stable: true, stage: ki,
        steady_um: 0.0203, trips: 0, vibration_um: 0.4933, worst_um: 1.4}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 17, offset_um: 0.0663, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz:
        6.0, score_um: 1.32, stable: true, stage: margin, steady_um: 0.0245, trips: 0, vibration_um: 0.9733,
        worst_um: 1.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 18, offset_um: 0.0366,
        probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki:
        11314000000.0, proposed.kp: 2.2627, residual_hz: 10.5, score_um: 0.7667, stable: true, stage:
        margin, steady_um: 0.0155, trips: 0, vibration_um: 0.67, worst_um: 1.1}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 19, offset_um: 0.1017, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 8000000000.0, proposed.kp: 2.2627, residual_hz:
        4.0, score_um: 0.9867, stable: true, stage: ki, steady_um: 0.0291, trips: 0, vibration_um: 0.67,
        worst_um: 1.4}, {acceleration_cutoff: 45.0, derivative_cutoff: 45.0, index: 20, offset_um: 0.0479,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki:
        11314000000.0, proposed.kp: 2.2627, residual_hz: 4.5, score_um: 1.22, stable: true, stage: f_d,
        steady_um: 0.0188, trips: 0, vibration_um: 0.9033, worst_um: 1.7}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 21, offset_um: 0.0591, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.16971, proposed.ki: 11314000000.0, proposed.kp: 2.2627,
        residual_hz: 4.5, score_um: 0.8733, stable: true, stage: kd, steady_um: 0.0289, trips: 0, vibration_um:
        0.7, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 22, offset_um:
        0.0604, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.084853,
        proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 3.5, score_um: 0.9667, stable: true,
        stage: kd, steady_um: 0.026, trips: 0, vibration_um: 0.8133, worst_um: 1.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 23, offset_um: 0.0717, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 125000.0, proposed.kd: 0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627,
        residual_hz: 4.5, score_um: 0.6667, stable: true, stage: ka, steady_um: 0.0246, trips: 0, vibration_um:
        0.55, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 24, offset_um:
        0.0525, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 125000.0, proposed.kd:
        0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 4.5, score_um: 0.8467, stable:
        true, stage: margin, steady_um: 0.016, trips: 0, vibration_um: 0.66, worst_um: 1.4}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 25, offset_um: 0.0469, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 125000.0, proposed.kd: 0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627,
        residual_hz: 8.0, score_um: 0.6, stable: true, stage: margin, steady_um: 0.016, trips: 0, vibration_um:
        0.4867, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 26, offset_um:
        0.0533, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 176780.0, proposed.kd: 0.12,
        proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 3.5, score_um: 0.58, stable: true,
        stage: ka, steady_um: 0.0191, trips: 0, vibration_um: 0.42, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 27, offset_um: 989.6765, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 176780.0, proposed.kd: 0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627,
        residual_hz: 4.5, score_um: 191.4267, stable: false, stage: margin, steady_um: 190.5212, trips:
        4, vibration_um: 1.0, worst_um: 990.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 28, offset_um: 1508.4706, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka:
        176780.0, proposed.kd: 0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 7.0,
        score_um: 960.12, stable: false, stage: margin, steady_um: 958.7879, trips: 12, vibration_um:
        3.31, worst_um: 1511.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 29, offset_um:
        0.0425, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 88388.0, proposed.kd: 0.12,
        proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 3.5, score_um: 0.7267, stable: true,
        stage: ka, steady_um: 0.0152, trips: 0, vibration_um: 0.5433, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 30, offset_um: 688.7477, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 271800.0, proposed.kd: 0.1685, proposed.ki: 13000000000.0, proposed.kp: 4.17,
        residual_hz: 4.5, score_um: 79.1533, stable: false, stage: cma, steady_um: 78.598, trips: 2, vibration_um:
        0.5733, worst_um: 688.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 31, offset_um:
        0.0779, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 118600.0, proposed.kd: 0.1668,
        proposed.ki: 8063000000.0, proposed.kp: 4.322, residual_hz: 4.5, score_um: 0.7067, stable: true,
        stage: cma, steady_um: 0.0253, trips: 0, vibration_um: 0.54, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 32, offset_um: 0.053, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 206900.0, proposed.kd: 0.1261, proposed.ki: 13040000000.0, proposed.kp: 2.183,
        residual_hz: 3.0, score_um: 0.6733, stable: true, stage: cma, steady_um: 0.0265, trips: 0, vibration_um:
        0.4933, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 33, offset_um:
        0.1, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 140300.0, proposed.kd: 0.14, proposed.ki:
        11800000000.0, proposed.kp: 2.946, residual_hz: 3.5, score_um: 0.6267, stable: true, stage: cma,
        steady_um: 0.0302, trips: 0, vibration_um: 0.5033, worst_um: 0.8}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 34, offset_um: 0.0462, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 92970.0, proposed.kd: 0.1338, proposed.ki: 10540000000.0, proposed.kp: 3.798,
        residual_hz: 4.0, score_um: 0.66, stable: true, stage: cma, steady_um: 0.02, trips: 0, vibration_um:
        0.5267, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 35, offset_um:
        0.0558, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 96650.0, proposed.kd: 0.1619,
        proposed.ki: 14190000000.0, proposed.kp: 0.9341, residual_hz: 3.5, score_um: 0.72, stable: true,
        stage: cma, steady_um: 0.0316, trips: 0, vibration_um: 0.5533, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 36, offset_um: 0.0521, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 140300.0, proposed.kd: 0.14, proposed.ki: 11800000000.0, proposed.kp: 2.946,
        residual_hz: 6.0, score_um: 0.72, stable: true, stage: cma, steady_um: 0.0192, trips: 0, vibration_um:
        0.56, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 37, offset_um:
        0.0634, probe: validation, proposed.integral_band: 0.0, proposed.ka: 125000.0, proposed.kd: 0.12,
        proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 4.0, score_um: 0.5933, stable: true,
        stage: cma, steady_um: 0.0215, trips: 0, vibration_um: 0.4633, worst_um: 1.1}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 38, offset_um: 0.0852, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 171900.0, proposed.kd: 0.2445, proposed.ki: 14040000000.0, proposed.kp: 4.227,
        residual_hz: 4.5, score_um: 0.6067, stable: true, stage: cma, steady_um: 0.0243, trips: 0, vibration_um:
        0.4367, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 39, offset_um:
        0.0786, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 200300.0, proposed.kd: 0.1033,
        proposed.ki: 9799000000.0, proposed.kp: 4.22, residual_hz: 4.0, score_um: 0.7, stable: true, stage:
        cma, steady_um: 0.0256, trips: 0, vibration_um: 0.5533, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 40, offset_um: 0.0622, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 86110.0, proposed.kd: 0.1987, proposed.ki: 14610000000.0, proposed.kp: 2.355,
        residual_hz: 3.5, score_um: 0.7, stable: true, stage: cma, steady_um: 0.0222, trips: 0, vibration_um:
        0.53, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 41, offset_um:
        0.0505, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 157300.0, proposed.kd: 0.106,
        proposed.ki: 11110000000.0, proposed.kp: 4.845, residual_hz: 5.5, score_um: 0.7467, stable: true,
        stage: cma, steady_um: 0.0188, trips: 0, vibration_um: 0.5867, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 42, offset_um: 0.0266, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 112700.0, proposed.kd: 0.129, proposed.ki: 22190000000.0, proposed.kp: 1.636,
        residual_hz: 3.5, score_um: 0.72, stable: true, stage: cma, steady_um: 0.012, trips: 0, vibration_um:
        0.5567, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 43, offset_um:
        0.0677, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 111700.0, proposed.kd: 0.1185,
        proposed.ki: 16730000000.0, proposed.kp: 2.559, residual_hz: 4.0, score_um: 0.6933, stable: true,
        stage: cma, steady_um: 0.0182, trips: 0, vibration_um: 0.53, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 44, offset_um: 490.0391, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 171900.0, proposed.kd: 0.2445, proposed.ki: 14040000000.0, proposed.kp: 4.227,
        residual_hz: 6.0, score_um: 66.04, stable: false, stage: cma, steady_um: 65.3555, trips: 2, vibration_um:
        0.64, worst_um: 490.6}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 45, offset_um:
        0.0362, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 170300.0, proposed.kd: 0.1572,
        proposed.ki: 17260000000.0, proposed.kp: 2.503, residual_hz: 4.5, score_um: 0.6533, stable: true,
        stage: cma, steady_um: 0.0124, trips: 0, vibration_um: 0.4967, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 46, offset_um: 0.0649, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 113600.0, proposed.kd: 0.1876, proposed.ki: 17000000000.0, proposed.kp: 2.261,
        residual_hz: 4.0, score_um: 0.7, stable: true, stage: cma, steady_um: 0.0198, trips: 0, vibration_um:
        0.5267, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 47, offset_um:
        0.0666, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 123900.0, proposed.kd: 0.1209,
        proposed.ki: 13280000000.0, proposed.kp: 2.504, residual_hz: 4.0, score_um: 0.72, stable: true,
        stage: cma, steady_um: 0.0235, trips: 0, vibration_um: 0.5433, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 48, offset_um: 0.0636, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 140400.0, proposed.kd: 0.1542, proposed.ki: 9181000000.0, proposed.kp: 2.934,
        residual_hz: 3.5, score_um: 0.5667, stable: true, stage: cma, steady_um: 0.0215, trips: 0, vibration_um:
        0.3967, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 49, offset_um:
        0.0437, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 145900.0, proposed.kd: 0.13,
        proposed.ki: 14590000000.0, proposed.kp: 1.707, residual_hz: 3.0, score_um: 0.68, stable: true,
        stage: cma, steady_um: 0.0216, trips: 0, vibration_um: 0.53, worst_um: 1.1}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 50, offset_um: 0.0303, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 109000.0, proposed.kd: 0.1545, proposed.ki: 18160000000.0, proposed.kp: 3.273,
        residual_hz: 4.5, score_um: 0.64, stable: true, stage: cma, steady_um: 0.0104, trips: 0, vibration_um:
        0.5067, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 51, offset_um:
        0.0569, probe: validation, proposed.integral_band: 0.0, proposed.ka: 140400.0, proposed.kd: 0.1542,
        proposed.ki: 9181000000.0, proposed.kp: 2.934, residual_hz: 4.0, score_um: 0.4867, stable: true,
        stage: cma, steady_um: 0.015, trips: 0, vibration_um: 0.3633, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 52, offset_um: 0.0774, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 140400.0, proposed.kd: 0.1542, proposed.ki: 9181000000.0, proposed.kp: 2.934,
        residual_hz: 4.5, score_um: 0.6733, stable: true, stage: margin, steady_um: 0.0158, trips: 0,
        vibration_um: 0.5433, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        53, offset_um: 1039.5744, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 140400.0,
        proposed.kd: 0.1542, proposed.ki: 9181000000.0, proposed.kp: 2.934, residual_hz: 8.5, score_um:
        69.96, stable: false, stage: margin, steady_um: 69.3208, trips: 1, vibration_um: 0.7233, worst_um:
        1041.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 54, offset_um: 0.043, probe:
        nominal, proposed.integral_band: 0.0, proposed.ka: 126000.0, proposed.kd: 0.1013, proposed.ki:
        19540000000.0, proposed.kp: 2.395, residual_hz: 3.5, score_um: 0.72, stable: true, stage: cma,
        steady_um: 0.0197, trips: 0, vibration_um: 0.5367, worst_um: 1.0}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 55, offset_um: 0.0219, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 147700.0, proposed.kd: 0.1485, proposed.ki: 18500000000.0, proposed.kp: 3.54,
        residual_hz: 4.5, score_um: 0.6, stable: true, stage: cma, steady_um: 0.0102, trips: 0, vibration_um:
        0.4533, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 56, offset_um:
        689.8301, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 193300.0, proposed.kd: 0.1967,
        proposed.ki: 19360000000.0, proposed.kp: 2.172, residual_hz: 3.5, score_um: 236.2533, stable:
        false, stage: cma, steady_um: 235.7109, trips: 6, vibration_um: 0.8267, worst_um: 690.5}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 57, offset_um: 0.0587, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 98860.0, proposed.kd: 0.1889, proposed.ki: 13850000000.0, proposed.kp: 1.683,
        residual_hz: 3.0, score_um: 0.7067, stable: true, stage: cma, steady_um: 0.0234, trips: 0, vibration_um:
        0.5467, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 58, offset_um:
        0.0456, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 117300.0, proposed.kd: 0.2227,
        proposed.ki: 14590000000.0, proposed.kp: 3.845, residual_hz: 4.5, score_um: 0.5333, stable: true,
        stage: cma, steady_um: 0.0132, trips: 0, vibration_um: 0.4, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 59, offset_um: 0.0315, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 107400.0, proposed.kd: 0.1844, proposed.ki: 14100000000.0, proposed.kp: 2.767,
        residual_hz: 4.0, score_um: 0.6533, stable: true, stage: cma, steady_um: 0.013, trips: 0, vibration_um:
        0.4933, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 60, offset_um:
        0.0464, probe: validation, proposed.integral_band: 0.0, proposed.ka: 117300.0, proposed.kd: 0.2227,
        proposed.ki: 14590000000.0, proposed.kp: 3.845, residual_hz: 7.5, score_um: 0.64, stable: true,
        stage: cma, steady_um: 0.0152, trips: 0, vibration_um: 0.5433, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 61, offset_um: 0.0408, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 158600.0, proposed.kd: 0.1206, proposed.ki: 15100000000.0, proposed.kp: 3.779,
        residual_hz: 3.5, score_um: 0.54, stable: true, stage: cma, steady_um: 0.0133, trips: 0, vibration_um:
        0.44, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 62, offset_um:
        0.0778, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 97640.0, proposed.kd: 0.1395,
        proposed.ki: 15030000000.0, proposed.kp: 1.861, residual_hz: 3.5, score_um: 0.7533, stable: true,
        stage: cma, steady_um: 0.0195, trips: 0, vibration_um: 0.57, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 63, offset_um: 0.0426, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 207400.0, proposed.kd: 0.142, proposed.ki: 19170000000.0, proposed.kp: 3.802,
        residual_hz: 4.5, score_um: 0.64, stable: true, stage: cma, steady_um: 0.0165, trips: 0, vibration_um:
        0.5267, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 64, offset_um:
        0.0461, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 95310.0, proposed.kd: 0.1025,
        proposed.ki: 13830000000.0, proposed.kp: 4.677, residual_hz: 4.5, score_um: 0.78, stable: true,
        stage: cma, steady_um: 0.0178, trips: 0, vibration_um: 0.59, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 65, offset_um: 0.0389, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 187900.0, proposed.kd: 0.1289, proposed.ki: 13350000000.0, proposed.kp: 3.614,
        residual_hz: 4.0, score_um: 0.6933, stable: true, stage: cma, steady_um: 0.0146, trips: 0, vibration_um:
        0.5067, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 66, offset_um:
        0.0551, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 102900.0, proposed.kd: 0.1429,
        proposed.ki: 13750000000.0, proposed.kp: 3.202, residual_hz: 3.5, score_um: 0.7467, stable: true,
        stage: cma, steady_um: 0.0199, trips: 0, vibration_um: 0.5267, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 67, offset_um: 0.0327, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 158600.0, proposed.kd: 0.1206, proposed.ki: 15100000000.0, proposed.kp: 3.779,
        residual_hz: 5.0, score_um: 0.66, stable: true, stage: cma, steady_um: 0.0146, trips: 0, vibration_um:
        0.55, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 68, offset_um:
        0.1, probe: nominal, proposed.integral_band: 1.5e-07, proposed.ka: 125000.0, proposed.kd: 0.12,
        proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 3.5, score_um: 0.5867, stable: true,
        stage: band, steady_um: 0.0363, trips: 0, vibration_um: 0.4467, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 69, offset_um: 0.1, probe: validation, proposed.integral_band:
        1.5e-07, proposed.ka: 125000.0, proposed.kd: 0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627,
        residual_hz: 4.0, score_um: 0.4933, stable: true, stage: band, steady_um: 0.0382, trips: 0, vibration_um:
        0.3433, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 70, offset_um:
        0.2, probe: nominal, proposed.integral_band: 2.5e-07, proposed.ka: 125000.0, proposed.kd: 0.12,
        proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 3.0, score_um: 0.4667, stable: true,
        stage: band, steady_um: 0.0698, trips: 0, vibration_um: 0.35, worst_um: 0.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 71, offset_um: 0.4, probe: nominal, proposed.integral_band:
        4.5e-07, proposed.ka: 125000.0, proposed.kd: 0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627,
        residual_hz: 1.5, score_um: 0.3333, stable: true, stage: band, steady_um: 0.2442, trips: 0, vibration_um:
        0.1367, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 72, offset_um:
        0.6, probe: nominal, proposed.integral_band: 6.5e-07, proposed.ka: 125000.0, proposed.kd: 0.12,
        proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 1.0, score_um: 0.3733, stable: true,
        stage: band, steady_um: 0.2877, trips: 0, vibration_um: 0.1233, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 73, offset_um: 0.1, probe: extra_delay=1, proposed.integral_band:
        1.5e-07, proposed.ka: 125000.0, proposed.kd: 0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627,
        residual_hz: 4.0, score_um: 0.7867, stable: true, stage: margin, steady_um: 0.0285, trips: 0,
        vibration_um: 0.61, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        74, offset_um: 0.1, probe: gain_scale=1.5, proposed.integral_band: 1.5e-07, proposed.ka: 125000.0,
        proposed.kd: 0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 8.0, score_um:
        0.36, stable: true, stage: margin, steady_um: 0.0513, trips: 0, vibration_um: 0.2933, worst_um:
        0.7}]'
      tuning_tracking: 'tracking trial ka_scale=0.5 kd_scale=1: worst RMS 41.98 um; tracking trial ka_scale=0.5
        kd_scale=0.5: worst RMS 1.62 um; tracking trial ka_scale=0.25 kd_scale=0.5: worst RMS 1.37 um;
        tracking trial ka_scale=0.25 kd_scale=0.5 ki_scale=4: worst RMS 1.11 um; tracking trial ka_scale=0.25
        kd_scale=0.5 ki_scale=8: worst RMS 0.99 um; tracking margin (+1 sample of delay) ka_scale=0.25
        kd_scale=0.5 ki_scale=8: worst RMS 1.58 um'
