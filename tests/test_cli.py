"""pam, the command line: units, the parser, and the commands against a graph."""

import re
import subprocess
import time

import pytest
from conftest import ROOT, ros2run, with_params

from pam_cli import units
from pam_cli.main import build_parser


@pytest.mark.parametrize(
    'text,value',
    [('0.3mm', 3e-4), ('-500um', -5e-4), ('3e-4m', 3e-4), ('3e-4', 3e-4), ('.5 mm', 5e-4)],
)
def test_lengths_take_units_and_a_bare_number_is_metres(text, value):
    assert units.length(text) == pytest.approx(value, rel=1e-12)


def test_a_bad_unit_says_what_is_accepted():
    with pytest.raises(units.UnitError, match=r"unknown unit 'furlong' \(accepted: m, mm, um"):
        units.length('3furlong')
    with pytest.raises(units.UnitError, match='not a number'):
        units.length('nan')
    assert units.velocity('2mm/s') == pytest.approx(2e-3)
    assert units.duration('500ms') == pytest.approx(0.5)
    assert units.frequency('5Hz') == units.frequency('5') == 5.0
    assert units.force('500mN') == pytest.approx(0.5) and units.force('-6N') == units.force('-6')
    assert build_parser().parse_args(['knock', '-6N']).force == -6.0
    for bad in (['knock', '20kN'], ['knock', '2kN', '--for', '-1ms']):
        with pytest.raises(SystemExit):
            build_parser().parse_args(bad)


def test_negative_lengths_are_values_not_options():
    args = build_parser().parse_args(['move-to', '-0.5mm', '--tolerance', '2um'])
    assert args.position == pytest.approx(-5e-4) and args.tolerance == pytest.approx(2e-6)
    args = build_parser().parse_args(
        ['follow', 'sine', '--amplitude', '100um', '--frequency', '1', '--offset', '-0.2mm']
    )
    assert args.offset == pytest.approx(-2e-4) and args.kind == 'sine'


def test_samples_from_a_csv_with_a_header_and_a_unit(tmp_path):
    f = tmp_path / 'ref.csv'
    f.write_text('t,x\n0,0\n0.5,0.1\n1.0,0.2\n')
    times, positions = units.read_samples(str(f), 'mm')
    assert times == (0.0, 0.5, 1.0) and positions == pytest.approx((0.0, 1e-4, 2e-4))
    f.write_text('t,x\n0,0\n0.5,oops\n')
    with pytest.raises(units.UnitError, match=r'ref.csv:3: expected two numbers'):
        units.read_samples(str(f))


def test_board_without_seconds_is_a_usage_error_naming_the_form(capsys):
    from pam_cli.main import main

    assert main(['board', 'stall']) == 2
    assert 'pam board stall 0.5' in capsys.readouterr().err
    assert main(['board', 'status', '--control', '/nonexistent/board.ctl']) == 4
    assert 'start board_emulator with --control' in capsys.readouterr().err


def pam(*args, env, timeout=120):
    return subprocess.run(
        ros2run('pam_cli', 'pam', *args), capture_output=True, text=True, env=env, timeout=timeout
    )


def start_sim_and_controller(processes, sim_params=(), controller_params=()):
    """sim_node and controller_node, each with these parameters (name:=value)."""
    processes.start('sim', with_params('pam_sim', 'sim_node', *sim_params))
    processes.start(
        'controller', with_params('pam_controller', 'controller_node', *controller_params)
    )


