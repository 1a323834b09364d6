"""One parameter schema per node (generate_parameter_library's idea), no rclpy.

A ``Schema`` lists a node's parameters once: name, type, unit, default,
range or choices, description, read-only. The same list drives

- declaration (``pam_common.node.declare``: descriptors with ranges),
- validation as a whole (``Schema.validate``): unknown names are refused,
  naming the nearest valid one; types, ranges and choices are checked, with
  what is accepted in the message;
- the listing a node prints without starting (``--describe-parameters``)
  and the README's parameter tables (``scripts/param_docs.py``),
- a YAML file of the defaults (``Schema.defaults_yaml``).

Names are ROS dotted names ('proposed.kp'); ``flatten``/``unflatten``
convert to and from the nested YAML form.
"""

from __future__ import annotations

import difflib
import math
import re
from dataclasses import dataclass
from typing import Any, Iterable, Mapping

import yaml

# the parameters every rclpy node has
STANDARD_PARAMETERS = ('use_sim_time', 'start_type_description_service')

REQUIRED = object()  # a default that says: no default, the value must be given
ABSENT = None  # an optional parameter that may be left out


class SchemaError(ValueError):
    """A parameter value or name that a schema refuses, with the reason."""


@dataclass(frozen=True)
class Param:
    name: str
    type: type  # float, int, bool, str, or list (of float)
    default: Any = REQUIRED
    unit: str = ''
    description: str = ''
    low: float | None = None  # inclusive range for numbers (and list entries)
    high: float | None = None
    choices: tuple = ()
    read_only: bool = True
    min_len: int = 0  # lists
    item: type = float  # lists: float or str entries

    @property
    def required(self) -> bool:
        return self.default is REQUIRED

    def range_text(self) -> str:
        if self.choices:
            return ' | '.join(repr(c) for c in self.choices)
        if self.low is None and self.high is None:
            return ''
        lo = '-inf' if self.low is None else f'{self.low:g}'
        hi = 'inf' if self.high is None else f'{self.high:g}'
        return f'[{lo}, {hi}]'

    def check(self, value, where: str = '') -> Any:
        """The value, converted to the parameter's type; SchemaError if refused."""
        label = f'{where}{self.name}'
        unit = f' {self.unit}' if self.unit not in ('', '1') else ''  # '1': dimensionless
        if self.type is bool:
            if not isinstance(value, bool):
                raise SchemaError(f'{label} must be true or false, got {value!r}')
            return value
        if self.type is str:
            if not isinstance(value, str):
                raise SchemaError(f'{label} must be a string, got {value!r}')
            if self.choices and value not in self.choices:
                raise SchemaError(f'{label} {value!r} is not one of {list(self.choices)}')
            return value
        if self.type is list:
            if not isinstance(value, (list, tuple)) or len(value) < self.min_len:
                items = 'strings' if self.item is str else 'numbers'
                raise SchemaError(
                    f'{label} must be a list of at least {self.min_len} {items}'
                    f'{f" [{self.unit}]" if self.unit else ""}, got {value!r}'
                )
            if self.item is str:
                bad = [v for v in value if not isinstance(v, str)]
                if bad:
                    raise SchemaError(f'{label} must be a list of strings, got {value!r}')
                return list(value)
            return [self._number(v, f'{label}[{i}]', unit) for i, v in enumerate(value)]
        number = self._number(value, label, unit)
        if self.type is int:
            if number != int(number):
                raise SchemaError(f'{label} must be a whole number, got {value!r}')
            return int(number)
        return number

    def _number(self, value, label: str, unit: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise SchemaError(
                f'{label} must be a number{f" [{self.unit}]" if self.unit else ""}, got {value!r}'
            )
        value = float(value)
        lo = -math.inf if self.low is None else self.low
        hi = math.inf if self.high is None else self.high
        if not math.isfinite(value) or not lo <= value <= hi:
            raise SchemaError(
                f'{label} = {value!r}{unit} is outside {self.range_text()}{unit}'
                f'{f" ({self.description})" if self.description else ""}'
            )
        return value


class Schema:
    """The parameters of one node. ``free_prefixes`` are sub-trees taken as they
    come (e.g. a controller file's provenance record)."""

    def __init__(self, node: str, params: Iterable[Param], free_prefixes: tuple = ()):
        self.node = node
        self.params = tuple(params)
        self.by_name = {p.name: p for p in self.params}
        if len(self.by_name) != len(self.params):
            raise ValueError(f'schema {node}: duplicate parameter names')
        self.free_prefixes = tuple(free_prefixes)

    def __iter__(self):
        return iter(self.params)

    def __contains__(self, name: str) -> bool:
        return name in self.by_name

    def __getitem__(self, name: str) -> Param:
        return self.by_name[name]

    def is_free(self, name: str) -> bool:
        return name.startswith(self.free_prefixes) if self.free_prefixes else False

    def unknown(self, names: Iterable[str], allowed: Iterable[str] = ()) -> list[str]:
        extra = set(allowed)
        return sorted(
            n for n in names if n not in self.by_name and n not in extra and not self.is_free(n)
        )

    def unknown_message(self, names: list[str], where: str = '') -> str:
        parts = []
        for name in names:
            # rclpy's own parameters are candidates too: 'use_sim_tme' means use_sim_time
            candidates = list(self.by_name) + list(STANDARD_PARAMETERS)
            near = difflib.get_close_matches(name, candidates, n=1, cutoff=0.5)
            parts.append(f'{name!r}' + (f' (did you mean {near[0]!r}?)' if near else ''))
        return (
            f'{where}unknown parameter{"s" if len(names) > 1 else ""} of {self.node}: '
            f'{", ".join(parts)}; `{self.node} --describe-parameters` lists the accepted ones'
        )

    def validate(
        self, values: Mapping[str, Any], where: str = '', ignore: Iterable[str] = ()
    ) -> dict:
        """Check a flat mapping as a whole; return every parameter (defaults filled,
        optional absent ones as None). ``ignore``: names accepted and dropped."""
        ignore = set(ignore)
        bad = self.unknown(values, ignore)
        if bad:
            raise SchemaError(self.unknown_message(bad, where))
        out = {}
        for p in self.params:
            if p.name in values and values[p.name] is not None:
                out[p.name] = p.check(values[p.name], where)
            elif p.required:
                raise SchemaError(
                    f'{where}missing parameter {p.name!r} of {self.node}'
                    f'{f" [{p.unit}]" if p.unit else ""}: {p.description}'
                )
            else:
                out[p.name] = p.default
        for name, value in values.items():
            if self.is_free(name):
                out[name] = value
        return out

    # --- documentation ---
    def listing(self) -> str:
        """A plain-text table: name, type, default, unit, range, access, description."""
        rows = [('name', 'type', 'default', 'unit', 'range', 'access', 'description')]
        for p in self.params:
            rows.append(
                (
                    p.name,
                    p.type.__name__,
                    _default_text(p),
                    p.unit,
                    p.range_text(),
                    'read-only' if p.read_only else 'dynamic',
                    p.description,
                )
            )
        widths = [max(len(r[i]) for r in rows) for i in range(6)]
        lines = [f'parameters of {self.node}:']
        for r in rows:
            lines.append('  ' + '  '.join(r[i].ljust(widths[i]) for i in range(6)) + '  ' + r[6])
        return '\n'.join(lines)

    def markdown(self) -> str:
        lines = [
            '| parameter | type | default | unit | range | description |',
            '|---|---|---|---|---|---|',
        ]
        for p in self.params:
            access = '' if p.read_only else ' (dynamic)'
            # a '|' in a cell (|e|, a choice 'a' | 'b') would end it
            choices, description = (t.replace('|', '\\|') for t in (p.range_text(), p.description))
            lines.append(
                f'| `{p.name}` | {p.type.__name__} | {_default_text(p)} | {p.unit} | '
                f'{choices} | {description}{access} |'
            )
        return '\n'.join(lines)

    def defaults_yaml(self) -> str:
        """A parameter file with every default (``node: ros__parameters:``)."""
        flat = {p.name: p.default for p in self.params if not p.required and p.default is not None}
        return yaml.safe_dump({self.node: {'ros__parameters': unflatten(flat)}}, sort_keys=False)


def _default_text(p: Param) -> str:
    if p.required:
        return '(required)'
    if p.default is None:
        return '(optional)'
    if p.type is str:
        return repr(p.default)
    if p.type is list:
        fmt = (lambda v: repr(v)) if p.item is str else (lambda v: f'{v:g}')
        return (
            '[' + ', '.join(fmt(v) for v in p.default) + ']'
            if len(p.default) <= 4
            else f'[{len(p.default)} values]'
        )
    return (
        f'{p.default:g}'
        if p.type is float
        else str(p.default).lower()
        if p.type is bool
        else str(p.default)
    )


def unflatten(flat: Mapping[str, object]) -> dict:
    """ROS dotted parameter names ('tables.cpv_gain') to the nested YAML form."""
    out: dict = {}
    for key, value in flat.items():
        node = out
        *parents, leaf = key.split('.')
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = list(value) if isinstance(value, tuple) else value
    return out


def flatten(nested: Mapping, prefix: str = '') -> dict:
    out = {}
    for key, value in nested.items():
        name = f'{prefix}{key}'
        if isinstance(value, Mapping):
            out.update(flatten(value, name + '.'))
        else:
            out[name] = value
    return out


class ParameterFileLoader(yaml.SafeLoader):
    """yaml.SafeLoader that reads numbers as ROS 2 reads a parameter file.

    PyYAML follows YAML 1.1, where a float needs a dot: ``1e-4`` and ``5E3`` load
    as strings. rcl's parameter-file parser (rcl_yaml_param_parser, what
    ``--params-file`` uses) takes them as doubles, so a file that a node accepts
    from ``--params-file`` must not be refused when it comes as ``config_file``.
    """


ParameterFileLoader.add_implicit_resolver(
    'tag:yaml.org,2002:float',
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list('-+0123456789.'),
)


def load_parameter_yaml(text: str):
    """A parameter file's YAML document, numbers read as ROS 2 reads them."""
    return yaml.load(text, Loader=ParameterFileLoader)  # noqa: S506 (a SafeLoader)


def read_parameter_file(path, node: str) -> dict:
    """The flat ``ros__parameters`` of ``node`` in a parameter file; SchemaError if absent."""
    from pathlib import Path

    path = Path(path)
    try:
        doc = load_parameter_yaml(path.read_text())
    except (OSError, yaml.YAMLError) as exc:
        raise SchemaError(f'cannot read parameter file {path}: {exc}') from exc
    try:
        params = doc[node]['ros__parameters']
    except (TypeError, KeyError):
        raise SchemaError(f'{path}: expected "{node}: ros__parameters:"') from None
    if not isinstance(params, Mapping):
        raise SchemaError(f'{path}: "{node}: ros__parameters:" must be a mapping')
    return flatten(params)
