"""pam_common: what every PAM package shares, with light dependencies.

Pure modules (no rclpy): ``topics`` (names of the topic contract), ``paper``
(the reference paper's published figures), ``schema`` (one parameter schema
per node), ``timing`` (bounded-memory loop statistics), ``recording``
(open-loop sample records), ``kernel_cache`` (numba's cache keyed on every
kernel source). Node helpers (rclpy): ``node`` (QoS, diagnostics, parameter
declaration from a schema, ``run_node``), ``stamps`` and ``messages`` (the
encoder and pressure messages the sim and the driver publish alike),
``graph`` (processes of a graph, always cleaned up).
"""
