# Command to the 5/3 proportional servo valve (FESTO MPYE-5-1/8-LF).
# Published by pam_controller (or a calibration/experiment tool) on
# /pam/valve_command; executed by pam_driver or pam_sim, which hold the last
# command until the next one and clamp it to their configured limits.

# stamp: when the command was computed.
std_msgs/Header header

# Valve input u relative to the valve centre [V]. u > 0 fills muscle 1 and
# vents muscle 2. The paper's rig saturates beyond about +/-1.2 V.
float64 voltage

# header.stamp of the EncoderSample this command answers; zero when it
# answers none (open-loop tools). The difference to the receive time is the
# command latency; in lockstep the simulator waits for this answer.
builtin_interfaces/Time answered_stamp

# sequence of the EncoderSample answered [1]; 0 when none.
uint64 answered_sequence

# The law's x_r for this answer [m] (has_target true): with the sample's
# position, each sample's error is in the record without a state message per
# sample. false: open-loop tools, which have no target.
bool has_target
float64 target

# Who commands: the commanding node's name (controller_node fills its own).
# The valve takes commands from one source, the first to claim it (or the
# one its command_source parameter names); others are refused and counted.
string source

# What to hold when the answers stop coming (has_hold_voltage true): the
# executor applies hold_voltage for the periods after its
# command_hold_after-th sample without a newer answer (a stalled controller),
# until the next command. controller_node fills it with the law's feed-forward
# and integral, without the parts that answer the error of that one sample.
# false (open-loop tools, older senders): the last command is held, as a valve does.
bool has_hold_voltage
float64 hold_voltage
