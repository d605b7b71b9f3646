// body_filter's parameters: names, defaults, units and ranges, checked once for every adapter.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "aabb_body_filter/params.hpp"

namespace aabb_body_filter
{
struct FilterConfig
{
  double scan_duration = 0.1;  // s, length of one sweep
  std::string sweep_stamp = "start";  // the stamp is the sweep's "start" (ouster-ros) or "end" (velodyne)
  std::string time_field;      // per-point time field giving the sweep's span; empty: scan_duration
  double tf_timeout = 0.1;     // s
  double max_aabb_age = 1.0;   // s, how far from the sweep a box may be
  double aabb_history = 5.0;   // s, boxes kept back from the newest
  double max_clock_skew = 2.0; // s, how far after ROS time now a box may be stamped
  std::string on_missing_aabb = "drop";  // "drop" or "pass" (unfiltered, with a warning)
  bool invert = false;
  bool keep_organized = true;
  bool publish_removed = false;
  int queue_size = 1;
  std::string scan_removed_value = "nan";  // "nan" or "inf"

  // Throws ParamError naming the first parameter of the wrong type or out of range.
  static FilterConfig fromParams(const ParamMap& given);
  // The private parameter names fromParams reads.
  static const std::vector<std::string>& parameterNames();
  // This configuration with `changes` applied, by the same checks; only tunableNames() may change
  // while the node runs (dynamic_reconfigure). Throws ParamError.
  FilterConfig retuned(const ParamMap& changes) const;
  static const std::vector<std::string>& tunableNames();
  // One line with every value and its unit, for the start-up log.
  std::string describe() const;

  int64_t scanDurationNs() const { return int64_t(scan_duration * 1e9); }
  int64_t maxAabbAgeNs() const { return int64_t(max_aabb_age * 1e9); }
  int64_t aabbHistoryNs() const { return int64_t(aabb_history * 1e9); }
  int64_t maxClockSkewNs() const { return int64_t(max_clock_skew * 1e9); }
  int64_t tfTimeoutNs() const { return int64_t(tf_timeout * 1e9); }
};

}  // namespace aabb_body_filter
