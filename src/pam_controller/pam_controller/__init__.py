"""pam_controller: the paper's reaching/following controller (core, controller, config),
controller_node, and the design procedure that measures its tables (calibration)."""

from pam_common import kernel_cache as _kernel_cache

_kernel_cache.configure()  # before numba is first imported (see pam_common.kernel_cache)
