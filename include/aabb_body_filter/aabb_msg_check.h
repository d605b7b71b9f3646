// Checks an AABB message before use; shared by the rviz display and the nodelet (ROS glue).
#pragma once

#include <cmath>
#include <string>

#include <aabb_body_filter/AABB.h>

namespace aabb_body_filter
{
// Why the message cannot be used, or an empty string when it can (as ros_conversions.aabb_problem).
inline std::string aabbProblem(const AABB& msg)
{
  if (msg.header.frame_id.empty())
    return "empty header.frame_id";
  const double values[] = {msg.aabb_min.x, msg.aabb_min.y, msg.aabb_min.z,
                           msg.aabb_size.x, msg.aabb_size.y, msg.aabb_size.z};
  for (double v : values)
    if (!std::isfinite(v))
      return "non-finite aabb_min or aabb_size";
  if (msg.aabb_size.x < 0 || msg.aabb_size.y < 0 || msg.aabb_size.z < 0)
    return "negative aabb_size";
  return "";
}

}  // namespace aabb_body_filter
