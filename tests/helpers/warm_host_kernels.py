"""Load (or compile) the hosts' compiled kernels once, as sim_node and driver_node do
at start-up with a hosted controller: the sim's loop and the driver's board link,
each warmed up with the paper controller's law. Run by test_kernel_cache.py."""

import rclpy
from rclpy.node import Node

from pam_common.blocks import SampleRing
from pam_common.graph import claim_domain, release_domain
from pam_controller.config import default_config_file
from pam_controller.hosted import PaperController
from pam_driver import compiled_link
from pam_driver.conversions import Encoder, PressureSensor, ValveDac
from pam_driver.safety import Limits
from pam_sim import compiled_loop
from pam_sim.loop import SimLoop
from pam_sim.params import PlantParams
from pam_sim.plant import Plant

RATE = 10000.0

ctx = rclpy.Context()
domain = claim_domain()
rclpy.init(context=ctx, domain_id=domain)
try:
    node = Node('kernel_cache_probe', context=ctx)
    controller = PaperController(node, RATE, str(default_config_file(RATE)))
    law = controller.prepare_compiled()[0]
    sim = SimLoop(Plant(PlantParams.default(), 1.0 / RATE, seed=7), 100_000, controller)
    compiled_loop.warm_up(sim, law)
    conv = compiled_link.conversions(
        Encoder(1e-7, -1, 1000),
        (PressureSensor(2.5e5, -2.5e5), PressureSensor(2.4e5, -2.3e5)),
        ValveDac(centre=5.0, limit=2.0),
        Limits(-1.3e-3, 1.3e-3, 5.5e5, 0.05),
    )
    compiled_link.warm_up(compiled_link.CompiledLink(conv, SampleRing(256)), law)
    node.destroy_node()
finally:
    rclpy.shutdown(context=ctx)
    release_domain(domain)
print('warm')
