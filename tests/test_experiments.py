"""pam_experiments: protocol, bags, analysis, recorder and the main job."""

import json
import subprocess
import sys
from types import SimpleNamespace

import numpy as np
import pytest
from conftest import ROOT, collect_diagnostics, ros2run, spin_until, with_params

from pam_experiments.analysis import runs_from_bag, summarize
from pam_experiments.protocols.positioning import Protocol, RunSequencer
from pam_recording.bag import TOPICS, BagWriter, read_bag, typestore


@pytest.fixture(scope='module')
def store():
    return typestore()


def test_the_bags_type_hashes_are_the_ones_ros_generates(store):
    """ros2 bag info / play check RIHS01 hashes: ours must equal rosidl's."""
    share = ROOT / 'install/pam_msgs/share/pam_msgs/msg'
    for name in ('EncoderSample', 'ValveCommand', 'PositionTarget', 'ControllerState'):
        generated = json.loads((share / f'{name}.json').read_text())['type_hashes']
        ros_hash = next(
            h['hash_string'] for h in generated if h['type_name'] == f'pam_msgs/msg/{name}'
        )
        assert store.hash_rihs01(f'pam_msgs/msg/{name}') == ros_hash


def test_protocol_refuses_a_window_outside_the_run():
    with pytest.raises(ValueError, match='window'):
        Protocol(window=(3.0, 6.0))
    with pytest.raises(ValueError, match='runs_per_target'):
        Protocol(runs_per_target=0)


def test_the_plant_sweep_refuses_a_bad_grid_naming_what_is_accepted(capsys):
    from pam_experiments.cli import plant_sweep

    assert plant_sweep.parse_vary(['damping=1000,2000']) == {'damping': [1000.0, 2000.0]}
    for bad, says in (
        (['--vary', 'damping'], 'must be KEY=V1,V2'),
        (['--vary', 'damping=1e3,x'], 'must be numbers'),
        (['--vary', 'dampin=1'], "accepted: ['mass'"),
        (['--vary', 'damping=-5'], 'outside its physical range'),
        (['--runs', '1'], 'at least 2'),
        (['--redesign', '--rate', '0'], 'expected a rate in [1, 20000] Hz'),
    ):
        with pytest.raises(SystemExit):
            plant_sweep.main(bad)
        assert says in capsys.readouterr().err, bad


def test_sequencer_starts_steps_and_ends_each_run_on_sample_time():
    seq = RunSequencer(
        Protocol(
            targets=(0.5e-3,), runs_per_target=2, run_length=2.0, step_time=0.5, window=(1.0, 2.0)
        )
    )
    actions = []
    t = 0.0
    for _ in range(6000):
        a = seq.update(t)
        if a:
            actions.append((a[0], round(t, 3)))
            if a[0] == 'start':
                seq.begin(t + 0.001)  # plant ready one sample later
            if a[0] == 'done':
                break
        t += 0.001
    assert [a for a, _ in actions] == ['start', 'step', 'end', 'start', 'step', 'end', 'done']
    assert actions[1][1] == pytest.approx(0.501) and actions[2][1] == pytest.approx(2.001)


