// Quaternions as ROS messages carry them (x, y, z, w) and the rigid transforms they make: the one
// conversion every part of the package uses (bound to Python as _core.pose_matrices and
// _core.rotation_quaternions).
#pragma once

#include <Eigen/Geometry>

namespace aabb_body_filter
{
// The transform of a translation and a quaternion (x, y, z, w), normalized first as tf2 does; the
// quaternion must have a direction.
Eigen::Isometry3d poseOf(const Eigen::Vector3d& translation, const Eigen::Vector4d& rotation_xyzw);

// The unit quaternion (x, y, z, w) of a rotation matrix, w >= 0.
Eigen::Vector4d quaternionOf(const Eigen::Matrix3d& rotation);

}  // namespace aabb_body_filter
