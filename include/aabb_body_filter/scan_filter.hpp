// Removes the beams of a planar laser scan whose returns lie inside any of a set of boxes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aabb_body_filter/box.hpp"
#include "aabb_body_filter/ray_test.hpp"

namespace aabb_body_filter
{
struct ScanLayout
{
  double angle_min = 0;        // rad, beam 0
  double angle_increment = 0;  // rad between beams
  double range_min = 0;        // m
  double range_max = 0;        // m
};

// A box and where the scan frame is relative to it when the first and the last beam were
// measured (box <- scan at each time). Beam i is tested with the rigid interpolation between the
// two (translation linear, rotation slerp) at i / (n - 1), as laser_geometry does.
struct ScanBox
{
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Isometry3d box_from_scan_first = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d box_from_scan_last = Eigen::Isometry3d::Identity();
  std::vector<BoxPart> parts;  // as Box::parts
};

// Beam i points at angle_min + i * angle_increment in the scan's x-y plane. A beam whose range is
// finite, within [range_min, range_max] and whose return lies inside a box (inclusive) gets
// `removed_value` in `out`; every other beam keeps its range. `removed` (optional, n bytes) is set
// to 1 for removed beams. With `invert` the beams with a return outside every box are removed
// instead. With `ray`, the ray test (ray_test.hpp) from the scan's origin too, and `left_out`
// (optional) gets the parts it left out for containing that origin. Returns how many beams were
// removed. Throws std::invalid_argument for a non-finite angle, a bad range interval or a bad box.
std::size_t filterScan(const float* ranges, std::size_t n, const ScanLayout& layout, const std::vector<ScanBox>& boxes,
                       float removed_value, float* out, uint8_t* removed = nullptr, bool invert = false,
                       const RayOptions& ray = {}, std::vector<std::string>* left_out = nullptr);

}  // namespace aabb_body_filter
