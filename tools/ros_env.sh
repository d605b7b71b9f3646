# Sourced by the tools: the built package on the ROS paths, logs in build/, and a host name
# that resolves on machines without DNS for their own name.
set +u
# shellcheck disable=SC1091
source "$(dirname "${BASH_SOURCE[0]}")/../build/devel/setup.bash"
set -u
export ROS_HOME="${ROS_HOME:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build/ros_home}"
export ROS_HOSTNAME="${ROS_HOSTNAME:-localhost}"
export ROS_MASTER_URI="${ROS_MASTER_URI:-http://localhost:11311}"
mkdir -p "$ROS_HOME"
