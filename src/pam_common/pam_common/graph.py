"""Processes of a graph started from Python, always cleaned up (no rclpy).

Used by the main job, the benchmarks and the tests: each node in a process
group of its own, in a ROS domain of the caller's choosing with discovery
limited to this machine, its output in a log file; ``stop`` sends SIGINT
(what Ctrl-C sends, so the nodes put their valves safe and close their
bags), then SIGKILL after a timeout.
"""

from __future__ import annotations

import os
import signal
import subprocess
from pathlib import Path


def executable(package: str, name: str) -> str:
    """<prefix>/lib/<package>/<name>: what `ros2 run package name` starts."""
    from ament_index_python.packages import get_package_prefix

    return os.path.join(get_package_prefix(package), 'lib', package, name)


def isolated_env(domain: int, base: dict | None = None) -> dict:
    env = dict(os.environ if base is None else base)
    env.update(
        ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', PYTHONUNBUFFERED='1'
    )
    env.pop('ROS_STATIC_PEERS', None)
    return env


class Graph:
    def __init__(self, env: dict, logdir: str | os.PathLike):
        self.env, self.logdir, self.procs = env, Path(logdir), []
        self.logdir.mkdir(parents=True, exist_ok=True)

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()

    def start(self, name: str, argv, **popen) -> subprocess.Popen:
        log = open(self.logdir / f'{name}.log', 'w')
        proc = subprocess.Popen(
            argv,
            env=popen.pop('env', self.env),
            stdout=log,
            stderr=subprocess.STDOUT,
            start_new_session=True,
            **popen,
        )
        self.procs.append((name, proc, log))
        return proc

    def stop(self, name: str | None = None, timeout: float = 20.0) -> None:
        """SIGINT the process group(s), SIGKILL after ``timeout``; newest first."""
        for n, proc, log in reversed(self.procs):
            if name is not None and n != name:
                continue
            if proc.poll() is None:
                try:
                    os.killpg(proc.pid, signal.SIGINT)
                    proc.wait(timeout=timeout)
                except subprocess.TimeoutExpired:
                    os.killpg(proc.pid, signal.SIGKILL)
                    proc.wait()
                except ProcessLookupError:
                    proc.wait()
            if not log.closed:
                log.close()

    def output(self, name: str) -> str:
        for n, _, log in self.procs:
            if n == name and not log.closed:
                log.flush()
        return (self.logdir / f'{name}.log').read_text()

    def names(self) -> list[str]:
        return [n for n, _, _ in self.procs]
