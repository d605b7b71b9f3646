#include "aabb_body_filter/filter_config.hpp"

#include <limits>

namespace aabb_body_filter
{
namespace
{
// Upper bounds keep every duration well inside what ros::Duration and int64 nanoseconds hold.
constexpr double kMaxSweep = 60.0;      // s: even a nodding 2D lidar sweeps faster
constexpr double kMaxTfTimeout = 10.0;  // s: longer only stalls the callback
constexpr double kMaxBoxTime = 3600.0;  // s
constexpr double kMaxShadow = 100.0;    // m: beyond any robot
constexpr double kMaxTolerance = 1.0;   // m: a lidar noisier than that sees no robot
constexpr double kMaxMinRange = 10.0;   // m
constexpr double kMaxDivergence = 0.1;  // rad: about 6 degrees
constexpr double kMaxRayPadding = 0.1;  // m: a model further off than that needs fixing
constexpr double kMaxStampOffset = 1.0;  // s: a driver further off than that needs fixing
constexpr double kMaxMotionTolerance = 0.5;  // s: joint states later than that need fixing
}  // namespace

const ParamTable<FilterConfig>& FilterConfig::table()
{
  using C = FilterConfig;
  static const ParamTable<C> rows = {
      numberParam("scan_duration", &C::scan_duration, 0, kMaxSweep, "s", Tunable::No,
                  "The length of one sweep, for clouds without ~time_field."),
      choiceParam("sweep_stamp", &C::sweep_stamp, Tunable::No,
                  "The stamp is the sweep's start (ouster-ros) or its end (velodyne_pointcloud)."),
      textParam("time_field", &C::time_field, Empty::Allowed, Tunable::No,
                "A per-point time field giving the sweep's span (ouster-ros t, velodyne time, Hesai/Livox "
                "timestamp); empty: ~scan_duration."),
      numberParam("tf_timeout", &C::tf_timeout, 0, kMaxTfTimeout, "s", Tunable::No,
                  "How long to wait for a transform at the cloud's stamp."),
      numberParam("stamp_offset", &C::stamp_offset, -kMaxStampOffset, kMaxStampOffset, "s", Tunable::Yes,
                  "Added to each cloud's and scan's stamp before its boxes and transforms are looked up: a driver's "
                  "known delay (negative: the data is older than its stamp says). The output keeps the stamp."),
      numberParam("motion_tolerance", &C::motion_tolerance, 0, kMaxMotionTolerance, "s", Tunable::Yes,
                  "How late the joint states may be: each sweep is tested against the body over this much more "
                  "time on either side, the newest body carried on at its own speed where none is newer yet; the ray "
                  "test grows each part by its travel in this time."),
      numberParam("max_aabb_age", &C::max_aabb_age, 0, kMaxBoxTime, "s", Tunable::Yes,
                  "How far from the sweep a box may be."),
      numberParam("aabb_history", &C::aabb_history, 0, kMaxBoxTime, "s", Tunable::No,
                  "How long boxes are kept back from the newest."),
      numberParam("max_clock_skew", &C::max_clock_skew, 0, kMaxBoxTime, "s", Tunable::No,
                  "Boxes and transforms stamped later than this after ROS time now are left out."),
      choiceParam("on_missing_aabb", &C::on_missing_aabb, Tunable::Yes,
                  "Without a usable box: drop the message, or pass it unfiltered with a warning."),
      boolParam("invert", &C::invert, Tunable::Yes, "Keep only what lies inside the boxes."),
      boolParam("keep_organized", &C::keep_organized, Tunable::No,
                "Organized clouds stay organized (removed points get NaN x, y, z)."),
      boolParam("publish_removed", &C::publish_removed, Tunable::No,
                "Also publish what was removed on cloud_removed and scan_removed."),
      integerParam("queue_size", &C::queue_size, 1, 100, Tunable::No, "Clouds (and scans) waiting for the filter."),
      choiceParam("scan_removed_value", &C::scan_removed_value, Tunable::No,
                  "The range given to a removed LaserScan beam."),
      boolParam("shadow_test", &C::shadow_test, Tunable::Yes,
                "The ray test: also remove returns whose ray from the sensor meets the body (noise, the veil of "
                "mixed pixels at its edges, what it hides)."),
      numberParam("max_shadow_distance", &C::max_shadow_distance, 0, kMaxShadow, "m", Tunable::Yes,
                  "How far behind the body the ray test removes returns; 0: unlimited."),
      numberParam("range_tolerance", &C::range_tolerance, 0, kMaxTolerance, "m", Tunable::Yes,
                  "The ray test extends each ray this far beyond its return: returns this close in front of the "
                  "body are the body's (range noise)."),
      textParam("sensor_frame", &C::sensor_frame, Empty::Allowed, Tunable::No,
                "The frame whose origin is the sensor's (looked up at the cloud's stamp); empty: the cloud's frame "
                "(ouster-ros: os_lidar vs os_sensor)."),
      numberParam("min_range", &C::min_range, 0, kMaxMinRange, "m", Tunable::Yes,
                  "Returns closer than this to the sensor are removed (its own housing); 0: none."),
      numberParam("beam_divergence", &C::beam_divergence, 0, kMaxDivergence, "rad", Tunable::Yes,
                  "The full angle of the lidar's beam footprint at 1/e^2 of its peak: the ray test widens each part "
                  "along each ray by its radius."),
      numberParam("ray_padding", &C::ray_padding, 0, kMaxRayPadding, "m", Tunable::Yes,
                  "How far the robot may stand off its model: the ray test grows each part by this, by at most "
                  "4 degrees as seen from the sensor."),
      choiceParam("crop_engine", &C::crop_engine, Tunable::No,
                  "What tests the boxes' bounds: the native single pass, or pcl::CropBox (the same output, slower)."),
  };
  return rows;
}

RayOptions FilterConfig::rayOptions(const Eigen::Vector3d& origin) const
{
  RayOptions ray;
  ray.enabled = shadow_test;
  ray.origin = origin;
  ray.range_tolerance = range_tolerance;
  ray.max_shadow = max_shadow_distance;
  ray.min_range = min_range;
  ray.spread = footprintSpread(beam_divergence);
  ray.padding = ray_padding;
  ray.motion_tolerance = motion_tolerance;
  return ray;
}

float FilterConfig::scanRemovedValue() const
{
  return scan_removed_value == ScanRemoved::Inf ? std::numeric_limits<float>::infinity()
                                                : std::numeric_limits<float>::quiet_NaN();
}

}  // namespace aabb_body_filter
