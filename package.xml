<?xml version="1.0"?>
<package format="3">
  <name>aabb_body_filter</name>
  <version>0.1.0</version>
  <description>
    Removes a robot's own body from lidar point clouds and laser scans with a dynamic
    axis-aligned bounding box computed at runtime from the robot's URDF and joint states.
  </description>
  <maintainer email="maintainers@aabb-body-filter.invalid">aabb_body_filter maintainers</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <build_depend>message_generation</build_depend>
  <build_depend>pybind11-dev</build_depend>
  <build_depend>eigen</build_depend>
  <build_depend>libpcl-all-dev</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>pluginlib</depend>
  <depend>tf2</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>rviz</depend>
  <depend>diagnostic_updater</depend>
  <depend>pcl_conversions</depend>

  <exec_depend>rospy</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>python3-numpy</exec_depend>

  <test_depend>rostest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>

  <export>
    <rviz plugin="${prefix}/rviz_plugin/plugin_description.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
