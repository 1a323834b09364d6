"""pam_sim: the paper's PAM rig model as a library (model, plant, openloop), and sim_node."""

from pam_common import kernel_cache as _kernel_cache

_kernel_cache.configure()  # before numba is first imported (see pam_common.kernel_cache)
