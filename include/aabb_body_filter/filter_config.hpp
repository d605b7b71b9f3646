// body_filter's parameters: declared once, in FilterConfig::table() (filter_config.cpp).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "aabb_body_filter/modes.hpp"
#include "aabb_body_filter/param_table.hpp"
#include "aabb_body_filter/crop.hpp"

namespace aabb_body_filter
{
enum class Sweep  // body_filter ~sweep_stamp: what a cloud's stamp is
{
  Start,  // the sweep's first point (ouster-ros)
  End,    // its last (velodyne_pointcloud)
};

enum class OnMissing  // body_filter ~on_missing_aabb: a message without a usable box
{
  Drop,
  Pass,  // published unfiltered, with a warning
};

enum class ScanRemoved  // body_filter ~scan_removed_value: the range of a removed LaserScan beam
{
  Nan,
  Inf,
};

template <>
struct EnumNames<Sweep>
{
  static constexpr const char* type = "Sweep";
  static constexpr std::pair<Sweep, const char*> values[] = {{Sweep::Start, "start"}, {Sweep::End, "end"}};
};

template <>
struct EnumNames<OnMissing>
{
  static constexpr const char* type = "OnMissing";
  static constexpr std::pair<OnMissing, const char*> values[] = {{OnMissing::Drop, "drop"}, {OnMissing::Pass, "pass"}};
};

template <>
struct EnumNames<ScanRemoved>
{
  static constexpr const char* type = "ScanRemoved";
  static constexpr std::pair<ScanRemoved, const char*> values[] = {{ScanRemoved::Nan, "nan"},
                                                                    {ScanRemoved::Inf, "inf"}};
};

struct FilterConfig : Configuration<FilterConfig>
{
  double scan_duration = 0.1;  // s
  Sweep sweep_stamp = Sweep::Start;
  std::string time_field;
  double tf_timeout = 0.1;      // s
  double stamp_offset = 0.0;    // s
  double motion_tolerance = 0.01;  // s
  double max_aabb_age = 1.0;    // s
  double aabb_history = 5.0;    // s
  double max_clock_skew = 2.0;  // s
  OnMissing on_missing_aabb = OnMissing::Drop;
  bool invert = false;
  bool keep_organized = true;
  bool publish_removed = false;
  int queue_size = 1;
  ScanRemoved scan_removed_value = ScanRemoved::Nan;
  bool shadow_test = true;
  double max_shadow_distance = 2.0;  // m
  double range_tolerance = 0.1;      // m
  std::string sensor_frame;
  double min_range = 0.0;            // m
  double beam_divergence = 0.0052;   // rad
  double ray_padding = 0.01;         // m
  CropEngine crop_engine = CropEngine::Native;

  static const ParamTable<FilterConfig>& table();

  int64_t scanDurationNs() const { return int64_t(scan_duration * 1e9); }
  int64_t stampOffsetNs() const { return std::llround(stamp_offset * 1e9); }
  int64_t motionToleranceNs() const { return std::llround(motion_tolerance * 1e9); }
  int64_t maxAabbAgeNs() const { return int64_t(max_aabb_age * 1e9); }
  int64_t aabbHistoryNs() const { return int64_t(aabb_history * 1e9); }
  int64_t maxClockSkewNs() const { return int64_t(max_clock_skew * 1e9); }
  // The ray test's options for a message whose sensor origin is `origin` (in its frame).
  RayOptions rayOptions(const Eigen::Vector3d& origin) const;
  // The range a removed LaserScan beam gets.
  float scanRemovedValue() const;
  // A line to log at start-up beside describe() ('' when none): what ~crop_engine pcl cannot do.
  std::string startupNote() const { return crop_engine == CropEngine::Pcl ? pclEngineLimits() : ""; }
};

}  // namespace aabb_body_filter
