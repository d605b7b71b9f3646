<!-- body_filter as a nodelet inside the lidar driver's nodelet manager: clouds pass by pointer, no
     serialization. With ouster-ros, for example:
       roslaunch aabb_body_filter body_filter_nodelet.launch manager:=/ouster/os_nodelet_mgr cloud_in:=/ouster/points
     Without a manager of your own, start_manager:=true starts one. -->
<launch>
  <arg name="manager" default="aabb_body_filter_manager" doc="nodelet manager to load into"/>
  <arg name="start_manager" default="false" doc="start the manager here"/>
  <arg name="cloud_in" default="cloud_in"/>
  <arg name="cloud_out" default="cloud_out"/>
  <arg name="aabb" default="aabb"/>
  <arg name="filter_config" default="$(find aabb_body_filter)/config/body_filter.yaml"/>

  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="body_filter" output="screen"
        args="load aabb_body_filter/BodyFilterNodelet $(arg manager)">
    <rosparam command="load" file="$(arg filter_config)"/>
    <remap from="aabb" to="$(arg aabb)"/>
    <remap from="cloud_in" to="$(arg cloud_in)"/>
    <remap from="cloud_out" to="$(arg cloud_out)"/>
  </node>
</launch>
