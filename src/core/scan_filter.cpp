#include "aabb_body_filter/scan_filter.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>
#include <stdexcept>

#include "aabb_body_filter/crop.hpp"
#include "aabb_body_filter/sweep_span.hpp"

namespace aabb_body_filter
{
namespace
{
// A return as a point: x, y, z in the scan's frame, its place in the scan (0 first beam, 1 last)
// and its beam's index, each FLOAT64 (exact for both, and for the beams' products with cos, sin).
constexpr uint32_t kPlace = 24, kBeam = 32, kStep = 40;

CloudLayout returnsLayout(uint32_t count)
{
  return CloudLayout{{{"x", 0, 8, 1}, {"y", 8, 8, 1}, {"z", 16, 8, 1}, {"place", kPlace, 8, 1}, {"beam", kBeam, 8, 1}},
                     count, 1, kStep, count * kStep, false, true};
}

void put(uint8_t* point, uint32_t offset, double v) { std::memcpy(point + offset, &v, sizeof v); }

void validate(const ScanLayout& layout)
{
  if (!std::isfinite(layout.angle_min) || !std::isfinite(layout.angle_increment))
    throw std::invalid_argument("scan angle_min and angle_increment must be finite");
  if (!std::isfinite(layout.range_min) || std::isnan(layout.range_max) || layout.range_min > layout.range_max)
    throw std::invalid_argument("scan range_min must be finite and not above range_max");
}
}  // namespace

double scanDuration(const ScanInfo& scan)
{
  return double(scan.ranges > 0 ? scan.ranges - 1 : 0) * scan.time_increment;
}

std::string scanProblem(const ScanInfo& scan)
{
  const double duration = scanDuration(scan);
  if (scan.intensities != 0 && scan.intensities != scan.ranges)
    return "ranges and intensities have different lengths (" + std::to_string(scan.ranges) + ", " +
           std::to_string(scan.intensities) + ")";
  if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment))
    return "non-finite angle_min or angle_increment";
  if (!std::isfinite(duration) || std::abs(duration) > kMaxSpan)
  {
    char text[96];
    std::snprintf(text, sizeof text, "time_increment %g s over %g beams is no scan", scan.time_increment,
                  double(scan.ranges));
    return text;
  }
  return "";
}

std::size_t filterScan(const float* ranges, std::size_t n, const ScanLayout& layout, const std::vector<Box>& boxes,
                       float removed_value, float* out, uint8_t* removed, bool invert, const RayOptions& ray,
                       std::vector<std::string>* left_out)
{
  validate(layout);
  // The returns, what the crop keeps and what it removes, in one buffer kept from scan to scan: freed
  // and allocated anew, glibc hands it back to the kernel and each scan pays its page faults again.
  thread_local std::vector<uint8_t> buffer;
  if (buffer.size() < 3 * n * kStep)
    buffer.resize(3 * n * kStep);
  uint8_t* const returns = buffer.data();
  uint32_t count = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const float r = ranges[i];
    out[i] = r;
    if (removed)
      removed[i] = 0;
    if (!std::isfinite(r) || r < layout.range_min || r > layout.range_max)
      continue;  // no return: left as it is
    const double angle = layout.angle_min + double(i) * layout.angle_increment;
    uint8_t* point = returns + std::size_t(count++) * kStep;
    put(point, 0, r * std::cos(angle));
    put(point, 8, r * std::sin(angle));
    put(point, 16, 0.0);
    put(point, kPlace, n > 1 ? double(i) / double(n - 1) : 0.0);
    put(point, kBeam, double(i));
  }
  for (const Box& box : boxes)
    validateBox(box);
  if (count == 0)
    return 0;
  const CloudLayout cloud = returnsLayout(count);
  CropOptions options{invert, false, ray, {}, SweepClock{PointTime{kPlace, FieldType::Float64, 1, 0}, 0, 1}};
  options.ray.organized = true;  // the returns in beam order: each one's neighbours lie beside it
  uint8_t *const kept = returns + n * kStep, *const gone = kept + n * kStep;
  const CropResult r = cropCloud(returns, cloud.row_step, cloud, boxes, options, kept, gone);
  for (std::size_t k = 0; k < r.removed_points; ++k)
  {
    double beam = 0;
    std::memcpy(&beam, gone + k * kStep + kBeam, sizeof beam);
    out[std::size_t(beam)] = removed_value;
    if (removed)
      removed[std::size_t(beam)] = 1;
  }
  if (left_out)
    *left_out = r.ray_left_out;
  return r.removed_points;
}

}  // namespace aabb_body_filter
