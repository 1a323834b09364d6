"""The paper's design procedure (section 3.2), automated.

- ``signals``: the open-loop experiments' inputs and their analysis;
- ``plan``: the experiments of a calibration and the player that runs them
  one sample at a time;
- ``fitting``: S, C_PV and Compensator D from the measurements;
- ``design``: the analysis as a whole, the controller file, the report;
- ``tuning``: the closed-loop trials that choose Kp, Ki, f_d, Kd and Ka with
  a margin (steps 2.1 and 3), and Ka's share while tracking;
- ``trials``: a trial played one sample at a time, for a rig or the sim graph;
- ``node``: ``ros2 run pam_controller calibrate``, the procedure through the
  topics of a rig or the sim.
All but ``node`` are plain modules (no rclpy). The same plan on the library
simulator, offline, is pam_experiments.cli.calibrate.
"""
