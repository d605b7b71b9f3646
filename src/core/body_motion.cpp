#include "aabb_body_filter/body_motion.hpp"

#include <algorithm>

#include <Eigen/Geometry>

namespace aabb_body_filter
{
namespace
{
constexpr double kStill = 1e-4;  // m: a part that moves less is where it was

bool sameBody(const StampedBox& a, const StampedBox& b)
{
  if (a.frame_id != b.frame_id || a.parts.size() != b.parts.size())
    return false;
  for (std::size_t i = 0; i < a.parts.size(); ++i)
    if (a.parts[i].name != b.parts[i].name || a.parts[i].shape != b.parts[i].shape)
      return false;
  return true;
}

// How far the part reaches from its origin (m): a turn moves none of its points further than this
// times the angle.
double reach(const BoxPart& part)
{
  return std::max(part.min.norm(), part.max.norm());
}

// part <- box `s` steps past b, a being one step before it; `travel` grows to the farthest any of
// its points went (m).
Eigen::Isometry3d poseCarriedOn(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s, double part_reach,
                            double& travel)
{
  const Eigen::Isometry3d from = a.inverse(), to = b.inverse();  // box <- part
  const Eigen::AngleAxisd turn(Eigen::Matrix3d(to.linear() * from.linear().transpose()));
  const Eigen::Vector3d step = to.translation() - from.translation();
  travel = std::max(travel, s * (step.norm() + turn.angle() * part_reach));
  Eigen::Isometry3d moved = Eigen::Isometry3d::Identity();
  moved.linear() = Eigen::AngleAxisd(turn.angle() * s, turn.axis()).toRotationMatrix() * to.linear();
  moved.translation() = to.translation() + s * step;
  return moved.inverse();
}
}  // namespace

std::optional<StampedBox> movedOn(const StampedBox& before, const StampedBox& last, int64_t at_ns)
{
  if (before.stamp_ns >= last.stamp_ns || at_ns <= last.stamp_ns || !sameBody(before, last))
    return std::nullopt;
  const double s = double(at_ns - last.stamp_ns) / double(last.stamp_ns - before.stamp_ns);
  StampedBox moved = last;
  moved.stamp_ns = at_ns;
  double travel = 0;
  if (last.parts.empty())
  {
    const Eigen::Vector3d lo = last.min + s * (last.min - before.min), hi = last.max + s * (last.max - before.max);
    moved.min = lo.cwiseMin(hi);
    moved.max = lo.cwiseMax(hi);
    travel = std::max((moved.min - last.min).cwiseAbs().maxCoeff(), (moved.max - last.max).cwiseAbs().maxCoeff());
  }
  else
  {
    for (std::size_t i = 0; i < last.parts.size(); ++i)
      moved.parts[i].part_from_box =
          poseCarriedOn(before.parts[i].part_from_box, last.parts[i].part_from_box, s, reach(last.parts[i]), travel);
    std::tie(moved.min, moved.max) = boundsOfParts(moved.parts);
  }
  if (travel < kStill)
    return std::nullopt;
  return moved;
}

}  // namespace aabb_body_filter
