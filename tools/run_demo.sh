#!/usr/bin/env bash
# Runs the demo on the simulated robot. Until the hexapod demo lands, it runs the smallest
# end-to-end check: an AABB through a real roscore.
set -eo pipefail
cd "$(dirname "$0")/.."
source tools/ros_env.sh
rostest tests/aabb_topic.test
