#!/usr/bin/env bash
# Runs the benchmarks; figures are ratios against baselines timed in the same run.
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/ros_env.sh
# the benchmark nodelets, exported by a package of their own
export ROS_PACKAGE_PATH="$PWD/bench/plugins:$ROS_PACKAGE_PATH"
out=build/bench/results
mkdir -p "$out"
echo "=== core (C++): cropCloud vs memcpy vs pcl::CropBox<PCLPointCloud2> ==="
build/bench/bench_core "$out"
echo "=== the ray test on the demo's hexapod (2048x128, the robot off its model) ==="
/usr/bin/python3 bench/bench_ray_test.py
echo "=== core through Python (pybind11) ==="
/usr/bin/python3 bench/bench_binding.py "$out"
echo "=== aabb_publisher at 100 Hz (real roscore, robot_state_publisher) ==="
(cd bench && /usr/bin/python3 bench_aabb_publisher.py ../urdf/hexapod.urdf)
echo "=== body_filter vs a rospy relay, 2048x128 Ouster cloud at 10 Hz (real roscore) ==="
(cd bench && /usr/bin/python3 bench_body_filter.py ../"$out")
echo "=== BodyFilterNodelet vs a pcl_ros-style CropBox nodelet vs the rospy node (one manager) ==="
(cd bench && /usr/bin/python3 bench_nodelet.py ../"$out" ../"$out"/nodelet_manager.log)
echo "=== LaserScan: 1081 beams at 40 Hz, 2880 beams at 20 Hz (rospy node and nodelet) ==="
(cd bench && /usr/bin/python3 bench_scan.py)
echo "=== filter_bag vs a plain copy of the same bag (100 Ouster clouds, tf and joint states) ==="
(cd bench && /usr/bin/python3 bench_filter_bag.py ../"$out")