@pytest.mark.graph
def test_pam_drives_the_sim_graph_and_prints_refusals(processes, ros_env):
    start_sim_and_controller(processes, controller_params=['use_sim_time:=true'])
    out = pam('target', '0.3mm', '--watch', '2s', env=ros_env)
    assert out.returncode == 0, out.stdout + out.stderr
    assert 'sent to /controller_node' in out.stdout and 'applied' in out.stdout
    # the watch is on the graph's clock (lockstep runs faster or slower than the wall
    # clock): its last second holds one second of states at 100 Hz
    states = int(re.search(r'over the last second: [\d.]+ um \((\d+) states', out.stdout)[1])
    assert 95 <= states <= 101, out.stdout
    out = pam('target', '5mm', '--watch', '0', env=ros_env)
    assert out.returncode == 1 and 'outside the working range' in out.stderr, out.stderr
    # the action's refusal reaches the client, with the reason
    out = pam('move-to', '5mm', env=ros_env)
    last = out.stderr.splitlines()[-1]
    assert out.returncode == 1 and last.startswith('refused: target 0.005 m is outside'), last
    out = pam('follow', 'ramp', '--to', '0.5mm', '--velocity', '50mm/s', env=ros_env)
    assert out.returncode == 1 and 'exceeds the controller\'s limit' in out.stderr, out.stderr
    out = pam('move-to', '-0.2mm', '--settle', '0.5s', env=ros_env)
    assert out.returncode == 0 and out.stdout.splitlines()[-1].startswith('settled'), out.stdout
    out = pam('state', '--once', env=ros_env)
    assert out.returncode == 0 and 'FOLLOWING' in out.stdout and '-0.200000 mm' in out.stdout
    # a knock on the held mover: the sim applies it and takes it off, the controller
    # ends back within 1 um with no FAULT. (How far 6 N for 20 ms moves it depends on
    # whether the guide was stuck: 1 um to over 100 um; lockstep runs faster than
    # this process's clock, so 20 ms here are tens of ms of the sim's: not 10 N)
    out = pam('knock', '6N', '--watch', '5s', env=ros_env)
    assert out.returncode == 0, out.stdout + out.stderr
    assert re.search(r'peak \|error\| [\d.]+ um; back within 1 um for good after', out.stdout)
    # watched on the graph's clock: 5 s of states at 100 Hz, however fast lockstep runs
    states = int(re.search(r'\((\d+) states\)', out.stdout)[1])
    assert 490 <= states <= 502, out.stdout
    said = processes.output('sim')
    assert 'disturbance: 6 N on the mover' in said and 'disturbance: 0 N on the mover' in said
    out = pam('knock', '3 parsecs', env=ros_env)
    assert out.returncode == 2 and 'accepted: N, mN, kN' in out.stderr, out.stderr


@pytest.mark.graph
def test_a_controller_on_a_source_at_another_rate_says_so_and_refuses_targets(processes, ros_env):
    """sim_node at 2 kHz beside the default controller_node (the 1 kHz design): the
    controller reads the source's rate from the samples, latches FAULT with both
    rates and what to start instead, holds the valve safe, and a target is refused
    with that reason, not run by a law made for another rate."""
    start_sim_and_controller(processes, ['rate:=2000'], ['use_sim_time:=true'])
    # (the watch ends at the FAULT; two 1 s windows of samples show the rate)
    out = pam('target', '0.3mm', '--watch', '20s', env=ros_env)
    said = out.stdout + out.stderr
    # sent before the fault (REACHING, then the FAULT: 3) or after it (refused: 1)
    assert out.returncode in (1, 3), said
    assert 'encoder samples come every 0.5 ms (2000 Hz)' in said, said
    assert 'this design is for 1000 Hz' in said and 'sample_rate:=' in said, said
    assert 'FAULT: FAULT' not in said, said  # the controller's message says FAULT once
    out = pam('target', '0.2mm', '--watch', '0', env=ros_env)
    assert out.returncode == 1 and '(2000 Hz)' in out.stderr, out.stdout + out.stderr
    out = pam('clear-fault', env=ros_env)
    assert out.returncode != 0 and '(2000 Hz)' in out.stdout + out.stderr, out.stdout + out.stderr
    out = pam('state', '--once', env=ros_env)
    assert 'FAULT' in out.stdout and 'u +0.000 V' in out.stdout, out.stdout


