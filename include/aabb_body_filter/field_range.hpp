// The smallest and largest value of one numeric field over a cloud (e.g. per-point time).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "aabb_body_filter/cloud_layout.hpp"

namespace aabb_body_filter
{
struct FieldRange
{
  double min = 0, max = 0;
  bool valid = false;  // false when the cloud has no point with a finite value
};

// Validates the layout; throws std::invalid_argument when the field is missing or not scalar.
FieldRange fieldRange(const uint8_t* data, std::size_t data_size, const CloudLayout& layout, const std::string& name);

}  // namespace aabb_body_filter
