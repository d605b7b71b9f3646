# aabb_publisher settings for the demo hexapod, over config/aabb_publisher.yaml.
ignore_links: [lidar_link]   # the lidar never sees its own housing
rate: 100.0                  # Hz, twice the gait's joint states: every robot state gets its box
# The tolerance covers the legs' motion between two robot states (50 Hz); the simulated robot's
# few millimetres off its URDF (sim_robot.REAL_ROBOT) are the ray test's ~ray_padding.
tolerance: [0.03, 0.03, 0.03]  # m
shape_padding: 0.015           # m, on every side of every shape: the same margin as the tolerance's half
