<!-- body_filter as a nodelet inside the lidar driver's nodelet manager (clouds pass by pointer, no
     serialization), and aabb_publisher for its AABB. With ouster-ros, for example:
       roslaunch aabb_body_filter body_filter_nodelet.launch manager:=/ouster/os_nodelet_mgr cloud_in:=/ouster/points time_field:=t
     Without a manager of your own, start_manager:=true starts one. Driver presets as in
     body_filter.launch (Ouster: time_field:=t sweep_stamp:=start; Velodyne: time_field:=time
     sweep_stamp:=end; Hesai, RoboSense, Livox: time_field:=timestamp). -->
<launch>
  <arg name="manager" default="aabb_body_filter_manager" doc="nodelet manager to load into"/>
  <arg name="start_manager" default="false" doc="start the manager here"/>
  <arg name="cloud_in" default="cloud_in" doc="lidar PointCloud2 topic"/>
  <arg name="cloud_out" default="cloud_out" doc="filtered PointCloud2 topic"/>
  <arg name="scan_in" default="scan_in" doc="LaserScan topic"/>
  <arg name="scan_out" default="scan_out" doc="filtered LaserScan topic"/>
  <arg name="aabb" default="aabb" doc="AABB topic"/>
  <arg name="aabb_links" default="aabb_links" doc="per-link boxes topic (AABBArray); they win over aabb"/>
  <arg name="body_shapes" default="body_shapes" doc="exact body topic (BodyShapes); it wins over aabb_links and aabb"/>
  <!-- "(yaml)": the setting stays as the YAML file (aabb_config, filter_config) has it -->
  <arg name="boxes" default="(yaml)" doc="aabb_publisher's body model: shapes (every collision shape as itself), links (one box per link) or robot (one AABB)"/>
  <arg name="base_frame" default="(yaml)" doc="frame the AABB is computed and published in"/>
  <arg name="ignore_links" default="(yaml)" doc="links aabb_publisher leaves out, as a YAML list: [lidar_housing]"/>
  <arg name="robot_description" default="robot_description" doc="parameter holding the URDF"/>
  <arg name="time_field" default="(yaml)" doc="per-point time field (t, time, timestamp)"/>
  <arg name="sweep_stamp" default="(yaml)" doc="the stamp is the sweep's start (ouster-ros) or end (velodyne)"/>
  <arg name="sensor_frame" default="(yaml)" doc="the frame of the sensor's origin, if not the cloud's (ouster-ros: os_lidar; its clouds are in os_sensor)"/>
  <arg name="min_range" default="(yaml)" doc="m: returns nearer the sensor are removed (its housing)"/>
  <arg name="beam_divergence" default="(yaml)" doc="rad: the beam's full angle at 1/e^2 (Velodyne: 0.003)"/>
  <arg name="start_aabb_publisher" default="true" doc="start aabb_publisher here"/>
  <arg name="aabb_config" default="$(find aabb_body_filter)/config/aabb_publisher.yaml"/>
  <arg name="filter_config" default="$(find aabb_body_filter)/config/body_filter.yaml"/>

  <include if="$(arg start_aabb_publisher)" file="$(find aabb_body_filter)/launch/aabb_publisher.launch">
    <arg name="aabb" value="$(arg aabb)"/>
    <arg name="aabb_links" value="$(arg aabb_links)"/>
    <arg name="body_shapes" value="$(arg body_shapes)"/>
    <arg name="boxes" value="$(arg boxes)"/>
    <arg name="base_frame" value="$(arg base_frame)"/>
    <arg name="ignore_links" value="$(arg ignore_links)"/>
    <arg name="robot_description" value="$(arg robot_description)"/>
    <arg name="config" value="$(arg aabb_config)"/>
  </include>
  <node if="$(arg start_manager)" pkg="nodelet" type="nodelet" name="$(arg manager)" args="manager" output="screen"/>
  <node pkg="nodelet" type="nodelet" name="body_filter" output="screen"
        args="load aabb_body_filter/BodyFilterNodelet $(arg manager)">
    <rosparam command="load" file="$(arg filter_config)"/>
    <param if="$(eval arg('time_field') != '(yaml)')" name="time_field" value="$(arg time_field)"/>
    <param if="$(eval arg('sweep_stamp') != '(yaml)')" name="sweep_stamp" value="$(arg sweep_stamp)"/>
    <param if="$(eval arg('sensor_frame') != '(yaml)')" name="sensor_frame" value="$(arg sensor_frame)"/>
    <param if="$(eval arg('min_range') != '(yaml)')" name="min_range" type="double" value="$(arg min_range)"/>
    <param if="$(eval arg('beam_divergence') != '(yaml)')" name="beam_divergence" type="double" value="$(arg beam_divergence)"/>
    <remap from="aabb" to="$(arg aabb)"/>
    <remap from="aabb_links" to="$(arg aabb_links)"/>
    <remap from="body_shapes" to="$(arg body_shapes)"/>
    <remap from="cloud_in" to="$(arg cloud_in)"/>
    <remap from="cloud_out" to="$(arg cloud_out)"/>
    <remap from="scan_in" to="$(arg scan_in)"/>
    <remap from="scan_out" to="$(arg scan_out)"/>
  </node>
</launch>
