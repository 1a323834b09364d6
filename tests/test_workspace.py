"""The install tree holds what the packages declare, startable as `ros2 run` would."""

import ast
import os
import subprocess
import sys

import pytest
from conftest import ROOT, ros2run

PYTHON_PACKAGES = ['pam_sim', 'pam_controller', 'pam_driver']


def declared_executables(package):
    """console_scripts names from the package's setup.py, read without running it."""
    tree = ast.parse((ROOT / 'src' / package / 'setup.py').read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Dict):
            for key, value in zip(node.keys, node.values, strict=False):
                if isinstance(key, ast.Constant) and key.value == 'console_scripts':
                    return [ast.literal_eval(e).split('=')[0].strip() for e in value.elts]
    return []


@pytest.mark.parametrize('package', PYTHON_PACKAGES)
def test_declared_executables_are_installed_where_ros2_run_looks(package):
    libdir = ROOT / 'install' / package / 'lib' / package
    for exe in declared_executables(package):
        path = libdir / exe
        assert path.is_file(), f'{package}: executable {exe} missing from {libdir}'
        assert os.access(path, os.X_OK), f'{path} is not executable'


def test_the_nodes_are_declared():
    assert 'sim_node' in declared_executables('pam_sim')
    assert 'controller_node' in declared_executables('pam_controller')


@pytest.mark.parametrize('package', PYTHON_PACKAGES + ['pam_msgs'])
def test_package_manifest_is_format_3_with_a_valid_maintainer_email(package):
    import re
    import xml.etree.ElementTree as ET

    root = ET.parse(ROOT / 'src' / package / 'package.xml').getroot()
    assert root.get('format') == '3'
    emails = [m.get('email') for m in root.findall('maintainer')]
    assert emails and all(re.fullmatch(r'[^@\s]+@[^@\s]+\.[a-z]{2,}', e) for e in emails)


@pytest.mark.graph
def test_ros2run_reports_an_unknown_executable_with_what_exists():
    out = subprocess.run(ros2run('pam_sim', 'no_such_node'), capture_output=True, text=True)
    assert out.returncode != 0
    assert "no executable 'no_such_node'" in out.stderr and 'sim_node' in out.stderr


@pytest.mark.graph
def test_ros2run_reports_an_unknown_package():
    out = subprocess.run(ros2run('pam_nothing', 'x'), capture_output=True, text=True)
    assert out.returncode != 0 and "package 'pam_nothing' not found" in out.stderr


@pytest.mark.graph
def test_cmake_repair_is_in_place_and_checked():
    out = subprocess.run(
        [sys.executable, str(ROOT / 'scripts/fix_wheel_cmake.py'), '--check', str(ROOT / '.venv')],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 0, out.stderr


@pytest.mark.graph
def test_cmake_repair_refuses_wheels_that_export_an_unknown_build_path(tmp_path):
    cmake = tmp_path / 'share' / 'foo_msgs' / 'cmake'
    cmake.mkdir(parents=True)
    (cmake / 'export_foo.cmake').write_text(
        'INTERFACE_INCLUDE_DIRECTORIES "/opt/python/cp311-cp311/include/python3.12"\n'
    )
    out = subprocess.run(
        [sys.executable, str(ROOT / 'scripts/fix_wheel_cmake.py'), str(tmp_path)],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 2
    assert 'does not know' in out.stderr and 'python3.12' in out.stderr
    assert 'python3.12' in (cmake / 'export_foo.cmake').read_text()  # left untouched


@pytest.mark.graph
def test_cmake_repair_refuses_a_prefix_without_the_wheels(tmp_path):
    out = subprocess.run(
        [sys.executable, str(ROOT / 'scripts/fix_wheel_cmake.py'), str(tmp_path)],
        capture_output=True,
        text=True,
    )
    assert out.returncode == 2 and 'expected at least' in out.stderr
