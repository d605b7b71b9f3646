#include "aabb_body_filter/ray_test.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace aabb_body_filter
{
namespace
{
constexpr double kParallel = 1e-12;

// Clips the ray's interval [t0, t1] to a ray interval [s0, s1] of a shape; false when empty.
bool clip(double& t0, double& t1, double s0, double s1)
{
  t0 = std::max(t0, s0);
  t1 = std::min(t1, s1);
  return t0 <= t1;
}

// The interval of the ray (o, u) within a * t^2 + 2 b t + c <= 0 (a > 0), or false.
bool quadratic(double a, double b, double c, double& s0, double& s1)
{
  const double disc = b * b - a * c;
  if (disc < 0)
    return false;
  const double root = std::sqrt(disc);
  s0 = (-b - root) / a;
  s1 = (-b + root) / a;
  return true;
}
}  // namespace

double rayEntry(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, double extend)
{
  const Eigen::Vector3d d = p - o;
  const double length = d.norm();
  if (!(length > 0))
    return -1;
  const Eigen::Vector3d u = d / length;
  double t0 = 0, t1 = length + extend;
  for (int i = 0; i < 3; ++i)  // the part's bounds: its slabs
  {
    if (std::abs(u[i]) < kParallel)
    {
      if (o[i] < part.min[i] || o[i] > part.max[i])
        return -1;
      continue;
    }
    const double a = (part.min[i] - o[i]) / u[i], b = (part.max[i] - o[i]) / u[i];
    if (!clip(t0, t1, std::min(a, b), std::max(a, b)))
      return -1;
  }
  double s0 = 0, s1 = 0;
  switch (part.shape)
  {
    case PartShape::Box: break;
    case PartShape::Sphere:
      if (!quadratic(1.0, o.dot(u), o.squaredNorm() - part.radius * part.radius, s0, s1) || !clip(t0, t1, s0, s1))
        return -1;
      break;
    case PartShape::Cylinder:
    {
      const double a = u.x() * u.x() + u.y() * u.y(), c = o.x() * o.x() + o.y() * o.y() - part.radius * part.radius;
      if (a < kParallel)
      {
        if (c > 0)
          return -1;
        break;  // along the axis, within the radius: the slabs hold it
      }
      if (!quadratic(a, o.x() * u.x() + o.y() * u.y(), c, s0, s1) || !clip(t0, t1, s0, s1))
        return -1;
      break;
    }
    case PartShape::Hull:
      for (const Eigen::Vector4d& plane : part.planes)
      {
        const double along = plane.head<3>().dot(u), room = plane[3] - plane.head<3>().dot(o);
        if (std::abs(along) < kParallel)
        {
          if (room < 0)
            return -1;
          continue;
        }
        const double t = room / along;
        if (!(along > 0 ? clip(t0, t1, -std::numeric_limits<double>::infinity(), t)
                        : clip(t0, t1, t, std::numeric_limits<double>::infinity())))
          return -1;
      }
      break;
  }
  return t0;
}

bool shadowedBy(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, const RayOptions& options)
{
  const double entry = rayEntry(part, o, p, options.range_tolerance);
  return entry >= 0 && (options.max_shadow <= 0 || (p - o).norm() - entry <= options.max_shadow);
}

bool containsPoint(const BoxPart& part, const Eigen::Vector3d& o)
{
  return (o.array() >= part.min.array()).all() && (o.array() <= part.max.array()).all() &&
         insideShape(part, o.x(), o.y(), o.z());
}

BoxPart grownBy(const BoxPart& part, double delta)
{
  BoxPart out = part;
  const Eigen::Vector3d centre = (part.min + part.max) / 2;
  out.min = (part.min.array() - delta).min(centre.array());
  out.max = (part.max.array() + delta).max(centre.array());
  out.radius = std::max(part.radius + delta, 1e-9);
  for (Eigen::Vector4d& plane : out.planes)
    plane[3] += delta;
  out.padding = 0;
  return out;
}

std::vector<BoxPart> rayParts(const Box& box, const Eigen::Vector3d& origin, const RayOptions& options)
{
  std::vector<BoxPart> parts =
      box.parts.empty() ? std::vector<BoxPart>{BoxPart{box.min, box.max, Eigen::Isometry3d::Identity(), PartShape::Box,
                                                       0, {}, "", 0}}
                        : box.parts;
  for (BoxPart& part : parts)
  {
    const Eigen::Vector3d centre = part.part_from_box.inverse() * ((part.min + part.max) / 2);
    const double slack = (centre - origin).norm() * options.divergence + kRaySlack;
    part = grownBy(part, slack - part.padding);
  }
  return parts;
}

RayTest::RayTest(const std::vector<Box>& boxes, const RayOptions& options)
  : options_(options), boxes_(boxes.size()), by_time_(options.time && options.box_times.size() == boxes.size() && boxes.size() > 1)
{
  if (!options.enabled)
    return;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (std::size_t k = 0; k < boxes.size(); ++k)
    for (const BoxPart& part : rayParts(boxes[k], boxes[k].box_from_cloud * options.origin, options))
    {
      const Box& box = boxes[k];
      Part p{k, part, part.part_from_box * box.box_from_cloud, {}, {}};
      p.origin = p.part_from_cloud * options.origin;
      if (containsPoint(part, p.origin))
      {
        if (std::find(left_out_.begin(), left_out_.end(), part.name) == left_out_.end())
          left_out_.push_back(part.name);
        continue;
      }
      const Eigen::Isometry3d cloud_from_part = p.part_from_cloud.inverse();
      const Eigen::Vector3d centre = cloud_from_part * ((part.min + part.max) / 2);
      const double radius = (part.max - part.min).norm() / 2;
      p.sphere = sphereOf(centre, radius);
      lo = lo.cwiseMin(centre - Eigen::Vector3d::Constant(radius));
      hi = hi.cwiseMax(centre + Eigen::Vector3d::Constant(radius));
      parts_.push_back(std::move(p));
    }
  if (!parts_.empty())
    all_ = sphereOf((lo + hi) / 2, (hi - lo).norm() / 2);
}

RayTest::Sphere RayTest::sphereOf(const Eigen::Vector3d& centre, double radius) const
{
  Sphere s;
  s.v = centre - options_.origin;
  const double distance = s.v.norm();
  s.around_origin = distance <= radius;
  s.cone2 = distance * distance - radius * radius;
  const double near = std::max(0.0, distance - radius - options_.range_tolerance);
  s.near2 = near * near;
  const double far = options_.max_shadow > 0 ? distance + radius + options_.max_shadow
                                             : std::numeric_limits<double>::infinity();
  s.far2 = far * far;
  return s;
}

bool RayTest::inSphere(const Sphere& s, const Eigen::Vector3d& d, double range2) const
{
  if (range2 < s.near2 || range2 > s.far2)
    return false;
  if (s.around_origin)
    return true;
  const double along = d.dot(s.v);
  return along > 0 && along * along >= range2 * s.cone2;
}

std::size_t RayTest::boxOf(const uint8_t* point) const
{
  if (!by_time_)
    return boxes_;
  const PointTime& pt = *options_.time;
  const double raw = readScalar(point + pt.offset, pt.type);
  const double t = raw * pt.scale + pt.shift;
  if (!std::isfinite(t))
    return boxes_;
  std::size_t best = 0;
  for (std::size_t k = 1; k < options_.box_times.size(); ++k)
    if (std::abs(options_.box_times[k] - t) < std::abs(options_.box_times[best] - t))
      best = k;
  return best;
}

template <typename Scalar>
void RayTest::mark(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz, uint8_t* inside) const
{
  const double min_range2 = options_.min_range * options_.min_range;
  for (uint32_t i = 0; i < n; ++i)
  {
    if (inside[i])
      continue;
    const uint8_t* point = chunk + i * step;
    Scalar x, y, z;
    std::memcpy(&x, point + xyz.x, sizeof x);
    std::memcpy(&y, point + xyz.y, sizeof y);
    std::memcpy(&z, point + xyz.z, sizeof z);
    const Eigen::Vector3d p(x, y, z);
    if (!p.allFinite())
      continue;
    const Eigen::Vector3d d = p - options_.origin;
    const double range2 = d.squaredNorm();
    if (range2 < min_range2)
    {
      inside[i] = 1;
      continue;
    }
    if (parts_.empty() || !inSphere(all_, d, range2))
      continue;  // most returns: not looking at the robot
    const std::size_t box = boxOf(point);
    for (const Part& part : parts_)
      if ((box == boxes_ || part.box == box) && inSphere(part.sphere, d, range2) &&
          shadowedBy(part.part, part.origin, part.part_from_cloud * p, options_))
      {
        inside[i] = 1;
        break;
      }
  }
}

template void RayTest::mark<float>(const uint8_t*, uint32_t, std::size_t, const XyzAccess&, uint8_t*) const;
template void RayTest::mark<double>(const uint8_t*, uint32_t, std::size_t, const XyzAccess&, uint8_t*) const;

}  // namespace aabb_body_filter
