<!-- aabb_publisher alone: the robot's AABB from robot_description and tf, on `aabb`; with
     boxes:=shapes (the default) also every collision shape as itself on `body_shapes`, with
     boxes:=links one box per link on `aabb_links`. -->
<launch>
  <arg name="aabb" default="aabb" doc="AABB topic"/>
  <arg name="aabb_links" default="aabb_links" doc="per-link boxes topic (AABBArray)"/>
  <arg name="body_shapes" default="body_shapes" doc="exact body topic (BodyShapes)"/>
  <arg name="boxes" default="shapes" doc="shapes: also every collision shape as itself (exact); links: also one box per link; robot: the AABB only"/>
  <arg name="base_frame" default="base_link" doc="frame the AABB is computed and published in"/>
  <arg name="robot_description" default="robot_description" doc="parameter holding the URDF"/>
  <arg name="config" default="$(find aabb_body_filter)/config/aabb_publisher.yaml"/>

  <node pkg="aabb_body_filter" type="aabb_publisher" name="aabb_publisher" output="screen">
    <rosparam command="load" file="$(arg config)"/>
    <param name="base_frame" value="$(arg base_frame)"/>
    <param name="boxes" value="$(arg boxes)"/>
    <remap from="robot_description" to="$(arg robot_description)"/>
    <remap from="aabb" to="$(arg aabb)"/>
    <remap from="aabb_links" to="$(arg aabb_links)"/>
    <remap from="body_shapes" to="$(arg body_shapes)"/>
  </node>
</launch>