def synthetic_bag(path, store, error_of_run, faults=None):
    """A bag like the runner's: events and encoder samples with a known error;
    ``faults``: per run, the FAULT reason its run_end event carries ('' for none)."""
    from rosbags.typesys.stores.ros2_jazzy import builtin_interfaces__msg__Time as Time
    from rosbags.typesys.stores.ros2_jazzy import std_msgs__msg__Header as Header
    from rosbags.typesys.stores.ros2_jazzy import std_msgs__msg__String as String

    enc = store.types['pam_msgs/msg/EncoderSample']
    w = BagWriter(path, TOPICS, store=store)
    proto = dict(
        targets=[0.5e-3],
        runs_per_target=len(error_of_run),
        run_length=5.0,
        step_time=1.0,
        window=[3.0, 5.0],
        start_position=1e-6,
        seed_base=0,
    )
    w.write_message('/pam/experiment/parameters', 0, String(json.dumps({'protocol': proto})))
    t, seq = 0.0, 0
    for run, err in enumerate(error_of_run):
        t0 = t
        w.write_message(
            '/pam/experiment/events',
            int(t * 1e9),
            String(json.dumps(dict(event='run_start', t=t0, run=run, target=0.5e-3, seed=run))),
        )
        for k in range(5000):
            t = t0 + k * 1e-3
            x = 1e-6 if k < 1000 else 0.5e-3 - err(k * 1e-3)
            seq += 1
            stamp = Time(sec=int(t), nanosec=int(round((t - int(t)) * 1e9)))
            w.write_message(
                '/pam/encoder',
                int(t * 1e9),
                enc(
                    header=Header(stamp=stamp, frame_id='e'),
                    sequence=seq,
                    counts=int(round(x / 1e-7)),
                    position=x,
                    resolution=1e-7,
                    applied_sequence=seq - 1,
                ),
            )
        t += 1e-3
        w.write_message(
            '/pam/experiment/events',
            int(t * 1e9),
            String(
                json.dumps(
                    dict(
                        event='run_end',
                        t=t,
                        run=run,
                        target=0.5e-3,
                        seed=run,
                        fault=(faults or [''] * len(error_of_run))[run],
                    )
                )
            ),
        )
    w.close()


def test_analysis_of_a_bag_with_known_errors_gives_those_errors(tmp_path, store):
    # run 0: a 0.6 um, 20 Hz sine; run 1: 2 um until 3.5 s, then 0.3 um constant
    errors = [lambda t: 0.6e-6 * np.sin(2 * np.pi * 20 * t), lambda t: 2e-6 if t < 3.5 else 0.3e-6]
    synthetic_bag(tmp_path / 'bag', store, errors)
    data = read_bag(tmp_path / 'bag', store)
    runs = runs_from_bag(data)
    assert [r.index for r in runs] == [0, 1]
    assert runs[0].max_abs_error == pytest.approx(0.6e-6, rel=5e-3)  # sampled peak
    assert runs[0].frequency == pytest.approx(20.0, abs=0.6)
    assert runs[0].half_range == pytest.approx(0.6e-6, rel=5e-3)
    assert runs[1].max_abs_error == pytest.approx(2e-6)
    row = summarize(runs)[0]
    assert row.runs == 2 and row.mean == pytest.approx(1.3e-6, rel=1e-3)
    assert row.paper_mean == pytest.approx(0.640e-6)


def test_the_report_counts_the_runs_below_1um_and_names_the_runs_that_faulted(tmp_path, store):
    from pam_experiments.analysis import fault_lines, format_table

    errors = [lambda t: 0.4e-6, lambda t: 0.999e-6, lambda t: 1e-6, lambda t: 150e-6]
    reason = 'FAULT: following error +150.0 um beyond the limit 100 um'
    synthetic_bag(tmp_path / 'bag', store, errors, faults=['', '', '', reason])
    runs = runs_from_bag(read_bag(tmp_path / 'bag', store))
    row = summarize(runs)[0]
    assert (row.below_1um, row.faults) == (2, 1)  # 1.0 um is not below 1 um
    assert format_table([row]).splitlines()[1].split()[-2:] == ['2', '1']
    assert fault_lines(runs) == [f'{runs[3].variant} run 3 (+0.50 mm): {reason}']


def test_a_bag_can_be_written_only_once(tmp_path, store):
    BagWriter(tmp_path / 'b', TOPICS, store=store).close()
    with pytest.raises(FileExistsError, match='exists already'):
        BagWriter(tmp_path / 'b', TOPICS, store=store)


