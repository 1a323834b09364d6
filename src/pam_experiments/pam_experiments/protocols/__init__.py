"""The experiment protocols as plain data and state machines (no rclpy): what a
run is, in which order runs come, how a bag is cut into runs and judged."""
