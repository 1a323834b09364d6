"""The compiled hosted loop (pam_sim.compiled_loop) against the interpreted one: the
same kernels in the same order, so a run gives the same numbers sample for sample,
with the stamped targets, a knock and a trip handed back to Python where they must be.

In-process (an rclpy Node for the hosted controller's interface, never spun; no
process started), in lockstep: no wall clock in the figures."""

import numpy as np
import pytest
import rclpy
from rclpy.node import Node
from rclpy.parameter import Parameter

from pam_common.graph import claim_domain, release_domain
from pam_controller import core
from pam_controller.config import default_config_file
from pam_controller.hosted import PaperController
from pam_sim import compiled_loop as cl
from pam_sim.loop import SimLoop
from pam_sim.params import PlantParams
from pam_sim.plant import Plant

RATE = 10000.0
PERIOD_NS = 100_000


@pytest.fixture
def context():
    ctx = rclpy.Context()
    domain = claim_domain()
    rclpy.init(context=ctx, domain_id=domain)
    nodes = []
    yield ctx, nodes
    for n in nodes:
        n.destroy_node()
    rclpy.shutdown(context=ctx)
    release_domain(domain)


def hosted(context, name, overrides=(), config=None):
    ctx, nodes = context
    node = Node(name, context=ctx, parameter_overrides=list(overrides))
    nodes.append(node)
    controller = PaperController(node, RATE, str(config or default_config_file(RATE)))
    sim = SimLoop(Plant(PlantParams.default(), 1.0 / RATE, seed=7), PERIOD_NS, controller)
    return sim, controller


def interpreted(sim, controller, start, end):
    """Samples [start, end) through SimLoop.sample, as ring rows."""
    ints, floats, parts = [], [], np.zeros(cl.N_PARTS)
    for k in range(start, end):
        u = sim.sample(k * PERIOD_NS)
        controller.parts(parts)
        ints.append((sim.sequence, k * PERIOD_NS, sim.counts))
        floats.append((sim.counts * 1e-7, sim.p1, sim.p2, u, *parts))
    return np.array(ints), np.array(floats)


def compiled(loop, controller, start, end):
    assert loop.serve(controller, 0, 0, index=start, end_index=end) == end
    ints, floats = loop.ring.take()
    return ints[:, : cl.RI_DUE], floats


def both(context, schedule, overrides=(), config=None):
    """Run the interpreted and the compiled loop through ``schedule``: a list of
    (samples, what to do to each (sim, controller) before them)."""
    a = hosted(context, 'interpreted', overrides, config)
    b = hosted(context, 'compiled', overrides, config)
    loop = cl.CompiledHostedLoop(b[0], cl.SampleRing(1 << 16), realtime=False)
    out_a, out_b, k = [], [], 0
    for n, action in schedule:
        for sim, controller in (a, b):
            action(sim, controller)
        out_a.append(interpreted(*a, k, k + n))
        out_b.append(compiled(loop, b[1], k, k + n))
        k += n
    ia, fa = (np.concatenate([o[i] for o in out_a]) for i in (0, 1))
    ib, fb = (np.concatenate([o[i] for o in out_b]) for i in (0, 1))
    return a, b, (ia, fa), (ib, fb)


def target(position, at_sample=0):
    def act(sim, controller):
        controller.loop.offer_target(at_sample * PERIOD_NS, position)

    return act


def force(newtons):
    return lambda sim, controller: sim.plant.set_external_force(newtons)


def test_the_compiled_loop_gives_the_interpreted_numbers_sample_for_sample(context):
    """A target, a second target stamped for a later sample (the kernel hands that
    sample to Python), and a 40 N, 50 ms knock that the core recovers from."""
    a, b, (ia, fa), (ib, fb) = both(
        context,
        [
            (4000, target(0.3e-3)),
            (100, target(0.5e-3, at_sample=4050)),
            (8000, lambda sim, controller: None),
            (500, force(40.0)),  # 50 ms: some 40 um, beyond recovery_band
            (8000, force(0.0)),
        ],
    )
    assert len(ia) == len(ib) == 20600
    assert np.array_equal(ia, ib)  # sequence, stamp, encoder counts
    assert np.array_equal(fa, fb)  # position, pressures, command, the loop's parts
    phases = fa[:, cl.RF_PARTS]
    assert phases[-1] == core.PHASE_FOLLOWING
    assert fa[-1, cl.RF_PARTS + 1] == 0.5e-3  # the stamped target took over
    sa, sb = a[1].loop.stats, b[1].loop.stats
    assert sa == sb
    assert sa['recoveries'] == 1 and sa['samples_answered'] == 20600
    assert a[1].loop.message == b[1].loop.message and 'recovered' in b[1].loop.message
    assert abs(fb[-1, cl.RF_PARTS + 2]) < 1e-6


def test_a_trip_in_the_compiled_loop_latches_fault_with_the_reason(context, tmp_path):
    """An unstable gain (the chatter recovery off): both loops trip at the same
    sample, with the same message, and the command goes to the safe voltage."""
    from conftest import without_chatter_recovery

    unstable = [Parameter('hosted.proposed.kd', value=0.6)]
    config = without_chatter_recovery(tmp_path, RATE)
    a, b, (ia, fa), (ib, fb) = both(context, [(20000, target(0.3e-3))], unstable, config)
    assert np.array_equal(fa, fb)
    phases = fb[:, cl.RF_PARTS]
    assert phases[-1] == core.PHASE_FAULT
    assert b[1].loop.stats['trips'] == 1 and b[1].loop.stats == a[1].loop.stats
    assert b[1].loop.message.startswith('FAULT: ') and b[1].loop.message == a[1].loop.message
    assert fb[-1, cl.RF_VOLTAGE] == b[1].safe_voltage


