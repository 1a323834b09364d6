"""What every node of the graph shares: QoS, /diagnostics, parameters from a schema, main().

So that start-up refusal, parameter listing, shutdown and diagnostics look
the same for every node (sim, driver, controller, recorder, runner,
calibrate).
"""

from __future__ import annotations

import gc
import os
import re
import signal
import sys
from typing import Callable, Mapping

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.exceptions import ParameterUninitializedException
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from .schema import STANDARD_PARAMETERS, Schema, SchemaError

# QoS of the /pam sample topics on every node: reliable, so that lockstep never
# waits for a lost sample and the recorder sees every message; keep last 1000
# (1 s at 1 kHz). The recorder reads with a deeper history of its own; 10000
# here cost the real-time loop about 10 % of its in-period answers.
PAM_QOS = QoSProfile(
    depth=1000, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST
)
# A real-time loop's input: the newest sample only (a loop that fell behind must
# answer the present, not a backlog), best effort (a reliable depth-1 reader
# throttled the writer here).
NEWEST_QOS = QoSProfile(
    depth=1, reliability=ReliabilityPolicy.BEST_EFFORT, history=HistoryPolicy.KEEP_LAST
)
# A real-time executor's valve commands (driver_node, sim_node in real time): the
# newest only, best effort. Reliable and 1000 deep, a driver whose executor fell
# behind for a moment worked through a backlog of answers to old samples, each
# refused as stale, and never caught up (the mover stood still, 290 um short).
COMMAND_QOS_REALTIME = NEWEST_QOS
# Targets: a few, reliable.
TARGET_QOS = QoSProfile(
    depth=10, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST
)
TARGET_QOS_DEEP = QoSProfile(
    depth=200, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST
)
# Experiment events and parameters are kept for late joiners: a recorder whose
# subscription matches a moment after the first event still gets it.
EVENTS_QOS = QoSProfile(
    depth=1000,
    reliability=ReliabilityPolicy.RELIABLE,
    history=HistoryPolicy.KEEP_LAST,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)
LATCHED_QOS = QoSProfile(
    depth=10,
    reliability=ReliabilityPolicy.RELIABLE,
    history=HistoryPolicy.KEEP_LAST,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
)

_UNSET = {
    float: Parameter.Type.DOUBLE,
    int: Parameter.Type.INTEGER,
    bool: Parameter.Type.BOOL,
    str: Parameter.Type.STRING,
    list: Parameter.Type.DOUBLE_ARRAY,
}


def diagnostics(node, name: str, level: int, message: str, values: Mapping) -> DiagnosticArray:
    """One DiagnosticArray with one status, stamped with the node's clock."""
    status = DiagnosticStatus(
        level=level,
        name=name,
        hardware_id=node.get_name(),
        message=message,
        values=[KeyValue(key=k, value=str(v)) for k, v in values.items()],
    )
    arr = DiagnosticArray(status=[status])
    arr.header.stamp = node.get_clock().now().to_msg()
    return arr


def descriptor(p) -> ParameterDescriptor:
    d = ParameterDescriptor(
        description=f'{p.description}' + (f' [{p.unit}]' if p.unit else ''), read_only=p.read_only
    )
    if p.choices:
        d.additional_constraints = 'one of ' + ', '.join(repr(c) for c in p.choices)
    if p.low is not None and p.high is not None:
        if p.type is float:
            d.floating_point_range = [
                FloatingPointRange(from_value=float(p.low), to_value=float(p.high))
            ]
        elif p.type is int:
            d.integer_range = [IntegerRange(from_value=int(p.low), to_value=int(p.high))]
    return d


