// A planar laser scan through the cloud engine (crop.hpp): its returns become points, cropped as a
// cloud, and the removed beams' ranges are written back.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "aabb_body_filter/box.hpp"
#include "aabb_body_filter/ray_test.hpp"

namespace aabb_body_filter
{
// The parts of a sensor_msgs/LaserScan the policy reads.
struct ScanInfo
{
  int64_t stamp_ns = 0;
  std::string frame_id;
  std::size_t ranges = 0;
  std::size_t intensities = 0;
  double angle_min = 0, angle_increment = 0, time_increment = 0, range_min = 0, range_max = 0;
};

// s from the first beam to the last (negative for a laser that counts its beams backwards in time).
double scanDuration(const ScanInfo& scan);
// Why the scan cannot be filtered ('' when it can): intensities of another length than its ranges,
// non-finite angles, a sweep that is no scan's.
std::string scanProblem(const ScanInfo& scan);

struct ScanLayout
{
  double angle_min = 0;        // rad, beam 0
  double angle_increment = 0;  // rad between beams
  double range_min = 0;        // m
  double range_max = 0;        // m
};

// Beam i points at angle_min + i * angle_increment in the scan's x-y plane; its return, when its
// range is finite and within [range_min, range_max], is a point of the scan's frame measured a
// fraction i / (n - 1) through the scan. A box with a pose at the scan's end (box_from_cloud_end:
// the laser turns against it) is posed per beam between its two poses, as laser_geometry does. A
// beam whose return the crop (and the ray test from the scan's origin, with `ray`) removes gets
// `removed_value` in `out`, every other beam keeps its range; `removed` (optional, n bytes) is 1
// for removed beams, `left_out` (optional) gets the parts the ray test left out. Returns how many
// beams were removed. Throws std::invalid_argument for a non-finite angle, a bad range interval or
// a bad box.
std::size_t filterScan(const float* ranges, std::size_t n, const ScanLayout& layout, const std::vector<Box>& boxes,
                       float removed_value, float* out, uint8_t* removed = nullptr, bool invert = false,
                       const RayOptions& ray = {}, std::vector<std::string>* left_out = nullptr);

}  // namespace aabb_body_filter
