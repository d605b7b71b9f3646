<!-- The robot's AABB from robot_description and tf, and the filter between a lidar and mapping.
     roslaunch aabb_body_filter body_filter.launch cloud_in:=/os_cloud_node/points cloud_out:=/points_filtered -->
<launch>
  <arg name="cloud_in" default="cloud_in" doc="lidar PointCloud2 topic"/>
  <arg name="cloud_out" default="cloud_out" doc="filtered PointCloud2 topic"/>
  <arg name="aabb" default="aabb" doc="AABB topic"/>
  <arg name="aabb_config" default="$(find aabb_body_filter)/config/aabb_publisher.yaml"/>
  <arg name="filter_config" default="$(find aabb_body_filter)/config/body_filter.yaml"/>

  <node pkg="aabb_body_filter" type="aabb_publisher" name="aabb_publisher" output="screen">
    <rosparam command="load" file="$(arg aabb_config)"/>
    <remap from="aabb" to="$(arg aabb)"/>
  </node>
  <node pkg="aabb_body_filter" type="body_filter" name="body_filter" output="screen">
    <rosparam command="load" file="$(arg filter_config)"/>
    <remap from="aabb" to="$(arg aabb)"/>
    <remap from="cloud_in" to="$(arg cloud_in)"/>
    <remap from="cloud_out" to="$(arg cloud_out)"/>
  </node>
</launch>
