<library path="lib/libaabb_body_filter_rviz">
  <class name="aabb_body_filter/AABB" type="aabb_body_filter::AabbDisplay" base_class_type="rviz::Display">
    <description>Draws an aabb_body_filter/AABB as a transparent cuboid with its edges.</description>
    <message_type>aabb_body_filter/AABB</message_type>
  </class>
  <class name="aabb_body_filter/AABBArray" type="aabb_body_filter::AabbArrayDisplay" base_class_type="rviz::Display">
    <description>Draws an aabb_body_filter/AABBArray (per-link boxes) as transparent cuboids, each at its link's pose.</description>
    <message_type>aabb_body_filter/AABBArray</message_type>
  </class>
  <class name="aabb_body_filter/BodyShapes" type="aabb_body_filter::BodyShapesDisplay" base_class_type="rviz::Display">
    <description>Draws an aabb_body_filter/BodyShapes (the exact body: boxes, cylinders, spheres, convex hulls) as transparent shapes, each at its pose.</description>
    <message_type>aabb_body_filter/BodyShapes</message_type>
  </class>
</library>
