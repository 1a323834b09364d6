"""pam_controller: the paper's reaching/following controller, and controller_node."""
import pam_sim  # noqa: F401  (keys numba's cache on all kernel sources before numba loads)