@pytest.mark.graph
def test_a_controller_on_the_wall_clock_beside_a_lockstep_sim_says_so_and_holds(
    processes, ros_env
):
    """A newcomer's mix: sim_node in its default lockstep and controller_node on the
    wall clock (no use_sim_time), at 10 kHz, where lockstep runs slower than the wall
    clock. The controller says how to run in lockstep, answers every sample however
    far behind the wall clock its stamps fall (they run at the graph's pace, not
    late), and settles the target, as it does in lockstep."""
    start_sim_and_controller(processes, ['rate:=10000'], ['sample_rate:=10000'])
    out = pam('target', '0.3mm', '--watch', '2s', env=ros_env)
    said = out.stdout + out.stderr
    assert out.returncode == 0, said
    assert 'FOLLOWING' in said and 'FAULT' not in said, said
    log = processes.output('controller')
    assert 'a node publishes /clock' in log and 'use_sim_time:=true' in log, log
    assert 'not answered' not in log, log


@pytest.mark.graph
def test_a_lockstep_controller_beside_a_real_time_sim_says_to_drop_use_sim_time(
    processes, ros_env
):
    """The other mix: sim_node in real time and controller_node with use_sim_time
    (lockstep reads every sample in order, so a stall leaves it behind for good).
    No /clock comes, so its ROS timers never fire; it says so on the steady clock.
    The target may settle or, behind after a stall, latch FAULT with its reason (on
    CI: "the valve has applied none of this controller's commands"); never silence."""
    start_sim_and_controller(processes, ['clock_mode:=realtime'], ['use_sim_time:=true'])
    out = pam('target', '0.3mm', '--watch', '2s', env=ros_env)
    assert out.returncode in (0, 3), out.stdout + out.stderr  # settled, or FAULT said
    deadline = time.monotonic() + 10
    said = 'encoder samples come but no node publishes /clock'
    while said not in processes.output('controller'):
        assert time.monotonic() < deadline, processes.output('controller')
        time.sleep(0.1)
    assert 'start it without use_sim_time' in processes.output('controller')


@pytest.mark.graph
def test_a_controller_node_beside_a_hosted_sim_is_told_it_is_not_heard(processes, ros_env):
    """Both quick starts at once: sim_node hosting its controller and a
    controller_node. The sim latches itself as the valve's owner, "(hosted)";
    controller_node says it is not heard and refuses targets instead of moving
    (its commands would be refused and it would latch FAULT while the hosted
    controller holds)."""
    processes.start(
        'sim',
        ros2run(
            'pam_sim', 'sim_node', '--ros-args', '-p', 'clock_mode:=realtime',
            '-p', 'controller:=hosted',
        ),
    )  # fmt: skip
    processes.start('controller', ros2run('pam_controller', 'controller_node'))
    deadline = time.monotonic() + 60
    while 'hosts its own controller' not in processes.output('controller'):
        assert time.monotonic() < deadline, processes.output('controller')
        time.sleep(0.1)
    out = pam('target', '0.3mm', '--watch', '2s', env=ros_env)
    assert out.returncode == 0, out.stdout + out.stderr
    log = processes.output('controller')
    assert "ignored: /sim_node hosts its own controller (controller:=hosted)" in log, log
    assert 'FAULT' not in log, log  # it never moved
    out = pam('state', '--once', env=ros_env)
    assert 'owner /sim_node (hosted)' in out.stdout, out.stdout


def test_pam_names_the_controllers_whose_states_it_would_mix(capsys):
    from types import SimpleNamespace

    from pam_cli.main import Graph

    g = SimpleNamespace(warned_many=False, topics=SimpleNamespace(CONTROLLER_STATE='pam/x'))
    Graph.warn_if_many(g, ['/sim_node'])
    assert capsys.readouterr().err == ''
    Graph.warn_if_many(g, ['/sim_node', '/controller_node'])
    Graph.warn_if_many(g, ['/sim_node', '/controller_node'])  # once
    err = capsys.readouterr().err
    assert err.count('\n') == 1 and 'pam: 2 controllers publish /pam/x' in err
    assert '(/sim_node, /controller_node)' in err and 'stop all but one' in err


