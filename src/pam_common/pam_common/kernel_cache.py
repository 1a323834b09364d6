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
import shutil
import sys
import time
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


# Every change of a kernel package's sources makes a new cache (about 3 MB): the
# ones unused for a while beyond the most recent few are removed, so that a
# developer's cache does not grow for ever. A cache in use by a process of an
# older checkout is younger than the age limit, and stays.
KEEP_CACHES = 8
KEEP_DAYS = 7.0


def prune(current: str, keep: int = KEEP_CACHES, days: float = KEEP_DAYS) -> list[str]:
    """Mark ``current`` used now, and remove the sibling caches that are neither
    among the ``keep`` most recently used nor used within ``days``. Returns the
    removed paths."""
    here = Path(current)
    here.mkdir(parents=True, exist_ok=True)
    os.utime(here)
    siblings = sorted(
        (p for p in here.parent.iterdir() if p.is_dir()),
        key=lambda p: p.stat().st_mtime,
        reverse=True,
    )
    limit = time.time() - days * 86400.0
    removed = []
    for old in siblings[keep:]:
        if old != here and old.stat().st_mtime < limit:
            shutil.rmtree(old, ignore_errors=True)
            removed.append(str(old))
    return removed


def configure() -> None:
    """Set NUMBA_CACHE_DIR (a user's own setting wins). numba reads it when it is first
    imported, so a script that imported numba before a PAM package would otherwise
    keep numba's per-file cache, and with it stale plant kernels in the closed loop:
    then numba's configuration is read again (the kernels are compiled after this)."""
    if 'NUMBA_CACHE_DIR' not in os.environ:
        os.environ['NUMBA_CACHE_DIR'] = cache_dir()
        try:
            prune(os.environ['NUMBA_CACHE_DIR'])
        except OSError:
            pass  # a read-only or shared home: numba reports what it cannot write itself
        if 'numba' in sys.modules:
            from numba.core import config

            config.reload_config()
