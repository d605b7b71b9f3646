#!/usr/bin/env bash
# Ubuntu 20.04's toolchain for the core and its bindings: CMake 3.16.3, pybind11 2.4.3 (its own
# headers, as a pip install of 2.4 gives them: no CMake package; Debian's pybind11 package is hidden
# from this build) and Python 3.8 (the machine's pyenv build) with numpy 1.17.5 from PyPI.
# Configures and builds the core-only build (cmake/core_only) with them, checks that it used those
# versions, and runs the pure pytest suite against it under Python 3.8.
# Without PyPI in reach or without a Python 3.8 (a bootstrapped root) it is skipped, saying so and
# claiming nothing; once it has them, any version it does not get fails it.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build/compat
want_cmake=3.16.3 want_pybind11=2.4.3 want_numpy=1.17.5
fail() { echo "check_compat: FAILED: $*"; exit 1; }
python=$(ls -d "$HOME"/.pyenv/versions/3.8.*/bin/python3.8 2>/dev/null | sort -V | tail -1 || true)
if [ -z "$python" ]; then
  echo "check_compat: SKIPPED: no Python 3.8 here (~/.pyenv/versions/3.8.*): Ubuntu 20.04's toolchain not checked"
  exit 0
fi
rm -rf "$dir"
mkdir -p "$dir"
venv=$PWD/$dir/venv
"$python" -m venv "$venv"
# PyPI out of reach (an offline machine, a bootstrapped root): nothing to check with, said loudly.
if ! "$venv/bin/python" -m pip download -q --no-deps -d "$dir/probe" "cmake==$want_cmake.post1" >"$dir/pip.log" 2>&1; then
  echo "check_compat: SKIPPED: PyPI is out of reach from here (see $dir/pip.log)"
  exit 0
fi
"$venv/bin/python" -m pip install -q "cmake==$want_cmake.post1" "pybind11==$want_pybind11" "numpy==$want_numpy" \
  pytest hypothesis pyyaml >>"$dir/pip.log" 2>&1 || { tail -20 "$dir/pip.log"; fail "cannot install the pinned versions"; }

cmake_version=$("$venv/bin/cmake" --version | head -1 | awk '{print $3}')
python_version=$("$venv/bin/python" -c 'import platform; print(platform.python_version())')
headers=$("$venv/bin/python" -c 'import pybind11; print(pybind11.get_include())')
header_version=$(awk '/#define PYBIND11_VERSION_(MAJOR|MINOR|PATCH) /{v = v (v ? "." : "") $3} END {print v}' \
  "$headers/pybind11/detail/common.h")
[ "$cmake_version" = "$want_cmake" ] || fail "CMake is $cmake_version, not $want_cmake"
[ "$header_version" = "$want_pybind11" ] || fail "pybind11's headers in $headers are $header_version, not $want_pybind11"
case "$python_version" in 3.8.*) ;; *) fail "Python is $python_version, not 3.8";; esac
echo "check_compat: CMake $cmake_version, pybind11 $header_version ($headers), Python $python_version," \
  "numpy $("$venv/bin/python" -c 'import numpy; print(numpy.__version__)'), $(g++ --version | head -1)"

"$venv/bin/cmake" -S cmake/core_only -B "$dir/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_DISABLE_FIND_PACKAGE_pybind11=ON \
  -DPYTHON_EXECUTABLE="$venv/bin/python" >"$dir/configure.log" 2>&1 || { cat "$dir/configure.log"; fail "configure"; }
grep -q "pybind11 headers from pip: $headers " "$dir/configure.log" ||
  { cat "$dir/configure.log"; fail "the build did not use pybind11's headers from $headers"; }
"$venv/bin/cmake" --build "$dir/build" -- -j2 >"$dir/build.log" 2>&1 || { tail -40 "$dir/build.log"; fail "build"; }
grep -q -- "-isystem $headers" "$dir/build/python/CMakeFiles/_core.dir/flags.make" ||
  fail "_core was not compiled against $headers"
# The package's pure Python modules beside the module just built, as catkin's devel space does it.
pkg=$dir/build/python/aabb_body_filter
cat >"$pkg/__init__.py" <<PY
__path__.append("$PWD/src/aabb_body_filter")
exec(open("$PWD/src/aabb_body_filter/__init__.py").read())
PY
PYTHONPATH="$PWD/$dir/build/python" "$venv/bin/python" -c \
  'import sys; from aabb_body_filter import _core; assert sys.version_info[:2] == (3, 8); print("check_compat: _core imported under Python", sys.version.split()[0], "from", _core.__file__)'
tests=(test_aabb_geometry test_body_shapes test_ray_test test_core_bad_input test_core_scan test_demo_score test_filter_session test_link_boxes
       test_fuzz test_params test_raycast test_urdf_meshes)
tests+=(test_core_crop test_core_properties)
files=()
for t in "${tests[@]}"; do files+=("tests/$t.py"); done
PYTHONPATH="$PWD/$dir/build/python" "$venv/bin/python" -m pytest -q -p no:cacheprovider "${files[@]}" 2>&1 | tail -5
exit "${PIPESTATUS[0]}"
