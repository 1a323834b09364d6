"""Deterministic, distinct values in every field of a ROS message (all types of pam_msgs)."""

import importlib

from pam_msgs.action import MoveTo
from pam_msgs.msg import ControllerState, EncoderSample, PositionTarget, ValveCommand
from pam_msgs.srv import ResetPlant

# every pam_msgs type that can travel on a topic, with a topic name each
TYPES = {
    'EncoderSample': EncoderSample,
    'ValveCommand': ValveCommand,
    'PositionTarget': PositionTarget,
    'ControllerState': ControllerState,
    'MoveTo_Goal': MoveTo.Goal,
    'MoveTo_Result': MoveTo.Result,
    'MoveTo_Feedback': MoveTo.Feedback,
    'ResetPlant_Request': ResetPlant.Request,
    'ResetPlant_Response': ResetPlant.Response,
}


def _msg_class(type_name):
    pkg, name = type_name.split('/')
    return getattr(importlib.import_module(f'{pkg}.msg'), name)


def fill(msg, seed=1):
    """Set every field of msg to a value derived from its position and seed."""
    for k, (name, ftype) in enumerate(msg.get_fields_and_field_types().items()):
        v = seed * 100 + k
        if ftype in ('double', 'float'):
            value = v + 0.25
        elif ftype in ('int64', 'int32', 'int16', 'int8'):
            value = -(v % 100) - 1
        elif ftype in ('uint64', 'uint32', 'uint16'):
            value = v + 7
        elif ftype in ('uint8', 'octet', 'byte'):
            value = (v % 250) + 1
        elif ftype == 'boolean':
            value = bool(v % 2) or True
        elif ftype == 'string':
            value = f'{name}-{v}'
        elif '/' in ftype:
            value = fill(_msg_class(ftype)(), seed + k + 1)
        else:
            raise TypeError(f'no fill for field {name} of type {ftype}')
        setattr(msg, name, value)
    return msg


def differences(a, b, prefix=''):
    """Field paths where a and b differ (recursing into nested messages)."""
    out = []
    for name, ftype in a.get_fields_and_field_types().items():
        va, vb = getattr(a, name), getattr(b, name)
        if '/' in ftype:
            out += differences(va, vb, f'{prefix}{name}.')
        elif va != vb:
            out.append(f'{prefix}{name}: sent {va!r}, received {vb!r}')
    return out
