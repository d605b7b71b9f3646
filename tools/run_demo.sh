#!/usr/bin/env bash
# Runs the demo on the simulated robot. Until the hexapod demo lands, it runs the smallest
# end-to-end check: an AABB through a real roscore.
set -eo pipefail
cd "$(dirname "$0")/.."
source build/devel/setup.bash
export ROS_HOME="$PWD/build/ros_home"
rostest tests/aabb_topic.test
