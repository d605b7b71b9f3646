// Quaternions and the transforms they make.
#include <gtest/gtest.h>

#include <cmath>

#include "aabb_body_filter/rotation.hpp"

using namespace aabb_body_filter;

TEST(Rotation, PoseOfNormalizesTheQuaternion)
{
  const Eigen::Isometry3d p = poseOf({1, 2, 3}, {0, 0, 2, 2});  // a quarter turn about z, not normalized
  EXPECT_TRUE((p * Eigen::Vector3d(1, 0, 0)).isApprox(Eigen::Vector3d(1, 3, 3), 1e-12));
  EXPECT_TRUE(p.linear().isUnitary(1e-12));
}

TEST(Rotation, QuaternionOfARotationRoundTripsWithNonNegativeW)
{
  for (const Eigen::Vector4d& q : {Eigen::Vector4d(0.1, -0.7, 0.2, -0.5), Eigen::Vector4d(1, 0, 0, 0),
                                   Eigen::Vector4d(0, 0, 0, 1), Eigen::Vector4d(0.3, 0.3, -0.3, 0.01)})
  {
    const Eigen::Matrix3d r = poseOf(Eigen::Vector3d::Zero(), q).linear();
    const Eigen::Vector4d back = quaternionOf(r);
    EXPECT_NEAR(back.norm(), 1.0, 1e-12);
    EXPECT_GE(back[3], 0.0);
    EXPECT_TRUE(poseOf(Eigen::Vector3d::Zero(), back).linear().isApprox(r, 1e-12));
  }
}
