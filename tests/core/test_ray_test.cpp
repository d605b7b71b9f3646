// The ray test: where rays enter each kind of part, what a part shadows, the parts left out for
// holding the sensor, and the crop with it.
#include <gtest/gtest.h>

#include <cstring>

#include "aabb_body_filter/aabb_check.hpp"
#include "aabb_body_filter/crop.hpp"
#include "aabb_body_filter/ray_test.hpp"

using namespace aabb_body_filter;

namespace
{
BoxPart cube(double half, const std::string& name = "cube")
{
  return BoxPart{Eigen::Vector3d::Constant(-half), Eigen::Vector3d::Constant(half), Eigen::Isometry3d::Identity(),
                 PartShape::Box, 0, {}, name, 0};
}

BoxPart round(PartShape shape, double radius, double half_length)
{
  BoxPart p = cube(radius);
  p.shape = shape;
  p.radius = radius;
  p.min.z() = -half_length;
  p.max.z() = half_length;
  return p;
}

RayOptions options(double tolerance, double shadow, Eigen::Vector3d origin = Eigen::Vector3d(-2, 0, 0))
{
  return RayOptions{true, origin, tolerance, shadow, 0};
}

const Eigen::Vector3d kSensor(-2, 0, 0);
}  // namespace

TEST(RayTest, EntryIntoEachKind)
{
  EXPECT_NEAR(rayEntry(cube(0.5), kSensor, {2, 0, 0}, 0), 1.5, 1e-12);
  EXPECT_NEAR(rayEntry(round(PartShape::Sphere, 0.5, 0.5), kSensor, {2, 0, 0}, 0), 1.5, 1e-12);
  EXPECT_NEAR(rayEntry(round(PartShape::Cylinder, 0.5, 1.0), kSensor, {2, 0, 0}, 0), 1.5, 1e-12);
  BoxPart hull = cube(0.5);
  hull.shape = PartShape::Hull;
  for (int i = 0; i < 3; ++i)
    for (double sign : {-1.0, 1.0})
    {
      Eigen::Vector4d plane = Eigen::Vector4d::Zero();
      plane[i] = sign;
      plane[3] = 0.5;
      hull.planes.push_back(plane);
    }
  EXPECT_NEAR(rayEntry(hull, kSensor, {2, 0, 0}, 0), 1.5, 1e-12);
  // past a sphere's side but through its box's corner: a miss for the sphere, a hit for the box
  EXPECT_LT(rayEntry(round(PartShape::Sphere, 0.5, 0.5), kSensor, {2, 0.9, 0.9}, 0), 0);
  EXPECT_GT(rayEntry(cube(0.5), {-2, 0.45, 0.45}, {2, 0.45, 0.45}, 0), 0);
  EXPECT_LT(rayEntry(cube(0.5), kSensor, {-1.0, 0, 0}, 0.2), 0) << "stops short of the part";
  EXPECT_NEAR(rayEntry(cube(0.5), kSensor, {-0.6, 0, 0}, 0.2), 1.5, 1e-12) << "extended into it";
}

TEST(RayTest, WhatAPartShadows)
{
  const BoxPart body = cube(0.5);
  const RayOptions o = options(0.05, 2.0);
  EXPECT_TRUE(shadowedBy(body, kSensor, {1.0, 0, 0}, o)) << "straight behind, within the distance";
  EXPECT_TRUE(shadowedBy(body, kSensor, {1.4, 0.1, 0}, o)) << "1.9 m behind the entry";
  EXPECT_FALSE(shadowedBy(body, kSensor, {3.0, 0, 0}, o)) << "beyond ~max_shadow_distance";
  EXPECT_TRUE(shadowedBy(body, kSensor, {3.0, 0, 0}, options(0.05, 0.0))) << "0: unlimited";
  EXPECT_FALSE(shadowedBy(body, kSensor, {1.0, 1.0, 0}, o)) << "beside";
  EXPECT_TRUE(shadowedBy(body, kSensor, {-0.54, 0, 0}, o)) << "in front within ~range_tolerance";
  EXPECT_FALSE(shadowedBy(body, kSensor, {-0.6, 0, 0}, o)) << "in front beyond it";
}

TEST(RayTest, PartsHoldingTheSensorAreLeftOutAndNamed)
{
  Box robot;  // the whole-robot box holds the sensor; a link box in front of it does not
  robot.min = Eigen::Vector3d(-3, -1, -1);
  robot.max = Eigen::Vector3d(1, 1, 1);
  robot.parts = {cube(0.5, "arm")};
  robot.parts.push_back(cube(0.3, "mount"));
  robot.parts.back().part_from_box.translation() = -kSensor;  // centred on the sensor
  const RayTest test({robot}, options(0.05, 2.0));
  EXPECT_EQ(test.leftOut(), std::vector<std::string>{"mount"});
  Box alone;
  alone.min = robot.min;
  alone.max = robot.max;
  EXPECT_EQ(RayTest({alone}, options(0.05, 2.0)).leftOut(), std::vector<std::string>{""});
}

TEST(RayTest, CropRemovesTheShadowAndKeepsTheRest)
{
  // a cube of 0.5 m half size at the origin of the cloud's frame (the test grows it by kRaySlack),
  // the sensor at (-2, 0, 0)
  const std::vector<Eigen::Vector3f> points = {{1.0f, 0, 0},   {3.0f, 0, 0},  {1.0f, 1.2f, 0}, {-0.54f, 0, 0},
                                               {-0.6f, 0, 0},  {-1.9f, 0, 0}, {0.2f, 0.2f, 0.2f}};
  const std::vector<bool> removed = {true, false, false, true, false, true, true};
  CloudLayout layout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}}, uint32_t(points.size()), 1, 12,
                     uint32_t(12 * points.size()), false, true};
  std::vector<uint8_t> data(layout.row_step), out(data.size()), gone(data.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    std::memcpy(data.data() + 12 * i, points[i].data(), 12);
  Box box;
  box.min = Eigen::Vector3d::Constant(-0.5);
  box.max = Eigen::Vector3d::Constant(0.5);
  RayOptions ray = options(0.05, 2.0);
  ray.min_range = 0.2;  // (-1.9, 0, 0) lies 0.1 m from the sensor
  const CropResult r = cropCloud(data.data(), data.size(), layout, {box}, CropOptions{false, true, ray}, out.data(),
                                 gone.data());
  ASSERT_EQ(r.removed_points, std::size_t(std::count(removed.begin(), removed.end(), true)));
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (removed[i])
      EXPECT_EQ(std::memcmp(gone.data() + 12 * k++, data.data() + 12 * i, 12), 0) << "point " << i;
  RayOptions off = ray;
  off.enabled = false;
  off.min_range = 0;
  EXPECT_EQ(cropCloud(data.data(), data.size(), layout, {box}, CropOptions{false, true, off}, out.data()).removed_points,
            1u)
      << "containment alone";
}
