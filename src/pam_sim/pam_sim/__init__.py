"""pam_sim: the paper's PAM rig model as a library, and sim_node.

numba caches a compiled kernel keyed on its own source file only, so a kernel
that calls kernels of another file (the offline closed loop calls pam_sim's
plant and pam_controller's control law) would keep running stale code after
those change. The cache directory is therefore keyed on a hash of every
kernel source; this runs before numba is first imported.
"""
import hashlib
import importlib.util
import os
from pathlib import Path


def _kernel_cache_dir() -> str:
    here = Path(__file__).parent
    files = sorted(here.glob('*.py'))
    spec = importlib.util.find_spec('pam_controller')
    if spec is not None and spec.origin:
        files += sorted(Path(spec.origin).parent.glob('*.py'))
    digest = hashlib.sha256()
    for f in files:
        if f.is_file():
            digest.update(f.read_bytes())
    base = Path(os.environ.get('XDG_CACHE_HOME', Path.home() / '.cache')) / 'pam_numba'
    return str(base / digest.hexdigest()[:16])


os.environ.setdefault('NUMBA_CACHE_DIR', _kernel_cache_dir())
