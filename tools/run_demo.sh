#!/usr/bin/env bash
# Runs the demo headless (RVIZ=1 also opens rviz): DURATION seconds, report and picture in OUTPUT.
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/ros_env.sh
output="${OUTPUT:-$PWD/demo_output}"
rviz=false
[ "${RVIZ:-0}" = 1 ] && rviz=true
echo "[demo] ${DURATION:-20} s of simulated lidar on the walking hexapod; report and picture in $output"
roslaunch --screen aabb_body_filter demo.launch duration:="${DURATION:-20}" output_dir:="$output" rviz:="$rviz" \
  2>&1 | grep -vE '^\s*$|^\.\.\. logging|^started roslaunch|^process\[|^setting /run_id|^ROS_MASTER_URI|^SUMMARY|^=+$|^PARAMETERS|^ \* /|^NODES|^    [a-z_]+ \(|^  /$|^auto-starting|^started core service|^core service|^\[[a-z_/]+-[0-9]+\] (process has finished|killing|escalating)|^shutting down|^\.\.\. shutting|^done$'
test -f "$output/report.json"
