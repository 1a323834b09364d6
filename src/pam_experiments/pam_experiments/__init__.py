"""pam_experiments: what couples the simulator and the controller, and the experiments.

The offline closed-loop batch (offline, table2, closed_loop_targets), the
open-loop report of the sim beside the paper, the offline calibration, the
protocol runners, the bag analysis (bags of pam_recording), the main job,
benchmarks.
"""

from pam_common import kernel_cache as _kernel_cache

_kernel_cache.configure()  # before numba is first imported (see pam_common.kernel_cache)
