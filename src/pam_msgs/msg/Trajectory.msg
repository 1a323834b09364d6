# A reference for the tracking controller, on /pam/trajectory or as the goal
# of the follow_trajectory action. It starts where the mover is: when its first
# position is elsewhere, the controller leads in with a point-to-point move
# inside the limits. A new trajectory or target pre-empts the running one.
# Refused, with the reason, when a time does not increase, a position is outside
# the working range or not finite, the velocity or acceleration exceeds the
# controller's limits (tracking.max_velocity, tracking.max_acceleration), or it
# is empty or longer than tracking.max_duration.

std_msgs/Header header

# "samples": times[] and positions[] (linear between samples);
# "point_to_point": to end_position, velocity, acceleration and jerk limited;
# "ramp": at constant speed max_velocity to end_position (corners jerk-limited);
# "sine": offset + amplitude sin(2 pi frequency t) for cycles periods.
string kind

float64[] times           # [s] from the start, strictly increasing (samples)
float64[] positions       # [m] (samples)
float64 end_position      # [m] point_to_point, ramp
float64 max_velocity      # [m/s] point_to_point, ramp; 0 = the controller's limit
float64 max_acceleration  # [m/s^2] point_to_point, ramp corners; 0 = the limit
float64 max_jerk          # [m/s^3] point_to_point, ramp corners; 0 = the limit
float64 offset            # [m] sine
float64 amplitude         # [m] sine
float64 frequency         # [Hz] sine
float64 cycles            # sine; whole or not
float64 hold_time         # [s] the end position is held (judged) this long after the end; 0 = 1.0
