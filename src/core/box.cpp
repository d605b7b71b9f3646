#include "aabb_body_filter/box.hpp"

#include <cmath>
#include <limits>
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

void validateCorners(const Eigen::Vector3d& min, const Eigen::Vector3d& max)
{
  if (!min.allFinite() || !max.allFinite())
    throw std::invalid_argument("box corners must be finite, got min " + str(min) + " max " + str(max));
  if ((min.array() > max.array()).any())
    throw std::invalid_argument("box min " + str(min) + " exceeds max " + str(max) + " on some axis");
}
}  // namespace

void validatePart(const BoxPart& part)
{
  validateCorners(part.min, part.max);
  validateRigid(part.part_from_box.matrix());
  const std::string rule = shapeRuleProblem(part);
  if (!rule.empty())
    throw std::invalid_argument(rule);
}

void validateBox(const Box& box)
{
  validateCorners(box.min, box.max);
  validateRigid(box.box_from_cloud.matrix());
  if (box.box_from_cloud_end)
    validateRigid(box.box_from_cloud_end->matrix());
  for (const BoxPart& part : box.parts)
    validatePart(part);
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> boundsOfParts(const std::vector<BoxPart>& parts)
{
  if (parts.empty())
    throw std::invalid_argument("no parts to bound");
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const BoxPart& part : parts)
  {
    validatePart(part);
    const Eigen::Isometry3d box_from_part = part.part_from_box.inverse();
    // An oriented box's exact bounds: its centre +- |R| half-extents.
    const Eigen::Vector3d centre = box_from_part * ((part.min + part.max) / 2);
    const Eigen::Vector3d half = box_from_part.linear().cwiseAbs() * ((part.max - part.min) / 2);
    lo = lo.cwiseMin(centre - half);
    hi = hi.cwiseMax(centre + half);
  }
  return {lo, hi};
}

BoxMotion::BoxMotion(const Box& box)
  : q0(box.box_from_cloud.linear()),
    q1(box.box_from_cloud_end.value_or(box.box_from_cloud).linear()),
    t0(box.box_from_cloud.translation()),
    t1(box.box_from_cloud_end.value_or(box.box_from_cloud).translation())
{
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
