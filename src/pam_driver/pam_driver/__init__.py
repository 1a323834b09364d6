"""pam_driver: the rig driver, its board protocol, safety and a board emulator."""
import pam_sim  # noqa: F401  (keys numba's cache before numba loads)