def test_a_chatter_recovery_in_the_compiled_loop_is_the_interpreted_one(context):
    """The same unstable gain with the chatter recovery: the command's reversals
    between the valve limits send both loops back to the reaching phase at the
    same sample, with the same message; here the mover then sticks at the target
    and no trip follows."""
    unstable = [Parameter('hosted.proposed.kd', value=0.6)]
    a, b, (ia, fa), (ib, fb) = both(context, [(20000, target(0.3e-3))], unstable)
    assert np.array_equal(fa, fb)
    assert b[1].loop.stats['recoveries'] >= 1 and b[1].loop.stats == a[1].loop.stats
    assert b[1].loop.stats['trips'] == 0
    assert b[1].loop.message.startswith('recovered: the command reversed between the valve')
    assert b[1].loop.message == a[1].loop.message


def test_a_request_from_another_thread_stops_the_kernel_at_once(context):
    """The interface raises the host's flag when it queues a request, and the kernel
    returns before its next sample, so that the request is applied there."""
    sim, controller = hosted(context, 'flagged')
    loop = cl.CompiledHostedLoop(sim, cl.SampleRing(1024), realtime=False)
    controller.set_attention(lambda: loop.flags.__setitem__(cl.ATTENTION, 1))
    law, until = controller.prepare_compiled()
    assert until == 2**63 - 1
    controller.ui._do(lambda: None)  # what a target, a goal or a gain change does
    assert loop.run(law, 0, 0, 0, until, 100) == 0
    loop.flags[cl.ATTENTION] = 0
    assert loop.run(law, 0, 0, 0, until, 100) == 100


def test_a_movetos_settle_window_is_stepped_by_the_kernel_to_the_same_sample(context):
    """A MoveTo goal stays in the kernel (its window is compiled): it settles at the
    same sample with the same result as in the interpreted loop; a second goal that
    cannot settle in time times out alike."""
    from pam_controller.goals import GoalTracker

    def goal(position, tolerance, timeout):
        def act(sim, controller):
            controller.loop.start_goal(GoalTracker(position, tolerance, 1000, timeout))

        return act

    a, b, (ia, fa), (ib, fb) = both(
        context,
        [(12000, goal(0.3e-3, 1e-6, 50000)), (3000, goal(0.6e-3, 1e-9, 2000))],
    )
    assert np.array_equal(ia, ib) and np.array_equal(fa, fb)
    done_a, done_b = list(a[1].loop.finished), list(b[1].loop.finished)
    assert [r.outcome for r in done_b] == ['settled', 'timeout']
    assert done_a == done_b  # the same sample count, window maximum and final error
    assert b[1].loop.goal is None


def test_a_trajectory_is_followed_in_the_kernel_with_the_interpreted_numbers(context):
    """A trajectory stays in the kernel (its reference and figures are compiled):
    the same samples, the same result at the same sample as the interpreted loop,
    and a second trajectory that pre-empts the first ends it alike. Before, every
    sample of a trajectory went through the interpreter: hosted at 10 kHz in real
    time a third of them came late."""
    from pam_controller.trajectory import TrajectorySpec

    def follow(spec):
        def act(sim, controller):
            run = controller.loop.make_run(spec, sim.counts * 1e-7)
            controller.loop.start_trajectory(run)

        return act

    sine = TrajectorySpec('sine', offset=0.3e-3, amplitude=0.1e-3, frequency=5.0, cycles=2)
    ramp = TrajectorySpec('ramp', end_position=0.5e-3, max_velocity=2e-3, hold_time=0.2)
    a, b, (ia, fa), (ib, fb) = both(
        context,
        [(8000, target(0.3e-3)), (2000, follow(sine)), (8000, follow(ramp))],
    )
    assert np.array_equal(ia, ib) and np.array_equal(fa, fb)
    done_a, done_b = list(a[1].loop.finished_trajectories), list(b[1].loop.finished_trajectories)
    assert [r.outcome for r in done_b] == ['preempted', 'done']
    assert done_a == done_b
    assert 0 < done_b[1].rms_error < 5e-6 and abs(done_b[1].final_error) < 1e-6
    assert b[1].loop.trajectory is None


def test_the_kernel_answers_a_trajectorys_samples_itself(context):
    """While a trajectory runs, prepare_compiled offers the law with the run's
    arrays and the kernel answers every sample of it without returning (before,
    it offered none and each sample went through Python)."""
    from pam_controller.trajectory import TrajectorySpec

    sim, controller = hosted(context, 'tracking_in_kernel')
    loop = cl.CompiledHostedLoop(sim, cl.SampleRing(1 << 15), realtime=False)
    run = controller.loop.make_run(
        TrajectorySpec('sine', offset=0.0, amplitude=50e-6, frequency=2.0, cycles=1), 0.0
    )
    controller.loop.start_trajectory(run)
    law, until = controller.prepare_compiled()
    size = run.ref.x.size + run.ref.hold
    assert loop.run(law, 0, 0, 0, until, size + 100) == size  # back to Python at its end
    assert run.finished and run.k == size
    controller.loop.after_compiled(size, sim.time_ns, None, 0)
    assert [r.outcome for r in controller.loop.finished_trajectories] == ['done']
