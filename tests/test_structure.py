"""The boundaries: one direction of dependencies, one parameter schema per node,
and the plain state machines the nodes wire (no processes started here)."""

import ast
import contextlib
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml
from conftest import ROOT, ros2run

from pam_common.schema import SchemaError, flatten

SRC = ROOT / 'src'
# what each package may import of the others (design brief section 9)
ALLOWED = {
    'pam_common': {'pam_msgs'},
    'pam_sim': {'pam_msgs', 'pam_common'},
    'pam_controller': {'pam_msgs', 'pam_common'},
    'pam_driver': {'pam_msgs', 'pam_common'},
    'pam_cli': {'pam_msgs', 'pam_common'},
    'pam_emulator': {'pam_msgs', 'pam_common', 'pam_sim', 'pam_driver'},
    'pam_recording': {'pam_msgs', 'pam_common'},
    'pam_experiments': {
        'pam_msgs',
        'pam_common',
        'pam_sim',
        'pam_controller',
        'pam_driver',
        'pam_recording',
    },
}
EXCEPTIONS = {}


def imported_packages(path: Path) -> set:
    tree = ast.parse(path.read_text())
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name.split('.')[0] for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.add(node.module.split('.')[0])
    return {p for p in out if p.startswith('pam_')}


@pytest.mark.parametrize('package', sorted(ALLOWED))
def test_dependencies_point_one_way(package):
    for path in sorted((SRC / package / package).rglob('*.py')):
        rel = f'{package}/{path.relative_to(SRC / package / package)}'
        allowed = ALLOWED[package] | {package} | EXCEPTIONS.get(rel, set())
        bad = imported_packages(path) - allowed
        assert not bad, f'{rel} imports {sorted(bad)}'


def relative_import_graph(base: Path) -> dict:
    """module -> the modules of the same package it imports relatively."""
    graph = {}
    for path in base.rglob('*.py'):
        parts = list(path.relative_to(base).with_suffix('').parts)
        deps = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom) and node.level > 0:
                target = parts[: -node.level] + (node.module.split('.') if node.module else [])
                deps.add('.'.join(target))
                for alias in node.names:  # from . import core
                    deps.add('.'.join(target + [alias.name]))
        name = '.'.join(parts[:-1] if parts[-1] == '__init__' else parts)
        graph[name] = deps
    return graph


def find_cycle(graph: dict):
    state, cycle = {}, []

    def visit(m, stack):
        if state.get(m) == 'done' or m not in graph:
            return
        if state.get(m) == 'open':
            cycle.append(stack + [m])
            return
        state[m] = 'open'
        for d in graph[m]:
            visit(d, stack + [m])
        state[m] = 'done'

    for m in graph:
        visit(m, [])
    return cycle[0] if cycle else None


@pytest.mark.parametrize('package', sorted(ALLOWED))
def test_no_import_cycle_inside_a_package(package):
    graph = relative_import_graph(SRC / package / package)
    cycle = find_cycle(graph)
    assert cycle is None, f'{package}: import cycle {" -> ".join(cycle)}'


def test_the_cycle_check_finds_a_cycle():
    assert find_cycle({'a': {'b'}, 'b': {'a'}}) == ['a', 'b', 'a']
    assert find_cycle({'a': {'b'}, 'b': set()}) is None


def test_the_controller_schema_refuses_an_unknown_key_naming_the_nearest(tmp_path):
    from pam_controller.config import ConfigError, load_config

    doc = yaml.safe_load((ROOT / 'config/controller.yaml').read_text())
    doc['controller_node']['ros__parameters']['proposed']['kp_typo'] = 3.0
    path = tmp_path / 'c.yaml'
    path.write_text(yaml.safe_dump(doc))
    with pytest.raises(
        ConfigError,
        match=r"unknown parameter of controller_node: "
        r"'proposed.kp_typo' \(did you mean 'proposed.kp'\?\)",
    ):
        load_config(path)


