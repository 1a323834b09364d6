"""The reference paper's published figures (Wang, Sato & Kagawa 2014), SI units.

One place for every number the project compares itself with; the paper's
own units are in the comments.
"""

# Table 2: targets and the mean / standard deviation of the max |error| over 3-5 s
TABLE2_TARGETS = (-1.0e-3, -0.5e-3, 0.0, 0.3e-3, 0.5e-3, 0.7e-3, 1.0e-3)  # [m]
TABLE2_TARGETS_MM = tuple(round(t * 1e3, 6) for t in TABLE2_TARGETS)
TABLE2_MEAN_UM = (0.880, 0.625, 0.655, 0.485, 0.640, 0.800, 0.850)
TABLE2_STD_UM = (0.062, 0.043, 0.059, 0.035, 0.049, 0.032, 0.045)

# Table 1: PID gains (units chosen in pam_controller.config's docstring)
TABLE1_PID = dict(kp=1.2, ki=30.0, kd=0.005)
TABLE1_PROPOSED = dict(kp=4.0, ki=40.0, kd=0.15)

# Eq. (3)-(4): the amplitude relation and Compensator D
EQ3_SLOPE = 0.4e9  # [Pa/m]  (0.4 MPa/mm)
EQ3_DEAD_ZONE = 2000.0  # [Pa]    (0.002 MPa)
EQ4_BAND = 1.0e-7  # [m]     (0.0001 mm)

# Section 4 (Fig. 14): residual vibration at a 1 mm step
RESIDUAL_PID_UM = 2.8
RESIDUAL_PROPOSED_UM = 0.8

# Section 3.2: derivative filter, and the protocol of section 4
DERIVATIVE_CUTOFF = 300.0  # [Hz] f_d
SAMPLE_RATE = 10000.0  # [Hz]
RUN_LENGTH = 5.0  # [s]
STEP_TIME = 1.0  # [s]
WINDOW = (3.0, 5.0)  # [s]
START_POSITION = 1.0e-6  # [m]
