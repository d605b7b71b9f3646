// One box's bounds as plain scalars (internal to the core): rows of box <- cloud, then the bounds,
// for the tight loops that test every point of a cloud.
#pragma once

#include <Eigen/Geometry>

namespace aabb_body_filter
{
template <typename Scalar>
struct BoxTest
{
  Scalar r[3][3], t[3], lo[3], hi[3];
};

template <typename Scalar>
BoxTest<Scalar> prepareTest(const Eigen::Isometry3d& frame_from_cloud, const Eigen::Vector3d& min,
                            const Eigen::Vector3d& max)
{
  BoxTest<Scalar> test;
  const auto& m = frame_from_cloud.matrix();
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
      test.r[i][j] = Scalar(m(i, j));
    test.t[i] = Scalar(m(i, 3));
    test.lo[i] = Scalar(min[i]);
    test.hi[i] = Scalar(max[i]);
  }
  return test;
}

// Whether q = r p + t lies in the box; sums in this order, without fused multiply-adds, in every
// path that tests a point, so that each gives the same verdict. A NaN coordinate fails.
template <typename Scalar>
inline bool insideTest(const BoxTest<Scalar>& b, Scalar x, Scalar y, Scalar z)
{
  const Scalar qx = b.r[0][0] * x + b.r[0][1] * y + b.r[0][2] * z + b.t[0];
  const Scalar qy = b.r[1][0] * x + b.r[1][1] * y + b.r[1][2] * z + b.t[1];
  const Scalar qz = b.r[2][0] * x + b.r[2][1] * y + b.r[2][2] * z + b.t[2];
  return (qx >= b.lo[0]) & (qx <= b.hi[0]) & (qy >= b.lo[1]) & (qy <= b.hi[1]) & (qz >= b.lo[2]) & (qz <= b.hi[2]);
}
}  // namespace aabb_body_filter
