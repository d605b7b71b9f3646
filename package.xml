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

  <!-- the messages, and Eigen, which the core's exported headers include -->
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>shape_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>eigen</depend>
  <depend>dynamic_reconfigure</depend>

  <!-- used inside the nodelet, the rviz display and the bindings only -->
  <build_depend>pybind11-dev</build_depend>
  <depend>assimp</depend>
  <depend>qhull</depend>
  <build_depend>python3-dev</build_depend>
  <build_depend>libpcl-all-dev</build_depend>
  <build_depend>qtbase5-dev</build_depend>
  <build_depend>roscpp</build_depend>
  <exec_depend>roscpp</exec_depend>
  <build_depend>nodelet</build_depend>
  <exec_depend>nodelet</exec_depend>
  <build_depend>pluginlib</build_depend>
  <exec_depend>pluginlib</exec_depend>
  <build_depend>tf2</build_depend>
  <exec_depend>tf2</exec_depend>
  <build_depend>tf2_msgs</build_depend>
  <exec_depend>tf2_msgs</exec_depend>
  <build_depend>tf2_ros</build_depend>
  <exec_depend>tf2_ros</exec_depend>
  <build_depend>tf2_eigen</build_depend>
  <build_depend>rviz</build_depend>
  <exec_depend>rviz</exec_depend>
  <build_depend>diagnostic_updater</build_depend>
  <exec_depend>diagnostic_updater</exec_depend>
  <build_depend>pcl_conversions</build_depend>

  <!-- the rospy nodes -->
  <exec_depend>rospy</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>python3-tqdm</exec_depend>

  <!-- tests and the demo -->
  <test_depend>gtest</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
  <test_depend>python3-matplotlib</test_depend>
  <test_depend>xvfb</test_depend>
  <test_depend>imagemagick</test_depend>

  <export>
    <rviz plugin="${prefix}/rviz_plugin/plugin_description.xml"/>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
