# One sample of the linear encoder, the rig's only feedback sensor
# (paper section 2.1: GSI Mercury II 5800, 100 nm resolution).
# Published by pam_driver (rig) or pam_sim (model) on /pam/encoder.

# stamp: the instant the position was sampled (sim time in lockstep mode).
# frame_id: the encoder's frame, "pam_encoder" by default.
std_msgs/Header header

# Sample number since the source started or was last reset [1]. A gap means
# a sample was lost; the controller answers each sample once.
uint64 sequence

# Raw counter value after the source's sign and zero offset [counts].
int64 counts

# Mover position x [m]: counts * resolution. x > 0 contracts muscle 1
# (eps1 = x, eps2 = -x, paper eq. (2)).
float64 position

# Size of one count [m]; 1.0e-7 on the paper's rig.
float64 resolution

# The sequence of the sample that the last valve command this source applied
# answers (ValveCommand.answered_sequence); 0 while none was applied. A
# controller whose answers stop showing here knows that its commands do not
# act (refused as stale or as not the owner, the valve held safe, lost), and
# says so instead of waiting silently.
uint64 applied_sequence
