# aabb_publisher settings for the demo hexapod, over config/aabb_publisher.yaml.
ignore_links: [lidar_link]   # the lidar never sees its own housing
rate: 50.0                   # Hz, close to the gait's joint states
# The simulated robot is exactly its URDF: the tolerance only covers the legs' motion between two
# boxes (50 Hz) and float rounding.
tolerance: [0.03, 0.03, 0.03]  # m
