<library path="lib/libaabb_body_filter_nodelet">
  <class name="aabb_body_filter/BodyFilterNodelet" type="aabb_body_filter::BodyFilterNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Removes the robot's body (the points inside its AABBs) from cloud_in into cloud_out.</description>
  </class>
</library>
