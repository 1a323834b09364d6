# State of the reaching/following controller (paper Fig. 9-11), published by
# pam_controller on /pam/controller_state: controller_node with every
# state_every-th answered sample (its state_rate) and at every change of phase,
# a hosted controller at its host's live_rate. Every sample's x, u and x_r are
# in /pam/encoder and /pam/valve_command (external) or /pam/samples (hosted).

uint8 PHASE_IDLE = 0       # no target yet: the valve is held at the safe command
uint8 PHASE_REACHING = 1   # open loop, u = S(x_r) (paper section 3.2, step 1)
uint8 PHASE_FOLLOWING = 2  # closed loop, Fig. 11
uint8 PHASE_FAULT = 3      # encoder lost or invalid: safe valve command until cleared

# stamp: the stamp of the encoder sample this state answers.
std_msgs/Header header

uint8 phase

# Controller variant: "pid", "proposed" or "proposed_linear_d".
string variant

float64 target           # x_r [m]
float64 position         # x measured [m]
float64 error            # x_r - x [m]

# Parts of the pressure-difference node of Fig. 11 [Pa]:
float64 pressure_pd            # PD output after Compensator D
float64 pressure_integral      # integrator output (bypasses D)
float64 pressure_acceleration  # acceleration feedback (subtracted at the node)

# Parts of the valve voltage [V]: u = voltage_feedforward + voltage_feedback,
# then saturated to the output limits.
float64 voltage_feedforward    # S(x_r), feed-forward element S
float64 voltage_feedback       # C_PV times the pressure node
float64 voltage                # the command sent, after saturation
bool saturated                 # true when the output limit clipped u

# Counters since start [1].
uint64 sequence                # the states this source published, this one included:
                               # a gap is a lost message
uint64 samples_answered
uint64 stale_samples           # samples older than the last one, ignored
uint64 rejected_targets

# Reason of the last fault or rejection; empty when none.
string message

# The publishing node's fully qualified name (controller_node, or the sim_node /
# driver_node hosting the controller): a client tells two controllers' states apart.
string source
