# A block of consecutive loop samples, for recording and analysis at rates
# where a message per sample costs more than the loop can spare (10 kHz from
# Python). Published by a node that runs the loop beside the I/O (sim_node or
# driver_node with controller:=hosted) on /pam/samples, every block_period;
# every sample of the loop is in exactly one block, so a gap in the sequences
# is a lost sample. Arrays are parallel: entry i is sample first_sequence + i.

# stamp: the stamp of the block's first sample.
std_msgs/Header header

uint64 first_sequence        # sequence of entry 0 (as EncoderSample.sequence)
float64 sample_period        # [s]
string variant               # the hosted controller's variant

int64[] stamp_ns             # sample time [ns] (sim time in lockstep)
int32[] counts               # encoder counts
float64[] position           # encoder position [m]
float64[] pressure_1         # [Pa] absolute
float64[] pressure_2         # [Pa] absolute
float64[] voltage            # the command answering the sample [V]
uint8[] phase                # ControllerState.PHASE_*
float64[] target             # x_r [m]
float64[] error              # x_r - x [m]
float64[] voltage_feedforward   # S(x_r) [V]
float64[] voltage_feedback      # C_PV part [V]
float64[] pressure_pd           # [Pa]
float64[] pressure_integral     # [Pa]
float64[] pressure_acceleration # [Pa]
float64[] latency            # [s] wall time from the sample's due time to its command
