"""A node ends for good on SIGTERM: its DDS participant goes before the interpreter
does. A participant left to Fast DDS's exit-time destructor can deadlock with a
discovery callback (another node of the graph exiting at the same moment): the
process then spins a core for ever and ignores further signals. That race is
rare (about 1 exit in 15 when a graph is stopped at once), so the test checks
its cause instead: after the node's own clean-up no participant is left."""

import json
import subprocess
import sys

import pytest

# Runs a node's main() as its console script does; 1 s into the spin a SIGTERM
# ends it, as `kill` or launch would; after main() returns (its clean-up done)
# it reports whether Fast DDS's threads of a participant are still there.
PROBE = r"""
import json, os, signal, sys, threading
import rclpy.executors

spin = rclpy.executors.Executor.spin
def spin_then_terminate(self):
    threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGTERM)).start()
    spin(self)
rclpy.executors.Executor.spin = spin_then_terminate

module = __import__(sys.argv[1], fromlist=['main'])
sys.argv = [sys.argv[1]] + sys.argv[2:]
rc = module.main()
threads = [open(f'/proc/self/task/{t}/comm').read().strip() for t in os.listdir('/proc/self/task')]
# (dds.shm.wdog is the shared-memory transport's process-wide watchdog, not a participant's)
mine = sorted(t for t in threads if t.startswith('dds.') and t != 'dds.shm.wdog')
print(json.dumps({'rc': rc, 'dds_threads': mine}))
"""


@pytest.mark.graph
@pytest.mark.parametrize(
    'module,args',
    [
        ('pam_controller.controller_node', []),
        ('pam_sim.sim_node', ['--ros-args', '-p', 'clock_mode:=realtime']),
        ('pam_recording.recorder_node', ['--ros-args', '-p', 'bag:={tmp}/bag']),
    ],
    ids=['controller_node', 'sim_node', 'recorder'],
)
def test_a_node_leaves_no_dds_participant_behind_after_sigterm(module, args, ros_env, tmp_path):
    args = [a.replace('{tmp}', str(tmp_path)) for a in args]
    try:
        done = subprocess.run(
            [sys.executable, '-c', PROBE, module, *args],
            env=ros_env,
            capture_output=True,
            text=True,
            timeout=90,
        )
    except subprocess.TimeoutExpired as exc:
        pytest.fail(f'{module} did not exit after SIGTERM: {exc.stderr}')
    lines = [line for line in done.stdout.splitlines() if line.startswith('{')]
    assert lines, f'{module} ended without its report ({done.returncode}): {done.stderr[-3000:]}'
    report = json.loads(lines[-1])
    assert report['rc'] == 0, done.stderr[-3000:]
    assert report['dds_threads'] == [], (
        f'{module} keeps a DDS participant past its clean-up (threads '
        f'{report["dds_threads"]}): Fast DDS would delete it at exit, where it can deadlock'
    )


def test_a_signal_between_two_hand_spun_turns_is_the_shutdown_not_an_rcl_error(domain_id):
    """pam and the runners spin by hand (spin_once in a wait loop). A SIGTERM that
    lands between the helper's check and the turn leaves rclpy's executor to create
    its wait timer on a dead context: an RCLError ("the given context is not
    valid") that pam printed as a traceback instead of exiting 143."""
    import rclpy

    from pam_common.node import spin_once

    rclpy.init(domain_id=domain_id)
    node = rclpy.create_node('spin_once_race')
    executor = rclpy.executors.SingleThreadedExecutor()
    executor.add_node(node)
    turn = executor.spin_once

    def signal_lands_first(timeout_sec):
        rclpy.shutdown()  # what rclpy's SIGTERM handler does
        turn(timeout_sec=timeout_sec)

    try:
        spin_once(executor, 0.01)  # a live context: one ordinary turn
        executor.spin_once = signal_lands_first
        with pytest.raises(rclpy.executors.ExternalShutdownException):
            spin_once(executor, 0.01)
        with pytest.raises(rclpy.executors.ExternalShutdownException):
            spin_once(node, 0.01)  # a node (rclpy.spin_once) after the shutdown
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
