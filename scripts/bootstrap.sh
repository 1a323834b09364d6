#!/usr/bin/env bash
# Set up the workspace from nothing, and do nothing when nothing changed:
#   1. .venv with the pinned ROS 2 Jazzy wheels, colcon and the Python deps
#      (redone only when requirements.txt / requirements.lock change);
#   2. the repair of the wheels' exported CMake paths (scripts/fix_wheel_cmake.py);
#   3. the venv made a colcon underlay (.venv/local_setup.*);
#   4. colcon build --symlink-install (redone only when a build-relevant file
#      changed: package manifests, setup files, interface definitions, config,
#      or the list of files; edits to Python sources are live via symlinks).
# Usage: scripts/bootstrap.sh [--force]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
venv="$root/.venv"
python=${PYTHON:-python3}
force=${1:-}

say() { printf '[bootstrap] %s\n' "$*"; }
t0=$(date +%s%N)

# --- 1. virtual environment --------------------------------------------------
req_sha=$( { cat requirements.txt requirements.lock; "$python" -c 'import sys; print(sys.version)'; } | sha256sum | cut -d' ' -f1)
if [ "$force" = "--force" ] || [ ! -x "$venv/bin/python" ] || [ "$(cat "$venv/.pam-requirements.sha256" 2>/dev/null)" != "$req_sha" ]; then
  say "creating $venv from requirements.txt (constraints: requirements.lock)"
  rm -rf "$venv"
  "$python" -m venv "$venv"
  # (this machine's pip.conf names local indexes that may be absent: drop that noise;
  # pip byte-compiles: with PYTHONDONTWRITEBYTECODE=1, as set here, nothing is
  # compiled later and every node start compiled its imports again, 5.4 s against 2 s)
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
      -r requirements.txt -c requirements.lock 2> >(grep -v "^WARNING: Location 'file:" >&2)
  "$venv/bin/python" scripts/fix_wheel_cmake.py "$venv"
  echo "$req_sha" > "$venv/.pam-requirements.sha256"
  rm -f install/.pam-build.sha256
fi
# Verified on every run: a wheel changed under us fails here, loudly.
"$venv/bin/python" scripts/fix_wheel_cmake.py --check "$venv" >/dev/null

# --- 2. the venv as a colcon underlay -----------------------------------------
cat > "$venv/local_setup.sh" <<EOF
# Written by scripts/bootstrap.sh: makes this venv the underlay of the
# workspace (the ROS 2 wheels install their ament index under it).
_pam_venv="$venv"
export VIRTUAL_ENV="\$_pam_venv"
for _pam_var in AMENT_PREFIX_PATH CMAKE_PREFIX_PATH; do
  eval "_pam_val=\\\${\$_pam_var:-}"
  case ":\$_pam_val:" in *":\$_pam_venv:"*) ;; *) export "\$_pam_var=\$_pam_venv\${_pam_val:+:\$_pam_val}";; esac
done
case ":\$PATH:" in *":\$_pam_venv/bin:"*) ;; *) export PATH="\$_pam_venv/bin:\$PATH";; esac
unset _pam_venv _pam_var _pam_val
EOF
for sh in bash zsh; do printf '. "%s/local_setup.sh"\n' "$venv" > "$venv/local_setup.$sh"; done

# --- 3. colcon build ------------------------------------------------------------
build_sha=$( {
    find src config -type f -not -path '*/__pycache__/*' | LC_ALL=C sort
    find src config -type f \( -name package.xml -o -name setup.py -o -name setup.cfg \
        -o -name CMakeLists.txt -o -name '*.msg' -o -name '*.srv' -o -name '*.action' \
        -o -path '*/resource/*' \) | LC_ALL=C sort | xargs cat
    cat "$venv/.pam-requirements.sha256"
  } | sha256sum | cut -d' ' -f1)
if [ "$force" = "--force" ] || [ ! -f install/setup.bash ] || [ "$(cat install/.pam-build.sha256 2>/dev/null)" != "$build_sha" ]; then
  say "colcon build --symlink-install"
  mkdir -p log
  # a file moved or deleted in src/ leaves a dangling symlink in build/ (symlink
  # install), on which setuptools' copy fails: they go first
  if [ -d build ]; then find build -xtype l -delete; fi
  (
    set +u
    # shellcheck disable=SC1091
    . "$venv/local_setup.sh"
    colcon build --symlink-install --event-handlers console_cohesion- summary+ \
        --cmake-args -DBUILD_TESTING=OFF -DPython3_EXECUTABLE="$venv/bin/python" \
        > log/pam-build.out 2>&1 || { cat log/pam-build.out; exit 1; }
  ) || { say "colcon build failed (output above, also in log/pam-build.out)"; exit 1; }
  echo "$build_sha" > install/.pam-build.sha256
fi
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
say "workspace ready in $((ms / 1000)).$(printf '%03d' $((ms % 1000))) s; use it with: source env.sh"
