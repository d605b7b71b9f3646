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

std::string shapeProblem(const PosedShape& s)
{
  const std::string problem = descriptionProblem(s);
  if (!problem.empty())
    return problem;
  if (!std::isfinite(s.padding) || s.padding < 0)
    return "padding " + std::to_string(s.padding) + " is not a finite length >= 0";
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
                l.padding, PartFill::LinkBox});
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
    BoxPart part = partOf(s);
    part.name = s.link;
    part.padding = s.padding;
    part.part_from_box = poseOf(s.position, s.orientation_xyzw).inverse();
    parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace aabb_body_filter
