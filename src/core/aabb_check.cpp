#include "aabb_body_filter/aabb_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aabb_body_filter/rotation.hpp"

namespace aabb_body_filter
{
std::string aabbProblem(const std::string& frame_id, const Eigen::Vector3d& min, const Eigen::Vector3d& size)
{
  if (frame_id.empty())
    return "empty header.frame_id";
  if (!min.allFinite() || !size.allFinite())
    return "non-finite aabb_min or aabb_size";
  if ((size.array() < 0).any())
  {
    char text[128];
    std::snprintf(text, sizeof text, "negative aabb_size (%g, %g, %g)", size.x(), size.y(), size.z());
    return text;
  }
  if (!(min + size).allFinite())
    return "aabb_min + aabb_size overflows";
  return "";
}

namespace
{
// float32 rounding of a unit quaternion stays far inside this; anything else is not a rotation.
constexpr double kUnitTolerance = 1e-3;
}  // namespace

namespace
{
std::string poseProblem(const Eigen::Vector3d& position, const Eigen::Vector4d& orientation_xyzw)
{
  const double norm = orientation_xyzw.norm();
  if (!position.allFinite() || !std::isfinite(norm) || std::abs(norm - 1) > kUnitTolerance)
  {
    char text[96];
    std::snprintf(text, sizeof text, "a non-finite position or a quaternion of norm %g", norm);
    return text;
  }
  return "";
}

// A hull's planes from its outward triangles, each plane once.
std::vector<Eigen::Vector4d> planesOf(const PosedShape& s)
{
  std::vector<Eigen::Vector4d> planes;
  for (const auto& t : s.triangles)
  {
    const Eigen::Vector3d a = s.vertices[t[0]], b = s.vertices[t[1]], c = s.vertices[t[2]];
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-12)
      continue;  // a sliver: its neighbours hold the plane
    n.normalize();
    const Eigen::Vector4d plane(n.x(), n.y(), n.z(), n.dot(a));
    const bool known = std::any_of(planes.begin(), planes.end(),
                                   [&](const Eigen::Vector4d& p) { return (p - plane).cwiseAbs().maxCoeff() < 1e-9; });
    if (!known)
      planes.push_back(plane);
  }
  return planes;
}

std::string shapeProblem(const PosedShape& s)
{
  if (s.type > kCylinder)
    return "shape type " + std::to_string(s.type) + " is no box (1), sphere (2), cylinder (3) or hull (0)";
  const std::size_t wanted = s.type == kBox ? 3 : s.type == kCylinder ? 2 : s.type == kSphere ? 1 : 0;
  if (s.dimensions.size() < wanted)
    return "needs " + std::to_string(wanted) + " dimensions, got " + std::to_string(s.dimensions.size());
  for (std::size_t i = 0; i < wanted; ++i)
  {
    const double d = s.dimensions[i];
    // A flat box is a box (inclusive bounds); a round shape needs a radius.
    if (!std::isfinite(d) || d < 0 || (s.type != kBox && d == 0))
    {
      char text[112];
      std::snprintf(text, sizeof text, "dimension %zu is %g: it must be finite and above 0%s", i, d,
                    s.type == kBox ? " or 0" : "");
      return text;
    }
  }
  if (!std::isfinite(s.padding) || s.padding < 0)
    return "padding " + std::to_string(s.padding) + " is not a finite length >= 0";
  if (s.type != kHull)
    return "";
  if (s.vertices.size() < 4)
    return "a hull of " + std::to_string(s.vertices.size()) + " vertices (at least 4 that are not in one plane)";
  double scale = 0;
  for (const Eigen::Vector3d& v : s.vertices)
  {
    if (!v.allFinite())
      return "a hull vertex is not finite";
    scale = std::max(scale, v.cwiseAbs().maxCoeff());
  }
  for (const auto& t : s.triangles)
    for (uint32_t i : t)
      if (i >= s.vertices.size())
        return "a hull triangle names vertex " + std::to_string(i) + " of " + std::to_string(s.vertices.size());
  const std::vector<Eigen::Vector4d> planes = planesOf(s);
  if (planes.size() < 4)
    return "a hull of " + std::to_string(planes.size()) + " planes spans no volume";
  for (const Eigen::Vector4d& p : planes)
    for (const Eigen::Vector3d& v : s.vertices)
      if (p.head<3>().dot(v) > p[3] + 1e-6 * std::max(scale, 1.0))
        return "the hull is not convex or its triangles do not face outward";
  return "";
}
}  // namespace

std::string linkBoxesProblem(const std::string& frame_id, const std::vector<LinkBox>& links)
{
  if (frame_id.empty())
    return "empty header.frame_id";
  if (links.empty())
    return "no link boxes";
  for (const LinkBox& l : links)
  {
    const std::string problem = aabbProblem(frame_id, l.min, l.size);
    if (!problem.empty())
      return "link '" + l.link + "': " + problem;
    const std::string pose = poseProblem(l.position, l.orientation_xyzw);
    if (!pose.empty())
      return "link '" + l.link + "': " + pose;
    if (!(l.padding >= 0 && 2 * l.padding <= l.size.minCoeff()))
      return "link '" + l.link + "': padding " + std::to_string(l.padding) + " is not within 0 and half its smallest size";
  }
  return "";
}

std::vector<BoxPart> partsOf(const std::vector<LinkBox>& links)
{
  std::vector<BoxPart> parts;
  for (const LinkBox& l : links)
    parts.push_back(
        BoxPart{l.min, l.min + l.size, poseOf(l.position, l.orientation_xyzw).inverse(), PartShape::Box, 0, {}, l.link,
                l.padding});
  return parts;
}

std::string bodyShapesProblem(const std::string& frame_id, const std::vector<PosedShape>& shapes)
{
  if (frame_id.empty())
    return "empty header.frame_id";
  if (shapes.empty())
    return "no shapes";
  for (const PosedShape& s : shapes)
  {
    std::string problem = shapeProblem(s);
    if (problem.empty())
      problem = poseProblem(s.position, s.orientation_xyzw);
    if (!problem.empty())
      return "link '" + s.link + "': " + problem;
  }
  return "";
}

std::vector<BoxPart> partsOf(const std::vector<PosedShape>& shapes)
{
  std::vector<BoxPart> parts;
  for (const PosedShape& s : shapes)
  {
    BoxPart part;
    part.name = s.link;
    part.padding = s.padding;
    part.part_from_box = poseOf(s.position, s.orientation_xyzw).inverse();
    switch (s.type)
    {
      case kBox:
        part.shape = PartShape::Box;
        part.max = Eigen::Vector3d(s.dimensions[0], s.dimensions[1], s.dimensions[2]) / 2;
        break;
      case kCylinder:
        part.shape = PartShape::Cylinder;
        part.radius = s.dimensions[1];
        part.max = Eigen::Vector3d(part.radius, part.radius, s.dimensions[0] / 2);
        break;
      case kSphere:
        part.shape = PartShape::Sphere;
        part.radius = s.dimensions[0];
        part.max = Eigen::Vector3d::Constant(part.radius);
        break;
      default:
        part.shape = PartShape::Hull;
        part.planes = planesOf(s);
        part.min = part.max = s.vertices[0];
        for (const Eigen::Vector3d& v : s.vertices)
        {
          part.min = part.min.cwiseMin(v);
          part.max = part.max.cwiseMax(v);
        }
        break;
    }
    if (part.shape != PartShape::Hull)
      part.min = -part.max;
    parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace aabb_body_filter
