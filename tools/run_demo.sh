#!/usr/bin/env bash
# Runs the demo headless (RVIZ=1 also opens rviz): DURATION seconds, report and picture in OUTPUT;
# BOXES=links filters with one box per link, BOXES=robot with the robot's AABB, instead of the exact shapes.
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/ros_env.sh
output="${OUTPUT:-$PWD/demo_output}"
log="$PWD/build/demo_launch.log"
rviz=false
[ "${RVIZ:-0}" = 1 ] && rviz=true
rm -f "$output/report.json"
echo "[demo] ${DURATION:-20} s of simulated lidar on the walking hexapod, boxes: ${BOXES:-shapes} (nodes' output: $log)"
if ! roslaunch aabb_body_filter demo.launch duration:="${DURATION:-20}" output_dir:="$output" rviz:="$rviz" \
    boxes:="${BOXES:-shapes}" \
    >"$log" 2>&1; then
  tail -n 30 "$log" >&2
  echo "[demo] roslaunch failed: see $log" >&2
  exit 1
fi
if [ ! -f "$output/report.json" ]; then
  echo "[demo] no report was written: see $log" >&2
  exit 1
fi
cat "$output/report.txt"
