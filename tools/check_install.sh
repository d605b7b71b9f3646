#!/usr/bin/env bash
# The install space works on its own: builds the package in a fresh catkin workspace, runs
# `catkin_make install`, moves src/, build/ and devel/ away, and then, from install/setup.bash
# alone: imports the bindings and messages, finds the exported plugins (and no benchmark plugin),
# and runs aabb_publisher and the nodelet through the installed launch file on a roscore of its own.
set -euo pipefail
cd "$(dirname "$0")/.."
package=$PWD
# Outside the package: `roslaunch aabb_body_filter X.launch` searches the whole package tree for X.
work=$(mktemp -d "${TMPDIR:-/tmp}/aabb_body_filter_install_check.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/ws/src/aabb_body_filter"
git ls-files -z | (cd "$package" && xargs -0 cp --parents -t "$work/ws/src/aabb_body_filter")
cd "$work/ws"
clean_env=(env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME="$work"
           ROS_HOME="$work/ros_home" ROS_IP=127.0.0.1 ROS_MASTER_URI=http://127.0.0.1:11399)
"${clean_env[@]}" catkin_make -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=OFF \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3 -DPython_EXECUTABLE=/usr/bin/python3 \
  install -j2 >"$work/build.log" 2>&1 || { tail -40 "$work/build.log"; exit 1; }
mkdir -p "$work/moved"
mv src build devel "$work/moved/"

"${clean_env[@]}" bash -e -c '
  set +u; source install/setup.bash; set -u
  fail() { echo "check_install: FAILED: $*"; exit 1; }
  /usr/bin/python3 -c "from aabb_body_filter import _core, _tf, _mesh, _body_messages; from aabb_body_filter.msg import AABB, AABBArray; from aabb_body_filter.cfg import BodyFilterConfig, AabbPublisherConfig; print(\"check_install: bindings and messages from\", _core.__file__)"
  share=$(rospack find aabb_body_filter)
  case "$share" in "$PWD"/install/*) ;; *) fail "rospack finds the package at $share, not in the install space";; esac
  rospack plugins --attrib=plugin nodelet | grep -q "^aabb_body_filter $PWD/install/" || fail "nodelet plugin not exported"
  rospack plugins --attrib=plugin rviz | grep -q "^aabb_body_filter $PWD/install/" || fail "rviz plugin not exported"
  [ -f install/lib/libaabb_body_filter_rviz.so ] || fail "rviz display library not installed"
  ! rospack plugins --attrib=plugin nodelet | grep -q bench || fail "a benchmark plugin is exported"
  roscore -p 11399 >roscore.log 2>&1 &
  core=$!
  trap "kill \$core \$launch 2>/dev/null; wait" EXIT
  launch=
  sleep 3
  # a robot of one link: its box needs no transform at all
  echo "<robot name=\"r\"><link name=\"base_link\"><collision><geometry><box size=\"1 1 1\"/></geometry></collision></link></robot>" >robot.urdf
  rosparam set -t robot.urdf robot_description
  roslaunch aabb_body_filter body_filter_nodelet.launch start_manager:=true >launch.log 2>&1 &
  launch=$!
  timeout 30 rostopic echo -n 1 /aabb/header/frame_id | grep -q base_link || { cat launch.log; fail "no AABB from the installed aabb_publisher"; }
  # the manager publishes cloud_out once the nodelet is loaded
  loaded() { rostopic info /cloud_out 2>/dev/null | grep -A1 "^Publishers:" | grep -q aabb_body_filter_manager; }
  for _ in $(seq 30); do loaded && break; sleep 1; done
  loaded || { cat launch.log; fail "the installed nodelet did not load"; }
  echo "check_install: the installed aabb_publisher publishes and the installed nodelet loads"
  kill $(jobs -p) 2>/dev/null || true
'
echo "check_install: install space OK ($work/ws/install)"
