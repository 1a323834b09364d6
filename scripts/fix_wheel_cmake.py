#!/usr/bin/env python3
"""Repair the include paths that the ROS 2 Jazzy PyPI wheels export to CMake.

The wheels are built in a manylinux container whose interpreter lives in
/opt/python/cp311-cp311. Their exported CMake targets
(share/<pkg>/cmake/export_<pkg>__rosidl_generator_pyExport.cmake) name that
interpreter's Python and numpy include directories, which do not exist here,
so any ament_cmake interface package (pam_msgs) fails to configure against
them. This script points those two paths at the interpreter of the venv.

It is strict on purpose: if the wheels change (a new path appears, the files
move, the count changes), it stops with an error instead of half-patching, so
that a silent wheel upgrade cannot leave a workspace that builds by accident.

Usage: fix_wheel_cmake.py PREFIX        (PREFIX = the venv)
       fix_wheel_cmake.py --check PREFIX (verify only; exit 1 if not repaired)
"""

import argparse
import re
import sys
import sysconfig
from pathlib import Path

BUILD_PREFIX = '/opt/python/cp311-cp311'
# The only two paths under BUILD_PREFIX that the wheels are known to export.
KNOWN_PATHS = {
    f'{BUILD_PREFIX}/include/python3.11': 'python',
    f'{BUILD_PREFIX}/lib/python3.11/site-packages/numpy/_core/include': 'numpy',
}
# Files known to carry them (ros-jazzy-common-interfaces 5.3.6 and its deps).
FILE_GLOB = 'share/*/cmake/*.cmake'
EXPECTED_MIN_FILES = 10
PATH_RE = re.compile(re.escape(BUILD_PREFIX) + r'[^;"\s)]*')


def local_paths() -> dict:
    try:
        import numpy
    except ImportError as exc:  # pragma: no cover - numpy is in requirements
        sys.exit(f'fix_wheel_cmake: numpy is not importable ({exc}); install requirements first')
    python_inc = Path(sysconfig.get_paths()['include'])
    numpy_inc = Path(numpy.get_include())
    for name, path in (('python', python_inc), ('numpy', numpy_inc)):
        if not path.is_dir():
            sys.exit(f'fix_wheel_cmake: the local {name} include dir {path} does not exist')
    return {'python': str(python_inc), 'numpy': str(numpy_inc)}


def scan(prefix: Path):
    """Return {file: set(build-prefix paths found)} for all exported cmake files."""
    found = {}
    for f in sorted(prefix.glob(FILE_GLOB)):
        text = f.read_text(errors='replace')
        paths = set(PATH_RE.findall(text))
        if paths:
            found[f] = paths
    return found


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('prefix', type=Path, help='the venv that holds the ROS wheels')
    ap.add_argument('--check', action='store_true', help='verify only, change nothing')
    args = ap.parse_args()
    prefix = args.prefix.resolve()
    local = local_paths()

    found = scan(prefix)
    unknown = {p for paths in found.values() for p in paths} - set(KNOWN_PATHS)
    if unknown:
        print(
            'fix_wheel_cmake: the wheels export build-container paths this script does not know:',
            *sorted(unknown),
            'Inspect them and extend KNOWN_PATHS.',
            sep='\n  ',
            file=sys.stderr,
        )
        return 2

    # Files already repaired carry the local paths in the exported target.
    marker = 'INTERFACE_INCLUDE_DIRECTORIES "' + local['python'] + ';' + local['numpy'] + '"'
    repaired = [f for f in prefix.glob(FILE_GLOB) if marker in f.read_text(errors='replace')]

    if args.check:
        if found:
            print(
                f'fix_wheel_cmake: {len(found)} files still name {BUILD_PREFIX}', file=sys.stderr
            )
            return 1
        if len(repaired) < EXPECTED_MIN_FILES:
            print(
                f'fix_wheel_cmake: only {len(repaired)} repaired files found, expected at least '
                f'{EXPECTED_MIN_FILES}: the wheels changed',
                file=sys.stderr,
            )
            return 1
        print(f'fix_wheel_cmake: ok, {len(repaired)} exported targets point at {local["python"]}')
        return 0

    total = len(found) + len(repaired)
    if total < EXPECTED_MIN_FILES:
        print(
            f'fix_wheel_cmake: found {total} exported python targets under {prefix}, expected at '
            f'least {EXPECTED_MIN_FILES}; are the ROS wheels installed in this prefix?',
            file=sys.stderr,
        )
        return 2
    for f in found:
        text = f.read_text()
        for build_path, kind in KNOWN_PATHS.items():
            text = text.replace(build_path, local[kind])
        f.write_text(text)
    left = scan(prefix)
    if left:
        print(
            f'fix_wheel_cmake: {len(left)} files still name {BUILD_PREFIX} after the repair',
            file=sys.stderr,
        )
        return 2
    print(f'fix_wheel_cmake: repaired {len(found)} files ({len(repaired)} were already repaired)')
    return 0


if __name__ == '__main__':
    sys.exit(main())