def test_unanswered_samples_count_from_the_first_recorded_answer():
    """A recorder that matched the controller's publishers after the sim's (discovery
    on a busy machine) holds samples before the first answer: said apart, not counted
    as samples the controller left unanswered; a gap in the answers after it is."""
    from pam_recording.loss import LossCounter

    loss = LossCounter()
    loss.seen['/pam/encoder'] = set(range(1, 101))
    loss.seen['/pam/valve_command'] = set(range(31, 101)) - {50, 51}
    loss.seen['/pam/controller_state'] = set(range(31, 101))
    s = loss.summary()
    assert s['unanswered_samples'] == 2 and s['samples_before_first_answer'] == 30
    assert s['lost'] == {'/pam/encoder': 0, '/pam/controller_state': 0}
    loss.seen['/pam/valve_command'] = set()  # no controller at all
    assert loss.summary()['unanswered_samples'] == 100


@pytest.mark.parametrize('storage', ['mcap', 'sqlite3'])
def test_recorder_round_trip_keeps_every_message_and_value(processes, ros_node, tmp_path, storage):
    from pam_common.node import PAM_QOS
    from pam_msgs.msg import EncoderSample

    bag = tmp_path / 'bag'
    rec = processes.start(
        'recorder',
        ros2run(
            'pam_recording',
            'recorder',
            '--ros-args',
            '-p',
            f'bag:={bag}',
            '-p',
            f'storage:={storage}',
        ),
    )
    from pam_msgs.msg import PositionTarget

    pub = ros_node.create_publisher(EncoderSample, '/pam/encoder', PAM_QOS)
    counts = collect_diagnostics(ros_node, 'pam_recording: recorder')
    # warm up on another topic until the recorder has matched and received
    from std_msgs.msg import String

    from pam_common.node import EVENTS_QOS

    warm = ros_node.create_publisher(PositionTarget, '/pam/target', 10)
    events = ros_node.create_publisher(String, '/pam/experiment/events', EVENTS_QOS)
    events.publish(String(data='{"event": "test"}'))
    warm_timer = ros_node.create_timer(0.01, lambda: warm.publish(PositionTarget(position=0.0)))
    spin_until(
        ros_node,
        lambda: (
            int(counts.get('received /pam/target', 0)) > 0 and pub.get_subscription_count() > 0
        ),
        30,
        'the recorder to match',
    )
    warm_timer.cancel()
    # a 1 kHz source, as the graph's (500 back to back would overrun the
    # publisher's keep-last-100 history, which no node of the graph does)
    sent = []

    def tick():
        if len(sent) < 500:
            k = len(sent) + 1
            m = EncoderSample(sequence=k, counts=k * 3, position=k * 3e-7, resolution=1e-7)
            m.header.stamp.sec, m.header.stamp.nanosec = k // 1000, (k % 1000) * 1_000_000
            pub.publish(m)
            sent.append(m)

    ros_node.create_timer(0.001, tick)
    # wait until the recorder says (on /diagnostics) that all 500 arrived
    spin_until(
        ros_node,
        lambda: counts.get('received /pam/encoder') == '500',
        30,
        'the recorder to receive 500 samples',
    )
    import os
    import signal

    summary = bag.parent / 'bag.summary.json'
    os.killpg(rec.pid, signal.SIGINT)
    assert rec.wait(timeout=20) == 0
    s = json.loads(summary.read_text())
    assert s['received']['/pam/encoder'] == 500 and s['written']['/pam/encoder'] == 500
    assert s['lost']['/pam/encoder'] == 0 and s['published']['/pam/encoder'] == 500
    data = read_bag(bag)
    assert data.counts['/pam/encoder'] == 500
    assert list(data.encoder_seq) == list(range(1, 501))
    assert np.allclose(data.encoder_x, [m.position for m in sent])
    # each topic carries the QoS its publisher offered, for ros2 bag play (as
    # rosbag2 records it: DDS discovery tells reliability and durability, not
    # the history depth)
    from rosbags.highlevel import AnyReader
    from rosbags.interfaces import QosDurability, QosReliability

    with AnyReader([bag], default_typestore=typestore()) as reader:
        offered = {c.topic: c.ext.offered_qos_profiles for c in reader.connections}
    (enc,) = offered['/pam/encoder']
    assert enc.reliability == QosReliability.RELIABLE
    assert enc.durability == QosDurability.VOLATILE
    (ev,) = offered['/pam/experiment/events']
    assert ev.durability == QosDurability.TRANSIENT_LOCAL
    assert ev.reliability == QosReliability.RELIABLE


