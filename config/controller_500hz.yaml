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
    switch_band: 2.0e-06
    switch_count: 50
    derivative_cutoff: 150.0
    acceleration_cutoff: 150.0
    pid:
      kp: 1200.0
      ki: 30000.0
      kd: 5.0
    proposed:
      kp: 1.81
      ki: 12800000000.0
      kd: 0.096
      ka: 0.0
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
    provenance:
      date: '2026-12-15T01:46:51+00:00'
      source: library simulator (config/plant.yaml)
      sample_rate_hz: 500.0
      plan: "{dwell: 1.0, lead_in: 2, max_voltage: 1.5, position_limit: 0.002, sine_amplitudes: [\n  \
        \  0.005, 0.01, 0.02, 0.03, 0.05], sine_duration: 2.0, sine_frequencies: [5.0, 10.0],\n  sine_offsets:\
        \ [-0.5, 0.0, 0.5], step: 0.1, voltage_limit: 2.0}"
      fits: "{compensator: {dead_zone_pa: 1397.24753147694, dead_zone_stderr: 106.62903138041308,\n  \
        \  points: 28, residual_rms_pa: 379.4269541943346, slope_pa_per_m: 402218995.5424972,\n    slope_stderr:\
        \ 6838067.657302921}, cpv: {fit_range_v: [-1.0, 1.0], gain_v_per_pa: 2.2149807119479603e-06,\n\
        \    points: 21, residual_rms_pa: 39627.73329371383, stderr: 7.179404382750878e-08},\n  feedforward:\
        \ {hysteresis_m: 3.5563600000000027e-05, monotone_violation_m: 0.0, points: 21,\n    saturated_above_v:\
        \ 1.1, saturated_below_v: -1.1}}"
      warnings: none
      tuning: lowest mean max |e| (0.975 um over 12 runs at 500 Hz) among 15 stable-checked gain sets;
        margin met (+1 sample, x1.5); Table 1's gains lacked the margin here and were scaled by 0.8^2
        before the search
      tuning_start: "{acceleration_cutoff: 150.0, derivative_cutoff: 150.0, proposed.ka: 0.0, proposed.kd:\
        \ 0.15,\n  proposed.ki: 40000000000.0, proposed.kp: 4.0}"
      tuning_settings: "{backoff: 0.8, cutoff_floor: 20.0, duration: 4.2, improvement: 0.02, ka_reference:\
        \ 125000.0,\n  margin_delay: 1, margin_gain: 1.5, max_backoffs: 5, max_steps: 4, max_trials: 60,\n\
        \  nyquist_fraction: 0.6, residual_factor: 10.0, runs_per_target: 3, stable_limit: 5.0e-06,\n\
        \  step_factor: 1.4142135623730951, step_time: 0.2, targets: [-0.001, -0.0003, 0.0005,\n    0.001],\
        \ window: [2.2, 4.2]}"
      tuning_trials: '[{acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 1, probe: nominal,
        proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz:
        7.0, score_um: 171.7667, stable: false, stage: start, steady_um: 170.8266, trips: 5, vibration_um:
        1.1, worst_um: 490.6}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 2, probe:
        nominal, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0, proposed.kp: 3.2, residual_hz:
        7.0, score_um: 0.95, stable: true, stage: backoff, steady_um: 0.0105, trips: 0, vibration_um:
        0.8667, worst_um: 1.9}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 3, probe:
        extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0, proposed.kp: 3.2,
        residual_hz: 0.5, score_um: 989.55, stable: false, stage: margin, steady_um: 989.0278, trips:
        2, vibration_um: 1.825, worst_um: 990.4}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0,
        index: 4, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0,
        proposed.kp: 3.2, residual_hz: 0.5, score_um: 1510.85, stable: false, stage: margin, steady_um:
        1507.8356, trips: 2, vibration_um: 5.475, worst_um: 1511.2}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 5, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 25600000000.0,
        proposed.kp: 2.56, residual_hz: 6.5, score_um: 1.325, stable: true, stage: backoff, steady_um:
        0.0301, trips: 0, vibration_um: 1.1542, worst_um: 1.7}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 6, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 25600000000.0,
        proposed.kp: 2.56, residual_hz: 8.5, score_um: 2.0, stable: true, stage: margin, steady_um: 0.0228,
        trips: 0, vibration_um: 1.825, worst_um: 2.1}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 7, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 25600000000.0,
        proposed.kp: 2.56, residual_hz: 6.5, score_um: 1.3, stable: true, stage: margin, steady_um: 0.0281,
        trips: 0, vibration_um: 1.125, worst_um: 1.3}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 8, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 36204000000.0,
        proposed.kp: 3.6204, residual_hz: 7.5, score_um: 1.3, stable: true, stage: kp, steady_um: 0.0177,
        trips: 0, vibration_um: 1.1625, worst_um: 1.8}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 9, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 18102000000.0,
        proposed.kp: 1.8102, residual_hz: 3.5, score_um: 1.05, stable: true, stage: kp, steady_um: 0.0232,
        trips: 0, vibration_um: 0.8375, worst_um: 1.6}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 10, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 18102000000.0,
        proposed.kp: 1.8102, residual_hz: 3.0, score_um: 2.15, stable: true, stage: margin, steady_um:
        0.0283, trips: 0, vibration_um: 1.4, worst_um: 2.3}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 11, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 18102000000.0,
        proposed.kp: 1.8102, residual_hz: 6.5, score_um: 1.4, stable: true, stage: margin, steady_um:
        0.0301, trips: 0, vibration_um: 1.325, worst_um: 1.6}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 12, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 12800000000.0,
        proposed.kp: 1.28, residual_hz: 5.0, score_um: 1.175, stable: true, stage: kp, steady_um: 0.0296,
        trips: 0, vibration_um: 0.9083, worst_um: 1.7}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 13, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 25600000000.0,
        proposed.kp: 1.8102, residual_hz: 5.0, score_um: 1.25, stable: true, stage: ki, steady_um: 0.0154,
        trips: 0, vibration_um: 1.0542, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 14, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 12800000000.0,
        proposed.kp: 1.8102, residual_hz: 3.5, score_um: 0.975, stable: true, stage: ki, steady_um: 0.0193,
        trips: 0, vibration_um: 0.8458, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 15, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 12800000000.0,
        proposed.kp: 1.8102, residual_hz: 3.0, score_um: 1.95, stable: true, stage: margin, steady_um:
        0.0637, trips: 0, vibration_um: 1.775, worst_um: 2.0}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 16, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 12800000000.0,
        proposed.kp: 1.8102, residual_hz: 9.5, score_um: 1.3, stable: true, stage: margin, steady_um:
        0.0207, trips: 0, vibration_um: 1.2, worst_um: 1.4}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 17, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 9051000000.0,
        proposed.kp: 1.8102, residual_hz: 4.5, score_um: 1.2167, stable: true, stage: ki, steady_um: 0.0287,
        trips: 0, vibration_um: 0.9958, worst_um: 1.5}, {acceleration_cutoff: 35.0, derivative_cutoff:
        35.0, index: 18, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 12800000000.0,
        proposed.kp: 1.8102, residual_hz: 4.5, score_um: 1.425, stable: true, stage: f_d, steady_um: 0.0304,
        trips: 0, vibration_um: 1.0833, worst_um: 2.0}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 19, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.13576, proposed.ki: 12800000000.0,
        proposed.kp: 1.8102, residual_hz: 4.0, score_um: 1.0833, stable: true, stage: kd, steady_um: 0.0263,
        trips: 0, vibration_um: 0.8958, worst_um: 1.7}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 20, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.067882, proposed.ki: 12800000000.0,
        proposed.kp: 1.8102, residual_hz: 3.5, score_um: 1.2167, stable: true, stage: kd, steady_um: 0.0292,
        trips: 0, vibration_um: 1.0458, worst_um: 1.9}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 21, probe: nominal, proposed.ka: 125000.0, proposed.kd: 0.096, proposed.ki: 12800000000.0,
        proposed.kp: 1.8102, residual_hz: 3.5, score_um: 1.0417, stable: true, stage: ka, steady_um: 0.0192,
        trips: 0, vibration_um: 0.7583, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 22, probe: nominal, proposed.ka: 62500.0, proposed.kd: 0.096, proposed.ki: 12800000000.0,
        proposed.kp: 1.8102, residual_hz: 4.5, score_um: 1.15, stable: true, stage: ka, steady_um: 0.03,
        trips: 0, vibration_um: 0.8792, worst_um: 1.4}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 23, probe: nominal, proposed.ka: 31250.0, proposed.kd: 0.096, proposed.ki: 12800000000.0,
        proposed.kp: 1.8102, residual_hz: 3.5, score_um: 1.0083, stable: true, stage: ka, steady_um: 0.0305,
        trips: 0, vibration_um: 0.8375, worst_um: 1.2}]'
