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
      kp: 2.56
      ki: 25600000000.0
      kd: 0.096
      ka: 44190.0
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
      ka_scale: 0.5
      creep_gain: 220.4
      creep_time: 0.2
      kd_scale: 0.5
      ki_scale: 4.0
    answer_delay_tolerance: 1.5
    provenance:
      date: '2026-12-20T10:10:30+00:00'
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
      tuning: lowest mean max |e| (0.800 um over 15 runs at 1000 Hz) among 49 stable-checked gain sets;
        margin met (+1 sample, x1.5) on a loop delay of 0.5 sample; Table 1's gains lacked the margin
        here and were scaled by 0.8^2 before the search; the integral band 0.15 um took the mean of two
        looks from 0.980 to 0.850 um
      tuning_rig_minutes: '105.4'
      tuning_start: "{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, proposed.integral_band: 0.0,\n\
        \  proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki: 40000000000.0, proposed.kp: 4.0}"
      tuning_settings: "{backoff: 0.8, cutoff_floor: 20.0, duration: 4.2, encoder_resolution: 1.0e-07,\
        \ hold_tolerance: 1.25e-07,\n  improvement: 0.02, integral_band_counts: [0.0, 1.5, 2.5, 4.5, 6.5],\
        \ ka_reference: 125000.0,\n  loop_delay: 0.5, margin_delay: 1.0, margin_gain: 1.5, max_backoffs:\
        \ 5, max_steps: 4,\n  max_trials: 100, nyquist_fraction: 0.6, refine_population: 6, refine_range:\
        \ 4.0,\n  refine_sigma: 0.3465735902799727, refine_trials: 30, residual_factor: 10.0, runs_per_target:\
        \ 3,\n  stable_limit: 5.0e-06, step_factor: 1.4142135623730951, step_time: 0.2, targets: [\n \
        \   -0.001, -0.0005, 0.0003, 0.0007, 0.001], window: [2.2, 4.2]}"
      tuning_trials: '[{acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 1, offset_um: 489.8463,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.15, proposed.ki:
        40000000000.0, proposed.kp: 4.0, residual_hz: 8.0, score_um: 33.5867, stable: false, stage: start,
        steady_um: 32.6667, trips: 1, vibration_um: 0.92, worst_um: 490.4}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 2, offset_um: 0.0383, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0, proposed.kp: 3.2, residual_hz:
        6.5, score_um: 1.1533, stable: true, stage: backoff, steady_um: 0.0135, trips: 0, vibration_um:
        0.93, worst_um: 1.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 3, offset_um:
        689.4822, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.12,
        proposed.ki: 32000000000.0, proposed.kp: 3.2, residual_hz: 8.5, score_um: 177.4933, stable: false,
        stage: margin, steady_um: 176.4439, trips: 5, vibration_um: 1.2133, worst_um: 689.8}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 4, offset_um: 1508.4072, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.12, proposed.ki: 32000000000.0, proposed.kp: 3.2, residual_hz:
        4.5, score_um: 846.98, stable: false, stage: margin, steady_um: 845.6504, trips: 13, vibration_um:
        3.0767, worst_um: 1511.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 5, offset_um:
        0.0431, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki:
        25600000000.0, proposed.kp: 2.56, residual_hz: 5.0, score_um: 1.1, stable: true, stage: backoff,
        steady_um: 0.0176, trips: 0, vibration_um: 0.9233, worst_um: 1.5}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 6, offset_um: 0.058, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz:
        7.0, score_um: 1.3267, stable: true, stage: margin, steady_um: 0.0211, trips: 0, vibration_um:
        1.1433, worst_um: 1.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 7, offset_um:
        0.0316, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.096,
        proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz: 12.5, score_um: 1.1, stable: true,
        stage: margin, steady_um: 0.0118, trips: 0, vibration_um: 1.0, worst_um: 1.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 8, offset_um: 0.0375, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 36204000000.0, proposed.kp: 3.6204, residual_hz:
        7.5, score_um: 1.0867, stable: true, stage: kp, steady_um: 0.0095, trips: 0, vibration_um: 0.9333,
        worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 9, offset_um: 0.0617,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki:
        18102000000.0, proposed.kp: 1.8102, residual_hz: 4.5, score_um: 1.2133, stable: true, stage: kp,
        steady_um: 0.0245, trips: 0, vibration_um: 0.9167, worst_um: 1.6}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 10, offset_um: 0.023, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 36204000000.0, proposed.kp: 2.56, residual_hz:
        6.0, score_um: 1.1533, stable: true, stage: ki, steady_um: 0.0125, trips: 0, vibration_um: 0.97,
        worst_um: 2.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 11, offset_um: 0.0525,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki:
        18102000000.0, proposed.kp: 2.56, residual_hz: 4.5, score_um: 1.1533, stable: true, stage: ki,
        steady_um: 0.0176, trips: 0, vibration_um: 0.9733, worst_um: 1.7}, {acceleration_cutoff: 50.0,
        derivative_cutoff: 50.0, index: 12, offset_um: 0.0373, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz:
        8.5, score_um: 1.38, stable: true, stage: f_d, steady_um: 0.0165, trips: 0, vibration_um: 1.2167,
        worst_um: 1.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 13, offset_um: 0.0506,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.13576, proposed.ki:
        25600000000.0, proposed.kp: 2.56, residual_hz: 5.0, score_um: 1.0067, stable: true, stage: kd,
        steady_um: 0.0175, trips: 0, vibration_um: 0.7733, worst_um: 1.5}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 14, offset_um: 988.4434, probe: extra_delay=1, proposed.integral_band:
        0.0, proposed.ka: 0.0, proposed.kd: 0.13576, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz:
        4.5, score_um: 492.0467, stable: false, stage: margin, steady_um: 491.349, trips: 12, vibration_um:
        1.37, worst_um: 988.9}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 15, offset_um:
        1508.5814, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd:
        0.13576, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz: 0.5, score_um: 1048.0667,
        stable: false, stage: margin, steady_um: 1046.7162, trips: 15, vibration_um: 3.2, worst_um: 1511.1},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 16, offset_um: 0.0372, probe: nominal,
        proposed.integral_band: 0.0, proposed.ka: 0.0, proposed.kd: 0.067882, proposed.ki: 25600000000.0,
        proposed.kp: 2.56, residual_hz: 6.5, score_um: 1.26, stable: true, stage: kd, steady_um: 0.0172,
        trips: 0, vibration_um: 1.0733, worst_um: 1.7}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 17, offset_um: 0.0698, probe: nominal, proposed.integral_band: 0.0, proposed.ka:
        125000.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz: 4.5,
        score_um: 0.8267, stable: true, stage: ka, steady_um: 0.0187, trips: 0, vibration_um: 0.68, worst_um:
        1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 18, offset_um: 988.4516, probe:
        extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 125000.0, proposed.kd: 0.096, proposed.ki:
        25600000000.0, proposed.kp: 2.56, residual_hz: 5.5, score_um: 224.18, stable: false, stage: margin,
        steady_um: 223.1234, trips: 5, vibration_um: 1.1833, worst_um: 990.7}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 19, offset_um: 1508.5922, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 125000.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56,
        residual_hz: 0.5, score_um: 1047.9467, stable: false, stage: margin, steady_um: 1046.8066, trips:
        15, vibration_um: 2.9633, worst_um: 1511.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 20, offset_um: 0.0393, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 62500.0,
        proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz: 4.5, score_um:
        0.9467, stable: true, stage: ka, steady_um: 0.017, trips: 0, vibration_um: 0.75, worst_um: 1.2},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 21, offset_um: 0.0496, probe: extra_delay=1,
        proposed.integral_band: 0.0, proposed.ka: 62500.0, proposed.kd: 0.096, proposed.ki: 25600000000.0,
        proposed.kp: 2.56, residual_hz: 6.0, score_um: 1.2867, stable: true, stage: margin, steady_um:
        0.0168, trips: 0, vibration_um: 1.12, worst_um: 1.9}, {acceleration_cutoff: 300.0, derivative_cutoff:
        300.0, index: 22, offset_um: 0.0267, probe: gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka:
        62500.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz: 11.0,
        score_um: 0.92, stable: true, stage: margin, steady_um: 0.0088, trips: 0, vibration_um: 0.8133,
        worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 23, offset_um: 0.0343,
        probe: nominal, proposed.integral_band: 0.0, proposed.ka: 88388.0, proposed.kd: 0.096, proposed.ki:
        25600000000.0, proposed.kp: 2.56, residual_hz: 4.5, score_um: 0.9533, stable: true, stage: ka,
        steady_um: 0.0172, trips: 0, vibration_um: 0.7733, worst_um: 1.3}, {acceleration_cutoff: 300.0,
        derivative_cutoff: 300.0, index: 24, offset_um: 0.0346, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 44194.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56,
        residual_hz: 6.5, score_um: 0.8867, stable: true, stage: ka, steady_um: 0.0128, trips: 0, vibration_um:
        0.75, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 25, offset_um:
        0.0285, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 44194.0, proposed.kd:
        0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz: 6.5, score_um: 1.18, stable:
        true, stage: margin, steady_um: 0.0101, trips: 0, vibration_um: 1.0367, worst_um: 1.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 26, offset_um: 0.0196, probe: gain_scale=1.5, proposed.integral_band:
        0.0, proposed.ka: 44194.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56,
        residual_hz: 11.0, score_um: 0.8267, stable: true, stage: margin, steady_um: 0.0066, trips: 0,
        vibration_um: 0.7233, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index:
        27, offset_um: 0.0481, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 31250.0, proposed.kd:
        0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz: 5.0, score_um: 1.12, stable:
        true, stage: ka, steady_um: 0.0221, trips: 0, vibration_um: 0.8967, worst_um: 1.5}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 28, offset_um: 0.03, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 96080.0, proposed.kd: 0.1348, proposed.ki: 29410000000.0, proposed.kp: 4.718,
        residual_hz: 8.5, score_um: 0.9267, stable: true, stage: cma, steady_um: 0.0152, trips: 0, vibration_um:
        0.78, worst_um: 1.1}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 29, offset_um:
        0.049, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 41940.0, proposed.kd: 0.1334,
        proposed.ki: 18250000000.0, proposed.kp: 4.89, residual_hz: 8.5, score_um: 0.9067, stable: true,
        stage: cma, steady_um: 0.0128, trips: 0, vibration_um: 0.7967, worst_um: 1.3}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 30, offset_um: 0.0377, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 73160.0, proposed.kd: 0.1009, proposed.ki: 29510000000.0, proposed.kp: 2.47,
        residual_hz: 4.5, score_um: 0.9533, stable: true, stage: cma, steady_um: 0.017, trips: 0, vibration_um:
        0.7733, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 31, offset_um:
        0.0592, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 49610.0, proposed.kd: 0.112,
        proposed.ki: 26700000000.0, proposed.kp: 3.333, residual_hz: 6.5, score_um: 1.04, stable: true,
        stage: cma, steady_um: 0.0186, trips: 0, vibration_um: 0.87, worst_um: 1.4}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 32, offset_um: 0.0523, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 32870.0, proposed.kd: 0.107, proposed.ki: 23840000000.0, proposed.kp: 4.297,
        residual_hz: 8.5, score_um: 1.0267, stable: true, stage: cma, steady_um: 0.0129, trips: 0, vibration_um:
        0.89, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 33, offset_um:
        0.0518, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 34170.0, proposed.kd: 0.1295,
        proposed.ki: 32110000000.0, proposed.kp: 1.057, residual_hz: 4.5, score_um: 0.9733, stable: true,
        stage: cma, steady_um: 0.0206, trips: 0, vibration_um: 0.7267, worst_um: 1.3}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 34, offset_um: 489.7879, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 33170.0, proposed.kd: 0.1728, proposed.ki: 39690000000.0, proposed.kp: 7.277,
        residual_hz: 15.0, score_um: 33.6333, stable: false, stage: cma, steady_um: 32.6651, trips: 1,
        vibration_um: 0.8833, worst_um: 490.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0,
        index: 35, offset_um: 0.037, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 43170.0,
        proposed.kd: 0.0686, proposed.ki: 23320000000.0, proposed.kp: 6.416, residual_hz: 9.5, score_um:
        1.06, stable: true, stage: cma, steady_um: 0.0113, trips: 0, vibration_um: 0.9733, worst_um: 1.5},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 36, offset_um: 989.6482, probe:
        nominal, proposed.integral_band: 0.0, proposed.ka: 52830.0, proposed.kd: 0.2526, proposed.ki:
        25170000000.0, proposed.kp: 3.061, residual_hz: 0.5, score_um: 690.1, stable: false, stage: cma,
        steady_um: 689.5557, trips: 15, vibration_um: 1.4367, worst_um: 990.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 37, offset_um: 0.0242, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 43990.0, proposed.kd: 0.0911, proposed.ki: 18600000000.0, proposed.kp: 7.183,
        residual_hz: 11.0, score_um: 0.9, stable: true, stage: cma, steady_um: 0.0081, trips: 0, vibration_um:
        0.8367, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 38, offset_um:
        0.0283, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 29940.0, proposed.kd: 0.172,
        proposed.ki: 20450000000.0, proposed.kp: 1.668, residual_hz: 4.0, score_um: 0.9533, stable: true,
        stage: cma, steady_um: 0.0129, trips: 0, vibration_um: 0.79, worst_um: 1.5}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 39, offset_um: 0.0579, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 38520.0, proposed.kd: 0.1489, proposed.ki: 17760000000.0, proposed.kp: 2.98,
        residual_hz: 4.5, score_um: 0.9133, stable: true, stage: cma, steady_um: 0.0183, trips: 0, vibration_um:
        0.7333, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 40, offset_um:
        0.042, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 24030.0, proposed.kd: 0.1485,
        proposed.ki: 21500000000.0, proposed.kp: 4.423, residual_hz: 7.0, score_um: 1.06, stable: true,
        stage: cma, steady_um: 0.0174, trips: 0, vibration_um: 0.8633, worst_um: 1.5}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 41, offset_um: 0.0554, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 39300.0, proposed.kd: 0.1477, proposed.ki: 17800000000.0, proposed.kp: 3.49,
        residual_hz: 6.5, score_um: 1.0667, stable: true, stage: cma, steady_um: 0.0222, trips: 0, vibration_um:
        0.86, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 42, offset_um:
        0.0378, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 34570.0, proposed.kd: 0.1042,
        proposed.ki: 15990000000.0, proposed.kp: 6.015, residual_hz: 9.5, score_um: 1.0, stable: true,
        stage: cma, steady_um: 0.0173, trips: 0, vibration_um: 0.8767, worst_um: 1.5}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 43, offset_um: 0.1085, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 34650.0, proposed.kd: 0.1715, proposed.ki: 12500000000.0, proposed.kp: 8.816,
        residual_hz: 17.0, score_um: 0.96, stable: true, stage: cma, steady_um: 0.0608, trips: 0, vibration_um:
        0.8667, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 44, offset_um:
        0.0681, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 25150.0, proposed.kd: 0.09885,
        proposed.ki: 13250000000.0, proposed.kp: 3.949, residual_hz: 6.5, score_um: 1.06, stable: true,
        stage: cma, steady_um: 0.0236, trips: 0, vibration_um: 0.8867, worst_um: 1.4}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 45, offset_um: 0.0394, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 44290.0, proposed.kd: 0.1356, proposed.ki: 25860000000.0, proposed.kp: 4.925,
        residual_hz: 7.0, score_um: 0.9, stable: true, stage: cma, steady_um: 0.0116, trips: 0, vibration_um:
        0.75, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 46, offset_um:
        0.0198, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 41010.0, proposed.kd: 0.1395,
        proposed.ki: 27520000000.0, proposed.kp: 10.01, residual_hz: 17.5, score_um: 0.8533, stable: true,
        stage: cma, steady_um: 0.007, trips: 0, vibration_um: 0.7933, worst_um: 1.4}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 47, offset_um: 0.027, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 32370.0, proposed.kd: 0.1764, proposed.ki: 21750000000.0, proposed.kp: 5.357,
        residual_hz: 10.0, score_um: 1.0133, stable: true, stage: cma, steady_um: 0.0134, trips: 0, vibration_um:
        0.8733, worst_um: 1.3}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 48, offset_um:
        689.4961, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 51810.0, proposed.kd: 0.246,
        proposed.ki: 12540000000.0, proposed.kp: 7.737, residual_hz: 21.5, score_um: 177.2, stable: false,
        stage: cma, steady_um: 176.4595, trips: 5, vibration_um: 0.8433, worst_um: 690.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 49, offset_um: 0.0472, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 82280.0, proposed.kd: 0.09863, proposed.ki: 15390000000.0, proposed.kp: 6.59,
        residual_hz: 8.5, score_um: 0.92, stable: true, stage: cma, steady_um: 0.0175, trips: 0, vibration_um:
        0.7533, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 50, offset_um:
        0.0674, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 38570.0, proposed.kd: 0.1301,
        proposed.ki: 17150000000.0, proposed.kp: 2.97, residual_hz: 4.0, score_um: 0.9333, stable: true,
        stage: cma, steady_um: 0.0246, trips: 0, vibration_um: 0.7233, worst_um: 1.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 51, offset_um: 0.047, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 51610.0, proposed.kd: 0.1133, proposed.ki: 18950000000.0, proposed.kp: 4.349,
        residual_hz: 8.5, score_um: 0.98, stable: true, stage: cma, steady_um: 0.0192, trips: 0, vibration_um:
        0.78, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 52, offset_um:
        0.0199, probe: validation, proposed.integral_band: 0.0, proposed.ka: 41010.0, proposed.kd: 0.1395,
        proposed.ki: 27520000000.0, proposed.kp: 10.01, residual_hz: 17.0, score_um: 0.7933, stable: true,
        stage: cma, steady_um: 0.0054, trips: 0, vibration_um: 0.7367, worst_um: 1.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 53, offset_um: 0.0476, probe: validation, proposed.integral_band:
        0.0, proposed.ka: 44194.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56,
        residual_hz: 6.0, score_um: 1.0733, stable: true, stage: cma, steady_um: 0.0182, trips: 0, vibration_um:
        0.9067, worst_um: 1.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 54, offset_um:
        689.7246, probe: extra_delay=1, proposed.integral_band: 0.0, proposed.ka: 41010.0, proposed.kd:
        0.1395, proposed.ki: 27520000000.0, proposed.kp: 10.01, residual_hz: 32.5, score_um: 112.3467,
        stable: false, stage: margin, steady_um: 111.2305, trips: 3, vibration_um: 1.2267, worst_um: 690.6},
        {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 55, offset_um: 1039.5742, probe:
        gain_scale=1.5, proposed.integral_band: 0.0, proposed.ka: 41010.0, proposed.kd: 0.1395, proposed.ki:
        27520000000.0, proposed.kp: 10.01, residual_hz: 50.0, score_um: 316.6467, stable: false, stage:
        margin, steady_um: 315.7539, trips: 6, vibration_um: 1.52, worst_um: 1041.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 56, offset_um: 0.0377, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 55540.0, proposed.kd: 0.0839, proposed.ki: 9664000000.0, proposed.kp: 5.45,
        residual_hz: 8.5, score_um: 0.9533, stable: true, stage: cma, steady_um: 0.0151, trips: 0, vibration_um:
        0.8, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 57, offset_um:
        989.6072, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 51100.0, proposed.kd: 0.2541,
        proposed.ki: 16910000000.0, proposed.kp: 5.826, residual_hz: 0.5, score_um: 689.86, stable: false,
        stage: cma, steady_um: 689.3875, trips: 15, vibration_um: 1.5133, worst_um: 990.6}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 58, offset_um: 0.0417, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 43370.0, proposed.kd: 0.05756, proposed.ki: 13510000000.0, proposed.kp: 4.429,
        residual_hz: 8.0, score_um: 1.02, stable: true, stage: cma, steady_um: 0.015, trips: 0, vibration_um:
        0.8433, worst_um: 1.7}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 59, offset_um:
        0.1146, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 107000.0, proposed.kd: 0.1176,
        proposed.ki: 6608000000.0, proposed.kp: 4.723, residual_hz: 8.0, score_um: 0.88, stable: true,
        stage: cma, steady_um: 0.06, trips: 0, vibration_um: 0.6167, worst_um: 1.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 60, offset_um: 0.1031, probe: nominal, proposed.integral_band:
        0.0, proposed.ka: 48020.0, proposed.kd: 0.07624, proposed.ki: 10080000000.0, proposed.kp: 7.123,
        residual_hz: 10.5, score_um: 0.9733, stable: true, stage: cma, steady_um: 0.0733, trips: 0, vibration_um:
        0.8533, worst_um: 1.4}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 61, offset_um:
        0.0513, probe: nominal, proposed.integral_band: 0.0, proposed.ka: 83070.0, proposed.kd: 0.1442,
        proposed.ki: 12240000000.0, proposed.kp: 5.985, residual_hz: 10.0, score_um: 0.9133, stable: true,
        stage: cma, steady_um: 0.0167, trips: 0, vibration_um: 0.7667, worst_um: 1.3}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 62, offset_um: 0.0507, probe: nominal, proposed.integral_band:
        1.5e-07, proposed.ka: 44194.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56,
        residual_hz: 4.5, score_um: 0.8, stable: true, stage: band, steady_um: 0.0163, trips: 0, vibration_um:
        0.64, worst_um: 1.2}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 63, offset_um:
        0.1, probe: validation, proposed.integral_band: 1.5e-07, proposed.ka: 44194.0, proposed.kd: 0.096,
        proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz: 7.0, score_um: 0.9, stable: true,
        stage: band, steady_um: 0.0438, trips: 0, vibration_um: 0.6967, worst_um: 1.5}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 64, offset_um: 0.2, probe: nominal, proposed.integral_band:
        2.5e-07, proposed.ka: 44194.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56,
        residual_hz: 6.5, score_um: 0.5733, stable: true, stage: band, steady_um: 0.0668, trips: 0, vibration_um:
        0.4667, worst_um: 1.0}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 65, offset_um:
        0.4, probe: nominal, proposed.integral_band: 4.5e-07, proposed.ka: 44194.0, proposed.kd: 0.096,
        proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz: 3.0, score_um: 0.32, stable: true,
        stage: band, steady_um: 0.2405, trips: 0, vibration_um: 0.07, worst_um: 1.2}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 66, offset_um: 0.6, probe: nominal, proposed.integral_band:
        6.5e-07, proposed.ka: 44194.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56,
        residual_hz: 0.5, score_um: 0.6133, stable: true, stage: band, steady_um: 0.4174, trips: 0, vibration_um:
        0.2067, worst_um: 1.8}, {acceleration_cutoff: 300.0, derivative_cutoff: 300.0, index: 67, offset_um:
        0.1, probe: extra_delay=1, proposed.integral_band: 1.5e-07, proposed.ka: 44194.0, proposed.kd:
        0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56, residual_hz: 6.0, score_um: 1.0067, stable:
        true, stage: margin, steady_um: 0.0211, trips: 0, vibration_um: 0.9133, worst_um: 1.7}, {acceleration_cutoff:
        300.0, derivative_cutoff: 300.0, index: 68, offset_um: 0.0475, probe: gain_scale=1.5, proposed.integral_band:
        1.5e-07, proposed.ka: 44194.0, proposed.kd: 0.096, proposed.ki: 25600000000.0, proposed.kp: 2.56,
        residual_hz: 11.0, score_um: 0.8867, stable: true, stage: margin, steady_um: 0.009, trips: 0,
        vibration_um: 0.7633, worst_um: 1.3}]'
      tuning_tracking: 'tracking trial ka_scale=0.5 kd_scale=1: worst RMS 2.99 um; tracking trial ka_scale=0.5
        kd_scale=0.5: worst RMS 1.35 um; tracking trial ka_scale=0.25 kd_scale=0.5: worst RMS 1.32 um;
        tracking trial ka_scale=0.5 kd_scale=0.5 ki_scale=4: worst RMS 1.01 um; tracking trial ka_scale=0.5
        kd_scale=0.5 ki_scale=8: worst RMS 0.99 um; tracking margin (+1 sample of delay) ka_scale=0.5
        kd_scale=0.5 ki_scale=4: worst RMS 1.33 um'
