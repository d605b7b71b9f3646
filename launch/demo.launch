<!-- The demo: a walking hexapod with a head-mounted simulated lidar, filtered end to end.
     roslaunch aabb_body_filter demo.launch [duration:=20] [output_dir:=/tmp/demo] [rviz:=true] [boxes:=links|robot]
     [joint_latency:=0.03] -->
<launch>
  <arg name="duration" default="20" doc="seconds of filtered clouds before the report"/>
  <arg name="output_dir" default="/tmp/aabb_body_filter_demo" doc="where report.txt, report.json and demo.png go"/>
  <arg name="rviz" default="false" doc="also open rviz with rviz/demo.rviz"/>
  <arg name="boxes" default="shapes" doc="shapes: every collision shape as itself; links: one box per link; robot: one AABB"/>
  <arg name="width" default="1024"/>
  <arg name="height" default="64"/>
  <arg name="joint_latency" default="0.005" doc="s the simulated robot's joint states (and so its tf) lag it"/>
  <arg name="report_required" default="true" doc="end the launch when the report is written"/>
  <arg name="filter_config" default="$(find aabb_body_filter)/config/body_filter.yaml" doc="body_filter's parameters"/>

  <param name="robot_description" textfile="$(find aabb_body_filter)/urdf/hexapod.urdf"/>
  <node pkg="aabb_body_filter" type="hexapod_gait" name="hexapod_gait"/>
  <!-- every joint state of the gait (50 Hz) on tf: at its default 50 Hz limit robot_state_publisher drops
       those that come a little early, and the legs move twice as far between two robot states -->
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="200.0"/>
  </node>

  <node pkg="aabb_body_filter" type="simulated_lidar" name="simulated_lidar">
    <rosparam command="load" file="$(find aabb_body_filter)/config/demo_scene.yaml"/>
    <param name="width" value="$(arg width)"/>
    <param name="height" value="$(arg height)"/>
    <param name="joint_latency" value="$(arg joint_latency)"/>
    <remap from="points" to="lidar/points"/>
  </node>

  <include file="$(find aabb_body_filter)/launch/body_filter.launch">
    <arg name="cloud_in" value="lidar/points"/>
    <arg name="cloud_out" value="lidar/points_filtered"/>
    <arg name="boxes" value="$(arg boxes)"/>
    <arg name="time_field" value="t"/>  <!-- the simulated lidar writes ouster-ros's per-point times -->
    <arg name="filter_config" value="$(arg filter_config)"/>
  </include>
  <rosparam command="load" ns="aabb_publisher" file="$(find aabb_body_filter)/config/hexapod.yaml"/>
  <node pkg="aabb_body_filter" type="demo_report" name="demo_report" output="screen" required="$(arg report_required)">
    <param name="duration" value="$(arg duration)"/>
    <param name="output_dir" value="$(arg output_dir)"/>
    <param name="boxes" value="$(arg boxes)"/>
    <remap from="points" to="lidar/points"/>
    <remap from="robot_hits" to="simulated_lidar/robot_hits"/>
    <remap from="points_filtered" to="lidar/points_filtered"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find aabb_body_filter)/rviz/demo.rviz"/>
</launch>
