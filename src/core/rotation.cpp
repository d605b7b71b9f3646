#include "aabb_body_filter/rotation.hpp"

namespace aabb_body_filter
{
Eigen::Isometry3d poseOf(const Eigen::Vector3d& translation, const Eigen::Vector4d& rotation_xyzw)
{
  const Eigen::Vector4d q = rotation_xyzw.normalized();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
  pose.translation() = translation;
  return pose;
}

Eigen::Vector4d quaternionOf(const Eigen::Matrix3d& rotation)
{
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0)
    q.coeffs() = -q.coeffs();
  return q.coeffs();  // Eigen keeps x, y, z, w
}

}  // namespace aabb_body_filter
