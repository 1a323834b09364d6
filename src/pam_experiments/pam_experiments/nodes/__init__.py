"""The protocol runners as ROS nodes (``ros2 run pam_experiments positioning_runner``,
``tracking_runner``): thin wrappers around pam_experiments.protocols."""
