"""pam_experiments: protocol runner, recorder, bag analysis of the PAM graph."""
import pam_sim  # noqa: F401  (keys numba's cache before numba loads)