def test_the_main_job_refuses_a_controller_file_that_is_not_there(tmp_path, capsys):
    from pam_experiments.cli import positioning

    with pytest.raises(SystemExit) as exc:
        positioning.main(['--config', str(tmp_path / 'mine.yaml'), '--out', str(tmp_path)])
    assert exc.value.code == 2
    assert 'mine.yaml: no such file' in capsys.readouterr().err


def test_the_main_job_refuses_a_target_outside_the_controllers_range(tmp_path, capsys):
    """A target the controller would refuse is refused before any node starts (a run
    to it measured the 1.4 mm distance as its error); a range widened on the
    command line is the one that counts."""
    from pam_experiments.cli import positioning

    with pytest.raises(SystemExit) as exc:
        # a list that starts with a negative target is a value (argparse took it for
        # an option: "expected one argument")
        positioning.main(['--targets', '-1,0.3,1.4', '--out', str(tmp_path)])
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert '--targets: 1.4 mm outside the working range [-1, 1] mm of ' in err
    assert 'controller.yaml (position_min, position_max)' in err
    args = SimpleNamespace(
        targets=(1.2e-3,),
        config=None,
        rate=1000.0,
        controller_param=['position_max:=0.0012'],
        host_param=[],
    )
    assert positioning.targets_outside(args) == ''
    with pytest.raises(SystemExit) as exc:
        positioning.main(['--targets', '0.3mm', '--out', str(tmp_path)])
    assert "accepted numbers in mm, e.g. -0.5,0.3,1" in capsys.readouterr().err


@pytest.mark.graph
def test_the_runner_refuses_a_target_the_controller_would_refuse(processes):
    """ros2 run positioning_runner with a target beyond controller_node's range: the
    runner reads the range with the node's parameters and refuses to start; where it
    cannot read it (a hosted controller), the controller's refusal ends the protocol
    with the reason. Either way no run is measured to a target never taken."""
    processes.start('sim', ros2run('pam_sim', 'sim_node'))
    processes.start(
        'controller',
        with_params(
            'pam_controller', 'controller_node', 'use_sim_time:=true', 'position_max:=0.0005'
        ),
    )

    def runner(name, *params):
        protocol = ('use_sim_time:=true', 'targets:=[0.0003, 0.0007]', 'runs_per_target:=1')
        command = with_params(
            'pam_experiments', 'positioning_runner', *protocol, 'min_recorders:=0', *params
        )
        proc = processes.start(name, command)
        return proc.wait(timeout=120), processes.output(name)

    code, log = runner('runner')
    assert code == 2, log
    assert (
        'refusing to start: targets [0.0007] m outside the working range [-0.001, 0.0005] m '
        'of controller_node (its position_min, position_max)' in log
    ), log
    code, log = runner('blind_runner', "describe_nodes:=['sim_node']")
    assert code == 1, log
    assert 'run 1/2 done (target +0.30 mm)' in log  # the first target is inside
    assert 'the controller refused a target of the protocol: ' in log, log
    assert 'run 2/2 done' not in log


def main_job(out, domain: int, *args) -> subprocess.CompletedProcess:
    """`make positioning` (the CLI) for the proposed variant into ``out``, in a domain
    of its own; ``args``: its further options."""
    return subprocess.run(
        [
            sys.executable,
            '-m',
            'pam_experiments.cli.positioning',
            '--variants',
            'proposed',
            '--out',
            str(out),
            *args,
        ],
        capture_output=True,
        text=True,
        timeout=300,
        env={**__import__('os').environ, 'PAM_EXPERIMENT_DOMAIN': str(domain)},
    )


