// Every shape posed and bounded in the base frame (ShapePoser, aabb_publisher's per robot state).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "aabb_body_filter/shape_poser.hpp"

using namespace aabb_body_filter;

namespace
{
Eigen::Isometry3d turnedAboutY(double angle, const Eigen::Vector3d& at)
{
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() = at;
  return pose;
}
}  // namespace

TEST(ShapePoser, ACylinderTurnedOnItsSideIsBoundedByItsDiscsAndItsLength)
{
  // a cylinder of radius 0.1 and half-length 0.3 along its z, on link 1, the link turned 90 degrees about y
  ShapeExtent cylinder;
  cylinder.link = 1;
  cylinder.half = {0, 0, 0.3};
  cylinder.disc = 0.1;
  cylinder.pad = 0.01;
  const ShapePoser poser({cylinder});
  PosedShapes out;
  poser.pose({Eigen::Isometry3d::Identity(), turnedAboutY(M_PI / 2, {1, 0, 0})}, 2.0, out);
  // along x its length, along y and z its discs; the padding twice (padding_scale 2)
  EXPECT_TRUE(out.lo[0].isApprox(Eigen::Vector3d(0.68, -0.12, -0.12), 1e-12)) << out.lo[0].transpose();
  EXPECT_TRUE(out.hi[0].isApprox(Eigen::Vector3d(1.32, 0.12, 0.12), 1e-12)) << out.hi[0].transpose();
  EXPECT_TRUE(out.positions[0].isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_NEAR(std::abs(out.orientations[0].y()), std::sin(M_PI / 4), 1e-12);
  EXPECT_GE(out.orientations[0].w(), 0.0);
}

TEST(ShapePoser, TheBodysBoundsHoldEveryShapes)
{
  ShapeExtent ball, box;
  ball.ball = 0.05;
  box.link = 1;
  box.half = {0.1, 0.2, 0.3};
  box.link_from_shape.translation() = Eigen::Vector3d(0, 0, 1);
  const ShapePoser poser({ball, box});
  PosedShapes out;
  poser.pose({Eigen::Isometry3d::Identity(), Eigen::Isometry3d(Eigen::Translation3d(2, 0, 0))}, 1.0, out);
  EXPECT_TRUE(out.min.isApprox(Eigen::Vector3d(-0.05, -0.2, -0.05)));
  EXPECT_TRUE(out.max.isApprox(Eigen::Vector3d(2.1, 0.2, 1.3)));
}

TEST(ShapePoser, TheBodyHoldsTheLinksPosesAndTheAabbWithItsTolerance)
{
  ShapeExtent box;
  box.half = {0.1, 0.2, 0.3};
  const ShapePoser poser({box});
  PosedBody body;
  poser.poseBody({turnedAboutY(M_PI / 2, {1, 0, 0})}, 1.0, {0.02, 0.04, 0.06}, body);
  // turned on its side the box's z half-extent lies along x
  EXPECT_TRUE(body.aabb.min.isApprox(Eigen::Vector3d(0.69, -0.22, -0.13), 1e-12)) << body.aabb.min.transpose();
  EXPECT_TRUE(body.aabb.size.isApprox(Eigen::Vector3d(0.62, 0.44, 0.26), 1e-12)) << body.aabb.size.transpose();
  ASSERT_EQ(body.base_from_links.size(), 1u);
  EXPECT_TRUE(body.base_from_links[0].translation().isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(body.base_from_links[0].linear().isApprox(turnedAboutY(M_PI / 2, {1, 0, 0}).linear()));
}

TEST(ShapePoser, NoShapeOrALinkNotPosedIsRefused)
{
  EXPECT_THROW(ShapePoser({}), std::invalid_argument);
  ShapeExtent shape;
  shape.link = 3;
  PosedShapes out;
  EXPECT_THROW(ShapePoser({shape}).pose({Eigen::Isometry3d::Identity()}, 1.0, out), std::invalid_argument);
}
