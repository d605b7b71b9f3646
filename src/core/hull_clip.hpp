// The clip of a ray to a hull's planes (internal to the core: HullKind::clip). A hull of tens of
// planes is the costliest part the ray test clips, and most rays it clips meet it.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace aabb_body_filter
{
// Clips [t0, t1] along o + t u to every plane's n . x <= d moved out by spread * t (planes: n, d);
// false when nothing is left or a plane parallel to the ray leaves it outside. Four planes at a time
// where the CPU has AVX2, with the same products and sums as one at a time: the same result.
bool clipToPlanes(const std::vector<Eigen::Vector4d>& planes, const Eigen::Vector3d& o, const Eigen::Vector3d& u,
                  double spread, double& t0, double& t1);
}  // namespace aabb_body_filter
