#!/usr/bin/env bash
# Runs every test: pytest (pure Python and the bindings, no roscore) then each rostest.
# Exits non-zero when any test fails.
set -uo pipefail
cd "$(dirname "$0")/.."
# shellcheck disable=SC1091
source tools/ros_env.sh
mkdir -p build/test_results

status=0
echo "=== pytest ==="
/usr/bin/python3 -m pytest -q -p no:cacheprovider --junitxml=build/test_results/pytest.xml tests || status=1

for test_file in tests/*.test; do
  echo "=== rostest $(basename "$test_file") ==="
  rostest "$test_file" || { echo "FAILED: rostest $test_file"; status=1; }
done

if [ "$status" = 0 ]; then echo "ALL TESTS PASSED"; else echo "SOME TESTS FAILED"; fi
exit "$status"
