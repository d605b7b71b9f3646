#include "aabb_body_filter/aabb_check.hpp"

#include <cstdio>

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

}  // namespace aabb_body_filter