@pytest.mark.parametrize(
    'arguments, says',
    [
        (['-p', 'rate=1000'], r"'-p rate=1000' is not a parameter setting: one is -p NAME:=VALUE"),
        (
            ['--params-file', '/nonexistent/plant.yaml'],
            r'the parameter file /nonexistent/plant.yaml does not exist',
        ),
        (
            ['--params-file', 'BROKEN'],
            r'the parameter file BROKEN is not a ROS parameter file \(line 3\)',
        ),
        (['-r', 'foo'], r"'-r foo' is not a remapping: one is -r FROM:=TO"),
    ],
)
def test_a_command_line_rcl_refuses_says_what_is_accepted(arguments, says, tmp_path, capsys):
    """What a newcomer mistypes first: without this, every node ended on an
    RCLError traceback that named a C source file."""
    from pam_common.node import ros_init

    broken = tmp_path / 'broken.yaml'
    broken.write_text('sim_node:\n  ros__parameters:\n    rate: [1\n')
    arguments = [str(broken) if a == 'BROKEN' else a for a in arguments]
    says = says.replace('BROKEN', re.escape(str(broken)))
    assert ros_init('sim_node', ['sim_node', '--ros-args', *arguments]) is False
    err = capsys.readouterr().err
    assert re.search('sim_node: refusing to start: ' + says, err), err
    assert '/project/src' not in err  # rcl's source locations are dropped


def test_every_key_of_the_shipped_files_is_in_its_schema():
    from pam_controller.schema import CONTROLLER_SCHEMA
    from pam_sim.schema import sim_schema

    for name, schema in (('controller', CONTROLLER_SCHEMA), ('plant', sim_schema())):
        doc = yaml.safe_load((ROOT / f'config/{name}.yaml').read_text())
        values = flatten(next(iter(doc.values()))['ros__parameters'])
        schema.validate(values)  # refuses an unknown key or a bad value


def test_defaults_live_in_the_schema_alone():
    """ControllerConfig's defaults are the schema's (reach_time once said 0.3 here, 0.6 there)."""
    from pam_controller.config import ControllerConfig
    from pam_controller.schema import CONTROLLER_SCHEMA

    fields = ControllerConfig.__dataclass_fields__
    for name in (
        'reach_time',
        'switch_band',
        'switch_count',
        'voltage_limit',
        'safe_voltage',
        'derivative_cutoff',
        'acceleration_cutoff',
        'encoder_timeout_periods',
        'position_min',
        'position_max',
    ):
        assert fields[name].default == CONTROLLER_SCHEMA[name].default, name


def test_schema_messages_say_what_is_accepted():
    from pam_driver.schema import DRIVER_SCHEMA

    with pytest.raises(SchemaError, match=r"rate = 50000.0 Hz is outside \[1, 20000\] Hz"):
        DRIVER_SCHEMA.validate({'rate': 50000.0})
    with pytest.raises(SchemaError, match=r"safe_mode 'open' is not one of \['hold', 'vent'\]"):
        DRIVER_SCHEMA.validate({'safe_mode': 'open'})
    with pytest.raises(SchemaError, match=r"'command_timout' \(did you mean 'command_timeout'"):
        DRIVER_SCHEMA.validate({'command_timout': 0.1})
    from pam_experiments.schema import TRACKING_RUNNER_SCHEMA

    # a list of names is asked for as names, not as numbers
    with pytest.raises(
        SchemaError, match=r"cases must be a list of at least 1 strings, got 'abc'"
    ):
        TRACKING_RUNNER_SCHEMA.validate({'cases': 'abc'})


@pytest.mark.graph
@pytest.mark.parametrize(
    'package,node',
    [
        ('pam_sim', 'sim_node'),
        ('pam_controller', 'controller_node'),
        ('pam_driver', 'driver_node'),
        ('pam_recording', 'recorder'),
        ('pam_experiments', 'positioning_runner'),
        ('pam_controller', 'calibrate'),
    ],
)
def test_every_node_lists_its_parameters_without_starting(package, node):
    out = subprocess.run(
        ros2run(package, node, '--describe-parameters'), capture_output=True, text=True, timeout=60
    )
    assert out.returncode == 0, out.stderr
    assert 'range' in out.stdout and 'description' in out.stdout
    assert len(out.stdout.splitlines()) > 2


