"""aabb_body_filter: remove the robot's own body from lidar data with a dynamic AABB."""
