# A new set-point for the mover, on /pam/target.
# A target outside the controller's working range (default -1e-3 .. 1e-3 m)
# or not finite is rejected: logged, counted in ControllerState and reported
# on /diagnostics; the controller keeps its previous target.

# header.stamp: zero (or a time already past) -> the target applies at once;
# a time ahead of the samples -> it applies exactly at the first sample with
# that stamp or later, which makes a lockstep run repeat exactly.
std_msgs/Header header

# Target position x_r [m].
float64 position

# true: a new run starts here; the controller forgets the motion so far (its
# filters and integrator) before taking the target, as after a restart.
bool restart
