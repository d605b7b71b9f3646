#!/usr/bin/env bash
# Builds the core's tests and its Python modules with AddressSanitizer + UndefinedBehaviorSanitizer
# and runs the core's gtest suite and the bindings' tests (crop, scans, FilterSession, parameters,
# fuzzing) against them. Any invalid access or undefined behaviour aborts the run.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck disable=SC1091
source tools/ros_env.sh
dir=build/sanitize
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAABB_SANITIZE=ON \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 -DPython_EXECUTABLE=/usr/bin/python3 \
  >"$dir.configure.log" 2>&1 || { cat "$dir.configure.log"; exit 1; }
make -C "$dir" -j2 _core _core_testing core_tests >"$dir.build.log" 2>&1 || { tail -50 "$dir.build.log"; exit 1; }
ASAN_OPTIONS=abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 "$dir/devel/lib/aabb_body_filter/core_tests"
# Python itself is not instrumented: the runtimes come first; leaks of the interpreter are not ours.
LD_PRELOAD="$(gcc -print-file-name=libasan.so) $(gcc -print-file-name=libubsan.so)" \
ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
PYTHONPATH="$PWD/$dir/devel/lib/python3/dist-packages:${PYTHONPATH:-}" \
  /usr/bin/python3 -m pytest -q -p no:cacheprovider \
  tests/test_core_crop.py tests/test_core_bad_input.py tests/test_core_properties.py tests/test_core_scan.py \
  tests/test_filter_session.py tests/test_params.py tests/test_fuzz.py tests/test_body_shapes.py tests/test_ray_test.py