def declare(node, schema: Schema, defaults: Mapping | None = None) -> dict:
    """Declare every parameter of ``schema`` on ``node`` (``defaults`` override the
    schema's, e.g. from a controller file), refuse unknown overrides, and return
    the values validated as a whole. Raises SchemaError with the reason."""
    defaults = dict(defaults or {})
    refuse_unknown_overrides(node, schema)
    widen_integer_overrides(node, schema)
    # the values as they will be, checked as a whole before anything is declared,
    # so that a bad value is refused with the schema's message (what is accepted)
    given = {n: v.value for n, v in (getattr(node, '_parameter_overrides', {}) or {}).items()}
    schema.validate(
        {
            p.name: given.get(p.name, defaults.get(p.name, p.default))
            for p in schema
            if not (p.required and p.name not in given and p.name not in defaults)
        }
        | {n: v for n, v in defaults.items() if schema.is_free(n)}
    )
    for p in schema:
        value = defaults.get(p.name, None if p.required else p.default)
        if value is None:
            unset = (
                Parameter.Type.STRING_ARRAY if p.type is list and p.item is str else _UNSET[p.type]
            )
            node.declare_parameter(p.name, unset, descriptor(p))
        else:
            if p.type is float and isinstance(value, int) and not isinstance(value, bool):
                value = float(value)
            if p.type is list:
                value = [str(v) if p.item is str else float(v) for v in value]
            node.declare_parameter(p.name, value, descriptor(p))
    return schema.validate(current(node, schema))


def widen_integer_overrides(node, schema: Schema) -> None:
    """`-p rate:=2000` gives rclpy an INTEGER, which it refuses for a DOUBLE
    parameter; a person who typed 2000 Hz meant 2000.0."""
    overrides = getattr(node, '_parameter_overrides', None)
    if not overrides:
        return
    for name, value in list(overrides.items()):
        if name in schema and value.type_ == Parameter.Type.INTEGER:
            p = schema[name]
            if p.type is float:
                overrides[name] = Parameter(name, Parameter.Type.DOUBLE, float(value.value))
        elif name in schema and value.type_ == Parameter.Type.INTEGER_ARRAY:
            if schema[name].type is list and schema[name].item is float:
                overrides[name] = Parameter(
                    name, Parameter.Type.DOUBLE_ARRAY, [float(v) for v in value.value]
                )


def current(node, schema: Schema) -> dict:
    """The node's values of the schema's parameters (None where unset)."""
    out = {}
    for p in schema:
        try:
            value = node.get_parameter(p.name).value
        except ParameterUninitializedException:
            value = None  # an optional parameter left out
        out[p.name] = list(value) if p.type is list and value is not None else value
    return out


def refuse_unknown_overrides(node, schema: Schema) -> None:
    """rclpy silently ignores an override (-p, --params-file) for a parameter that
    was never declared: a typo would go unnoticed. Refuse it instead."""
    given = getattr(node, '_parameter_overrides', {}) or {}
    # (qos_overrides.* too: no publisher here offers them, so they would do nothing)
    bad = schema.unknown(given, STANDARD_PARAMETERS)
    if bad:
        raise SchemaError(schema.unknown_message(bad))


def explain_ros_arguments_error(message: str) -> str:
    """What rcl's refusal of the command line (``failed to initialize rcl: ...``)
    means, in the user's words: which argument, what was wrong, what is accepted.
    rcl's own text stays at the end, without its source locations."""
    rcl = re.sub(r', at /\S+:\d+', '', message).replace('failed to initialize rcl: ', '')
    quoted = re.search(r": '(.*?)'(?:\.|$)", rcl)  # rcl quotes the argument it refused
    argument = quoted.group(1) if quoted else ''
    if 'parameter override rule' in rcl:
        what = (
            f'{argument!r} is not a parameter setting: one is -p NAME:=VALUE '
            '(e.g. -p rate:=1000; a string -p clock_mode:=realtime)'
        )
    elif 'remap rule' in rcl:
        what = f'{argument!r} is not a remapping: one is -r FROM:=TO (e.g. -r __ns:=/rig2)'
    elif 'params file' in rcl:
        path = argument.split(maxsplit=1)[-1] if argument else ''
        if path and not os.path.isfile(path):
            what = f'the parameter file {path} does not exist'
        else:
            near = re.search(r'line \d+', rcl)
            where = f' ({near.group(0)})' if near else ''
            what = (
                f'the parameter file {path} is not a ROS parameter file{where}: it holds, '
                'in YAML, a node name, under it ros__parameters:, under that NAME: VALUE '
                '(config/*.yaml are examples)'
            )
    elif 'log level' in rcl:
        what = f'{argument!r}: a log level is --log-level debug|info|warn|error|fatal'
    else:
        what = 'the ROS arguments were refused'
    return f'{what} [rcl: {rcl}]'


