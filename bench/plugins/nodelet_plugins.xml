<library path="lib/libaabb_body_filter_bench_nodelets">
  <class name="aabb_body_filter/bench/CloudSource" type="bench::CloudSource" base_class_type="nodelet::Nodelet">
    <description>Benchmark: publishes the Ouster 2048x128 cloud and its AABB, phase after phase.</description>
  </class>
  <class name="aabb_body_filter/bench/PclCropBox" type="bench::PclCropBox" base_class_type="nodelet::Nodelet">
    <description>Benchmark: what pcl_ros's CropBox nodelet does, with a transform from tf2.</description>
  </class>
  <class name="aabb_body_filter/bench/LatencySink" type="bench::LatencySink" base_class_type="nodelet::Nodelet">
    <description>Benchmark: latency from stamp to arrival per topic.</description>
  </class>
</library>
