#include "aabb_body_filter/box.hpp"

#include <sstream>
#include <stdexcept>

namespace aabb_body_filter
{
namespace
{
// Tolerates transforms that went through float32 or a few multiplications.
constexpr double kRigidTolerance = 1e-4;

std::string str(const Eigen::Vector3d& v)
{
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

void validateRigid(const Eigen::Matrix4d& m)
{
  if (!m.allFinite())
    throw std::invalid_argument("box transform has non-finite entries");
  if (!m.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), kRigidTolerance))
    throw std::invalid_argument("box transform is not rigid: last row must be (0, 0, 0, 1)");
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double orthonormal_error = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthonormal_error > kRigidTolerance || r.determinant() < 0)
    throw std::invalid_argument("box transform is not rigid: its rotation is not orthonormal with determinant +1");
}
}  // namespace

void validateBox(const Box& box)
{
  if (!box.min.allFinite() || !box.max.allFinite())
    throw std::invalid_argument("box corners must be finite, got min " + str(box.min) + " max " + str(box.max));
  if ((box.min.array() > box.max.array()).any())
    throw std::invalid_argument("box min " + str(box.min) + " exceeds max " + str(box.max) + " on some axis");
  validateRigid(box.box_from_cloud.matrix());
}

Box makeBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Matrix4d& box_from_cloud)
{
  validateRigid(box_from_cloud);
  Box box;
  box.min = min;
  box.max = max;
  box.box_from_cloud.matrix() = box_from_cloud;
  validateBox(box);
  return box;
}

}  // namespace aabb_body_filter
