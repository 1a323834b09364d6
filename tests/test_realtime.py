"""The real-time thread configuration (pam_common.realtime): applied where the OS
permits it, read back from the OS, and refused with one warning that says how to
grant it where it does not. No timing is asserted."""

import json
import os
import resource
import subprocess
import sys
import threading

import pytest
from conftest import ros2run

from pam_common.realtime import ThreadConfig, effective

PERMITTED = os.geteuid() == 0 or resource.getrlimit(resource.RLIMIT_RTPRIO)[0] >= 50


def in_thread(config: ThreadConfig) -> tuple[ThreadConfig, dict]:
    out = {}

    def run():
        config.apply()
        out['after'] = effective()

    t = threading.Thread(target=run)
    t.start()
    t.join()
    return config, out['after']


@pytest.mark.skipif(not PERMITTED, reason='SCHED_FIFO is not permitted to this user')
def test_the_loop_thread_gets_fifo_and_1ns_slack_and_the_caller_stays_normal():
    before = effective()
    config, after = in_thread(ThreadConfig(priority=50, cpu=0, lock_memory=False))
    assert not config.warnings, config.warnings
    assert after['policy'] == 'FIFO' and after['priority'] == 50
    # (kernels from 6.7 give SCHED_FIFO threads no slack at all: 0)
    assert after['timer_slack_ns'] <= 1 and after['cpus'] == '0'
    # per thread: this (the executor's) thread keeps its scheduling
    assert effective()['policy'] == before['policy'] and effective()['priority'] == 0
    assert config.summary().startswith('FIFO priority 50, timer slack ')


def test_priority_0_leaves_normal_scheduling():
    config, after = in_thread(ThreadConfig(priority=0, lock_memory=False))
    assert after['policy'] == 'OTHER' and after['priority'] == 0 and not config.warnings


REFUSED = """
import json, os
from pam_common.realtime import ThreadConfig
os.setgid(65534); os.setuid(65534)  # nobody: no rtprio, a small memlock limit
c = ThreadConfig(priority=50, cpu=-1, lock_memory=True).apply()
print(json.dumps(dict(warnings=c.warnings, applied=c.applied)))
"""


