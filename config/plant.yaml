# Plant parameters of the simulated PAM rig (paper section 2.2, design brief
# section 3), and the ROS parameters of pam_sim's sim_node.
# SI units throughout (REP 103); each value's unit is in its comment.
# The paper publishes the structure of the model but not its coefficients:
# these are chosen to be plausible for two FESTO DMSP-10-100N muscles, a
# MPYE-5-1/8-LF valve and a 1.75 kg mover, and calibrated against the paper's
# open-loop observations (design section 5). `make calibrate-sim` prints the
# comparison; docs/plant.md gives the reason for each choice.
sim_node:
  ros__parameters:
    rate: 1000.0            # [Hz] sample rate of /pam/encoder and /pam/pressure_*
    clock_mode: "lockstep"  # "lockstep" (publishes /clock, waits for each answer) or "realtime"
    lockstep_timeout: 0.5   # [s] wall time to wait for the answer before stepping anyway (counted)
    seed: 1                 # noise seed of the first run
    initial_position: 1.0e-6  # [m] mover position at start and after a reset (paper: 1 um)
    frame_id: "pam_encoder"
    plant:
      # --- mechanics, eq. (2) ---
      mass: 1.75                  # [kg] mover (paper 2.1)
      damping: 2000.0             # [N s/m] B. Paper: 20 N s/mm; 2 N s/mm chosen (docs/plant.md)
      end_stop: 3.0e-3            # [m] hard stops of the push-pull pair (paper: < +/-3 mm)
      # --- muscle force, eq. (1), per muscle, P in gauge [Pa], eps in [m] ---
      a0: 0.0                     # [N]
      a1: 1.05e-3                 # [N/Pa]      (1050 N/MPa)
      b0: -1.40e+5                # [N/m]       (-140 N/mm per muscle: the pair's static stiffness 280 N/mm)
      b1: 0.0                     # [N/(Pa m)]  (stiffness independent of pressure: eq. 3's slope independent of position)
      b2: 0.0                     # [N/(Pa^2 m)]
      # --- creep of the rubber: a stiffness that relaxes (standard linear solid) ---
      creep_stiffness: 1.40e+5    # [N/m] pair stiffness seen by fast motion only (140 N/mm: 2-10 Hz sees 420 N/mm = 0.4 MPa/mm x a1)
      creep_time: 0.2             # [s] its relaxation time (static map: 280 N/mm, stroke +/-1.46 mm)
      slow_creep_stiffness: 0.0   # [N/m] a second creep element that relaxes over seconds; 0 = none (docs/plant.md)
      slow_creep_time: 5.0        # [s] its relaxation time
      # --- muscle volume V = V0 + V_tube + dV/deps * eps ---
      muscle_volume: 7.9e-6       # [m^3] V0, 10 mm bore x 100 mm (paper 2.1)
      tube_volume: 3.0e-6         # [m^3] dead volume of tube and fittings
      volume_per_contraction: 1.05e-3  # [m^2] dV/deps; equals a1 for an ideal muscle (F = P dV/deps)
      # --- air ---
      supply_pressure: 5.0e+5      # [Pa] absolute (paper 2.1: 0.5 MPa)
      atmospheric_pressure: 1.013e+5  # [Pa]
      temperature: 293.15         # [K] supply air
      gas_constant: 287.0         # [J/(kg K)]
      heat_capacity_ratio: 1.4    # [1] kappa, nozzle flow
      polytropic_index: 1.2       # [1] n, chamber pressure dynamics
      linear_flow_ratio: 0.995    # [1] pressure ratio above which the nozzle flow is linearised (the exact function has an infinite slope at 1)
      # --- valve (FESTO MPYE-5-1/8-LF), u relative to the centre ---
      valve_max_area: 5.8e-6      # [m^2] effective area of one edge fully open (~350 l/min)
      valve_full_open_voltage: 5.0  # [V] spool travel to full opening
      valve_edge_width: 0.8       # [V] softness of the metering edge (overlap + radial clearance): sets the centre leakage and where pressure saturates (~1.2 V)
      valve_exhaust_ratio: 1.0    # [1] Se45, Se23 relative to Se14, Se12 (paper: fitted from step responses)
      valve_bandwidth: 100.0      # [Hz] first-order spool lag
      valve_voltage_limit: 5.0    # [V] command clamp (the valve's input range)
      valve_hysteresis: 0.0       # [V] width of the spool's hysteresis band (play); 0 = none (docs/plant.md)
      valve_stiction_jump: 0.0    # [V] the spool's breakaway jump within that band (stiction); 0 = play alone
      # --- friction of the linear guide, Fig. 3 ---
      coulomb_friction: 2.1       # [N] dynamic friction level (= a1 x 0.002 MPa, the dead zone of eq. 3)
      static_friction: 3.2        # [N] breakaway force while stuck
      stribeck_velocity: 2.0e-5   # [m/s] decay of friction from static to Coulomb
      stick_velocity: 1.0e-9      # [m/s] |v| below which the mover is at a stop (paper 2.2)
      friction_model: 0           # 0 switch (stick / Stribeck slip, Fig. 3); 1 LuGre (docs/plant.md)
      bristle_stiffness: 1.6e+6   # [N/m] LuGre sigma_0: 2 um of pre-sliding at static_friction
      bristle_damping: 1.7e+3     # [N s/m] LuGre sigma_1 = sqrt(sigma_0 M): the bristle critically damped by half
      # --- sensors and noise (seeded) ---
      encoder_resolution: 1.0e-7  # [m] (paper 2.1: 100 nm)
      pressure_resolution: 1200.0 # [Pa] (paper 2.1: 0.0012 MPa)
      pressure_noise: 300.0       # [Pa] standard deviation of the pressure sensors' noise
      command_noise: 2.0e-4       # [V] standard deviation of the valve's input noise
      supply_ripple: 1500.0       # [Pa] standard deviation of supply pressure fluctuation
      supply_ripple_bandwidth: 5.0  # [Hz] bandwidth of that fluctuation
      noise_interval: 1.0e-4      # [s] noise is redrawn on this fixed clock, whatever the step
      # --- integration ---
      time_step: 2.5e-5           # [s] internal step; a sample period must be a whole multiple of it
