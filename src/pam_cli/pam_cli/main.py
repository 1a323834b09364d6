"""pam: the command line of the graph (what `ros2 topic pub`, `ros2 action send_goal`
and `ros2 service call` do on a full install, with the graph's own sense).

    pam target 0.3mm                      a target on /pam/target, seen applied
    pam move-to -0.5mm --tolerance 1um    the move_to action, progress and result
    pam follow sine --amplitude 100um --frequency 1 --cycles 2
    pam follow ramp --to 0.5mm --velocity 1mm/s
    pam follow point-to-point --to 0.2mm [--velocity V --acceleration A --jerk J]
    pam follow samples path.csv [--unit mm]
    pam state [--once]                    phase, target, position, error, owner
    pam clear-fault [--node /driver_node]
    pam estop
    pam board stall 0.5 | drop S | corrupt S | disconnect S | status
    pam knock 10N --for 20ms              the simulated mover pushed, the recovery timed

Lengths take a unit (m, mm, um; a bare number is m), durations s or ms,
velocities mm/s. Every command waits for the controller itself (the node
that publishes /pam/controller_state, and its subscription matched) rather
than for any subscriber, prints what it did and what came back, and exits
0 on success, 1 when the request was refused or did not succeed, 3 when the
controller is in FAULT, 4 when no controller answered within --wait.
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import sys
import time

from pam_common.argparsing import Parser

from . import units

EXIT_OK, EXIT_REFUSED, EXIT_USAGE, EXIT_FAULT, EXIT_NO_GRAPH = 0, 1, 2, 3, 4
PHASES = {0: 'IDLE', 1: 'REACHING', 2: 'FOLLOWING', 3: 'FAULT'}


def fault_text(message: str) -> str:
    """A FAULT state's message as printed: the controllers' own start with 'FAULT: '."""
    return message if message.startswith('FAULT') else f'FAULT: {message}'


BOARD_FAULTS = ('stall', 'drop', 'corrupt', 'disconnect')


class NoGraph(RuntimeError):
    """What the command waited for did not come."""


def um(x: float) -> str:
    return f'{x * 1e6:+.2f} um'


def mm(x: float) -> str:
    return f'{x * 1e3:+.6f} mm'


class Graph:
    """The command's own node: the controller's states, waits on conditions."""

    def __init__(self, wait: float, namespace: str = ''):
        import rclpy
        from rclpy.qos import qos_profile_sensor_data
        from std_msgs.msg import String

        from pam_common import topics
        from pam_common.node import LATCHED_QOS
        from pam_msgs.msg import ControllerState

        self.rclpy, self.topics, self.wait = rclpy, topics, wait
        rclpy.init()
        # in the graph's namespace: the topic names are relative (pam_common.topics)
        self.node = rclpy.create_node(
            f'pam_cli_{os.getpid()}', namespace=namespace or os.environ.get('PAM_NAMESPACE', '')
        )
        self.executor = rclpy.executors.SingleThreadedExecutor()
        self.executor.add_node(self.node)
        self.state = None  # the followed controller's newest state
        self.states = 0
        # whose states pam follows (ControllerState.source): the controller that owns
        # the valve when several publish; until chosen, any
        self.followed = None
        self.owner = None
        self.warned_many = False  # told that more than one controller publishes states
        # best effort: a slow terminal never throttles the controller's publisher
        self.node.create_subscription(
            ControllerState, topics.CONTROLLER_STATE, self._on_state, qos_profile_sensor_data
        )
        self.node.create_subscription(String, topics.VALVE_OWNER, self._on_owner, LATCHED_QOS)

    def _on_state(self, msg):
        if self.followed is not None and msg.source and msg.source != self.followed:
            return  # another controller's: mixed in, its counters would mislead
        self.state = msg
        self.states += 1

    def _on_owner(self, msg):
        self.owner = msg.data

    def close(self):
        from pam_common.node import release

        release(self.node, self.executor)  # its action clients too (pam_common.node.release)
        self.rclpy.try_shutdown()

    def spin_once(self, timeout_sec: float):
        """One executor turn; ExternalShutdownException once SIGTERM took the context."""
        from pam_common.node import spin_once

        spin_once(self.executor, timeout_sec)

    def spin_until(self, predicate, timeout: float, what: str, waiting: str = ''):
        """Spin until ``predicate``; NoGraph after ``timeout``. ``waiting``: said on
        stderr once the wait passes 3 s (discovery alone takes 1-2 s here; a terminal
        silent for 20 s looks hung)."""
        start = time.monotonic()
        deadline = start + timeout
        while not predicate():
            now = time.monotonic()
            if now > deadline:
                raise NoGraph(f'no {what} within {timeout:g} s')
            if waiting and now - start > 3.0:
                print(f'pam: waiting for {waiting} (up to {timeout:g} s, --wait)', file=sys.stderr)
                waiting = ''
            self.spin_once(0.02)

    def spin_for(self, seconds: float):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            self.spin_once(min(0.02, max(0.0, deadline - time.monotonic())))

    def controller(self) -> str:
        """The fully qualified name of the node that publishes the controller's state
        (controller_node, or sim_node / driver_node hosting it), once it publishes."""
        self.spin_until(
            lambda: self.state is not None and self._controller_names(),
            self.wait,
            'controller (nothing publishes /pam/controller_state: is controller_node, or '
            'sim_node/driver_node with controller:=hosted, running in this ROS_DOMAIN_ID?)',
            waiting='the controller',
        )
        from pam_common.arbiter import HOSTED_OWNER_SUFFIX

        # follow the controller the valve takes commands from (its latched owner; a
        # hosting executor names itself '<node> (hosted)'): another's commands do not
        # act. The owner and the hosting node's publisher may be discovered a moment
        # after a controller_node beside them
        try:
            self.spin_until(lambda: self.owner is not None, min(self.wait, 3.0), 'owner')
            owner = self.owner.removesuffix(HOSTED_OWNER_SUFFIX)
            self.spin_until(
                lambda: owner in self._controller_names(), min(self.wait, 3.0), 'owner'
            )
        except NoGraph:
            owner = None  # none latched yet (an inactive driver), or not a controller
        names = self._controller_names()
        self.warn_if_many(names)
        if owner in names:
            names = [owner] + [n for n in names if n != owner]
        if self.followed != names[0]:
            self.followed, self.state = names[0], None
            self.spin_until(lambda: self.state is not None, self.wait, f'state of {names[0]}')
        return names[0]

    def warn_if_many(self, names: list[str] | None = None) -> None:
        """Say once when more than one node publishes the controller's state:
        /pam/target reaches every controller, and their states mix on the topic."""
        names = self._controller_names() if names is None else names
        if len(names) > 1 and not self.warned_many:
            self.warned_many = True
            topic = '/' + self.topics.CONTROLLER_STATE.lstrip('/')
            print(
                f'pam: {len(names)} controllers publish {topic} '
                f'({", ".join(names)}); every one takes /pam/target, and pam shows the '
                "states of the valve's owner only: stop all but one (a sim_node or "
                'driver_node with controller:=hosted runs its own)',
                file=sys.stderr,
            )

    def _controller_names(self) -> list[str]:
        infos = self.node.get_publishers_info_by_topic(self.topics.CONTROLLER_STATE)
        # an endpoint can be discovered before its node's name
        return [_fqn(i.node_namespace, i.node_name) for i in infos if _known(i)]

    def publisher_to_controller(self, msg_type, topic: str, qos):
        """A publisher on ``topic`` once the controller's own subscription matched it
        (not merely some subscriber: a recorder listens to /pam/target too)."""
        name = self.controller()
        pub = self.node.create_publisher(msg_type, topic, qos)

        def matched():
            infos = self.node.get_subscriptions_info_by_topic(topic)
            nodes = [_fqn(i.node_namespace, i.node_name) for i in infos]
            return name in nodes and pub.get_subscription_count() >= len(infos)

        self.spin_until(matched, self.wait, f'subscription of {name} on {topic}')
        # discovery has seen the reader; give the writer's match a moment to settle
        self.spin_for(0.1)
        self.warn_if_many()
        return pub, name

    def service(self, srv_type, name: str):
        client = self.node.create_client(srv_type, name)
        self.spin_until(client.service_is_ready, self.wait, f'service {name}')
        return client

    def call(self, client, request):
        future = client.call_async(request)
        self.spin_until(future.done, self.wait, f'answer from {client.srv_name}')
        return future.result()


def _known(info) -> bool:
    return not info.node_name.startswith('_NODE_NAME_UNKNOWN')


def _fqn(namespace: str, name: str) -> str:
    return f'{namespace.rstrip("/")}/{name}'


# --- commands ------------------------------------------------------------------
def cmd_target(g: Graph, args) -> int:
    from pam_common.node import TARGET_QOS
    from pam_msgs.msg import PositionTarget

    pub, name = g.publisher_to_controller(PositionTarget, g.topics.TARGET, TARGET_QOS)
    before = g.state
    rejected = before.rejected_targets
    pub.publish(PositionTarget(position=args.position, restart=args.restart))
    print(f'target {mm(args.position)} sent to {name}')

    def answered():
        s = g.state
        return s.rejected_targets > rejected or (
            s.target == args.position and s.samples_answered > before.samples_answered
        )

    g.spin_until(answered, g.wait, 'answer to the target')
    s = g.state
    if s.rejected_targets > rejected:
        print(f'refused: {s.message}', file=sys.stderr)
        return EXIT_REFUSED
    print(f'applied: phase {PHASES.get(s.phase, s.phase)}, error {um(s.error)}')
    return watch(g, args.watch, args.position)


class GraphClock:
    """The graph's time from the controller's states (their stamps: in lockstep the
    sim's time, which runs slower than the wall's at 10 kHz and faster at 1 kHz; in
    real time the wall's). A step of the stamps counts when it is forward and short:
    a controller on another clock than its source stamps the states it publishes
    while no sample comes on its own clock, and such a jump is no time passed."""

    def __init__(self):
        self.elapsed = 0.0  # [s] since the first state seen
        self.stamp = None

    def advance(self, state) -> float:
        t = state.header.stamp.sec + 1e-9 * state.header.stamp.nanosec
        if self.stamp is not None and 0.0 < t - self.stamp < 1.0:
            self.elapsed += t - self.stamp
        self.stamp = t
        return self.elapsed


def watch(g: Graph, seconds: float, target: float) -> int:
    """Print the error for ``seconds`` of the graph's clock (GraphClock), waiting at
    most ``seconds`` + --wait of wall time; the max |error| over its last second."""
    if seconds <= 0:
        return EXIT_OK
    wall_start = time.monotonic()
    wall_end = wall_start + seconds + g.wait
    tail = []  # (the graph's time since the first state [s], error)
    next_print = wall_start
    seen = g.states
    clock = GraphClock()
    while time.monotonic() < wall_end:
        g.spin_once(0.02)
        s = g.state
        if g.states != seen:
            seen = g.states
            tail.append((clock.advance(s), s.error))
        if s.phase == 3:
            print(fault_text(s.message), file=sys.stderr)
            return EXIT_FAULT
        if time.monotonic() >= next_print:
            next_print += 0.5
            g.warn_if_many()  # (a controller discovered after the first)
            print(f'  {PHASES.get(s.phase, s.phase):<9} error {um(s.error)}  u {s.voltage:+.3f} V')
        if clock.elapsed >= seconds:
            break
    watched = clock.elapsed
    if watched < seconds:
        print(
            f'the graph\'s clock advanced {watched:.3f} s of the {seconds:g} s watched in '
            f'{time.monotonic() - wall_start:.1f} s of wall time',
            file=sys.stderr,
        )
    last = [abs(e) for t, e in tail if t > watched - 1.0]
    worst = max(last) if last else float('nan')
    print(
        f'max |error| over the last second: {worst * 1e6:.2f} um '
        f'({len(last)} states, phase {PHASES.get(g.state.phase)})'
    )
    return EXIT_OK


def cmd_knock(g: Graph, args) -> int:
    """A force on the simulated mover (sim_node's /pam/disturbance) for ``--for``
    (0: left on; `pam knock 0` takes it off; timed on this process's clock), then
    how the controller took it over ``--watch`` of the graph's clock (GraphClock):
    the peak error, when it came back within ``--tolerance`` for good (from the
    first state after the force), the final error."""
    from std_msgs.msg import Float64

    name = g.controller()  # (once it publishes a state)
    topic = g.topics.DISTURBANCE
    pub = g.node.create_publisher(Float64, topic, 10)
    g.spin_until(lambda: pub.get_subscription_count() > 0, g.wait, f'sim_node on {topic}')
    g.spin_for(0.1)  # the writer's match settles, as for the targets
    start = time.monotonic()
    pub.publish(Float64(data=args.force))
    if args.duration > 0:
        g.spin_for(args.duration)  # (this process's clock: a few ms of jitter)
        pub.publish(Float64(data=0.0))
        held = f'for {(time.monotonic() - start) * 1e3:.0f} ms'
    else:
        held = 'left on (pam knock 0 takes it off)'
    print(f'{args.force:g} N on the mover {held}; {name} watched for {args.watch:g} s')
    if args.watch <= 0:
        return EXIT_OK
    seen, after = g.states, []
    clock = GraphClock()
    while time.monotonic() < start + args.watch + g.wait and clock.elapsed < args.watch:
        g.spin_once(0.01)
        if g.states != seen:
            seen = g.states
            after.append((clock.advance(g.state), g.state.error, g.state.phase))
    if not after:
        print('no state of the controller after the force', file=sys.stderr)
        return EXIT_NO_GRAPH
    peak = max(abs(e) for _, e, _ in after)
    # back for good: the state after the last one outside the tolerance (or in FAULT)
    outside = [i for i, (_, e, p) in enumerate(after) if abs(e) > args.tolerance or p == 3]
    last_out = outside[-1] if outside else -1
    back = after[last_out + 1][0] if last_out + 1 < len(after) else None
    final = after[-1][1]
    print(
        f'peak |error| {peak * 1e6:.2f} um; back within {args.tolerance * 1e6:g} um for good '
        f'{"after " + format(back, ".3f") + " s" if back is not None else "not within the watch"}'
        f'; final {um(final)} ({len(after)} states)'
    )
    if g.state.phase == 3:
        print(fault_text(g.state.message), file=sys.stderr)
        return EXIT_FAULT
    return EXIT_OK if back is not None else EXIT_REFUSED


def cmd_move_to(g: Graph, args) -> int:
    from rclpy.action import ActionClient

    from pam_msgs.action import MoveTo

    goal = MoveTo.Goal(
        target_position=args.position,
        tolerance=args.tolerance,
        settle_time=args.settle,
        timeout=args.timeout,
    )

    def line(fb):
        return (
            f'  {PHASES.get(fb.phase, fb.phase):<9} error {um(fb.error)}  window max '
            f'{fb.window_max_abs_error * 1e6:.2f} um  {fb.elapsed:.1f} s'
        )

    return _action(
        g, ActionClient, MoveTo, g.topics.MOVE_TO, goal, line, f'move_to {mm(args.position)}',
        lambda r: r.settled, _move_result,
    )  # fmt: skip


def _move_result(r) -> str:
    if r.message.startswith('refused'):
        return r.message
    return (
        f'{r.message}: max |error| {abs(r.max_abs_error) * 1e6:.2f} um over the settle window, '
        f'final {um(r.final_error)}, {r.elapsed:.2f} s'
    )


def _action(g, client_type, action_type, name, goal, line, what, succeeded, describe) -> int:
    """Send ``goal`` to the controller's action ``name``, print its feedback (``line``)
    every 0.5 s, then the result (``describe``); the exit status."""
    controller = g.controller()
    client = client_type(g.node, action_type, name)
    g.spin_until(client.server_is_ready, g.wait, f'{name} action server')
    last = [0.0]

    def feedback(f):
        now = time.monotonic()
        if now - last[0] >= 0.5:
            last[0] = now
            print(line(f.feedback))

    print(f'{what} on {controller}')
    return _goal(g, client, goal, feedback, succeeded, describe)


def _goal(g: Graph, client, goal, feedback, succeeded, describe) -> int:
    sent = client.send_goal_async(goal, feedback_callback=feedback)
    g.spin_until(sent.done, g.wait, 'goal acceptance')
    handle = sent.result()
    if not handle.accepted:
        print('refused: the goal was rejected (no reason given)', file=sys.stderr)
        return EXIT_REFUSED
    result = handle.get_result_async()
    try:
        g.spin_until(result.done, 1e9, 'result')
    except KeyboardInterrupt:
        cancel = handle.cancel_goal_async()
        g.spin_until(cancel.done, 5.0, 'cancel')
        print('canceled', file=sys.stderr)
        return EXIT_REFUSED
    r = result.result().result
    text = describe(r)
    if succeeded(r):
        print(text)
        return EXIT_OK
    print(text, file=sys.stderr)
    return EXIT_FAULT if r.message.startswith('fault') else EXIT_REFUSED


def trajectory_from_args(args):
    from pam_msgs.msg import Trajectory

    kind = args.kind.replace('-', '_')
    t = Trajectory(kind=kind, hold_time=args.hold)
    if kind == 'sine':
        t.offset, t.amplitude = args.offset, args.amplitude
        t.frequency, t.cycles = args.frequency, args.cycles
    elif kind in ('ramp', 'point_to_point'):
        t.end_position = args.to
        t.max_velocity = args.velocity
        if kind == 'point_to_point':
            t.max_acceleration, t.max_jerk = args.acceleration, args.jerk
    else:
        t.times, t.positions = units.read_samples(args.file, args.unit)
    return t


def cmd_follow(g: Graph, args) -> int:
    from rclpy.action import ActionClient

    from pam_msgs.action import FollowTrajectory

    trajectory = trajectory_from_args(args)

    def line(fb):
        return (
            f'  {fb.progress * 100:5.1f} %  error {um(fb.error)}  RMS '
            f'{fb.rms_error * 1e6:.2f} um  max {fb.max_error * 1e6:.2f} um'
        )

    return _action(
        g, ActionClient, FollowTrajectory, g.topics.FOLLOW_TRAJECTORY,
        FollowTrajectory.Goal(trajectory=trajectory), line, f'follow {trajectory.kind}',
        lambda r: r.success, _follow_result,
    )  # fmt: skip


def _follow_result(r) -> str:
    if r.message.startswith('refused'):
        return r.message
    settle = f'{r.settle_time:.2f} s' if r.settle_time >= 0 else 'never'
    return (
        f'{r.message}: RMS {r.rms_error * 1e6:.2f} um, max {r.max_error * 1e6:.2f} um, final '
        f'{um(r.final_error)}, settled below 1 um after {settle}, {r.duration:.2f} s'
    )


def cmd_state(g: Graph, args) -> int:
    name = g.controller()
    try:  # the latched owner, if the valve's executor publishes one
        g.spin_until(lambda: g.owner is not None, 2.0, 'owner')
    except NoGraph:
        pass
    g.warn_if_many()
    while True:
        s = g.state
        print(
            f'{name}  {PHASES.get(s.phase, s.phase):<9} {s.variant:<8} target {mm(s.target)}  '
            f'position {mm(s.position)}  error {um(s.error)}  u {s.voltage:+.3f} V  '
            f'owner {g.owner or "?"}' + (f'  [{s.message}]' if s.message else ''),
            flush=True,
        )
        if args.once:
            return EXIT_FAULT if s.phase == 3 else EXIT_OK
        g.spin_for(args.every)


def cmd_clear_fault(g: Graph, args) -> int:
    from std_srvs.srv import Trigger

    name = args.node or g.controller()
    client = g.service(Trigger, f'{name}/clear_fault')
    r = g.call(client, Trigger.Request())
    print(f'{name}: {r.message}', file=sys.stdout if r.success else sys.stderr)
    return EXIT_OK if r.success else EXIT_REFUSED


def cmd_estop(g: Graph, args) -> int:
    """Every ``*/estop`` Trigger service in the graph (the driver's), and the topic."""
    from std_msgs.msg import Bool
    from std_srvs.srv import Trigger

    g.spin_for(0.5)  # discovery
    services = [
        n
        for n, types in g.node.get_service_names_and_types()
        if n.endswith('/estop') and 'std_srvs/srv/Trigger' in types
    ]
    pub = g.node.create_publisher(Bool, g.topics.ESTOP, 10)
    for name in services:
        r = g.call(g.service(Trigger, name), Trigger.Request())
        print(f'{name}: {r.message}')
    if pub.get_subscription_count():
        pub.publish(Bool(data=True))
        g.spin_for(0.2)
        print(f'{g.topics.ESTOP}: sent to {pub.get_subscription_count()} subscriber(s)')
    if not services and not pub.get_subscription_count():
        print('estop: nobody serves */estop or listens on /pam/estop', file=sys.stderr)
        return EXIT_NO_GRAPH
    return EXIT_OK


def cmd_board(args) -> int:
    """The emulated board's control socket (board_emulator --control PATH)."""
    if args.action == 'status':
        line = 'status'
    elif args.seconds is None:
        print(
            f'pam board {args.action} needs SECONDS, e.g. pam board {args.action} 0.5',
            file=sys.stderr,
        )
        return EXIT_USAGE
    else:
        line = f'{args.action} {args.seconds:g}'
    try:
        with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
            s.settimeout(5.0)
            s.connect(args.control)
            s.sendall(line.encode() + b'\n')
            answer = s.makefile().readline()
    except OSError as exc:
        print(
            f'board: cannot reach {args.control} ({exc}); start board_emulator with '
            f'--control {args.control}',
            file=sys.stderr,
        )
        return EXIT_NO_GRAPH
    reply = json.loads(answer)
    print(json.dumps(reply, indent=1) if args.action == 'status' else answer.strip())
    return EXIT_OK if reply.get('ok', True) else EXIT_REFUSED


# --- the parser ----------------------------------------------------------------
def _unit(parse, name):
    def f(text):
        try:
            return parse(text)
        except units.UnitError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None

    f.__name__ = name
    return f


def _bounded(parse, name, strict):
    """``parse``, refusing a negative value (and 0 when ``strict``): a tolerance,
    a timeout or a wait of -1 s is a typing slip, said before any waiting."""

    def f(text):
        value = parse(text)
        if value < 0 or (strict and value == 0):
            raise argparse.ArgumentTypeError(
                f'{name} {text!r} must be {"> 0" if strict else ">= 0"}'
            )
        return value

    f.__name__ = name
    return f


LENGTH = _unit(units.length, 'length')
VELOCITY = _unit(units.velocity, 'velocity')
ACCELERATION = _unit(units.acceleration, 'acceleration')
JERK = _unit(units.jerk, 'jerk')
DURATION = _unit(units.duration, 'duration')
FREQUENCY = _unit(units.frequency, 'frequency')
_FORCE = _unit(units.force, 'force')


def FORCE(text):  # noqa: N802 (an argparse type, named as the others)
    """A force sim_node takes (pam_sim.plant: within +/-1e4 N), refused before any waiting."""
    value = _FORCE(text)
    if abs(value) > 1.0e4:
        raise argparse.ArgumentTypeError(f'force {text!r}: sim_node takes at most +/-1e4 N')
    return value


POSITIVE_LENGTH = _bounded(LENGTH, 'length', strict=True)
POSITIVE_DURATION = _bounded(DURATION, 'duration', strict=True)
POSITIVE_FREQUENCY = _bounded(FREQUENCY, 'frequency', strict=True)
NONNEGATIVE_DURATION = _bounded(DURATION, 'duration', strict=False)
NONNEGATIVE_VELOCITY = _bounded(VELOCITY, 'velocity', strict=False)
NONNEGATIVE_ACCELERATION = _bounded(ACCELERATION, 'acceleration', strict=False)
NONNEGATIVE_JERK = _bounded(JERK, 'jerk', strict=False)
POSITIVE_NUMBER = _bounded(float, 'number', strict=True)


def build_parser() -> argparse.ArgumentParser:
    ap = Parser(
        prog='pam',
        description=__doc__.split('\n\n')[0],
        epilog='Exit status: 0 done, 1 refused or not achieved, 2 usage, 3 FAULT, '
        '4 nothing answered.',
    )
    ap.add_argument(
        '--wait',
        type=POSITIVE_DURATION,
        default=20.0,
        help='how long to wait for the graph (20 s)',
    )
    ap.add_argument(
        '--namespace',
        default='',
        help='the graph\'s namespace, as its nodes got it with -r __ns:=/rig2 '
        '(default: $PAM_NAMESPACE, else none)',
    )
    sub = ap.add_subparsers(dest='command', required=True, metavar='COMMAND', parser_class=Parser)

    p = sub.add_parser('target', help='publish a target on /pam/target, see it applied')
    p.add_argument('position', type=LENGTH, help='e.g. 0.3mm, -500um, 3e-4 (m)')
    p.add_argument('--restart', action='store_true', help='a new run: filters start afresh')
    p.add_argument(
        '--watch',
        type=NONNEGATIVE_DURATION,
        default=3.0,
        help="print the error this long after, on the graph's clock (3 s; 0: no)",
    )
    p.set_defaults(func=cmd_target)

    p = sub.add_parser('move-to', help='the move_to action: move, settle, report')
    p.add_argument('position', type=LENGTH)
    p.add_argument('--tolerance', type=POSITIVE_LENGTH, default=1e-6, help='(1um)')
    p.add_argument('--settle', type=POSITIVE_DURATION, default=2.0, help='settle window (2 s)')
    p.add_argument('--timeout', type=POSITIVE_DURATION, default=10.0, help='(10 s)')
    p.set_defaults(func=cmd_move_to)

    p = sub.add_parser('follow', help='the follow_trajectory action')
    kinds = p.add_subparsers(dest='kind', required=True, metavar='KIND', parser_class=Parser)
    hold = dict(type=NONNEGATIVE_DURATION, default=0.0, help='hold the end this long (0: 1 s)')
    k = kinds.add_parser('sine', help='offset + amplitude sin(2 pi f t)')
    k.add_argument('--amplitude', type=LENGTH, required=True)
    k.add_argument('--frequency', type=POSITIVE_FREQUENCY, required=True, help='e.g. 1, 2Hz')
    k.add_argument('--cycles', type=POSITIVE_NUMBER, default=1.0)
    k.add_argument('--offset', type=LENGTH, default=0.0)
    k.add_argument('--hold', **hold)
    for name in ('ramp', 'point-to-point'):
        k = kinds.add_parser(name, help=f'{name} to --to')
        k.add_argument('--to', type=LENGTH, required=True)
        k.add_argument('--velocity', type=NONNEGATIVE_VELOCITY, default=0.0, help='0: the limit')
        if name == 'point-to-point':
            k.add_argument('--acceleration', type=NONNEGATIVE_ACCELERATION, default=0.0)
            k.add_argument('--jerk', type=NONNEGATIVE_JERK, default=0.0)
        k.add_argument('--hold', **hold)
    k = kinds.add_parser('samples', help='(time, position) rows from a CSV file')
    k.add_argument('file')
    k.add_argument('--unit', default='m', choices=('m', 'mm', 'um'), help='of the positions')
    k.add_argument('--hold', **hold)
    p.set_defaults(func=cmd_follow)

    p = sub.add_parser('state', help='the controller\'s live state')
    p.add_argument('--once', action='store_true', help='print one state and exit')
    p.add_argument(
        '--every', type=POSITIVE_DURATION, default=0.5, help='print a state this often (0.5 s)'
    )
    p.set_defaults(func=cmd_state)

    p = sub.add_parser('clear-fault', help='~/clear_fault of the controller (or --node)')
    p.add_argument('--node', default='', help='e.g. /driver_node')
    p.set_defaults(func=cmd_clear_fault)

    p = sub.add_parser('estop', help='the driver\'s e-stop (service and /pam/estop)')
    p.set_defaults(func=cmd_estop)

    p = sub.add_parser(
        'knock', help='a force on the simulated mover (/pam/disturbance), the recovery timed'
    )
    p.add_argument('force', type=FORCE, help='e.g. 10N, -6N, 500mN (a bare number is N)')
    p.add_argument(
        '--for',
        dest='duration',
        type=NONNEGATIVE_DURATION,
        default=0.02,
        help="how long (20 ms, on this process's clock; 0: left on)",
    )
    p.add_argument(
        '--watch',
        type=NONNEGATIVE_DURATION,
        default=1.5,
        help="watch the error this long, on the graph's clock (1.5 s)",
    )
    p.add_argument('--tolerance', type=POSITIVE_LENGTH, default=1e-6, help='(1um)')
    p.set_defaults(func=cmd_knock)

    p = sub.add_parser('board', help='the emulated board\'s fault injection and status')
    p.add_argument('action', choices=(*BOARD_FAULTS, 'status'))
    p.add_argument('seconds', nargs='?', type=POSITIVE_DURATION, default=None)
    p.add_argument('--control', default='/tmp/pam_board.ctl', help='(/tmp/pam_board.ctl)')
    p.set_defaults(func=None)
    return ap


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    if args.command == 'board':
        return cmd_board(args)
    if args.command == 'follow':
        try:
            trajectory_from_args(args)  # a bad CSV is a usage error, before any waiting
        except units.UnitError as exc:
            print(f'pam follow: {exc}', file=sys.stderr)
            return EXIT_USAGE
    g = Graph(args.wait, args.namespace)
    try:
        return args.func(g, args)
    except NoGraph as exc:
        print(f'pam {args.command}: {exc}', file=sys.stderr)
        return EXIT_NO_GRAPH
    except KeyboardInterrupt:
        return 130
    except g.rclpy.executors.ExternalShutdownException:
        return 143  # SIGTERM (a `timeout`, a service manager): rclpy took the context down
    finally:
        g.close()


if __name__ == '__main__':
    sys.exit(main())
