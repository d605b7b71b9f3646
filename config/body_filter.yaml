# body_filter defaults (see docs/parameters.md, "body_filter").
scan_duration: 0.1       # s, the sweep's length
sweep_stamp: start       # start (ouster-ros) or end (velodyne_pointcloud) of the sweep
time_field: ""           # per-point time field for the span instead (ouster-ros: t, velodyne: time, Hesai/Livox: timestamp)
tf_timeout: 0.1          # s
stamp_offset: 0.0        # s added to each stamp before its boxes and transforms are looked up (a driver's known delay)
motion_tolerance: 0.01   # s the joint states may be late: the body over this much more time each side of the sweep
max_aabb_age: 1.0        # s
aabb_history: 5.0        # s
max_clock_skew: 2.0      # s, boxes stamped later than this after ROS time now are dropped
on_missing_aabb: drop    # drop or pass
invert: false
keep_organized: true
publish_removed: false
queue_size: 1
scan_removed_value: nan   # nan or inf: the range given to removed LaserScan beams
shadow_test: true         # the ray test: returns whose ray from the sensor meets the body are the body's
max_shadow_distance: 2.0  # m behind the body; 0: unlimited
range_tolerance: 0.1      # m beyond each return (range noise: 3 sigma of a 3 cm lidar, 10 of a 1 cm one)
sensor_frame: ""          # the sensor's frame if not the cloud's (ouster-ros: os_sensor clouds, os_lidar origin)
min_range: 0.0            # m: returns closer to the sensor are removed (its housing); 0: none
beam_divergence: 0.0052   # rad, the beam's footprint at 1/e^2 (Ouster OS1: 0.18 degrees FWHM, about 0.3 at 1/e^2)
ray_padding: 0.01         # m the robot may stand off its model (the ray test); 0: none
crop_engine: native       # native or pcl (pcl::CropBox tests the bounds: the same output, slower)