def test_the_parameter_tables_come_from_the_schemas():
    """docs/parameters.md is written from the schemas (scripts/param_docs.py)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location('param_docs', ROOT / 'scripts' / 'param_docs.py')
    param_docs = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(param_docs)
    text = param_docs.README.read_text()
    assert param_docs.render(text) == text, 'run python scripts/param_docs.py'
    # every row keeps its six cells: a '|' in a description (|e|) is escaped
    for row in text.splitlines():
        if row.startswith('| `'):
            assert len(re.split(r'(?<!\\)\|', row)) == 8, row


def test_the_readme_is_short_and_its_links_exist():
    readme = (ROOT / 'README.md').read_text()
    assert len(readme.splitlines()) <= 200
    for link in re.findall(r'\]\(((?:docs/)[^)#]*)\)', readme):
        assert (ROOT / link).exists(), link
    history = re.compile(r'previous session|first release|issue [0-9]+', re.I)
    for f in [ROOT / 'README.md', *(ROOT / 'docs').rglob('*.md'), *(ROOT / 'src').rglob('*.py')]:
        assert not history.search(f.read_text()), f'{f}: says history, not what the software does'


def test_the_crc_is_the_standard_librarys_and_keeps_its_check_vector():
    from pam_driver import board_protocol as proto

    assert proto.crc16(b'123456789') == 0x29B1
    frame = proto.encode(proto.SAMPLE, 3, 1, 2, 3, 4, 5)
    assert proto.Decoder().feed(frame)[0].fields == (1, 2, 3, 4, 5)


# --- plain state machines that the nodes wire ---------------------------------
def test_lockstep_pacer_waits_for_the_answer_then_for_the_recorder():
    from pam_sim.lockstep import LockstepPacer

    p = LockstepPacer(answer_timeout=0.5, max_lead=10, recorder_timeout=5.0)
    assert not p.on_tick(0.0, graph_ready=False)  # nobody listens yet
    assert p.on_tick(0.0, graph_ready=True)  # starts once the graph is there
    p.published(1, 0.0)
    assert not p.on_answer(0, 0.01)  # an unrelated command
    assert p.on_answer(1, 0.01)  # the answer: step on
    p.published(2, 0.01)
    assert not p.on_tick(0.2) and p.on_tick(0.6)  # no answer: step on after the timeout
    assert p.counts['timeouts'] == 1
    p.published(3, 0.6)
    p.on_recorder_progress(3)
    for k in range(4, 15):
        assert p.on_answer(k - 1, 1.0)
        p.published(k, 1.0)
    assert not p.on_answer(14, 1.0)  # 11 ahead of the recorder: wait
    assert p.counts['recorder_waits'] == 1
    assert not p.on_recorder_progress(6)  # still 8 ahead (> half the lead)
    assert p.on_recorder_progress(10)  # within half the lead: go
    assert not p.on_answer(5, 1.0) and p.counts['late_answers'] == 1


def test_lockstep_pacer_steps_on_when_the_recorder_goes_quiet():
    from pam_sim.lockstep import LockstepPacer

    p = LockstepPacer(answer_timeout=0.5, max_lead=2, recorder_timeout=5.0)
    p.on_tick(0.0, True)
    p.on_recorder_progress(1)
    p.published(5, 0.0)
    assert not p.on_answer(5, 0.0)
    assert not p.on_tick(4.0) and p.on_tick(5.1)
    assert p.counts['recorder_timeouts'] == 1 and p.recorder_sequence is None


def test_the_lockstep_clock_ticks_at_its_own_rate_whatever_the_sample_rate():
    from pam_sim.lockstep import ClockThrottle

    ms = 1_000_000
    c = ClockThrottle(10 * ms)  # clock_rate 100 Hz
    ticks = [k for k in range(0, 35) if c.due(k * ms)]  # 1 kHz samples
    assert ticks == [0, 10, 20, 30]
    # a 3 ms sample period: the first sample at or after each 10 ms mark
    c = ClockThrottle(10 * ms)
    assert [k for k in range(0, 36, 3) if c.due(k * ms)] == [0, 12, 21, 30]
    # sim time that starts again below the last tick is told at once
    assert c.due(2 * ms)
    every = ClockThrottle(0)  # clock_rate 0: every sample
    assert all(every.due(k * ms) for k in range(5))


def test_states_while_silent_go_out_at_most_ten_a_second_however_often_checked():
    from pam_common.timing import RateLimit

    limit = RateLimit(0.1)
    checks = [k * 0.005 for k in range(70)]  # a watchdog every 5 ms for 0.35 s
    assert len([t for t in checks if limit.ready(t)]) == 4  # 0, 0.1, 0.2, 0.3 s
    assert limit.ready(10.0) and not limit.ready(10.05)


def test_stamped_targets_apply_at_their_sample_in_order():
    from pam_controller.targets import TargetSchedule

    s = TargetSchedule()
    assert s.due(1_000) == []
    assert s.offer(5_000, 2e-4, restart=True) == 'scheduled'
    assert s.offer(3_000, 1e-4) == 'scheduled'
    assert s.offer(0, 9e-4) == 'now'  # unstamped: at once
    assert [t.position for t in s.due(2_999)] == []
    assert [t.position for t in s.due(4_000)] == [1e-4]
    due = s.due(5_000)
    assert [(t.position, t.restart) for t in due] == [(2e-4, True)]
    assert s.offer(3_000_000, 1e-4) == 'scheduled'
    s.due(10_000_000)
    assert s.offer(5_000_000, 1e-4) == 'late'  # 5 ms behind the newest sample


def test_goal_tracker_settles_times_out_and_reports():
    from pam_controller.goals import GoalTracker

    g = GoalTracker(1e-4, tolerance=1e-6, settle_samples=5, timeout_samples=100)
    for _ in range(4):
        g.add(0.5e-6, following=True)
    assert not g.done
    g.add(0.5e-6, following=True)
    assert g.done and g.result.settled and g.result.max_abs_error == 0.5e-6
    g = GoalTracker(1e-4, tolerance=1e-6, settle_samples=5, timeout_samples=20)
    for _ in range(20):
        g.add(3e-6, following=True)
    assert g.result.outcome == 'timeout' and 'tolerance' in g.result.message
    g = GoalTracker(1e-4, tolerance=1e-6, settle_samples=5, timeout_samples=20)
    for _ in range(10):
        g.add(0.0, following=False)  # reaching: never settled
    assert not g.done
    g.finish('preempted', 0.0)
    assert g.result.outcome == 'preempted' and not g.result.settled


def test_controller_loop_refuses_stale_samples_and_preempts_goals():
    from pam_controller.config import default_config_file, load_config
    from pam_controller.goals import GoalTracker
    from pam_controller.loop import ControllerLoop

    loop = ControllerLoop(load_config(default_config_file()), 1e-3)
    assert loop.on_sample(1_000_000, 0.0) is not None
    assert loop.on_sample(1_000_000, 0.0) is None and loop.stats['stale_samples'] == 1
    g1 = GoalTracker(2e-4, 1e-6, 10, 1000)
    assert loop.start_goal(g1) is None and loop.goal is g1
    reason, when = loop.offer_target(0, 3e-4)
    assert reason is None and when == 'now'
    assert g1.result.outcome == 'preempted' and loop.goal is None
    reason, _ = loop.offer_target(0, 5e-3)
    assert 'outside the working range' in reason and loop.stats['rejected_targets'] == 1
    loop.fault('test fault')
    assert loop.check_goal(1e-4) and 'FAULT' in loop.message


def test_readme_layout_names_every_package():
    readme = (ROOT / 'README.md').read_text()
    for package in ALLOWED:
        assert re.search(rf'\b{package}\b', readme), package


def test_a_graph_claims_a_ros_domain_no_other_graph_holds(tmp_path, monkeypatch):
    """Two graphs of this project in one domain hear each other's samples: a
    claimed domain is skipped by every other claimer on the machine (a lock
    file each), and a released one rests for the quarantine (a killed graph's
    participants linger in discovery)."""
    import fcntl
    import os

    from pam_common import graph

    monkeypatch.setenv('PAM_DOMAIN_LOCKS', str(tmp_path))
    first = graph.claim_domain(start=41)
    assert first == 42 and graph.claim_domain(start=41) == 43  # DOMAINS[41] = 42
    other = os.open(tmp_path / 'pam-ros-domains' / '44.lock', os.O_RDWR | os.O_CREAT)
    fcntl.flock(other, fcntl.LOCK_EX | fcntl.LOCK_NB)  # as another process holds it
    assert graph.claim_domain(start=43) == 45
    graph.release_domain(42)
    assert graph.claim_domain(start=41) == 46  # 42 rests, 43-45 are held
    os.close(other)
    for d in (43, 45, 46):
        graph.release_domain(d)


def test_the_valve_takes_commands_from_one_owner_and_never_a_stale_one():
    from pam_common.arbiter import CommandArbiter

    a = CommandArbiter(release_after=1.0, max_age=20)
    assert a.accept('/ctl_a', 10, 10, now=0.0) is None  # the first claims it
    assert a.owner_change() == '/ctl_a' and a.owner_change() is None
    assert 'from ' in a.accept('/ctl_b', 10, 10, now=0.1)  # a second one: refused
    assert a.refused['foreign'] == 1 and "'/ctl_b'" in a.last_refused
    assert 'samples old' in a.accept('/ctl_a', 5, 30, now=0.2)  # 25 samples old: stale
    assert a.refused['stale'] == 1
    # an answer to a sample this source never sent (another sim in the domain)
    assert 'another source of samples' in a.accept('/ctl_a', 31, 30, now=0.25)
    assert a.refused['unknown'] == 1
    assert a.accept('/ctl_a', 0, 30, now=0.3) is None  # answers none: open loop
    assert a.accept('/ctl_b', 40, 40, now=1.5) is None  # the owner went quiet: free
    assert a.owner == '/ctl_b'
    named = CommandArbiter(named='/rig_ctl')
    assert named.accept('/other', 1, 1, now=0.0) and named.owner == '/rig_ctl'
    assert named.accept('/other', 1, 1, now=100.0)  # a named owner is never freed
    hosted = CommandArbiter(hosted=True)
    assert 'hosted' in hosted.accept('/ctl_a', 1, 1, now=0.0)


@pytest.mark.graph
def test_an_unknown_key_is_refused_by_the_node_and_by_the_offline_command(tmp_path):
    """The issue's check: `kp_typo: 3.0` in a controller file stops controller_node
    at start-up and `make table2 ARGS="--config F"`, both naming the key."""
    lines = (ROOT / 'config/controller.yaml').read_text().splitlines(keepends=True)
    at = next(k for k, line in enumerate(lines) if line.startswith('    proposed:'))
    text = ''.join(lines[: at + 1] + ['      kp_typo: 3.0\n'] + lines[at + 1 :])
    bad = tmp_path / 'typo.yaml'
    bad.write_text(text)
    node = subprocess.run(
        ros2run('pam_controller', 'controller_node', '--ros-args', '-p', f'config_file:={bad}'),
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert node.returncode == 2, node.stdout + node.stderr
    assert "'proposed.kp_typo' (did you mean 'proposed.kp'?)" in node.stderr
    offline = subprocess.run(
        [sys.executable, '-m', 'pam_experiments.cli.table2', '--config', str(bad), '--runs', '1'],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert offline.returncode == 2 and 'proposed.kp_typo' in offline.stderr, offline.stderr


class FakeClock:
    """A monotonic clock that moves only when slept on (or stalled)."""

    def __init__(self):
        self.t = 100.0

    def __call__(self):
        return self.t

    def sleep(self, seconds):
        self.t += seconds


@pytest.mark.parametrize('hosted', [True, False])
def test_the_real_time_pacing_computes_each_sample_on_time_and_after_a_stall(hosted):
    """On time: one sample per wake-up, at its due time. After a 25-period stall
    the hosted loop computes every missed sample at once (the physics skips no
    time, the controller sees every sample); the external loop skips ahead to
    now (a burst of old samples would be refused as stale), its time stretched."""
    from pam_sim.realtime_pacing import RealtimePacer

    clock = FakeClock()
    pacing = RealtimePacer(1e-3, hosted, clock=clock, sleep=clock.sleep)
    pacing.start()
    done = []
    for _ in range(5):
        wake, _ = pacing.wait()
        done += [(index, due) for _, index, due in pacing.samples(wake)]
    assert [i for i, _ in done] == [0, 1, 2, 3, 4]
    assert all(abs(due - (100.0 + i * 1e-3)) < 1e-12 for i, due in done)
    assert pacing.counts == dict(caught_up=0, resyncs=0, overruns=0)
    clock.t += 0.0255  # the machine stalls for 25.5 periods
    wake, interval = pacing.wait()
    after = [index for _, index, _ in pacing.samples(wake)]
    assert interval > 0.025
    if hosted:
        assert after == list(range(5, 30)) and pacing.counts['caught_up'] == 24
        assert pacing.counts['resyncs'] == 0
    else:  # skipped ahead: the next sample is the one due after now
        assert after == [] and pacing.counts['resyncs'] == 1
    wake, _ = pacing.wait()  # on time again: one sample, the next in the sim's time
    assert [index for _, index, _ in pacing.samples(wake)] == [30]
    with pytest.raises(ValueError, match='period'):
        RealtimePacer(0.0, hosted)


def memory_board():
    """A board held in memory for driver_node (a Backend): one sample a millisecond
    at ``position``; ``fail`` set, its read raises what it holds (a backend's bug)."""
    import threading
    import time

    from pam_driver.backend import Backend, BoardSample
    from pam_driver.conversions import Encoder, PressureSensor

    encoder, sensor = Encoder(), PressureSensor()

    class MemoryBoard(Backend):
        def __init__(self):
            self.position, self.counter, self.fail = 0.0, 0, None
            self.configured, self.safe_frames, self.commands = [], 0, []
            self.lock = threading.Lock()

        def open(self):
            pass

        def read(self, timeout):
            time.sleep(1e-3)  # one sample a millisecond
            with self.lock:
                if self.fail is not None:
                    raise self.fail
                self.counter += 1
                adc = sensor.adc(3.0e5)
                return [BoardSample(self.counter, encoder.raw(self.position), adc, adc, 0)]

        def command(self, dac, answered):
            self.commands.append((dac, answered))

        def configure(self, rate, watchdog, safe_mode):
            self.configured.append((rate, watchdog, safe_mode))

        def safe(self):
            with self.lock:
                self.safe_frames += 1

        def close(self):
            pass

    return MemoryBoard()


@contextlib.contextmanager
def driver_in_process(board):
    """driver_node on ``board`` in this process (a context of its own, no autostart)."""
    import rclpy
    from rclpy.parameter import Parameter

    from pam_common.graph import claim_domain, release_domain
    from pam_driver.driver_node import DriverNode

    context = rclpy.Context()
    domain = claim_domain()
    rclpy.init(context=context, domain_id=domain)
    node = DriverNode(
        backend=board,
        context=context,
        parameter_overrides=[Parameter('autostart', value=False)],
    )
    try:
        yield node
    finally:
        node.command_path.stop()
        node.close_board()
        node.destroy_node()
        rclpy.shutdown(context=context)
        release_domain(domain)


def wait_for(condition, seconds=10.0):
    import time

    deadline = time.monotonic() + seconds
    while not condition() and time.monotonic() < deadline:
        time.sleep(0.01)
    return condition()


def test_the_driver_runs_on_an_injected_backend_and_owns_safety_in_process():
    """driver_node takes its board as a Backend (the serial board by default): on
    a board held in memory it configures the board, answers nothing while
    inactive, and a sample beyond the soft position limit latches the fault and
    sends the safe command, with no process and no serial port."""
    board = memory_board()
    with driver_in_process(board) as node:
        node.trigger_configure()
        assert board.configured == [(1000.0, node.board_watchdog, node.safe_mode)]
        node.trigger_activate()
        assert wait_for(lambda: node.stats['samples'] >= 50) and not node.supervisor.latched
        safe_before = board.safe_frames
        with board.lock:
            board.position = node.params['position_max'] + 1e-4  # beyond the soft limit
        assert wait_for(lambda: node.supervisor.latched)
        assert 'position' in node.supervisor.latched, node.supervisor.latched
        assert wait_for(lambda: board.safe_frames > safe_before)  # the safe command went out
        assert node.stats['limit_hits'] == 1


def test_an_error_in_the_drivers_io_loop_latches_a_fault_and_puts_the_valve_safe():
    """An error the I/O thread has no rule for (here the backend's read raises)
    ends the thread; the node does not carry on as if running: the fault latches
    with the error named, the board gets the safe frame at once, ~/clear_fault
    refuses while no I/O thread runs, and cleanup + configure + activate start a
    new one that reads samples again."""
    board = memory_board()
    with driver_in_process(board) as node:
        node.trigger_configure()
        node.trigger_activate()
        assert wait_for(lambda: node.stats['samples'] >= 20)
        safe_before = board.safe_frames
        with board.lock:
            board.fail = RuntimeError('the decoder met a frame it cannot place')
        assert wait_for(lambda: node.supervisor.latched)
        assert 'I/O loop stopped: RuntimeError: the decoder met a frame' in (
            node.supervisor.latched
        )
        assert board.safe_frames > safe_before and not node.active
        cleared, message = node.clear_supervisor()
        assert not cleared and 'configured again' in message, message
        with board.lock:
            board.fail = None
        node.trigger_deactivate()
        node.trigger_cleanup()
        node.trigger_configure()
        node.trigger_activate()
        assert not node.supervisor.latched, node.supervisor.latched
        samples = node.stats['samples']
        assert wait_for(lambda: node.stats['samples'] > samples + 20)
        assert node.clear_supervisor() == (True, '')


def test_pam_experiments_is_in_rooms_and_no_command_line_imports_another():
    """pam_experiments' modules sit in their rooms (protocols, offline, nodes, cli,
    bench, and the shared libraries at the top); every module with a main is an
    entry point in cli/, nodes/ or bench/, and none of them imports another
    entry point: they share the libraries."""
    base = SRC / 'pam_experiments' / 'pam_experiments'
    rooms = {'protocols', 'offline', 'nodes', 'cli', 'bench'}
    assert {p.name for p in base.iterdir() if p.is_dir() and p.name != '__pycache__'} == rooms
    entry = {}
    for path in base.rglob('*.py'):
        if 'def main(' in path.read_text():
            room = path.parent.name
            assert room in ('cli', 'nodes', 'bench'), f'{path} has a main outside cli/nodes/bench'
            entry[f'pam_experiments.{room}.{path.stem}'] = path
    assert {'pam_experiments.cli.table2', 'pam_experiments.cli.positioning'} <= set(entry)
    for path in sorted(base.rglob('*.py')):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                assert node.level == 0, f'{path}: relative import (the rooms import absolutely)'
                assert node.module not in entry, f'{path.stem} imports {node.module}'
