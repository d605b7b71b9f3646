# aabb_publisher defaults (see docs/parameters.md, "aabb_publisher").
base_frame: base_link
rate: 20.0                       # Hz
mode: geometry                   # geometry: URDF collision shapes; points: origins of ~frames
frames: []                       # points mode only
links: []                        # empty: every link with <collision>
ignore_links: []                 # e.g. the lidar's own link
tolerance: [0.05, 0.05, 0.05]    # metres, added in total along x, y, z (half on each side)
padding: {}                      # {link: metres} added on every side of that link's shapes
padding_scale: 1.0               # multiplies every link's padding (0-10)
max_clock_skew: 2.0              # s: transforms stamped later than this after ROS time now are left out
publish_marker: true
boxes: shapes                    # robot: the AABB; links: also one box per link on aabb_links; shapes: also every
                                 # collision shape as itself on body_shapes (geometry mode)
shape_padding: 0.025             # m, ~boxes shapes: added on every side of every shape, besides ~padding
max_hull_planes: 64              # ~boxes shapes: the most planes of a mesh's convex hull
extra_shapes: []                 # fixed parts the URDF lacks: [{link, type: box|sphere|cylinder, dimensions, xyz, rpy, padding}]
