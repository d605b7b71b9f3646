// When each point of a cloud was measured, read from its own time field (ROS-free).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "aabb_body_filter/cloud_layout.hpp"

namespace aabb_body_filter
{
// A point's time from its per-point time field: raw * scale + shift, seconds after the cloud's stamp.
struct PointTime
{
  uint32_t offset = 0;  // of the field in a point
  FieldType type = FieldType::Float32;
  double scale = 1, shift = 0;

  double of(const uint8_t* point) const { return readScalar(point + offset, type) * scale + shift; }
};

// Where a point's time falls between two times the sensor's pose is known at (its start and end, s
// after the stamp): 0 at start, 1 at end, clamped; 0 when the two are the same or the time unknown.
struct SweepClock
{
  PointTime time;
  double start = 0, end = 1;

  double fraction(const uint8_t* point) const
  {
    const double f = (time.of(point) - start) / (end - start);
    return std::isfinite(f) ? std::clamp(f, 0.0, 1.0) : 0.0;
  }
};

}  // namespace aabb_body_filter
