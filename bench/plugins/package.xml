<?xml version="1.0"?>
<!-- The benchmark nodelets, found by pluginlib only when bench/plugins is on ROS_PACKAGE_PATH (make
     bench); never exported by aabb_body_filter itself, never installed. -->
<package format="2">
  <name>aabb_body_filter_bench</name>
  <version>0.1.0</version>
  <description>Benchmark nodelets of aabb_body_filter (make bench only).</description>
  <maintainer email="maintainers@aabb-body-filter.invalid">aabb_body_filter maintainers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>nodelet</depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
