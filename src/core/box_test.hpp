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

// q = r p + t, the point in the box's frame: sums in this order, without fused multiply-adds, in
// every path that tests a point, so that each gives the same verdict.
template <typename Scalar>
struct InFrame
{
  Scalar x, y, z;
};

template <typename Scalar>
inline InFrame<Scalar> inFrame(const BoxTest<Scalar>& b, Scalar x, Scalar y, Scalar z)
{
  return {b.r[0][0] * x + b.r[0][1] * y + b.r[0][2] * z + b.t[0], b.r[1][0] * x + b.r[1][1] * y + b.r[1][2] * z + b.t[1],
          b.r[2][0] * x + b.r[2][1] * y + b.r[2][2] * z + b.t[2]};
}

// Whether the point lies in the box's bounds. A NaN coordinate fails.
template <typename Scalar>
inline bool insideTest(const BoxTest<Scalar>& b, Scalar x, Scalar y, Scalar z)
{
  const InFrame<Scalar> q = inFrame(b, x, y, z);
  return (q.x >= b.lo[0]) & (q.x <= b.hi[0]) & (q.y >= b.lo[1]) & (q.y <= b.hi[1]) & (q.z >= b.lo[2]) & (q.z <= b.hi[2]);
}
}  // namespace aabb_body_filter
