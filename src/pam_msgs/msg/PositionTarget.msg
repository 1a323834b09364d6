# A new set-point for the mover, on /pam/target.
# A target outside the controller's working range (default -1e-3 .. 1e-3 m)
# or not finite is rejected: logged, counted in ControllerState and reported
# on /diagnostics; the controller keeps its previous target.

std_msgs/Header header

# Target position x_r [m].
float64 position
