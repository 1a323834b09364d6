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
      velocity_gain: 56.49
      acceleration_gain: -2.092
      ka_scale: 0.25
    provenance:
      date: '2026-12-15T04:55:09+00:00'
      source: library simulator (config/plant.yaml)
      sample_rate_hz: 1000.0
      plan: "{dwell: 1.0, lead_in: 2, max_voltage: 1.5, motion_sines: [[0.25, 0.4], [0.5, 0.4],\n    [1.0,\
        \ 0.4]], position_limit: 0.002, sine_amplitudes: [0.005, 0.01, 0.02, 0.03,\n    0.05], sine_duration:\
        \ 2.0, sine_frequencies: [5.0, 10.0], sine_offsets: [-0.5,\n    0.0, 0.5], step: 0.1, voltage_limit:\
        \ 2.0}"
      fits: "{compensator: {dead_zone_pa: 1396.3413399976216, dead_zone_stderr: 109.01468570759786,\n\
        \    points: 28, residual_rms_pa: 387.77213136809553, slope_pa_per_m: 401976449.7781887,\n   \
        \ slope_stderr: 6988694.589383439}, cpv: {fit_range_v: [-1.0, 1.0], gain_v_per_pa: 2.2149036436373067e-06,\n\
        \    points: 21, residual_rms_pa: 39632.094341230666, stderr: 7.179694830562778e-08},\n  feedforward:\
        \ {hysteresis_m: 3.553720000000002e-05, monotone_violation_m: 0.0, points: 21,\n    saturated_above_v:\
        \ 1.1, saturated_below_v: -1.1}, motion: {acceleration_gain_v_per_m_s2: -2.091901854837297,\n\
        \    points: 13910, r2: 0.939454082956739, velocity_gain_v_per_m_s: 56.488505768485474}}"
      warnings: none
      tuning: lowest mean max |e| (0.667 um over 15 runs at 1000 Hz) among 15 stable-checked gain sets;
        margin met (+1 sample, x1.5); Table 1's gains lacked the margin here and were scaled by 0.8^1
        before the search
      tuning_start: "{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, proposed.ka: 0.0, proposed.kd:\
        \ 0.15,\n  proposed.ki: 40000000000.0, proposed.kp: 4.0}"
      tuning_settings: "{backoff: 0.8, cutoff_floor: 20.0, duration: 4.2, improvement: 0.02, ka_reference:\
        \ 125000.0,\n  margin_delay: 1, margin_gain: 1.5, max_backoffs: 5, max_steps: 4, max_trials: 60,\n\
        \  nyquist_fraction: 0.6, residual_factor: 10.0, runs_per_target: 3, stable_limit: 5.0e-06,\n\
        \  step_factor: 1.4142135623730951, step_time: 0.2, targets: [-0.001, -0.0005, 0.0003,\n    0.0007,\
        \ 0.001], window: [2.2, 4.2]}"
      tuning_trials: '[{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 1, probe: nominal,
        proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz:
        8.0, score_um: 0.8667, stable: true, stage: start, steady_um: 0.0117, trips: 0, vibration_um:
        0.7733, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 2, probe:
        extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0,
        residual_hz: 0.5, score_um: 689.48, stable: false, stage: margin, steady_um: 689.155, trips: 5,
        vibration_um: 1.52, worst_um: 988.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        3, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp:
        4.0, residual_hz: 0.5, score_um: 1048.82, stable: false, stage: margin, steady_um: 1046.6442,
        trips: 5, vibration_um: 3.79, worst_um: 1511.2}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 4, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0,
        proposed.kp: 3.2, residual_hz: 5.5, score_um: 0.9533, stable: true, stage: backoff, steady_um:
        0.0121, trips: 0, vibration_um: 0.7767, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 5, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0,
        proposed.kp: 3.2, residual_hz: 7.0, score_um: 1.02, stable: true, stage: margin, steady_um: 0.011,
        trips: 0, vibration_um: 0.89, worst_um: 1.5}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 6, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0,
        proposed.kp: 3.2, residual_hz: 12.5, score_um: 0.64, stable: true, stage: margin, steady_um: 0.0043,
        trips: 0, vibration_um: 0.6, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 7, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 45255000000.0, proposed.kp:
        4.5255, residual_hz: 8.0, score_um: 0.9467, stable: true, stage: kp, steady_um: 0.0086, trips:
        0, vibration_um: 0.76, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 8, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 22627000000.0, proposed.kp:
        2.2627, residual_hz: 5.0, score_um: 0.8933, stable: true, stage: kp, steady_um: 0.017, trips:
        0, vibration_um: 0.7333, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 9, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 22627000000.0,
        proposed.kp: 2.2627, residual_hz: 5.0, score_um: 0.98, stable: true, stage: margin, steady_um:
        0.024, trips: 0, vibration_um: 0.76, worst_um: 1.5}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 10, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 22627000000.0,
        proposed.kp: 2.2627, residual_hz: 8.0, score_um: 0.58, stable: true, stage: margin, steady_um:
        0.0129, trips: 0, vibration_um: 0.49, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 11, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 16000000000.0,
        proposed.kp: 1.6, residual_hz: 3.5, score_um: 0.88, stable: true, stage: kp, steady_um: 0.0194,
        trips: 0, vibration_um: 0.71, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 12, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0,
        proposed.kp: 2.2627, residual_hz: 4.5, score_um: 0.9267, stable: true, stage: ki, steady_um: 0.0165,
        trips: 0, vibration_um: 0.82, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 13, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 16000000000.0,
        proposed.kp: 2.2627, residual_hz: 3.5, score_um: 0.7533, stable: true, stage: ki, steady_um: 0.0155,
        trips: 0, vibration_um: 0.6233, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 14, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 16000000000.0,
        proposed.kp: 2.2627, residual_hz: 4.5, score_um: 1.02, stable: true, stage: margin, steady_um:
        0.03, trips: 0, vibration_um: 0.82, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 15, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 16000000000.0,
        proposed.kp: 2.2627, residual_hz: 12.5, score_um: 0.94, stable: true, stage: margin, steady_um:
        0.0138, trips: 0, vibration_um: 0.75, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 16, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 11314000000.0,
        proposed.kp: 2.2627, residual_hz: 4.5, score_um: 0.7067, stable: true, stage: ki, steady_um: 0.0203,
        trips: 0, vibration_um: 0.4933, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 17, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 11314000000.0,
        proposed.kp: 2.2627, residual_hz: 6.0, score_um: 1.46, stable: true, stage: margin, steady_um:
        0.0279, trips: 0, vibration_um: 1.11, worst_um: 1.9}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 18, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 11314000000.0,
        proposed.kp: 2.2627, residual_hz: 9.0, score_um: 0.72, stable: true, stage: margin, steady_um:
        0.0136, trips: 0, vibration_um: 0.67, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 19, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 8000000000.0,
        proposed.kp: 2.2627, residual_hz: 4.0, score_um: 0.9867, stable: true, stage: ki, steady_um: 0.0291,
        trips: 0, vibration_um: 0.67, worst_um: 1.4}, {acceleration_cutoff: 45.0, derivative_cutoff: 45.0,
        index: 20, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 11314000000.0, proposed.kp:
        2.2627, residual_hz: 4.5, score_um: 1.22, stable: true, stage: f_d, steady_um: 0.0188, trips:
        0, vibration_um: 0.9033, worst_um: 1.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 21, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.16971, proposed.ki: 11314000000.0,
        proposed.kp: 2.2627, residual_hz: 4.5, score_um: 0.8733, stable: true, stage: kd, steady_um: 0.0289,
        trips: 0, vibration_um: 0.7, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 22, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.084853, proposed.ki: 11314000000.0,
        proposed.kp: 2.2627, residual_hz: 3.5, score_um: 0.9667, stable: true, stage: kd, steady_um: 0.026,
        trips: 0, vibration_um: 0.8133, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 23, probe: nominal, proposed.ka: 125000.0, proposed.kd: 0.12, proposed.ki: 11314000000.0,
        proposed.kp: 2.2627, residual_hz: 4.5, score_um: 0.6667, stable: true, stage: ka, steady_um: 0.0246,
        trips: 0, vibration_um: 0.55, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 24, probe: extra_delay=1, proposed.ka: 125000.0, proposed.kd: 0.12, proposed.ki:
        11314000000.0, proposed.kp: 2.2627, residual_hz: 3.5, score_um: 0.98, stable: true, stage: margin,
        steady_um: 0.0225, trips: 0, vibration_um: 0.68, worst_um: 1.4}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 25, probe: gain_scale=1.5, proposed.ka: 125000.0, proposed.kd:
        0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 8.0, score_um: 0.74, stable:
        true, stage: margin, steady_um: 0.0223, trips: 0, vibration_um: 0.66, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 26, probe: nominal, proposed.ka: 176780.0, proposed.kd:
        0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 3.5, score_um: 0.58, stable:
        true, stage: ka, steady_um: 0.0191, trips: 0, vibration_um: 0.42, worst_um: 0.9}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 27, probe: extra_delay=1, proposed.ka: 176780.0, proposed.kd:
        0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 3.5, score_um: 138.96, stable:
        false, stage: margin, steady_um: 137.9682, trips: 1, vibration_um: 1.09, worst_um: 690.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 28, probe: gain_scale=1.5, proposed.ka: 176780.0, proposed.kd:
        0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 5.5, score_um: 960.42, stable:
        false, stage: margin, steady_um: 958.815, trips: 4, vibration_um: 3.41, worst_um: 1511.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 29, probe: nominal, proposed.ka: 88388.0, proposed.kd:
        0.12, proposed.ki: 11314000000.0, proposed.kp: 2.2627, residual_hz: 3.5, score_um: 0.7267, stable:
        true, stage: ka, steady_um: 0.0152, trips: 0, vibration_um: 0.5433, worst_um: 1.0}]'
      tuning_tracking: 'tracking trial ka_scale=1: worst RMS 348.69 um, 3 trips; tracking trial ka_scale=0.5:
        worst RMS 28.89 um; tracking trial ka_scale=0.25: worst RMS 5.49 um; tracking trial ka_scale=0:
        worst RMS 5.94 um'
