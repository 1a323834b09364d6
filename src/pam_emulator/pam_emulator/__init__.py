"""pam_emulator: the rig's I/O board played on a pseudo-terminal by the simulator."""
