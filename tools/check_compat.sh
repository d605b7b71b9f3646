#!/usr/bin/env bash
# Ubuntu 20.04's toolchain for the core and its bindings: CMake 3.16.3 and pybind11 2.4.3 from PyPI,
# Python 3.8 (the machine's pyenv build) with numpy 1.17.5; without a Python 3.8, CMake 3.16.3 with
# Debian's Python and pybind11.
# Configures and builds the core-only build (cmake/core_only) with them and runs the pure pytest
# suite against it. Without PyPI in reach it is skipped, with a message.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build/compat
python=$(ls -d "$HOME"/.pyenv/versions/3.8.*/bin/python3.8 2>/dev/null | sort -V | tail -1 || true)
rm -rf "$dir"
mkdir -p "$dir"
venv=$PWD/$dir/venv
if [ -n "$python" ]; then
  "$python" -m venv "$venv"
  pins=(cmake==3.16.3.post1 pybind11==2.4.3 numpy==1.17.5 pytest hypothesis pyyaml)
else
  # No Python 3.8 here: CMake 3.16.3 with Debian's Python, numpy and pybind11 (pybind11 2.4 does not
  # build against Python 3.9 and later).
  echo "check_compat: no pyenv Python 3.8 on this machine: CMake 3.16.3 with /usr/bin/python3 and Debian's pybind11"
  /usr/bin/python3 -m venv --system-site-packages "$venv"
  pins=(cmake==3.16.3.post1)
fi
# PyPI out of reach (an offline machine, a bootstrapped root): nothing to check with, said loudly.
if ! "$venv/bin/python" -m pip download -q --no-deps -d "$dir/probe" cmake==3.16.3.post1 >"$dir/pip.log" 2>&1; then
  echo "check_compat: SKIPPED: PyPI is out of reach from here (see $dir/pip.log)"
  exit 0
fi
"$venv/bin/python" -m pip install -q "${pins[@]}" >>"$dir/pip.log" 2>&1 ||
  { echo "check_compat: cannot install ${pins[*]}"; tail -20 "$dir/pip.log"; exit 1; }
echo "check_compat: $("$venv/bin/cmake" --version | head -1), pybind11 $("$venv/bin/python" -c 'import pybind11; print(pybind11.__version__)'), Python $("$venv/bin/python" -c 'import platform; print(platform.python_version())'), numpy $("$venv/bin/python" -c 'import numpy; print(numpy.__version__)'), $(g++ --version | head -1)"
"$venv/bin/cmake" -S cmake/core_only -B "$dir/build" -DCMAKE_BUILD_TYPE=Release \
  -DPYTHON_EXECUTABLE="$venv/bin/python" >"$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; exit 1; }
"$venv/bin/cmake" --build "$dir/build" -- -j2 >"$dir/build.log" 2>&1 || { tail -40 "$dir/build.log"; exit 1; }
# The package's pure Python modules beside the module just built, as catkin's devel space does it.
pkg=$dir/build/python/aabb_body_filter
cat >"$pkg/__init__.py" <<PY
__path__.append("$PWD/src/aabb_body_filter")
exec(open("$PWD/src/aabb_body_filter/__init__.py").read())
PY
tests=(test_aabb_geometry test_core_bad_input test_core_scan test_demo_score test_filter_session test_link_boxes
       test_fuzz test_params test_raycast test_urdf_meshes)
[ -e "$pkg"/_pcl_reference*.so ] && tests+=(test_core_crop test_core_properties)
files=()
for t in "${tests[@]}"; do files+=("tests/$t.py"); done
PYTHONPATH="$PWD/$dir/build/python" "$venv/bin/python" -m pytest -q -p no:cacheprovider "${files[@]}" 2>&1 | tail -5