def test_the_external_real_time_graph_puts_its_two_loops_on_cpus_of_their_own(monkeypatch):
    """sim_node's loop threads on the last CPU, controller_node's sample path on the
    first, only where that is the graph (real time, over the topics, on the sim) and
    nothing names a CPU already."""
    from types import SimpleNamespace

    from pam_experiments import graph_run

    monkeypatch.setattr(graph_run.os, 'sched_getaffinity', lambda pid: {0, 1, 2})

    def args(**kw):
        base = dict(hosted=False, clock='realtime', host_param=[], controller_param=[])
        return SimpleNamespace(**(base | kw))

    assert graph_run.loop_cpus(args(), 'sim') == (
        ['-p', 'cpu_affinity:=2'],
        ['-p', 'cpu_affinity:=0'],
    )
    assert graph_run.loop_cpus(args(hosted=True), 'sim') == ([], [])
    assert graph_run.loop_cpus(args(clock='lockstep'), 'sim') == ([], [])
    assert graph_run.loop_cpus(args(), 'driver') == ([], [])
    assert graph_run.loop_cpus(args(controller_param=['cpu_affinity:=1']), 'sim') == ([], [])
    monkeypatch.setattr(graph_run.os, 'sched_getaffinity', lambda pid: {1})
    assert graph_run.loop_cpus(args(), 'sim') == ([], [])


@pytest.mark.graph
def test_main_job_runs_the_graph_records_and_reports(tmp_path):
    out = tmp_path / 'result'
    proc = main_job(out, 199, '--targets', '0.3', '--runs', '1')
    assert proc.returncode == 0, proc.stdout + proc.stderr
    line = next(ln for ln in proc.stdout.splitlines() if ln.startswith('proposed '))
    assert float(line.split()[3]) < 1.0  # mean max |error| [um] through the graph (design goal)
    assert 'lost (sequence gaps): /pam/encoder 0 of' in proc.stdout
    assert '/pam/controller_state 0 of' in proc.stdout
    # the nodes' parameters are in the bag, the controller's gains among them (its
    # unset optional tables made rclpy answer none of them, and the record was empty)
    from pam_controller.config import default_config_file, load_config

    recorded = read_bag(out / 'bags' / 'proposed').parameters
    gains = load_config(default_config_file(), 'proposed').gains
    assert recorded['controller_node']['proposed.kp'] == gains.kp
    assert recorded['controller_node']['tables.cpv_pressure'] is None
    assert recorded['sim_node']['rate'] == 1000.0
    for f in (
        'report.md',
        'table2.csv',
        'runs.csv',
        'fig14_controllers.png',
        'bags/proposed/metadata.yaml',
    ):
        assert (out / f).is_file(), f


@pytest.mark.graph
def test_a_run_that_trips_is_counted_and_named_and_the_protocol_goes_on(tmp_path):
    """A design unstable on a move (Kd x3.3: it holds the start, it trips on the 0.3 mm
    step) through the main job: the trip is in its run's run_end event, the table
    counts it, the reason is printed, and the run after it starts (the runner clears
    the fault before it sends the next start target: sent into the FAULT, the target
    was refused and the protocol ended, seen in real time through the driver); the
    runner logs a tripped run and one that did not trip (a logger call that changed
    severity at one call site once crashed it)."""
    from conftest import without_chatter_recovery

    config = without_chatter_recovery(tmp_path)
    text = config.read_text()
    assert text.count('\n      kd: 0.12\n') == 1
    config.write_text(text.replace('\n      kd: 0.12\n', '\n      kd: 0.4\n'))
    out = tmp_path / 'result'
    proc = main_job(out, 198, '--targets', '0.3,0', '--runs', '1', '--config', str(config))
    assert proc.returncode == 0, proc.stdout + proc.stderr
    rows = {
        ln.split()[1]: ln.split() for ln in proc.stdout.splitlines() if ln.startswith('proposed ')
    }
    assert rows['0.00'][-2:] == ['1', '0'], rows  # held the start: below 1 um, no FAULT
    assert rows['0.30'][-2:] == ['0', '1'], rows
    named = [ln for ln in proc.stdout.splitlines() if 'proposed run 0 (+0.30 mm): FAULT: ' in ln]
    assert len(named) == 1, proc.stdout
    log = (out / 'logs' / 'proposed' / 'runner.log').read_text()
    assert 'run 1/2 done (target +0.30 mm), in FAULT: FAULT: ' in log, log
    assert 'run 2/2 done (target +0.00 mm);' in log, log


