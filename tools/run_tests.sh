#!/usr/bin/env bash
# Runs every test: the core's own tests (gtest), pytest (pure Python and the bindings, no roscore),
# the core's tests again under
# ASan + UBSan, the core with Ubuntu 20.04's toolchain (tools/check_compat.sh), the install space
# (tools/check_install.sh), then each rostest.
# Exits non-zero when any test fails.
set -uo pipefail
cd "$(dirname "$0")/.."
# shellcheck disable=SC1091
source tools/ros_env.sh
mkdir -p build/test_results

# rviz needs a display: a virtual one unless there is one already.
xvfb_pid=""
if [ -z "${DISPLAY:-}" ]; then
  rm -f build/test_results/xvfb.display
  # rviz (OGRE) renders through GLX: ask for it explicitly
  Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp +extension GLX 3>build/test_results/xvfb.display \
    >build/test_results/xvfb.log 2>&1 &
  xvfb_pid=$!
  trap '[ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null' EXIT
  for _ in $(seq 50); do [ -s build/test_results/xvfb.display ] && break; sleep 0.1; done
  export DISPLAY=":$(cat build/test_results/xvfb.display)"
  echo "Xvfb on $DISPLAY"
fi

status=0
echo "=== catkin_lint (errors fail) ==="
catkin_lint -W1 . 2>&1 | grep -v "is executable but not installed" || true
catkin_lint -W0 -q . >/dev/null 2>&1 || { echo "FAILED: catkin_lint"; status=1; }

echo "=== the core's tests (gtest) ==="
{ make -C build -j"$(nproc)" core_tests >build/test_results/core_tests.build.log 2>&1 &&
  build/devel/lib/aabb_body_filter/core_tests --gtest_output=xml:build/test_results/core_tests.xml; } ||
  { tail -20 build/test_results/core_tests.build.log; echo "FAILED: core tests"; status=1; }

echo "=== pytest ==="
/usr/bin/python3 -m pytest -q -p no:cacheprovider --junitxml=build/test_results/pytest.xml tests || status=1

echo "=== the core's tests under AddressSanitizer + UndefinedBehaviorSanitizer ==="
bash tools/run_sanitizers.sh || { echo "FAILED: sanitizers"; status=1; }

echo "=== the core and its bindings with Ubuntu 20.04's CMake 3.16, pybind11 2.4 and Python 3.8 ==="
bash tools/check_compat.sh || { echo "FAILED: compatibility check"; status=1; }

echo "=== the install space alone (catkin_make install in a fresh workspace) ==="
bash tools/check_install.sh || { echo "FAILED: install space"; status=1; }

for test_file in tests/*.test; do
  echo "=== rostest $(basename "$test_file") ==="
  rostest "$test_file" || { echo "FAILED: rostest $test_file"; status=1; }
done

if [ "$status" = 0 ]; then echo "ALL TESTS PASSED"; else echo "SOME TESTS FAILED"; fi
exit "$status"
