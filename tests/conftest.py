"""Test isolation for everything that starts ROS processes.

Every test that touches ROS gets its own ROS_DOMAIN_ID, discovery limited
to localhost, and a process group per started node that is always ended at
teardown, even when the test fails. Waiting is on conditions (spinning the
test's own node), never on fixed sleeps.
"""

import itertools
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from pam_common.graph import Graph, claim_domain, release_domain

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'tests'))

os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
os.environ.pop('ROS_STATIC_PEERS', None)
_domain_ids = itertools.count(os.getpid() * 7)  # where each test's search starts


@pytest.fixture(autouse=True)
def _process_tier(request, monkeypatch):
    """Keeps the tiers honest: a test that starts a process must be marked
    ``graph`` (``make test-fast`` runs the others, in one process)."""
    started = []
    real_init = subprocess.Popen.__init__

    def init(self, *args, **kwargs):
        started.append(args[0] if args else kwargs.get('args'))
        real_init(self, *args, **kwargs)

    monkeypatch.setattr(subprocess.Popen, '__init__', init)
    yield
    if started and request.node.get_closest_marker('graph') is None:
        pytest.fail(
            f'{request.node.nodeid} starts a process ({started[0]!r}) but is not marked '
            '@pytest.mark.graph (make test-fast must start none)'
        )


@pytest.fixture
def domain_id():
    """A ROS_DOMAIN_ID for this test alone: held against every other graph of this
    project on the machine (pam_common.graph.claim_domain) while the test runs."""
    domain = claim_domain(next(_domain_ids))
    yield domain
    release_domain(domain)


@pytest.fixture
def ros_env(domain_id):
    env = dict(os.environ)
    env['ROS_DOMAIN_ID'] = str(domain_id)
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env['PYTHONUNBUFFERED'] = '1'
    return env


class Processes(Graph):
    """pam_common.graph's Graph, logs in the test's tmp_path, ended at teardown."""

    def stop_all(self):
        self.stop(timeout=5.0)


@pytest.fixture
def processes(ros_env, tmp_path, request):
    procs = Processes(ros_env, tmp_path)
    yield procs
    procs.stop_all()
    failed = getattr(request.node, 'rep_call', None)
    if failed is not None and failed.failed:
        for name, _, _ in procs.procs:
            print(f'----- {name} output -----\n{procs.output(name)[-4000:]}')


@pytest.hookimpl(hookwrapper=True, tryfirst=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    rep = outcome.get_result()
    setattr(item, 'rep_' + rep.when, rep)


@pytest.fixture
def ros_node(domain_id):
    """An rclpy node of the test process in the test's own domain."""
    import rclpy

    context = rclpy.Context()
    rclpy.init(context=context, domain_id=domain_id)
    node = rclpy.create_node('pytest_probe', context=context)
    executor = rclpy.executors.SingleThreadedExecutor(context=context)
    executor.add_node(node)
    node.executor_for_test = executor
    yield node
    executor.shutdown()
    node.destroy_node()
    rclpy.shutdown(context=context)


def spin_until(node, predicate, timeout, what='condition'):
    """Spin the test node until predicate() is true; fail after timeout [s]."""
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            pytest.fail(f'timed out after {timeout} s waiting for {what}')
        node.executor_for_test.spin_once(timeout_sec=0.05)


def call_trigger(node, service, timeout=10.0):
    """Call a std_srvs/Trigger service from the test node; its response."""
    from std_srvs.srv import Trigger

    client = node.create_client(Trigger, service)
    spin_until(node, lambda: client.service_is_ready(), timeout, f'the service {service}')
    future = client.call_async(Trigger.Request())
    spin_until(node, future.done, timeout, f'the answer of {service}')
    node.destroy_client(client)
    return future.result()


def spin_for(node, seconds):
    """Spin the test node for a fixed wall time: only to show that something
    does not happen (for anything that should happen, use spin_until)."""
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        node.executor_for_test.spin_once(timeout_sec=0.05)


def stop_for(proc, seconds: float) -> float:
    """Stop ``proc``'s process group (SIGSTOP) for about ``seconds``, as a loaded PC
    or a stalled transport stops a process; the time it actually stood still."""
    import signal

    start = time.monotonic()
    os.killpg(proc.pid, signal.SIGSTOP)
    try:
        time.sleep(seconds)
    finally:
        os.killpg(proc.pid, signal.SIGCONT)
    return time.monotonic() - start


def ros2run(package, executable, *args):
    return [sys.executable, str(ROOT / 'scripts' / 'ros2run'), package, executable, *args]


def with_params(package, executable, *params):
    """ros2run with these parameters (name:=value each)."""
    return ros2run(package, executable, '--ros-args', *[w for p in params for w in ('-p', p)])


def collect_diagnostics(node, status_name):
    """A dict kept up to date with the values of one /diagnostics status."""
    from diagnostic_msgs.msg import DiagnosticArray

    values = {}

    def on_diag(msg):
        for status in msg.status:
            if status.name == status_name:
                values.update({kv.key: kv.value for kv in status.values})

    node.create_subscription(DiagnosticArray, '/diagnostics', on_diag, 10)
    return values


def controller_probe(node, what='the loop', min_states=5, timeout=60):
    """The test node's view of a controller: its states as they come and a target
    publisher, once the loop publishes and listens. Returns (states, publisher)."""
    from pam_msgs.msg import ControllerState, PositionTarget

    states = []
    node.create_subscription(ControllerState, '/pam/controller_state', states.append, 1000)
    pub = node.create_publisher(PositionTarget, '/pam/target', 10)
    spin_until(
        node, lambda: len(states) > min_states and pub.get_subscription_count() > 0, timeout, what
    )
    return states, pub


def pytest_collection_modifyitems(config, items):
    """A test that asks for the ``processes`` fixture starts processes: graph."""
    for item in items:
        if 'processes' in getattr(item, 'fixturenames', ()):
            item.add_marker(pytest.mark.graph)


def without_chatter_recovery(tmp_path, rate=1000.0):
    """The rate's installed design with the chatter recovery off (chatter_reversals
    0), as a file: a test that wants an unstable loop's trip, not its recovery."""
    from pam_controller.config import default_config_file

    path = tmp_path / 'no_chatter_recovery.yaml'
    path.write_text(
        default_config_file(rate)
        .read_text()
        .replace('ros__parameters:\n', 'ros__parameters:\n    chatter_reversals: 0\n', 1)
    )
    return path
