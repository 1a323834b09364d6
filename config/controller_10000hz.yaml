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
    switch_band: 2.0e-06
    switch_count: 50
    derivative_cutoff: 300.0
    acceleration_cutoff: 300.0
    pid:
      kp: 1200.0
      ki: 30000.0
      kd: 5.0
    proposed:
      kp: 4.0
      ki: 56570000000.0
      kd: 0.15
      ka: 176800.0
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
      velocity_gain: 56.26
      acceleration_gain: -2.098
      ka_scale: 0.25
    provenance:
      date: '2026-12-15T04:55:43+00:00'
      source: library simulator (config/plant.yaml)
      sample_rate_hz: 10000.0
      plan: "{dwell: 1.0, lead_in: 2, max_voltage: 1.5, motion_sines: [[0.25, 0.4], [0.5, 0.4],\n    [1.0,\
        \ 0.4]], position_limit: 0.002, sine_amplitudes: [0.005, 0.01, 0.02, 0.03,\n    0.05], sine_duration:\
        \ 2.0, sine_frequencies: [5.0, 10.0], sine_offsets: [-0.5,\n    0.0, 0.5], step: 0.1, voltage_limit:\
        \ 2.0}"
      fits: "{compensator: {dead_zone_pa: 1407.2061723421982, dead_zone_stderr: 110.16951081762433,\n\
        \    points: 28, residual_rms_pa: 392.02770793606663, slope_pa_per_m: 401630000.66518867,\n  \
        \  slope_stderr: 7060936.573423637}, cpv: {fit_range_v: [-1.0, 1.0], gain_v_per_pa: 2.2149198902308712e-06,\n\
        \    points: 21, residual_rms_pa: 39632.10555694363, stderr: 7.179802190709976e-08},\n  feedforward:\
        \ {hysteresis_m: 3.551334000000001e-05, monotone_violation_m: 0.0, points: 21,\n    saturated_above_v:\
        \ 1.1, saturated_below_v: -1.1}, motion: {acceleration_gain_v_per_m_s2: -2.0978315911527226,\n\
        \    points: 139100, r2: 0.9385403736002753, velocity_gain_v_per_m_s: 56.25684588334566}}"
      warnings: none
      tuning: lowest mean max |e| (0.447 um over 15 runs at 10000 Hz) among 11 stable-checked gain sets;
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
        6.0, score_um: 0.7667, stable: true, stage: start, steady_um: 0.0177, trips: 0, vibration_um:
        0.6667, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 2, probe:
        extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0,
        residual_hz: 5.0, score_um: 0.64, stable: true, stage: margin, steady_um: 0.0121, trips: 0, vibration_um:
        0.58, worst_um: 0.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 3, probe:
        gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp:
        4.0, residual_hz: 11.0, score_um: 0.64, stable: true, stage: margin, steady_um: 0.0108, trips:
        0, vibration_um: 0.58, worst_um: 0.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 4, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp:
        5.6569, residual_hz: 7.5, score_um: 0.78, stable: true, stage: kp, steady_um: 0.0067, trips: 0,
        vibration_um: 0.65, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        5, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 28284000000.0, proposed.kp:
        2.8284, residual_hz: 3.5, score_um: 0.7867, stable: true, stage: kp, steady_um: 0.0108, trips:
        0, vibration_um: 0.5967, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 6, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp:
        4.0, residual_hz: 6.0, score_um: 0.7267, stable: true, stage: ki, steady_um: 0.009, trips: 0,
        vibration_um: 0.6233, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        7, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0, proposed.kp:
        4.0, residual_hz: 6.5, score_um: 0.82, stable: true, stage: margin, steady_um: 0.0108, trips:
        0, vibration_um: 0.67, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 8, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0,
        proposed.kp: 4.0, residual_hz: 11.0, score_um: 0.66, stable: true, stage: margin, steady_um: 0.0054,
        trips: 0, vibration_um: 0.59, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 9, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 80000000000.0,
        proposed.kp: 4.0, residual_hz: 7.0, score_um: 0.7733, stable: true, stage: ki, steady_um: 0.0079,
        trips: 0, vibration_um: 0.6933, worst_um: 1.0}, {acceleration_cutoff: 60.0, derivative_cutoff:
        60.0, index: 10, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 56569000000.0,
        proposed.kp: 4.0, residual_hz: 8.0, score_um: 0.9933, stable: true, stage: f_d, steady_um: 0.0095,
        trips: 0, vibration_um: 0.8467, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 11, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki: 56569000000.0,
        proposed.kp: 4.0, residual_hz: 6.5, score_um: 0.6067, stable: true, stage: kd, steady_um: 0.0126,
        trips: 0, vibration_um: 0.53, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 12, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki: 56569000000.0,
        proposed.kp: 4.0, residual_hz: 5.0, score_um: 0.44, stable: true, stage: margin, steady_um: 0.001,
        trips: 0, vibration_um: 0.34, worst_um: 0.8}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 13, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.21213, proposed.ki:
        56569000000.0, proposed.kp: 4.0, residual_hz: 0.5, score_um: 1047.88, stable: false, stage: margin,
        steady_um: 1033.3578, trips: 5, vibration_um: 45.36, worst_um: 1510.5}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 14, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.10607,
        proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 6.5, score_um: 0.76, stable: true,
        stage: kd, steady_um: 0.0128, trips: 0, vibration_um: 0.6767, worst_um: 1.0}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 15, probe: nominal, proposed.ka: 125000.0, proposed.kd:
        0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 4.0, score_um: 0.5, stable: true,
        stage: ka, steady_um: 0.009, trips: 0, vibration_um: 0.3933, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 16, probe: extra_delay=1, proposed.ka: 125000.0, proposed.kd:
        0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 4.5, score_um: 0.6, stable: true,
        stage: margin, steady_um: 0.0086, trips: 0, vibration_um: 0.53, worst_um: 0.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 17, probe: gain_scale=1.5, proposed.ka: 125000.0, proposed.kd:
        0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 7.0, score_um: 0.32, stable:
        true, stage: margin, steady_um: 0.0025, trips: 0, vibration_um: 0.24, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 18, probe: nominal, proposed.ka: 176780.0, proposed.kd:
        0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 3.5, score_um: 0.4467, stable:
        true, stage: ka, steady_um: 0.0079, trips: 0, vibration_um: 0.3567, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 19, probe: extra_delay=1, proposed.ka: 176780.0, proposed.kd:
        0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 3.5, score_um: 0.38, stable:
        true, stage: margin, steady_um: 0.0025, trips: 0, vibration_um: 0.32, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 20, probe: gain_scale=1.5, proposed.ka: 176780.0, proposed.kd:
        0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 8.0, score_um: 0.44, stable:
        true, stage: margin, steady_um: 0.0023, trips: 0, vibration_um: 0.42, worst_um: 0.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 21, probe: nominal, proposed.ka: 250000.0, proposed.kd:
        0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 4.5, score_um: 0.4267, stable:
        true, stage: ka, steady_um: 0.0063, trips: 0, vibration_um: 0.3433, worst_um: 0.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 22, probe: extra_delay=1, proposed.ka: 250000.0, proposed.kd:
        0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 3.5, score_um: 0.4, stable: true,
        stage: margin, steady_um: 0.004, trips: 0, vibration_um: 0.39, worst_um: 0.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 23, probe: gain_scale=1.5, proposed.ka: 250000.0, proposed.kd:
        0.15, proposed.ki: 56569000000.0, proposed.kp: 4.0, residual_hz: 202.0, score_um: 16.84, stable:
        false, stage: margin, steady_um: 0.8744, trips: 0, vibration_um: 15.71, worst_um: 34.0}]'
      tuning_tracking: 'tracking trial ka_scale=1: worst RMS 7.90 um; tracking trial ka_scale=0.5: worst
        RMS 3.41 um; tracking trial ka_scale=0.25: worst RMS 3.22 um; tracking trial ka_scale=0: worst
        RMS 3.69 um'
