#!/usr/bin/env bash
# Renders the README's pictures from one demo run: docs/demo.png (demo_report's picture) and
# docs/rviz_demo.png (rviz/demo.rviz in rviz under Xvfb, a screenshot while the clouds come in).
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/ros_env.sh
out="$PWD/build/pictures"
mkdir -p "$out"
rm -f "$out/report.json" "$out/demo.png"
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp +extension GLX 3>"$out/xvfb.display" >"$out/xvfb.log" 2>&1 &
xvfb_pid=$!
launch_pid=""
trap 'kill $launch_pid $xvfb_pid 2>/dev/null || true' EXIT
for _ in $(seq 50); do [ -s "$out/xvfb.display" ] && break; sleep 0.1; done
export DISPLAY=":$(cat "$out/xvfb.display")"
echo "[pictures] a ${DURATION:-20} s demo with rviz on $DISPLAY (output: $out/launch.log)"
roslaunch aabb_body_filter demo.launch duration:="${DURATION:-20}" output_dir:="$out" rviz:=true \
  >"$out/launch.log" 2>&1 &
launch_pid=$!
# the screenshot once filtered clouds have come for a while (rviz shows the last ones)
timeout 120 bash -c 'until rostopic echo -n 1 --noarr /lidar/points_filtered >/dev/null 2>&1; do sleep 1; done'
sleep 10
xwd -root -silent | convert xwd:- png24:docs/rviz_demo.png
wait "$launch_pid"
launch_pid=""
[ -f "$out/demo.png" ] || { echo "[pictures] the demo wrote no picture: see $out/launch.log" >&2; exit 1; }
cp "$out/demo.png" docs/demo.png
echo "[pictures] docs/demo.png and docs/rviz_demo.png written"
