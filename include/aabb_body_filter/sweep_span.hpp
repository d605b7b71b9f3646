// The time a cloud's sweep covers (ROS-free): from its per-point time field when it has one, read the
// way the drivers write them, else from ~scan_duration and ~sweep_stamp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "aabb_body_filter/cloud_layout.hpp"
#include "aabb_body_filter/filter_config.hpp"
#include "aabb_body_filter/point_time.hpp"

namespace aabb_body_filter
{
constexpr double kMaxSpan = 3600.0;  // s: per-point times or scan time further from the stamp are malformed

struct SweepSpan
{
  int64_t start = 0, end = 0;     // ns
  std::string missing_field;      // ~time_field, when the cloud has no such field (the span from ~scan_duration)
  std::optional<PointTime> time;  // how to read each point's time, when the field gave the span
};

// Throws std::invalid_argument for per-point times that are neither times from the stamp nor near it.
SweepSpan sweepSpan(const FilterConfig& config, int64_t stamp_ns, const CloudLayout& layout, const uint8_t* data,
                    std::size_t size);

}  // namespace aabb_body_filter
