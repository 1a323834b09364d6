"""numba's on-disk cache across processes: a second start of a host loads every
kernel it compiled the first time, and leaves the cache's indexes as they were."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

HELPER = Path(__file__).parent / 'helpers' / 'warm_host_kernels.py'


def indexes(cache: Path) -> dict:
    return {p: (p.stat().st_size, p.stat().st_mtime_ns) for p in cache.rglob('*.nbi')}


@pytest.mark.graph
def test_a_second_start_of_the_hosts_writes_nothing_to_numbas_cache():
    """A host kernel that takes the law's kernels as arguments never hits numba's
    cache (it keys on dispatcher objects, new in every process): every start
    appended an overload to its index, and a rewrite of that index ended
    sim_node at start-up with "ReferenceError: underlying object has vanished"
    once a few had piled up. Such kernels compile per process; the rest load. (The
    cache the nodes use: warm after the other graph tests, else the first start
    fills it.)"""
    from pam_common.kernel_cache import cache_dir

    env = dict(os.environ)
    env.pop('NUMBA_CACHE_DIR', None)

    def start():
        out = subprocess.run(
            [sys.executable, str(HELPER)], env=env, capture_output=True, text=True, timeout=600
        )
        assert out.returncode == 0 and out.stdout.strip() == 'warm', out.stderr[-3000:]

    start()
    cache = Path(cache_dir())
    first = indexes(cache)
    assert first, 'nothing was cached'
    kernels = {p.name for p in cache.rglob('*.nbc')}
    start()
    assert indexes(cache) == first
    assert {p.name for p in cache.rglob('*.nbc')} == kernels
