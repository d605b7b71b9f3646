// One slab of a branch-free ray clip (private to the core: the ray test's float passes).
#pragma once

#include <algorithm>

namespace aabb_body_filter
{
// Clips [near, far] to slope * s <= room without a branch; `outside`: no s at all (parallel, beyond).
template <typename Scalar>
inline void clipSlab(Scalar slope, Scalar room, Scalar& near, Scalar& far, int& outside)
{
  const Scalar s = room / slope;
  far = slope > 0 ? std::min(far, s) : far;
  near = slope < 0 ? std::max(near, s) : near;
  outside |= (slope == 0) & (room < 0);
}
}  // namespace aabb_body_filter
