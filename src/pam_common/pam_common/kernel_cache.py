"""numba's on-disk cache, keyed on every PAM kernel source (no rclpy, no numba import).

numba keys a cached kernel on its own source file only, so a kernel that
calls kernels of another file (the offline closed loop calls pam_sim's plant
and pam_controller's control law) would keep running stale code after those
change. The packages that hold kernels (pam_sim, pam_controller,
pam_experiments) call ``configure()`` first thing in their ``__init__``:
the cache directory is then a hash of every kernel package's sources,
found without importing them. Packages without kernels do not call it.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
from pathlib import Path

KERNEL_PACKAGES = (
    'pam_common',
    'pam_sim',
    'pam_controller',
    'pam_driver',
    'pam_emulator',
    'pam_experiments',
)


def cache_dir() -> str:
    digest = hashlib.sha256()
    for name in KERNEL_PACKAGES:
        spec = importlib.util.find_spec(name)
        if spec is None or not spec.submodule_search_locations:
            continue
        for folder in spec.submodule_search_locations:
            for f in sorted(Path(folder).rglob('*.py')):
                digest.update(f.read_bytes())
    base = Path(os.environ.get('XDG_CACHE_HOME', Path.home() / '.cache')) / 'pam_numba'
    return str(base / digest.hexdigest()[:16])


def configure() -> None:
    """Set NUMBA_CACHE_DIR (a user's own setting wins). numba reads it when it is first
    imported, so a script that imported numba before a PAM package would otherwise
    keep numba's per-file cache, and with it stale plant kernels in the closed loop:
    then numba's configuration is read again (the kernels are compiled after this)."""
    if 'NUMBA_CACHE_DIR' not in os.environ:
        os.environ['NUMBA_CACHE_DIR'] = cache_dir()
        if 'numba' in sys.modules:
            from numba.core import config

            config.reload_config()