@pytest.mark.graph
def test_pam_says_when_no_controller_answers(ros_env):
    out = pam('--wait', '1s', 'target', '0.1mm', env=ros_env, timeout=60)
    assert out.returncode == 4 and 'nothing publishes /pam/controller_state' in out.stderr


def test_the_workspace_puts_pam_on_the_path():
    assert (ROOT / 'scripts' / 'pam').stat().st_mode & 0o111


@pytest.mark.graph
def test_two_simulated_rigs_run_side_by_side_under_namespaces(processes, ros_env):
    """Relative names: `-r __ns:=/rigN` moves a whole graph; two in one domain, each
    with its own target and state; pam reaches each by its namespace. (Hosted
    loops: two real-time external graphs on 2 cores stall each other.)"""
    for ns in ('/rig1', '/rig2'):
        processes.start(
            f'sim{ns[1:]}',
            ros2run(
                'pam_sim', 'sim_node', '--ros-args', '-r', f'__ns:={ns}',
                '-p', 'clock_mode:=realtime', '-p', 'controller:=hosted',
            ),
        )  # fmt: skip
    one = pam('--namespace', '/rig1', 'target', '0.3mm', '--watch', '0', env=ros_env)
    two = pam('--namespace', '/rig2', 'target', '-0.2mm', '--watch', '0', env=ros_env)
    assert one.returncode == 0 and 'sent to /rig1/sim_node' in one.stdout, one.stderr
    assert two.returncode == 0 and 'sent to /rig2/sim_node' in two.stdout, two.stderr
    state = {
        ns: pam('--namespace', ns, 'state', '--once', env=ros_env).stdout
        for ns in ('/rig1', '/rig2')
    }
    assert state['/rig1'].startswith('/rig1/sim_node') and 'target +0.300000 mm' in state['/rig1']
    assert state['/rig2'].startswith('/rig2/sim_node') and 'target -0.200000 mm' in state['/rig2']


@pytest.mark.parametrize(
    'words, said',
    [
        (['move-to', '0.1mm', '--tolerance', '-1um'], "length '-1um' must be > 0"),
        (['move-to', '0.1mm', '--timeout', '0'], "duration '0' must be > 0"),
        (['--wait', '-2s', 'state'], "duration '-2s' must be > 0"),
        (['follow', 'sine', '--amplitude', '1um', '--frequency', '0'], "'0' must be > 0"),
        (['follow', 'ramp', '--to', '1um', '--velocity', '-1mm/s'], 'must be >= 0'),
        (['target', '0.1mm', '--watch', '-1'], "duration '-1' must be >= 0"),
    ],
)
def test_a_negative_tolerance_or_duration_is_refused_before_any_waiting(words, said, capsys):
    with pytest.raises(SystemExit) as exit_:
        build_parser().parse_args(words)
    assert exit_.value.code == 2 and said in capsys.readouterr().err


@pytest.mark.graph
def test_pam_says_it_waits_and_ends_quietly_on_sigterm(ros_env):
    """`timeout 5 pam target ...` with no graph: it says what it waits for, and a
    SIGTERM while it waits ends it with 143, not a traceback of rclpy's shutdown."""
    proc = subprocess.Popen(
        ros2run('pam_cli', 'pam', '--wait', '60s', 'target', '0.1mm'),
        stderr=subprocess.PIPE,
        text=True,
        env=ros_env,
    )
    try:
        first = proc.stderr.readline()  # blocks until pam has waited 3 s
        assert 'pam: waiting for the controller (up to 60 s, --wait)' in first
        proc.terminate()
        rest = proc.stderr.read()
        assert proc.wait(timeout=30) == 143, rest
        assert 'Traceback' not in rest, rest
    finally:
        proc.kill()
        proc.wait()
