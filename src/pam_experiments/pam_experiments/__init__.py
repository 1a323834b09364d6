"""pam_experiments: what couples the simulator and the controller, and the experiments.

Rooms: ``protocols`` (the protocols as data and state machines), ``offline``
(the compiled closed loops and the offline design), ``nodes`` (the protocol
runners), ``cli`` (one entry point per make target), ``bench`` (benchmarks);
the libraries they share sit here: analysis (bags -> Table 2), experiment_io,
graph_run (a graph of processes), cli_common, schema (the runners' parameters).
"""

from pam_common import kernel_cache as _kernel_cache

_kernel_cache.configure()  # before numba is first imported (see pam_common.kernel_cache)
