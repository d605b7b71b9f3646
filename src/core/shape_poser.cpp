#include "aabb_body_filter/shape_poser.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aabb_body_filter/rotation.hpp"

namespace aabb_body_filter
{
ShapePoser::ShapePoser(std::vector<ShapeExtent> shapes) : shapes_(std::move(shapes))
{
  if (shapes_.empty())
    throw std::invalid_argument("no collision shapes to bound");
}

void ShapePoser::pose(const std::vector<Eigen::Isometry3d>& base_from_links, double padding_scale,
                      PosedShapes& out) const
{
  const std::size_t n = shapes_.size();
  out.positions.resize(n);
  out.orientations.resize(n);
  out.lo.resize(n);
  out.hi.resize(n);
  out.min = Eigen::Vector3d::Constant(INFINITY);
  out.max = Eigen::Vector3d::Constant(-INFINITY);
  for (std::size_t k = 0; k < n; ++k)
  {
    const ShapeExtent& s = shapes_[k];
    if (s.link >= base_from_links.size())
      throw std::invalid_argument("a shape's link index is past the poses given");
    const Eigen::Isometry3d pose = base_from_links[s.link] * s.link_from_shape;
    const Eigen::Matrix3d r = pose.linear();
    Eigen::Vector3d half = r.cwiseAbs() * s.half;
    for (int i = 0; i < 3; ++i)
      half[i] += s.disc * std::sqrt(std::max(1.0 - r(i, 2) * r(i, 2), 0.0)) + s.ball + padding_scale * s.pad;
    out.positions[k] = pose.translation();
    out.orientations[k] = quaternionOf(r);
    out.lo[k] = pose.translation() - half;
    out.hi[k] = pose.translation() + half;
    out.min = out.min.cwiseMin(out.lo[k]);
    out.max = out.max.cwiseMax(out.hi[k]);
  }
}

void ShapePoser::poseBody(std::vector<Eigen::Isometry3d> base_from_links, double padding_scale,
                          const Eigen::Vector3d& tolerance, PosedBody& out) const
{
  pose(base_from_links, padding_scale, out.shapes);
  out.base_from_links = std::move(base_from_links);
  out.aabb = withTolerance(out.shapes.min, out.shapes.max, tolerance);
}

ToleratedBox withTolerance(const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Vector3d& tolerance)
{
  return {min - tolerance / 2, (max - min) + tolerance};
}

}  // namespace aabb_body_filter
