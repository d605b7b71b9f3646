// body_filter's parameters: declared once, in FilterConfig::table() (filter_config.cpp).
#pragma once

#include <cstdint>
#include <string>

#include "aabb_body_filter/modes.hpp"
#include "aabb_body_filter/param_table.hpp"

namespace aabb_body_filter
{
struct FilterConfig : Configuration<FilterConfig>
{
  double scan_duration = 0.1;  // s
  Sweep sweep_stamp = Sweep::Start;
  std::string time_field;
  double tf_timeout = 0.1;      // s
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
  double beam_divergence = 0.0035;   // rad

  static const ParamTable<FilterConfig>& table();

  int64_t scanDurationNs() const { return int64_t(scan_duration * 1e9); }
  int64_t maxAabbAgeNs() const { return int64_t(max_aabb_age * 1e9); }
  int64_t aabbHistoryNs() const { return int64_t(aabb_history * 1e9); }
  int64_t maxClockSkewNs() const { return int64_t(max_clock_skew * 1e9); }
};

}  // namespace aabb_body_filter