@pytest.mark.graph
@pytest.mark.skipif(os.geteuid() != 0, reason='needs root to become an unprivileged user')
def test_a_refused_configuration_warns_how_to_grant_it_and_runs_normally():
    out = subprocess.run([sys.executable, '-c', REFUSED], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    r = json.loads(out.stdout)
    assert r['applied']['policy'] == 'OTHER'
    fifo = [w for w in r['warnings'] if w.startswith('SCHED_FIFO priority 50 refused')]
    assert fifo and 'rtprio' in fifo[0] and 'limits.conf' in fifo[0]
    assert r['applied']['timer_slack_ns'] == 1  # slack needs no privilege


DDS_THREADS = """
import json, os, time
import rclpy
from std_msgs.msg import String
from pam_common.realtime import RECEPTION_THREAD
rclpy.init()
node = rclpy.create_node('dds_profile_probe')
node.create_subscription(String, '/pam_probe', lambda _: None, 10)
node.create_publisher(String, '/pam_probe', 10)
out = {}
for _ in range(50):  # the transports' receiving threads start with the participant
    for task in os.listdir('/proc/self/task'):
        name = open(f'/proc/self/task/{task}/comm').read().strip()
        if RECEPTION_THREAD.fullmatch(name):
            # /proc/<tid>/stat after the command (field 3 on): rt_priority is field 40,
            # policy 41
            fields = open(f'/proc/self/task/{task}/stat').read().rsplit(')', 1)[1].split()
            out[f'{name}/{task}'] = (int(fields[41 - 3]), int(fields[40 - 3]))
    if out:
        break
    time.sleep(0.1)
print(json.dumps(out))
"""


def dds_threads(env) -> dict:
    out = subprocess.run(
        [sys.executable, '-c', DDS_THREADS], capture_output=True, text=True, env=env, timeout=60
    )
    assert out.returncode == 0, out.stderr
    return {k: tuple(v) for k, v in json.loads(out.stdout.splitlines()[-1]).items()}


@pytest.mark.graph
@pytest.mark.skipif(not PERMITTED, reason='SCHED_FIFO is not permitted to this user')
def test_the_fastdds_profile_puts_the_receiving_threads_under_fifo_49(ros_env):
    from ament_index_python.packages import get_package_share_directory

    profile = os.path.join(
        get_package_share_directory('pam_common'), 'config', 'fastdds_realtime.xml'
    )
    plain = dds_threads(ros_env)
    assert plain and all(v == (0, 0) for v in plain.values()), plain  # OTHER without it
    tuned = dds_threads({**ros_env, 'FASTRTPS_DEFAULT_PROFILES_FILE': profile})
    names = {k.split('/')[0].rsplit('.', 1)[0] for k in tuned}
    assert names == {'dds.shm', 'dds.udp'}, tuned  # both transports still there
    assert all(v == (1, 49) for v in tuned.values()), tuned  # (policy, rt_priority)


RECEPTION = """
import json, os
import rclpy
from pam_common.realtime import RECEPTION_THREAD, configure_reception_threads
rclpy.init()
node = rclpy.create_node('reception_probe')
applied, warnings = configure_reception_threads(49)
others = {}
for task in os.listdir('/proc/self/task'):
    name = open(f'/proc/self/task/{task}/comm').read().strip()
    if name.startswith('dds.') and not RECEPTION_THREAD.fullmatch(name):
        others[name] = os.sched_getscheduler(int(task))
print(json.dumps(dict(applied=applied, warnings=warnings, others=others)))
"""


@pytest.mark.graph
@pytest.mark.skipif(not PERMITTED, reason='SCHED_FIFO is not permitted to this user')
def test_a_loop_process_puts_its_dds_reception_threads_one_below_the_loop(ros_env):
    """The threads that take samples and commands off the transport go under
    SCHED_FIFO (read back from the OS), both transports; the middleware's other
    threads (events, the shared-memory watchdog) keep normal scheduling."""
    out = subprocess.run(
        [sys.executable, '-c', RECEPTION], capture_output=True, text=True, env=ros_env, timeout=60
    )
    assert out.returncode == 0, out.stderr
    r = json.loads(out.stdout.splitlines()[-1])
    assert not r['warnings'], r['warnings']
    assert {n.rsplit('.', 1)[0] for n in r['applied']} == {'dds.shm', 'dds.udp'}, r
    assert set(r['applied'].values()) == {'FIFO 49'}, r
    assert r['others'] and all(policy == os.SCHED_OTHER for policy in r['others'].values()), r


# Waits for one /pam/encoder sample (30 s), then names this process's DDS threads.
ONE_SAMPLE = r"""
import json, os, time
import rclpy
from pam_msgs.msg import EncoderSample
from pam_common import topics
from pam_common.node import PAM_QOS
rclpy.init()
node = rclpy.create_node('loopback_probe')
got = []
node.create_subscription(EncoderSample, topics.ENCODER, got.append, PAM_QOS)
end = time.monotonic() + 30
while not got and time.monotonic() < end:
    rclpy.spin_once(node, timeout_sec=0.1)
names = sorted({open(f'/proc/self/task/{t}/comm').read().strip().rsplit('.', 1)[0]
                for t in os.listdir('/proc/self/task')})
print(json.dumps({'samples': len(got), 'threads': [n for n in names if n.startswith('dds.')]}))
"""


@pytest.mark.graph
def test_the_loopback_profile_carries_the_graph_without_shared_memory(processes, ros_env):
    """config/fastdds_loopback_udp.xml with the middleware's discovery range: the
    sim's samples reach another process, and neither end has a shared-memory
    transport (no dds.shm threads; the 333 ms health check of a joining
    participant lives there). Under LOCALHOST rmw_fastrtps adds shared memory
    back, which the profile's header says."""
    from ament_index_python.packages import get_package_share_directory

    profile = os.path.join(
        get_package_share_directory('pam_common'), 'config', 'fastdds_loopback_udp.xml'
    )
    env = {
        **ros_env,
        'ROS_AUTOMATIC_DISCOVERY_RANGE': 'SYSTEM_DEFAULT',
        'FASTRTPS_DEFAULT_PROFILES_FILE': profile,
    }
    processes.start(
        'sim', ros2run('pam_sim', 'sim_node', '--ros-args', '-p', 'clock_mode:=realtime'), env=env
    )
    out = subprocess.run(
        [sys.executable, '-c', ONE_SAMPLE], capture_output=True, text=True, env=env, timeout=90
    )
    assert out.returncode == 0, out.stderr
    seen = json.loads(out.stdout.splitlines()[-1])
    assert seen['samples'] >= 1, 'no sample over UDP loopback'
    assert 'dds.udp' in seen['threads'] and 'dds.shm' not in seen['threads'], seen
    shm = dds_threads(ros_env)  # the project's default (LOCALHOST): shared memory is there
    assert any(k.startswith('dds.shm') for k in shm), shm
