<!-- aabb_publisher alone: the robot's AABB from robot_description and tf, on `aabb`; with
     boxes:=shapes (the default) also every collision shape as itself on `body_shapes`, with
     boxes:=links one box per link on `aabb_links`. -->
<launch>
  <arg name="aabb" default="aabb" doc="AABB topic"/>
  <arg name="aabb_links" default="aabb_links" doc="per-link boxes topic (AABBArray)"/>
  <arg name="body_shapes" default="body_shapes" doc="exact body topic (BodyShapes)"/>
  <!-- "(yaml)": the setting stays as the YAML file (config) has it -->
  <arg name="boxes" default="(yaml)" doc="shapes: also every collision shape as itself (exact); links: also one box per link; robot: the AABB only"/>
  <arg name="base_frame" default="(yaml)" doc="frame the AABB is computed and published in"/>
  <arg name="ignore_links" default="(yaml)" doc="links left out, as a YAML list: [lidar_housing]"/>
  <arg name="robot_description" default="robot_description" doc="parameter holding the URDF"/>
  <arg name="config" default="$(find aabb_body_filter)/config/aabb_publisher.yaml"/>

  <node pkg="aabb_body_filter" type="aabb_publisher" name="aabb_publisher" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param if="$(eval arg('base_frame') != '(yaml)')" name="base_frame" value="$(arg base_frame)"/>
    <param if="$(eval arg('boxes') != '(yaml)')" name="boxes" value="$(arg boxes)"/>
    <rosparam if="$(eval arg('ignore_links') != '(yaml)')" param="ignore_links" subst_value="true">$(arg ignore_links)</rosparam>
    <remap from="robot_description" to="$(arg robot_description)"/>
    <remap from="aabb" to="$(arg aabb)"/>
    <remap from="aabb_links" to="$(arg aabb_links)"/>
    <remap from="body_shapes" to="$(arg body_shapes)"/>
  </node>
</launch>
