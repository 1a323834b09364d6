"""Real-time configuration of a loop thread, as ros2_control configures its update
thread (no rclpy).

ros2_control_node puts its update thread under SCHED_FIFO at priority 50
(``thread_priority``), can pin it to a CPU (``cpu_affinity``) and locks the
process's memory (``lock_memory``), and where the OS refuses it warns and
runs on with normal scheduling. The same here, plus the thread's timer slack
at 1 ns: Linux lets a normal thread's sleep end up to 50 us late (the
default slack) so that wake-ups can be merged, which alone is half a 10 kHz
period. Scheduling, slack and affinity are set in the calling thread only
(Linux applies them per thread), so the executor and DDS threads stay
normal; memory locking is per process.

One exception: the DDS reception threads of a process with a loop thread
(Fast DDS's ``dds.shm.<port>`` and ``dds.udp.<port>``) go under SCHED_FIFO one
priority below the loop. They hand each sample and command to the loop; left
normal, a busy machine delays them: with two other processes busy on the two
cores, 1-2 % of the external graph's answers at 1 kHz came late, the p99
command latency was 0.8-1.2 ms and the worst 6 ms; with them FIFO 0.02-0.06 %,
0.39 ms and 1.4 ms (docs/realtime.md).

Granting it on a rig (as ros2_control's docs say): a ``realtime`` group with
``@realtime - rtprio 99`` and ``@realtime - memlock unlimited`` in
/etc/security/limits.conf, the user in that group, then log in again; a
PREEMPT_RT kernel for the tightest latencies.
"""

from __future__ import annotations

import ctypes
import os
import re
import threading
from dataclasses import dataclass, field

from .schema import Param

PR_SET_TIMERSLACK, PR_GET_TIMERSLACK = 29, 30
MCL_CURRENT, MCL_FUTURE = 1, 2
GRANT = (
    'to grant it: a "realtime" group with "@realtime - rtprio 99" and "@realtime - memlock '
    'unlimited" in /etc/security/limits.conf, the user in it, log in again'
)

_libc = None


def libc():
    global _libc
    if _libc is None:
        # the process's own symbols include libc's (find_library would run ldconfig)
        _libc = ctypes.CDLL(None, use_errno=True)
    return _libc


def params() -> tuple:
    """The real-time parameters of every node with a loop thread (one definition)."""
    return (
        Param(
            'thread_priority',
            int,
            50,
            '',
            'SCHED_FIFO priority of the loop thread (ros2_control\'s default 50); 0: normal '
            'scheduling. Refused by the OS: a warning, and the loop runs normally',
            0,
            99,
        ),
        Param(
            'cpu_affinity',
            int,
            -1,
            '',
            'CPU the loop thread is pinned to; -1: any',
            -1,
            1023,
        ),
        Param(
            'lock_memory',
            bool,
            True,
            '',
            'mlockall the process (no page fault in the loop); refused: a warning',
        ),
        Param(
            'timer_slack',
            int,
            1,
            'ns',
            'timer slack of the loop thread (Linux default 50000: sleeps end up to 50 us late)',
            1,
            1000000,
        ),
    )


@dataclass
class ThreadConfig:
    """What a loop thread asked for, what it got, and what was refused."""

    priority: int = 50
    cpu: int = -1
    lock_memory: bool = True
    timer_slack_ns: int = 1
    applied: dict = field(default_factory=dict)
    warnings: list = field(default_factory=list)

    @classmethod
    def from_params(cls, p: dict) -> ThreadConfig:
        return cls(p['thread_priority'], p['cpu_affinity'], p['lock_memory'], p['timer_slack'])

    def apply(self) -> ThreadConfig:
        """Configure the calling thread; never raises: refusals become warnings."""
        self.warnings = []
        if self.timer_slack_ns > 0:
            if libc().prctl(PR_SET_TIMERSLACK, ctypes.c_ulong(self.timer_slack_ns), 0, 0, 0):
                self.warnings.append(f'timer slack {self.timer_slack_ns} ns refused')
        if self.priority > 0:
            try:
                os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(self.priority))
            except (PermissionError, OSError) as exc:
                self.warnings.append(
                    f'SCHED_FIFO priority {self.priority} refused ({exc.strerror}); the loop '
                    f'runs with normal scheduling; {GRANT}'
                )
        if self.cpu >= 0:
            try:
                os.sched_setaffinity(0, {self.cpu})
            except OSError as exc:
                self.warnings.append(
                    f'CPU affinity {self.cpu} refused ({exc.strerror}; CPUs here: '
                    f'{sorted(os.sched_getaffinity(0))})'
                )
        if self.lock_memory:
            if libc().mlockall(MCL_CURRENT | MCL_FUTURE):
                err = ctypes.get_errno()
                self.warnings.append(
                    f'lock_memory refused ({os.strerror(err)}); pages may fault in the loop; '
                    f'{GRANT}'
                )
        self.applied = effective()
        return self

    def summary(self) -> str:
        a = self.applied
        return (
            f'{a.get("policy", "?")} priority {a.get("priority", "?")}, timer slack '
            f'{a.get("timer_slack_ns", "?")} ns, CPUs {a.get("cpus", "?")}, memory '
            f'{"locked" if a.get("memory_locked") else "not locked"}'
        )


# Fast DDS names its reception threads after the transport and the port
RECEPTION_THREAD = re.compile(r'dds\.(shm|udp)\.\d+')


