# Sourced by the tools: the built package on the ROS paths, logs in build/, and a numeric
# loopback address, so ROS works on machines where neither their own name nor "localhost"
# resolves (no /etc/hosts, no DNS).
set +u
# shellcheck disable=SC1091
source "$(dirname "${BASH_SOURCE[0]}")/../build/devel/setup.bash"
set -u
export ROS_HOME="${ROS_HOME:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build/ros_home}"
if [ -z "${ROS_HOSTNAME:-}" ]; then export ROS_IP="${ROS_IP:-127.0.0.1}"; fi
export ROS_MASTER_URI="${ROS_MASTER_URI:-http://127.0.0.1:11311}"
mkdir -p "$ROS_HOME"
