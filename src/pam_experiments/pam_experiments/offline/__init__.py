"""The compiled closed loops (the pam_sim plant and the pam_controller law in one
numba kernel, no clock) and the offline design procedure built on them."""
