// Whether an AABB (as the message carries it: frame, minimum corner, size) can be used.
#pragma once

#include <string>

#include <Eigen/Core>

namespace aabb_body_filter
{
// Why the box cannot be used, or an empty string when it can: an empty frame, a non-finite value,
// a negative size, or a maximum corner (min + size) that overflows.
std::string aabbProblem(const std::string& frame_id, const Eigen::Vector3d& min, const Eigen::Vector3d& size);

}  // namespace aabb_body_filter
