# aabb_publisher turns more often than the bag's tf changes, so every robot state gets its box live
# and offline alike; the rest are the nodes' defaults.
rate: 200.0
