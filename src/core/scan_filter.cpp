#include "aabb_body_filter/scan_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aabb_body_filter
{
namespace
{
void validate(const ScanLayout& layout, const std::vector<ScanBox>& boxes)
{
  if (!std::isfinite(layout.angle_min) || !std::isfinite(layout.angle_increment))
    throw std::invalid_argument("scan angle_min and angle_increment must be finite");
  if (!std::isfinite(layout.range_min) || std::isnan(layout.range_max) || layout.range_min > layout.range_max)
    throw std::invalid_argument("scan range_min must be finite and not above range_max");
  for (const ScanBox& b : boxes)
  {
    Box first{b.min, b.max, b.box_from_scan_first, b.parts};
    Box last{b.min, b.max, b.box_from_scan_last, {}};
    validateBox(first);
    validateBox(last);
  }
}

bool within(const Eigen::Vector3d& q, const Eigen::Vector3d& min, const Eigen::Vector3d& max)
{
  return (q.array() >= min.array()).all() && (q.array() <= max.array()).all();
}

// box <- scan at fraction f of the scan: translation linear, rotation slerp.
Eigen::Isometry3d interpolate(const ScanBox& b, double f)
{
  const Eigen::Quaterniond q0(b.box_from_scan_first.linear()), q1(b.box_from_scan_last.linear());
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = q0.slerp(f, q1).toRotationMatrix();
  m.translation() = (1 - f) * b.box_from_scan_first.translation() + f * b.box_from_scan_last.translation();
  return m;
}

// Whether the ray test removes the return p of a beam measured when the box was at box_from_scan
// (the scan's origin is the ray's), with the box's ray parts; names the parts it leaves out.
bool shadowed(const std::vector<BoxPart>& parts, const Eigen::Isometry3d& box_from_scan, const Eigen::Vector3d& p,
              const RayOptions& ray, std::vector<std::string>* left_out)
{
  for (const BoxPart& part : parts)
  {
    const Eigen::Isometry3d part_from_scan = part.part_from_box * box_from_scan;
    const Eigen::Vector3d origin = part_from_scan.translation();
    if (containsPoint(part, origin))
    {
      if (left_out && std::find(left_out->begin(), left_out->end(), part.name) == left_out->end())
        left_out->push_back(part.name);
      continue;
    }
    if (shadowedBy(part, origin, part_from_scan * p, ray))
      return true;
  }
  return false;
}
}  // namespace

std::size_t filterScan(const float* ranges, std::size_t n, const ScanLayout& layout, const std::vector<ScanBox>& boxes,
                       float removed_value, float* out, uint8_t* removed, bool invert, const RayOptions& ray,
                       std::vector<std::string>* left_out)
{
  validate(layout, boxes);
  std::vector<bool> moving(boxes.size());
  std::vector<std::vector<BoxPart>> ray_parts(boxes.size());  // once per box: the slack barely moves in a scan
  for (std::size_t k = 0; k < boxes.size(); ++k)
  {
    const ScanBox& b = boxes[k];
    moving[k] = !b.box_from_scan_first.isApprox(b.box_from_scan_last, 1e-12);
    if (ray.enabled)
      ray_parts[k] = rayParts(Box{b.min, b.max, b.box_from_scan_first, b.parts});
  }

  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const float r = ranges[i];
    out[i] = r;
    if (removed)
      removed[i] = 0;
    if (!std::isfinite(r) || r < layout.range_min || r > layout.range_max)
      continue;  // no return: left as it is
    const double angle = layout.angle_min + double(i) * layout.angle_increment;
    const Eigen::Vector3d p(r * std::cos(angle), r * std::sin(angle), 0.0);
    const double f = n > 1 ? double(i) / double(n - 1) : 0.0;
    bool inside = ray.min_range > 0 && r < ray.min_range;
    for (std::size_t k = 0; k < boxes.size() && !inside; ++k)
    {
      const ScanBox& b = boxes[k];
      const Eigen::Isometry3d box_from_scan = moving[k] ? interpolate(b, f) : b.box_from_scan_first;
      const Eigen::Vector3d q = box_from_scan * p;
      inside = within(q, b.min, b.max);
      if (inside && !b.parts.empty())
        inside = std::any_of(b.parts.begin(), b.parts.end(), [&](const BoxPart& part) {
          const Eigen::Vector3d in_part = part.part_from_box * q;
          return within(in_part, part.min, part.max) && insideShape(part, in_part.x(), in_part.y(), in_part.z());
        });
      if (!inside && ray.enabled)
        inside = shadowed(ray_parts[k], box_from_scan, p, ray, left_out);
    }
    if (inside != invert)
    {
      out[i] = removed_value;
      if (removed)
        removed[i] = 1;
      ++count;
    }
  }
  return count;
}

}  // namespace aabb_body_filter
