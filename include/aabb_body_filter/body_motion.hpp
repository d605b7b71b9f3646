// A body carried on past its newest stamp (ROS-free), for ~motion_tolerance: joint states that come
// late leave the newest body behind the robot the lidar sees.
#pragma once

#include <cstdint>
#include <optional>

#include "aabb_body_filter/box_history.hpp"

namespace aabb_body_filter
{
// `last` moved on to `at_ns` as it moved since `before`: each part's origin at its own velocity and
// its orientation at its own angular velocity; a box without parts by its corners. None when the two
// are not one body (another model or frame in between), not in time order, or when nothing moved
// by 0.1 mm: then `last` is its own prediction.
std::optional<StampedBox> movedOn(const StampedBox& before, const StampedBox& last, int64_t at_ns);

}  // namespace aabb_body_filter