def reception_threads() -> dict:
    """This process's DDS reception threads: thread id -> name."""
    found = {}
    for tid in os.listdir('/proc/self/task'):
        try:
            with open(f'/proc/self/task/{tid}/comm') as f:
                name = f.read().strip()
        except OSError:
            continue  # a thread that just ended
        if RECEPTION_THREAD.fullmatch(name):
            found[int(tid)] = name
    return found


def configure_reception_threads(priority: int) -> tuple[dict, list]:
    """Put this process's DDS reception threads under SCHED_FIFO at ``priority``
    (Linux schedules threads by their id). Returns (thread name -> the policy and
    priority read back, warnings); never raises."""
    applied, warnings = {}, []
    for tid, name in sorted(reception_threads().items()):
        try:
            os.sched_setscheduler(tid, os.SCHED_FIFO, os.sched_param(priority))
        except ProcessLookupError:
            continue
        except OSError as exc:
            if not warnings:
                warnings.append(
                    f'SCHED_FIFO priority {priority} for the DDS reception threads refused '
                    f'({exc.strerror}): samples and commands wait for normal threads; {GRANT}'
                )
        try:
            policy = POLICIES.get(os.sched_getscheduler(tid), '?')
            applied[name] = f'{policy} {os.sched_getparam(tid).sched_priority}'
        except OSError:
            pass
    return applied, warnings


_reception_lock = threading.Lock()
_reception_done = False


class ThreadReport(dict):
    """What each configured loop thread of a node got, for its /diagnostics
    (``<what>_policy``, ``<what>_priority``, ..., ``<what>_warnings``), logged
    once when the thread configures itself. The first loop thread of a process
    under SCHED_FIFO also puts the process's DDS reception threads one priority
    below it (``dds_reception_*``)."""

    def __init__(self, logger):
        super().__init__()
        self.logger = logger

    def configured(self, what: str, rt: ThreadConfig) -> None:
        key = what.replace(' ', '_')
        self.update({f'{key}_{k}': v for k, v in rt.applied.items()})
        self[f'{key}_warnings'] = '; '.join(rt.warnings)
        for w in rt.warnings:
            self.logger.warn(f'{what}: {w}')
        self.logger.info(f'{what} thread: {rt.summary()}')
        if rt.priority > 0:
            self.configure_reception(max(rt.priority - 1, 1))

    def configure_reception(self, priority: int) -> None:
        global _reception_done
        with _reception_lock:
            if _reception_done:
                return
            _reception_done = True
        applied, warnings = configure_reception_threads(priority)
        got = sorted(set(applied.values()))
        self['dds_reception_threads'] = len(applied)
        self['dds_reception_scheduling'] = ', '.join(got)
        self['dds_reception_warnings'] = '; '.join(warnings)
        for w in warnings:
            self.logger.warn(w)
        self.logger.info(
            f'DDS reception threads ({", ".join(sorted(applied)) or "none found"}): '
            f'{", ".join(got) or "-"}'
        )


POLICIES = {
    getattr(os, n): n.removeprefix('SCHED_')
    for n in ('SCHED_OTHER', 'SCHED_FIFO', 'SCHED_RR', 'SCHED_BATCH', 'SCHED_IDLE')
    if hasattr(os, n)
}


def effective() -> dict:
    """The calling thread's scheduling as the OS reports it (read back, not assumed)."""
    policy = os.sched_getscheduler(0)
    slack = libc().prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0)
    return dict(
        policy=POLICIES.get(policy, str(policy)),
        priority=os.sched_getparam(0).sched_priority,
        timer_slack_ns=int(slack),
        cpus=','.join(str(c) for c in sorted(os.sched_getaffinity(0))),
        memory_locked=memory_locked(),
    )


def memory_locked() -> bool:
    """VmLck of this process above zero (mlockall took effect)."""
    try:
        with open('/proc/self/status') as f:
            for line in f:
                if line.startswith('VmLck:'):
                    return int(line.split()[1]) > 0
    except OSError:
        pass
    return False


def wakeup_lateness(period: float, seconds: float = 5.0, config: ThreadConfig | None = None):
    """The machine's floor under a real-time figure: how late a bare sleep loop at
    ``period`` wakes [s], in a fresh thread configured by ``config`` (None: the
    default scheduling and 50 us timer slack). Returns (median, p99, max, the
    fraction of wake-ups within one period, the thread's settings)."""
    import threading
    import time

    import numpy as np

    out = {}

    def run():
        applied = config.apply().summary() if config is not None else 'default scheduling'
        late = []
        next_t = time.monotonic()
        end = next_t + seconds
        while next_t < end:
            next_t += period
            now = time.monotonic()
            if now < next_t:
                time.sleep(next_t - now)
            late.append(time.monotonic() - next_t)
        out['late'], out['applied'] = np.array(late), applied

    t = threading.Thread(target=run, name='floor')
    t.start()
    t.join()
    late = out['late']
    return (
        float(np.median(late)),
        float(np.percentile(late, 99)),
        float(late.max()),
        float(np.mean(late < period)),
        out['applied'],
    )


def floor_lines(period: float, seconds: float = 5.0) -> list[str]:
    """Both floors, as a benchmark prints them beside its figures."""
    lines = []
    for name, cfg in (
        ('default scheduling', None),
        ('real-time configuration', ThreadConfig(50, -1, False, 1)),
    ):
        p50, p99, worst, within, applied = wakeup_lateness(period, seconds, cfg)
        lines.append(
            f'floor, {name} ({applied}): a bare {period * 1e3:g} ms sleep loop wakes late by '
            f'median {p50 * 1e6:.0f} us, p99 {p99 * 1e6:.0f} us, max {worst * 1e6:.0f} us; '
            f'{within * 100:.2f} % within the period'
        )
    return lines
