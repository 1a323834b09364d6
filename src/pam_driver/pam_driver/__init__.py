"""pam_driver: the rig driver (driver_node), the I/O board protocol, unit conversions,
the safety supervisor, and the board emulator (which alone uses the simulator)."""
