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
      kp: 1.448
      ki: 14480000000.0
      kd: 0.0768
      ka: 62500.0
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
      velocity_gain: 56.9
      acceleration_gain: -2.15
      ka_scale: 0.0
    provenance:
      date: '2026-12-15T04:56:29+00:00'
      source: library simulator (config/plant.yaml)
      sample_rate_hz: 500.0
      plan: "{dwell: 1.0, lead_in: 2, max_voltage: 1.5, motion_sines: [[0.25, 0.4], [0.5, 0.4],\n    [1.0,\
        \ 0.4]], position_limit: 0.002, sine_amplitudes: [0.005, 0.01, 0.02, 0.03,\n    0.05], sine_duration:\
        \ 2.0, sine_frequencies: [5.0, 10.0], sine_offsets: [-0.5,\n    0.0, 0.5], step: 0.1, voltage_limit:\
        \ 2.0}"
      fits: "{compensator: {dead_zone_pa: 1397.24753147694, dead_zone_stderr: 106.62903138041308,\n  \
        \  points: 28, residual_rms_pa: 379.4269541943346, slope_pa_per_m: 402218995.5424972,\n    slope_stderr:\
        \ 6838067.657302921}, cpv: {fit_range_v: [-1.0, 1.0], gain_v_per_pa: 2.2149807119479603e-06,\n\
        \    points: 21, residual_rms_pa: 39627.73329371383, stderr: 7.179404382750878e-08},\n  feedforward:\
        \ {hysteresis_m: 3.5563600000000027e-05, monotone_violation_m: 0.0, points: 21,\n    saturated_above_v:\
        \ 1.1, saturated_below_v: -1.1}, motion: {acceleration_gain_v_per_m_s2: -2.1504479253609348,\n\
        \    points: 6952, r2: 0.9439999268806221, velocity_gain_v_per_m_s: 56.90342459609069}}"
      warnings: none
      tuning: lowest mean max |e| (0.860 um over 15 runs at 500 Hz) among 16 stable-checked gain sets;
        margin met (+1 sample, x1.5); Table 1's gains lacked the margin here and were scaled by 0.8^3
        before the search
      tuning_start: "{acceleration_cutoff: 150.0, derivative_cutoff: 150.0, proposed.ka: 0.0, proposed.kd:\
        \ 0.15,\n  proposed.ki: 40000000000.0, proposed.kp: 4.0}"
      tuning_settings: "{backoff: 0.8, cutoff_floor: 20.0, duration: 4.2, improvement: 0.02, ka_reference:\
        \ 125000.0,\n  margin_delay: 1, margin_gain: 1.5, max_backoffs: 5, max_steps: 4, max_trials: 60,\n\
        \  nyquist_fraction: 0.6, residual_factor: 10.0, runs_per_target: 3, stable_limit: 5.0e-06,\n\
        \  step_factor: 1.4142135623730951, step_time: 0.2, targets: [-0.001, -0.0005, 0.0003,\n    0.0007,\
        \ 0.001], window: [2.2, 4.2]}"
      tuning_trials: '[{acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 1, probe: nominal,
        proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0, residual_hz:
        8.5, score_um: 275.1467, stable: false, stage: start, steady_um: 274.3735, trips: 8, vibration_um:
        1.1, worst_um: 690.5}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 2, probe:
        nominal, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0, proposed.kp: 3.2, residual_hz:
        7.0, score_um: 1.08, stable: true, stage: backoff, steady_um: 0.0112, trips: 0, vibration_um:
        0.9733, worst_um: 1.9}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 3, probe:
        extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0, proposed.kp: 3.2,
        residual_hz: 0.5, score_um: 689.5, stable: false, stage: margin, steady_um: 689.0545, trips: 5,
        vibration_um: 1.16, worst_um: 990.4}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index:
        4, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0, proposed.kp:
        3.2, residual_hz: 0.5, score_um: 1048.28, stable: false, stage: margin, steady_um: 1046.7557,
        trips: 5, vibration_um: 3.29, worst_um: 1511.2}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 5, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 25600000000.0,
        proposed.kp: 2.56, residual_hz: 6.5, score_um: 1.1933, stable: true, stage: backoff, steady_um:
        0.0246, trips: 0, vibration_um: 1.0567, worst_um: 1.7}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 6, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 25600000000.0,
        proposed.kp: 2.56, residual_hz: 8.5, score_um: 237.28, stable: false, stage: margin, steady_um:
        235.7718, trips: 2, vibration_um: 1.61, worst_um: 690.7}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 7, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 25600000000.0,
        proposed.kp: 2.56, residual_hz: 14.0, score_um: 356.92, stable: false, stage: margin, steady_um:
        355.6046, trips: 2, vibration_um: 1.83, worst_um: 1041.3}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 8, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 20480000000.0,
        proposed.kp: 2.048, residual_hz: 6.5, score_um: 1.0933, stable: true, stage: backoff, steady_um:
        0.0225, trips: 0, vibration_um: 0.91, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 9, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 20480000000.0,
        proposed.kp: 2.048, residual_hz: 6.5, score_um: 1.86, stable: true, stage: margin, steady_um:
        0.0292, trips: 0, vibration_um: 1.58, worst_um: 2.4}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 10, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 20480000000.0,
        proposed.kp: 2.048, residual_hz: 11.5, score_um: 0.92, stable: true, stage: margin, steady_um:
        0.0061, trips: 0, vibration_um: 0.9, worst_um: 1.3}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 11, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 28963000000.0,
        proposed.kp: 2.8963, residual_hz: 8.0, score_um: 1.26, stable: true, stage: kp, steady_um: 0.0173,
        trips: 0, vibration_um: 1.1567, worst_um: 1.7}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 12, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0,
        proposed.kp: 1.4482, residual_hz: 3.5, score_um: 1.0, stable: true, stage: kp, steady_um: 0.0142,
        trips: 0, vibration_um: 0.79, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 13, probe: extra_delay=1, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0,
        proposed.kp: 1.4482, residual_hz: 6.5, score_um: 1.82, stable: true, stage: margin, steady_um:
        0.0494, trips: 0, vibration_um: 1.44, worst_um: 2.1}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 14, probe: gain_scale=1.5, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0,
        proposed.kp: 1.4482, residual_hz: 8.0, score_um: 1.08, stable: true, stage: margin, steady_um:
        0.0203, trips: 0, vibration_um: 0.84, worst_um: 1.4}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 15, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 10240000000.0,
        proposed.kp: 1.024, residual_hz: 3.5, score_um: 1.2733, stable: true, stage: kp, steady_um: 0.0253,
        trips: 0, vibration_um: 1.04, worst_um: 1.6}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 16, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 20480000000.0,
        proposed.kp: 1.4482, residual_hz: 3.5, score_um: 1.24, stable: true, stage: ki, steady_um: 0.0236,
        trips: 0, vibration_um: 1.04, worst_um: 1.8}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 17, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 10240000000.0,
        proposed.kp: 1.4482, residual_hz: 4.5, score_um: 1.2933, stable: true, stage: ki, steady_um: 0.0254,
        trips: 0, vibration_um: 1.0433, worst_um: 1.7}, {acceleration_cutoff: 35.0, derivative_cutoff:
        35.0, index: 18, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0,
        proposed.kp: 1.4482, residual_hz: 4.5, score_um: 1.3333, stable: true, stage: f_d, steady_um:
        0.0178, trips: 0, vibration_um: 1.1167, worst_um: 1.7}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 19, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.10861, proposed.ki: 14482000000.0,
        proposed.kp: 1.4482, residual_hz: 4.5, score_um: 1.1333, stable: true, stage: kd, steady_um: 0.0315,
        trips: 0, vibration_um: 0.9633, worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 20, probe: nominal, proposed.ka: 0.0, proposed.kd: 0.054306, proposed.ki: 14482000000.0,
        proposed.kp: 1.4482, residual_hz: 4.5, score_um: 1.2933, stable: true, stage: kd, steady_um: 0.0198,
        trips: 0, vibration_um: 1.06, worst_um: 1.8}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 21, probe: nominal, proposed.ka: 125000.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0,
        proposed.kp: 1.4482, residual_hz: 3.5, score_um: 0.9, stable: true, stage: ka, steady_um: 0.0235,
        trips: 0, vibration_um: 0.7567, worst_um: 1.3}, {acceleration_cutoff: 150.0, derivative_cutoff:
        150.0, index: 22, probe: extra_delay=1, proposed.ka: 125000.0, proposed.kd: 0.0768, proposed.ki:
        14482000000.0, proposed.kp: 1.4482, residual_hz: 3.5, score_um: 632.36, stable: false, stage:
        margin, steady_um: 631.2623, trips: 4, vibration_um: 1.98, worst_um: 990.7}, {acceleration_cutoff:
        150.0, derivative_cutoff: 150.0, index: 23, probe: gain_scale=1.5, proposed.ka: 125000.0, proposed.kd:
        0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz: 0.5, score_um: 1048.66,
        stable: false, stage: margin, steady_um: 1046.7796, trips: 5, vibration_um: 3.45, worst_um: 1511.2},
        {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 24, probe: nominal, proposed.ka:
        62500.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz: 4.0,
        score_um: 0.86, stable: true, stage: ka, steady_um: 0.0206, trips: 0, vibration_um: 0.67, worst_um:
        1.4}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 25, probe: extra_delay=1,
        proposed.ka: 62500.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz:
        3.5, score_um: 1.72, stable: true, stage: margin, steady_um: 0.0279, trips: 0, vibration_um: 1.41,
        worst_um: 2.2}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 26, probe: gain_scale=1.5,
        proposed.ka: 62500.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz:
        7.5, score_um: 1.1, stable: true, stage: margin, steady_um: 0.0186, trips: 0, vibration_um: 0.94,
        worst_um: 1.2}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 27, probe: nominal,
        proposed.ka: 88388.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz:
        4.5, score_um: 1.18, stable: true, stage: ka, steady_um: 0.0277, trips: 0, vibration_um: 0.91,
        worst_um: 1.5}, {acceleration_cutoff: 150.0, derivative_cutoff: 150.0, index: 28, probe: nominal,
        proposed.ka: 44194.0, proposed.kd: 0.0768, proposed.ki: 14482000000.0, proposed.kp: 1.4482, residual_hz:
        3.5, score_um: 1.1867, stable: true, stage: ka, steady_um: 0.0234, trips: 0, vibration_um: 0.9667,
        worst_um: 1.6}]'
      tuning_tracking: 'tracking trial ka_scale=1: worst RMS 350.07 um, 3 trips; tracking trial ka_scale=0.5:
        worst RMS 7.64 um; tracking trial ka_scale=0.25: worst RMS 7.61 um; tracking trial ka_scale=0:
        worst RMS 7.45 um'
