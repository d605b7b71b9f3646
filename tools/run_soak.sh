#!/usr/bin/env bash
# Soak: SOAK_SECONDS (default 1800) of the Ouster cloud at 10 Hz through both filters.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck disable=SC1091
source tools/ros_env.sh
out=build/bench/results
mkdir -p "$out"
[ -f "$out/core.json" ] || build/bench/bench_core "$out" >/dev/null
(cd bench && /usr/bin/python3 soak.py ../"$out")