def ros_init(name: str, args=None) -> bool:
    """rclpy.init; a command line that rcl refuses (a mistyped -p, a missing or
    broken --params-file) prints what was wrong and what is accepted instead of
    a traceback, and returns False."""
    try:
        rclpy.init(args=args)
    except RuntimeError as exc:  # rclpy._rclpy_pybind11.RCLError
        if 'failed to initialize rcl' not in str(exc):
            raise
        explained = explain_ros_arguments_error(str(exc))
        print(f'{name}: refusing to start: {explained}', file=sys.stderr)
        return False
    return True


def run_node(
    name: str,
    factory: Callable,
    refused: tuple,
    args=None,
    on_shutdown: Callable | None = None,
    schema: Schema | None = None,
    executor=None,
) -> int:
    """rclpy.init, build the node (exit 2 with the reason if it refuses), spin, clean up.

    ``--describe-parameters`` prints the schema and exits without starting
    (``--describe-parameters=yaml``: a parameter file of the defaults).
    SIGINT and SIGTERM both end the spin cleanly, then ``on_shutdown`` runs
    (which puts a valve safe)."""
    argv = list(sys.argv[1:] if args is None else args)
    for a in argv:
        if a.startswith('--describe-parameters') and schema is not None:
            print(schema.defaults_yaml() if a.endswith('=yaml') else schema.listing())
            return 0
    if not ros_init(name, args):
        return 2
    try:
        node = factory()
    except (
        SchemaError,
        rclpy.exceptions.InvalidParameterTypeException,
        rclpy.exceptions.InvalidParameterValueException,
        *refused,
    ) as exc:
        print(f'{name}: refusing to start: {exc}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    # Everything built at start-up is permanent: move it out of the collector's
    # reach, so that a full collection cannot stall the loop for tens of ms.
    gc.collect()
    gc.freeze()
    if executor is None:
        executor = rclpy.get_global_executor()  # what rclpy.spin uses
    try:
        executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    except Exception:
        # a callback that was running when SIGINT/SIGTERM shut the context down
        # fails to publish: that is the shutdown, not an error to print
        if rclpy.ok():
            raise
    finally:
        # a second signal during the clean-up must not cut it short
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        if on_shutdown:
            on_shutdown(node)
        release(node, executor)
        rclpy.try_shutdown()
    return 0


def spin_once(spinner, timeout_sec: float) -> None:
    """One turn of ``spinner`` (an executor, or a node for rclpy.spin_once) that
    ends in ExternalShutdownException, as rclpy.spin does, when SIGINT/SIGTERM has
    taken the context down: between two turns, or during one (the next turn then
    fails to create its wait timer with an RCLError, "the given context is not
    valid", which is the shutdown, not an error; rclcpp#1066 is the same race)."""
    if not rclpy.ok():
        raise rclpy.executors.ExternalShutdownException()
    try:
        if isinstance(spinner, rclpy.executors.Executor):
            spinner.spin_once(timeout_sec=timeout_sec)
        else:
            rclpy.spin_once(spinner, timeout_sec=timeout_sec)
    except rclpy.executors.ExternalShutdownException:
        raise
    except Exception:
        if rclpy.ok():
            raise
        raise rclpy.executors.ExternalShutdownException() from None


def release(node, executor=None) -> None:
    """Destroy the node and everything of it, so that its DDS participant goes now.

    Whatever still holds the node's handle keeps the participant: here the
    waitables (action servers and clients), which rclpy's destroy_node leaves
    (the side nodes of the sample paths go with their paths: sample_path); the
    executor is shut down first so that no wait of it still holds an entity.
    A participant left alive outlives the interpreter and is deleted by Fast
    DDS's static destructor at exit, where a discovery callback from a node
    exiting at the same time deadlocks it: the process spins a core for ever,
    deaf to signals (Fast DDS 2.14, DomainParticipantImpl::disable waiting in
    set_listener for that callback; 1 exit in 15 here when a graph is stopped
    at once)."""
    if executor is not None:
        executor.shutdown(timeout_sec=1.0)
    for waitable in list(node.waitables):
        destroy = getattr(waitable, 'destroy', None)
        if destroy is not None:
            destroy()
    node.destroy_node()
