#include "aabb_body_filter/aabb_check.hpp"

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
    const double norm = l.orientation_xyzw.norm();
    if (!l.position.allFinite() || !std::isfinite(norm) || std::abs(norm - 1) > kUnitTolerance)
    {
      char text[96];
      std::snprintf(text, sizeof text, "a non-finite position or a quaternion of norm %g", norm);
      return "link '" + l.link + "': " + text;
    }
  }
  return "";
}

std::vector<BoxPart> partsOf(const std::vector<LinkBox>& links)
{
  std::vector<BoxPart> parts;
  for (const LinkBox& l : links)
  {
    parts.push_back(BoxPart{l.min, l.min + l.size, poseOf(l.position, l.orientation_xyzw).inverse()});
  }
  return parts;
}

}  // namespace aabb_body_filter