def launched(tree):
    """The constant keywords of every Node(...) of a launch file."""
    import ast

    return [
        {k.arg: k.value.value for k in n.keywords if isinstance(k.value, ast.Constant)}
        for n in ast.walk(tree)
        if isinstance(n, ast.Call) and getattr(n.func, 'id', '') == 'Node'
    ]


def test_launch_files_name_installed_executables_and_existing_files():
    """No `launch` here: check what a launch would need, statically."""
    import ast

    share = ROOT / 'install'
    files = sorted((ROOT / 'src').glob('*/launch/*.launch.py'))
    assert {f.parent.parent.name for f in files} == {'pam_experiments', 'pam_recording'}
    for f in files:
        owner = f.parent.parent.name
        tree = ast.parse(f.read_text())
        nodes = [
            n
            for n in ast.walk(tree)
            if isinstance(n, ast.Call) and getattr(n.func, 'id', '') == 'Node'
        ]
        assert nodes, f
        for n in nodes:
            kw = {k.arg: k.value.value for k in n.keywords if isinstance(k.value, ast.Constant)}
            exe = share / kw['package'] / 'lib' / kw['package'] / kw['executable']
            assert exe.is_file(), f'{f.name}: {exe} is not installed'
        declared = {
            a.args[0].value
            for a in ast.walk(tree)
            if isinstance(a, ast.Call) and getattr(a.func, 'id', '') == 'DeclareLaunchArgument'
        }
        used = {
            a.args[0].value
            for a in ast.walk(tree)
            if isinstance(a, ast.Call) and getattr(a.func, 'id', '') == 'LaunchConfiguration'
        }
        assert used <= declared, f'{f.name}: undeclared launch arguments {used - declared}'
        for call in ast.walk(tree):
            if (
                isinstance(call, ast.Call)
                and getattr(call.func, 'id', '') == 'PathJoinSubstitution'
            ):
                parts = call.args[0].elts
                if not all(isinstance(p, ast.Constant) for p in parts[1:]):
                    continue
                pkg = parts[0].args[0].value  # FindPackageShare('<pkg>')
                rest = [p.value for p in parts[1:]]
                path = share / pkg / 'share' / pkg / '/'.join(rest)
                assert path.is_file(), f'{f.name}: {path} does not exist'
        assert (share / owner / 'share' / owner / 'launch' / f.name).exists()
        if owner == 'pam_recording':  # the rig's launch: nothing of the simulator
            assert not {kw['package'] for kw in launched(tree)} & {'pam_sim', 'pam_experiments'}


@pytest.mark.parametrize('base', [0.5e-3, 0.996e-3, 0.0, -0.5e-3, -1.0e-3])
def test_the_10khz_design_resolves_half_micrometre_stairs_at_the_five_bases(base):
    """Fig. 18: the paper's 0.5 um resolution with the shipped 10 kHz design, offline."""
    from pam_controller.config import default_config_file, load_config
    from pam_experiments.cli.resolution import staircase
    from pam_sim.params import PlantParams

    cfg = load_config(default_config_file(10000.0))
    assert cfg.design_rates == (10000.0,)
    r = staircase(PlantParams.default(), cfg, base, rate=1e4, stairs=4, dwell=2.0)
    assert r.resolved, r.rises
    assert np.all(np.abs(r.rises - 0.5e-6) < 0.25e-6)
