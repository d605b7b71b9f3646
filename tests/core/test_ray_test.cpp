// The ray test: where rays enter each kind of part, what a part shadows, the parts left out for
// holding the sensor, and the crop with it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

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

// A box that is one cube part of `half` m half size, centred on the box's frame.
Box cubeBox(double half)
{
  Box box;
  box.min = Eigen::Vector3d::Constant(-half);
  box.max = Eigen::Vector3d::Constant(half);
  box.parts = {cube(half)};
  return box;
}

RayOptions options(double tolerance, double shadow, Eigen::Vector3d origin = Eigen::Vector3d(-2, 0, 0))
{
  return RayOptions{true, origin, tolerance, shadow, 0};
}

const Eigen::Vector3d kSensor(-2, 0, 0);

// Whether the ray test of one box removes one float point.
struct RayTestProbe
{
  static bool shadowed(const Box& box, const RayOptions& ray, const Eigen::Vector3d& p)
  {
    const float xyz[3] = {float(p.x()), float(p.y()), float(p.z())};
    uint8_t inside = 0;
    RayTest(std::vector<Box>{box}, ray).mark<float>(reinterpret_cast<const uint8_t*>(xyz), 1, 12, XyzAccess{0, 4, 8},
                                                     XyzColumns<float>{&xyz[0], &xyz[1], &xyz[2]}, &inside);
    return inside;
  }
};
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
  EXPECT_TRUE(shadowedBy({body, {}}, kSensor, {1.0, 0, 0}, o)) << "straight behind, within the distance";
  EXPECT_TRUE(shadowedBy({body, {}}, kSensor, {1.4, 0.1, 0}, o)) << "1.9 m behind the entry";
  EXPECT_FALSE(shadowedBy({body, {}}, kSensor, {3.0, 0, 0}, o)) << "beyond ~max_shadow_distance";
  EXPECT_TRUE(shadowedBy({body, {}}, kSensor, {3.0, 0, 0}, options(0.05, 0.0))) << "0: unlimited";
  EXPECT_FALSE(shadowedBy({body, {}}, kSensor, {1.0, 1.0, 0}, o)) << "beside";
  EXPECT_TRUE(shadowedBy({body, {}}, kSensor, {-0.54, 0, 0}, o)) << "in front within ~range_tolerance";
  EXPECT_FALSE(shadowedBy({body, {}}, kSensor, {-0.6, 0, 0}, o)) << "in front beyond it";
}

TEST(RayTest, ABoundShadowsOnlyWithinTheRangeTolerance)
{
  BoxPart robot = cube(0.5);
  robot.fill = PartFill::RobotBox;  // the robot's AABB: mostly air
  const RayOptions o = options(0.05, 2.0);
  EXPECT_TRUE(shadowedBy({robot, {}}, kSensor, {-0.54, 0, 0}, o)) << "just in front of it";
  EXPECT_FALSE(shadowedBy({robot, {}}, kSensor, {0.54, 0, 0}, o)) << "just behind its far face";
  EXPECT_FALSE(shadowedBy({robot, {}}, kSensor, {1.0, 0, 0}, o)) << "behind it";
  EXPECT_TRUE(shadowedBy({cube(0.5), {}}, kSensor, {1.0, 0, 0}, o)) << "a shape shadows";
}

TEST(RayTest, ALinkBoxHidesWhatLiesBehindItsOutlineOnly)
{
  // a link's box of 0.5 m half size, 2 m from the sensor, grown by 1 cm: its core is 0.49 m and less
  // (no padding of its own here)
  Box box = cubeBox(0.5);
  box.parts[0].fill = PartFill::LinkBox;
  RayOptions o = options(0.05, 2.0, {-2.5, 0, 0});
  o.padding = 0.01;
  const std::vector<RayPart> parts = rayParts(box, o.origin, o);
  ASSERT_TRUE(parts[0].core);
  EXPECT_NEAR(parts[0].core->max.y(), 0.49, 1e-5);
  EXPECT_FALSE(shadowedBy(parts[0], o.origin, {1.0, 0, 0}, o)) << "behind its middle: seen through its air";
  EXPECT_TRUE(shadowedBy(parts[0], o.origin, {1.0, 0.495 * 3.5 / 2, 0}, o)) << "behind its outline";
  EXPECT_TRUE(shadowedBy(parts[0], o.origin, {-0.54, 0, 0}, o)) << "just in front of it";
}

TEST(RayTest, AGrazingRaysNoiseIsMeasuredFromTheModelsSurface)
{
  // a cube of 0.5 m half size padded by 1.5 cm, its top seen at 3.8 degrees: the ray enters the
  // padding 22.5 cm before the top, farther than ~range_tolerance
  const Box box = cubeBox(0.5);
  RayOptions o = options(0.05, 2.0, {-1.5, 0, 0.6});
  o.padding = 0.015;
  const RayPart part = rayParts(box, o.origin, o)[0];
  const Eigen::Vector3d top(0, 0, 0.5), u = (top - o.origin).normalized();
  EXPECT_EQ(shadowOf(part, o.origin, top + 0.03 * u, o), Shadow::Body) << "3 cm of noise behind the top";
  EXPECT_EQ(shadowOf(part, o.origin, top - 0.03 * u, o), Shadow::Body) << "3 cm in front of it";
  EXPECT_EQ(shadowOf(part, o.origin, top + 0.2 * u, o), Shadow::Body) << "past the noise: seen through it";
  // a ray over the top's far edge, 1 cm above it: in the padding all along, never in the cube
  const Eigen::Vector3d above(0.4, 0, 0.51), v = (above - o.origin).normalized();
  EXPECT_EQ(shadowOf(part, o.origin, above + 0.1 * v, o), Shadow::Band) << "beyond its edge: its band";
}

TEST(RayTest, ThePaddingIsMetricFarAwayAndBoundedInAngleNearby)
{
  EXPECT_DOUBLE_EQ(rayPadding(0.01, 2.0), 0.01);
  EXPECT_NEAR(rayPadding(0.01, 0.08), 0.08 * std::tan(kMaxPaddingAngle), 1e-12) << "8 cm away: 5.6 mm";
  EXPECT_EQ(rayPadding(0.01, -1.0), 0.0);
  // a 0.5 m cube 2 m away grows by 1 cm; so does a 5 cm cube 5 cm from the sensor, but a ray must
  // also pass within 4 degrees of it
  const Box far = cubeBox(0.5);
  RayOptions padded = options(0.05, 2.0, {-2.5, 0, 0});
  padded.padding = 0.01;
  const RayPart far_part = rayParts(far, {-2.5, 0, 0}, padded)[0];
  EXPECT_NEAR(far_part.part.max.y(), 0.51, 1e-5);
  EXPECT_FALSE(far_part.near);
  // a return whose ray passes 5 mm beside the far cube is the body's with the padding, not without it
  const Eigen::Vector3d beside(1.0, 0.505 * 3.5 / 2, 0);  // y = 0.505 at the near face, x = -0.5
  EXPECT_TRUE(RayTestProbe::shadowed(far, padded, beside));
  padded.padding = 0;
  EXPECT_FALSE(RayTestProbe::shadowed(far, padded, beside));
  padded.padding = 0.01;
  Box near = far;
  near.parts = {cube(0.05)};
  const Eigen::Vector3d o(-0.1, 0, 0);
  const RayPart near_part = rayParts(near, o, padded)[0];
  EXPECT_NEAR(near_part.part.max.y(), 0.06, 1e-5);
  EXPECT_TRUE(near_part.near);
  // rays past the near face's rim, 7 cm away (4 degrees there: 4.9 mm), 2 mm and 11 mm beside it in
  // the face's plane (1.3 mm and 7 mm from the rim itself)
  const auto past_rim = [&](double beside_rim) {
    return Eigen::Vector3d(1.0, (0.05 + beside_rim) / 0.05 * 1.1, 0);  // through (-0.05, 0.05 + beside_rim)
  };
  EXPECT_NE(shadowOf(near_part, o, past_rim(0.002), padded), Shadow::None);
  EXPECT_EQ(shadowOf(near_part, o, past_rim(0.011), padded), Shadow::None) << "within 1 cm, but past 4 degrees";
  EXPECT_NE(shadowOf(rayParts(far, {-2.5, 0, 0}, padded)[0], {-2.5, 0, 0}, {1.0, 0.508 * 3.5 / 2, 0}, padded),
            Shadow::None)
      << "8 mm beside the far cube: within its 1 cm";
}

namespace
{
// Which returns of a row (over a row of no returns: an organized cloud) the crop removes with box.
std::vector<bool> removedOfRow(const std::vector<Eigen::Vector3d>& row, const Box& box, const RayOptions& ray)
{
  const uint32_t n = uint32_t(row.size());
  CloudLayout layout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}}, n, 2, 12, 12 * n, false, false};
  std::vector<float> xyz(6 * n, std::numeric_limits<float>::quiet_NaN());
  for (uint32_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k)
      xyz[3 * i + k] = float(row[i][k]);
  std::vector<uint8_t> out(xyz.size() * 4);
  cropCloud(reinterpret_cast<const uint8_t*>(xyz.data()), out.size(), layout, {box}, CropOptions{false, true, ray},
            out.data());
  std::vector<bool> removed;
  for (uint32_t i = 0; i < n; ++i)
  {
    float x;
    std::memcpy(&x, out.data() + 12 * i, 4);
    removed.push_back(std::isnan(x));
  }
  return removed;
}

// One row of returns along rays from the origin in the x-y plane at these slopes (y / x) and these
// x: which the crop removes against a 0.2 m cube at x = 1 m, grown and shrunk by 1 cm (its band:
// slopes 0.0947 to 0.1222 at its near face).
std::vector<bool> removedInRow(const std::vector<std::pair<double, double>>& slope_and_x)
{
  std::vector<Eigen::Vector3d> row;
  for (const auto& [slope, x] : slope_and_x)
    row.emplace_back(x, slope * x, 0);
  Box box;
  box.min = Eigen::Vector3d(0.9, -0.1, -0.1);
  box.max = Eigen::Vector3d(1.1, 0.1, 0.1);
  box.parts = {cube(0.1)};
  box.parts[0].part_from_box.translation() = Eigen::Vector3d(-1, 0, 0);
  RayOptions ray = options(0.1, 2.5, Eigen::Vector3d::Zero());
  ray.padding = 0.01;
  return removedOfRow(row, box, ray);
}
}  // namespace

// A part 3 cm from the sensor whose real surface lies 3 mm inside its model: a ray that crosses the
// model's far edge 8 cm away, inside the model shrunk by rayPadding at its nearest (2 mm there) but
// outside the real part, sees the ground 1.3 m away. That ground is not the body's: the inner is
// the model shrunk by the whole padding, since the real part stands within it of the model
// everywhere, and the angle bounds only the growth.
TEST(RayTest, TheGroundPastTheFarEdgeOfAPartBesideTheSensorIsNotItsShadow)
{
  // a 10 cm cube, its top 2.5 cm below the sensor, from 2 cm to 12 cm ahead of it
  Box box;
  box.min = Eigen::Vector3d(0.02, -0.05, -0.125);
  box.max = Eigen::Vector3d(0.12, 0.05, -0.025);
  box.parts = {cube(0.05)};
  box.parts[0].part_from_box.translation() = Eigen::Vector3d(-0.07, 0, 0.075);
  RayOptions ray = options(0.1, 2.5, Eigen::Vector3d::Zero());
  ray.padding = 0.01;
  // rays down the x-z plane at these slopes (z / x): the real part's top (3 mm below the model's) at
  // -0.26 and -0.25, the ground at z = -0.3 past it
  std::vector<Eigen::Vector3d> row;
  for (const double slope : {-0.26, -0.25, -0.235, -0.22, -0.205, -0.19})
  {
    const double x = slope < -0.24 ? 0.028 / -slope : 0.3 / -slope;
    row.emplace_back(x, 0, slope * x);
  }
  const std::vector<bool> removed = removedOfRow(row, box, ray);
  EXPECT_TRUE(removed[0] && removed[1]) << "the part's own returns";
  EXPECT_FALSE(removed[2]) << "the ground seen past the real part, through the model's rim";
  EXPECT_FALSE(removed[3] || removed[4] || removed[5]) << "the ground beyond";
}

TEST(RayTest, BehindThePaddingBandOnlyWhatLiesInFrontOfTheSceneBesideIt)
{
  // the cube's face at 0.9 m; a mixed pixel at 2 m in its band; the wall at 3 m
  const std::vector<bool> veil = removedInRow({{0.05, 0.9}, {0.08, 0.9}, {0.1, 2.0}, {0.115, 3.0}, {0.13, 3.0},
                                               {0.145, 3.0}, {0.16, 3.0}});
  EXPECT_EQ(veil, (std::vector<bool>{true, true, true, false, false, false, false}))
      << "the mixed pixel goes; the wall in the band beside it stays";
  // the same ray at 2 m, but on a surface seen at a grazing angle (x rising 0.2 m a column): it stays
  const std::vector<bool> ground = removedInRow({{0.05, 0.9}, {0.08, 0.9}, {0.1, 2.0}, {0.115, 2.2}, {0.13, 2.4},
                                                 {0.145, 2.6}, {0.16, 2.8}});
  EXPECT_FALSE(ground[2]) << "on a surface that goes on beyond it";
  // the same ray at 2 m, on the ground where it meets a wall: the return beside it lies as far
  const std::vector<bool> corner = removedInRow({{0.05, 0.9}, {0.08, 1.9}, {0.1, 2.0}, {0.115, 3.0}, {0.13, 3.0},
                                                 {0.145, 3.0}, {0.16, 3.0}});
  EXPECT_FALSE(corner[2]) << "nothing near the body beside it";
}

TEST(RayTest, AMixedPixelsRampPastTheBandIsTheBodysUpToTheScene)
{
  // the cube's face at 0.9 m, a mixed pixel at 1.5 m in its band, then the beam's tails: returns
  // rising to the wall at 3 m past the band (slopes past 0.1222)
  const std::vector<bool> ramp = removedInRow({{0.05, 0.9}, {0.08, 0.9}, {0.1, 1.5}, {0.13, 2.2}, {0.145, 2.6},
                                               {0.16, 3.0}, {0.175, 3.0}, {0.19, 3.0}, {0.205, 3.0}});
  EXPECT_EQ(ramp, (std::vector<bool>{true, true, true, true, true, false, false, false, false}))
      << "the ramp goes up to the wall";
  // past the band, the ground seen at a grazing angle (x rising 0.15 m a column): it stays
  const std::vector<bool> ground = removedInRow({{0.05, 0.9}, {0.08, 0.9}, {0.1, 1.5}, {0.13, 2.2}, {0.145, 2.35},
                                                 {0.16, 2.5}, {0.175, 2.65}, {0.19, 2.8}});
  EXPECT_EQ(ground, (std::vector<bool>{true, true, true, false, false, false, false, false}))
      << "a surface that goes on past the band is the scene";
}

TEST(RayTest, AReturnOnTheBodyBetweenTwoOfItsReturnsIsTheBodys)
{
  // beside the cube's side at 1 m, past its rim: its ray passes 1 cm beside the cube, 11 cm behind where
  // it met the padding; the returns beside it in its row lie inside the cube, as far (its surface's noise)
  const std::vector<bool> between = removedInRow({{0.05, 0.95}, {0.09, 1.0}, {0.115, 1.0}, {0.095, 1.01}, {0.05, 0.95}});
  EXPECT_EQ(between, (std::vector<bool>{true, true, true, true, true}));
  const std::vector<bool> beside = removedInRow({{0.05, 0.95}, {0.13, 1.0}, {0.115, 1.0}, {0.095, 1.01}, {0.05, 0.95}});
  EXPECT_FALSE(beside[2]) << "one of the returns beside it is not the body's";
  const std::vector<bool> farther = removedInRow({{0.05, 0.95}, {0.09, 1.0}, {0.115, 1.1}, {0.095, 1.01}, {0.05, 0.95}});
  EXPECT_FALSE(farther[2]) << "10 cm farther than the returns beside it: not on their surface";
}

TEST(RayTest, AReturnBetweenTwoPartsAlongItsRayIsTheirMixedPixel)
{
  // a cube 0.2 m half size 1 m in front of the sensor at the origin, and a return 0.5 m in front of it
  Box box;
  box.parts = {cube(0.2)};
  box.parts[0].part_from_box.translation() = Eigen::Vector3d(-1, 0, 0);
  box.min = Eigen::Vector3d(0.8, -0.2, -0.2);
  box.max = Eigen::Vector3d(1.2, 0.2, 0.2);
  const RayOptions o = options(0.05, 2.0, Eigen::Vector3d::Zero());
  const RayPart part = rayParts(box, Eigen::Vector3d::Zero(), o)[0];
  const Eigen::Vector3d origin = part.part.part_from_box * Eigen::Vector3d::Zero();
  const auto at = [&](double x, double y) { return part.part.part_from_box * Eigen::Vector3d(x, y, 0); };
  EXPECT_TRUE(meetsBeyond(part, origin, at(0.3, 0.0), 2.0));
  EXPECT_FALSE(meetsBeyond(part, origin, at(0.3, 0.1), 2.0)) << "its ray passes beside the cube";
  EXPECT_FALSE(meetsBeyond(part, origin, at(1.5, 0.0), 2.0)) << "behind it: its shadow, not in front";
  EXPECT_FALSE(meetsBeyond(part, origin, at(0.3, 0.0), 0.4)) << "not that far past the return";
  Box link = box;
  link.parts[0].fill = PartFill::LinkBox;
  EXPECT_TRUE(meetsBeyond(rayParts(link, Eigen::Vector3d::Zero(), o)[0], origin, at(0.3, 0.0), 2.0))
      << "a link reaches its box's faces: a mixed pixel of a part in front and that link";
  Box robot = box;
  robot.parts[0].fill = PartFill::RobotBox;
  EXPECT_FALSE(meetsBeyond(rayParts(robot, Eigen::Vector3d::Zero(), o)[0], origin, at(0.3, 0.0), 2.0))
      << "the robot's AABB is mostly air";
}

TEST(RayTest, TheReturnsInABandWhoseRaysGrazeAPartBeyondThemHaveTheVerdictsTheirTestsGive)
{
  // a rod 2 mm thick 0.3 m in front of the sensor, padded 1 cm (the rays beside it pass its band),
  // and a turned box 0.9 m out behind it; returns 0.6 m out, between the two, along rays aimed a hair
  // (0.1 um to 1 mm) either side of an edge of the box's bounds. Alone in its row, a return in the
  // rod's band is the body's only where its ray goes on into the box (a mixed pixel of the two):
  // the float pass that skips the parts the ray cannot meet past its return leaves each verdict
  // as the parts' own tests give it.
  Box body;
  body.parts = {round(PartShape::Cylinder, 0.002, 0.5), cube(0.05, "box")};
  body.parts[0].part_from_box.translation() = Eigen::Vector3d(-0.3, 0, 0);
  body.parts[1].max = Eigen::Vector3d(0.05, 0.02, 0.1), body.parts[1].min = -body.parts[1].max;
  body.parts[1].part_from_box = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(-0.9, 0, -0.05);
  std::tie(body.min, body.max) = boundsOfParts(body.parts);
  RayOptions o = options(0.1, 2.0, Eigen::Vector3d::Zero());
  o.padding = 0.01;
  const std::vector<RayPart> parts = rayParts(body, o.origin, o);
  const RayTest test({body}, o);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t band = 0, mixed = 0;
  const RayPart& box = parts[1];
  const Eigen::Isometry3d box_from_part = box.part.part_from_box.inverse();
  for (int n = 0; n < 2000; ++n)
  {
    // a point of an edge of the box's bounds (its frame), pushed a hair out or in
    Eigen::Vector3d q;
    for (int i = 0; i < 3; ++i)
      q[i] = unit(rng) < 0.5 ? box.part.min[i] : box.part.max[i];
    q[n % 3] = box.part.min[n % 3] + unit(rng) * (box.part.max[n % 3] - box.part.min[n % 3]);
    const Eigen::Vector3d out = (q - (box.part.min + box.part.max) / 2).normalized();
    const double hair = std::pow(10.0, -7 + 4 * unit(rng)) * (n % 2 ? 1 : -1);
    const Eigen::Vector3d p = (box_from_part * (q + out * hair)).normalized() * 0.6;
    const float xyz[3] = {float(p.x()), float(p.y()), float(p.z())};
    uint8_t inside = 0;
    test.mark<float>(reinterpret_cast<const uint8_t*>(xyz), 1, 12, XyzAccess{0, 4, 8},
                     XyzColumns<float>{&xyz[0], &xyz[1], &xyz[2]}, &inside, nullptr, RowView{0, 1, 0, 1, 12});
    const Eigen::Vector3d r(xyz[0], xyz[1], xyz[2]);
    Shadow most = Shadow::None;
    bool beyond = false;
    for (const RayPart& part : parts)
    {
      const Eigen::Vector3d origin = part.part.part_from_box * o.origin, at = part.part.part_from_box * r;
      most = std::max(most, shadowOf(part, origin, at, o));
      beyond |= meetsBeyond(part, origin, at, kBeyondReach);
    }
    band += most == Shadow::Band;
    mixed += most == Shadow::Band && beyond;
    EXPECT_EQ(bool(inside), most == Shadow::Body || (most == Shadow::Band && beyond))
        << "return " << n << " aimed " << hair << " m past the box's edge";
  }
  EXPECT_GT(mixed, 200u) << "rays in the rod's band that go on into the box";
  EXPECT_GT(band - mixed, 200u) << "and those that pass beside it";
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

namespace
{
// Returns at (x, 0.1, 0) for each x: which the crop removes with the whole-robot AABB [-0.5, 0.5] x
// [-0.5, 0.5] x [-0.2, 0.2] around the sensor at the origin, in a row; or, unorganized, how many.
Box robotBoxAroundTheOrigin()
{
  Box robot;
  robot.min = Eigen::Vector3d(-0.5, -0.5, -0.2);
  robot.max = Eigen::Vector3d(0.5, 0.5, 0.2);
  return robot;
}

std::vector<bool> removedBesideTheRobotsBox(const std::vector<double>& xs)
{
  std::vector<Eigen::Vector3d> row;
  for (const double x : xs)
    row.emplace_back(x, 0.1, 0);
  return removedOfRow(row, robotBoxAroundTheOrigin(), options(0.1, 2.0, Eigen::Vector3d::Zero()));
}

std::size_t removedOfUnorganized(const std::vector<double>& xs)
{
  const uint32_t n = uint32_t(xs.size());
  CloudLayout layout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}}, n, 1, 12, 12 * n, false, false};
  std::vector<float> xyz;
  for (const double x : xs)
    xyz.insert(xyz.end(), {float(x), 0.1f, 0.0f});
  std::vector<uint8_t> out(xyz.size() * 4);
  return cropCloud(reinterpret_cast<const uint8_t*>(xyz.data()), out.size(), layout, {robotBoxAroundTheOrigin()},
                   CropOptions{false, true, options(0.1, 2.0, Eigen::Vector3d::Zero())}, out.data())
      .removed_points;
}
}  // namespace

TEST(RayTest, ReturnsJustPastTheFacesOfTheRobotsBoxAroundTheSensorAreItsNoise)
{
  // a leg inside the box up to its face, its noise 2 cm past it, the wall 3 m away beyond
  EXPECT_EQ(removedBesideTheRobotsBox({0.44, 0.47, 0.49, 0.52, 3.0, 3.0, 3.0}),
            (std::vector<bool>{true, true, true, true, false, false, false}));
  // (with the wall beyond, a return 15 cm past the face would be a mixed pixel's ramp: no return beyond)
  const double none = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(removedBesideTheRobotsBox({0.44, 0.47, 0.49, 0.65, none, none, none})[3], false)
      << "15 cm past the face: more than ~range_tolerance";
  EXPECT_EQ(removedOfUnorganized({0.44, 0.47, 0.49, 0.52, 3.0, 3.0, 3.0}), 3u)
      << "without the grid it cannot tell the noise from a surface beside the box";
  // the ground crossing the face: every return past it lies in a line with the next two
  EXPECT_EQ(removedBesideTheRobotsBox({0.41, 0.44, 0.47, 0.50, 0.53, 0.56, 0.59, 0.62, 0.65, 0.68}),
            (std::vector<bool>{true, true, true, true, false, false, false, false, false, false}));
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
  const Box box = cubeBox(0.5);  // a shape: it shadows up to ~max_shadow_distance behind it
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

TEST(RayTest, APartLeftOutOfTheRayTestKeepsItsPointsPastTheRayTestsReach)
{
  // a mast around the sensor 3 m long (left out of the ray test: it holds the origin) and a ball
  // 0.5 m out: the box the ray test's returns lie in ends about 0.7 m out, and the chunks of the
  // mast's points past it are tested against the box's bounds still
  Box body;
  body.parts = {cube(0.05, "mast"), round(PartShape::Sphere, 0.05, 0.05)};
  body.parts[0].max.x() = 3.0;
  body.parts[1].part_from_box.translation() = Eigen::Vector3d(0, 0.5, 0);
  std::tie(body.min, body.max) = boundsOfParts(body.parts);
  const RayOptions ray = options(0.05, 0.1, Eigen::Vector3d::Zero());
  const uint32_t width = 256;
  std::vector<float> xyz;
  for (uint32_t c = 0; c < width; ++c)  // along the mast, 1-3 m out; x, y, z and an intensity
    for (float v : {1.0f + 2.0f * float(c) / width, 0.0f, 0.0f, 0.0f})
      xyz.push_back(v);
  CloudLayout layout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}}, width, 1, 16, 16 * width, false, true};
  std::vector<uint8_t> out(xyz.size() * 4);
  const auto* data = reinterpret_cast<const uint8_t*>(xyz.data());
  EXPECT_EQ(cropCloud(data, out.size(), layout, {body}, CropOptions{false, true, ray}, out.data()).removed_points, width)
      << "the mast's points, past the ray test's reach";
}

TEST(RayTest, ChunksWithNoPointTheRayTestCanReachKeepTheirPointsAsTheFullTestWould)
{
  // an organized cloud (4 rows of 2048): a few shapes 0.4-1 m from the sensor at the origin, and
  // returns on them, beside and behind them, and far out; float points, whose chunks with no point
  // in a box or in the reach of the ray test skip it, against the same points in float64, whose
  // every chunk is tested
  Box body;
  body.parts = {round(PartShape::Cylinder, 0.05, 0.2), cube(0.1, "trunk"), round(PartShape::Sphere, 0.08, 0.08)};
  body.parts[0].part_from_box.translation() = Eigen::Vector3d(-0.6, 0, 0);
  body.parts[1].part_from_box.translation() = Eigen::Vector3d(-0.9, -0.2, 0.1);
  body.parts[2].part_from_box.translation() = Eigen::Vector3d(-0.4, 0.3, -0.1);
  std::tie(body.min, body.max) = boundsOfParts(body.parts);
  RayOptions ray = options(0.1, 2.0, Eigen::Vector3d::Zero());
  ray.padding = 0.01;
  ray.spread = footprintSpread(0.005);
  const uint32_t width = 2048, height = 4;
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<float> xyz;
  std::vector<double> xyz64;
  const double reach = (body.max.norm() + 2.0) * 1.01;  // about where the ray test's box of returns lies
  for (uint32_t r = 0; r < height; ++r)
    for (uint32_t c = 0; c < width; ++c)
    {
      const double azimuth = 2 * M_PI * c / width, elevation = 0.2 * (r - 1.5);
      const Eigen::Vector3d u(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                              std::sin(elevation));
      // chunks of 128 columns (22.5 degrees): near and far returns (0-22.5 degrees); far ones
      // alone; returns about the faces of the box the ray test's returns lie in; and the shadow
      // behind the cylinder (at 0 degrees), returns 1.6-2.5 m out alone in the last chunk
      const uint32_t chunk = c / 128;
      const double range = chunk == 0   ? (unit(rng) < 0.5 ? 0.3 + 1.5 * unit(rng) : 5 + 25 * unit(rng))
                           : chunk < 8  ? 5 + 25 * unit(rng)
                           : chunk < 15 ? reach * (0.8 + 0.4 * unit(rng)) / u.cwiseAbs().maxCoeff()
                                        : 1.6 + 0.9 * unit(rng);
      for (int k = 0; k < 4; ++k)  // x, y, z and a float of padding (an intensity): as most drivers lay them out
      {
        xyz.push_back(k < 3 ? float(range * u[k]) : 0.0f);
        if (k < 3)
          xyz64.push_back(double(xyz.back()));
      }
    }
  const auto crop = [&](const void* points, uint32_t bytes) {
    const uint8_t type = bytes == 4 ? 7 : 8;
    const uint32_t step = bytes == 4 ? 16 : 24;
    CloudLayout layout{{{"x", 0, type, 1}, {"y", bytes, type, 1}, {"z", 2 * bytes, type, 1}}, width, height, step,
                       step * width, false, true};
    std::vector<uint8_t> out(std::size_t(layout.row_step) * height);
    cropCloud(static_cast<const uint8_t*>(points), out.size(), layout, {body}, CropOptions{false, true, ray}, out.data());
    std::vector<bool> removed;
    for (std::size_t i = 0; i < std::size_t(width) * height; ++i)
      removed.push_back(std::isnan(bytes == 4 ? double(reinterpret_cast<const float*>(out.data())[4 * i])
                                              : reinterpret_cast<const double*>(out.data())[3 * i]));
    return removed;
  };
  const std::vector<bool> as_float = crop(xyz.data(), 4), as_double = crop(xyz64.data(), 8);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < as_float.size(); ++i)
  {
    removed += as_float[i];
    EXPECT_EQ(as_float[i], as_double[i]) << "point " << i;
  }
  EXPECT_GT(removed, 20u) << "the body's returns and its shadow";
  std::size_t shadow = 0;
  for (std::size_t i = 0; i < as_float.size(); ++i)
    shadow += i % width >= 15 * 128 && as_float[i];
  EXPECT_GT(shadow, 5u) << "in the chunks of the shadow alone";
  EXPECT_LT(removed, as_float.size() / 4) << "and not the scene";
}

TEST(RayTest, TheFootprintWidensAlongTheRay)
{
  // rays along x at height y from x = -2 to 2 past parts of 0.5 m radius or half size at the origin,
  // a footprint of 0.01 rad (tan(0.005) per metre): a cube's top edge ends 2.5 m from the sensor,
  // where the footprint reaches 2.5 * spread; a ball's or a rod's side is nearest 2 m from it
  const double spread = std::tan(0.005);
  const auto entry = [&](const BoxPart& part, double y) {
    return rayEntry(part, {-2, y, 0}, {2, y, 0}, 0, spread);
  };
  BoxPart hull = cube(0.5);
  hull.shape = PartShape::Hull;
  hull.planes = {{1, 0, 0, 0.5}, {-1, 0, 0, 0.5}, {0, 1, 0, 0.5}, {0, -1, 0, 0.5}, {0, 0, 1, 0.5}, {0, 0, -1, 0.5}};
  for (const BoxPart& part : {cube(0.5), hull})
  {
    EXPECT_GT(entry(part, 0.5 + 2.5 * spread * 0.95), 0);
    EXPECT_LT(entry(part, 0.5 + 2.5 * spread * 1.05), 0) << "beyond the footprint";
    EXPECT_NEAR(entry(part, 0.5 + 2.5 * spread * 0.95), 2.5 * 0.95, 1e-6) << "where its reach passes the edge";
  }
  for (const BoxPart& part : {round(PartShape::Sphere, 0.5, 0.5), round(PartShape::Cylinder, 0.5, 1.0)})
  {
    EXPECT_GT(entry(part, 0.5 + 2 * spread * 0.95), 0);
    EXPECT_LT(entry(part, 0.5 + 2 * spread * 1.1), 0) << "beyond the footprint";
  }
}

TEST(RayTest, BesideAnEdgeOrARimTheFootprintIsRound)
{
  // a ray in the x-z plane passing the edge of a cube (or the rim of a cylinder about z) at
  // (0.5, 0, 0.5) at a distance d, out along the bisector of its two faces, nearest 2.5 m from the
  // sensor: the footprint touches it when d <= 2.5 * spread. Each bound moved out by the reach
  // alone would reach sqrt(2) times as far there.
  const double spread = std::tan(0.005), reach = 2.5 * spread;
  const Eigen::Vector3d u = Eigen::Vector3d(1, 0, -1).normalized(), out = Eigen::Vector3d(1, 0, 1).normalized();
  for (const BoxPart& part : {cube(0.5), round(PartShape::Cylinder, 0.5, 0.5)})
    for (double d : {0.9 * reach, 1.2 * reach})
    {
      const Eigen::Vector3d nearest = Eigen::Vector3d(0.5, 0, 0.5) + d * out, o = nearest - 2.5 * u;
      EXPECT_EQ(rayEntry(part, o, o + 4.0 * u, 0, spread) > 0, d < reach) << "d = " << d / reach << " x the reach";
    }
  const Eigen::Vector3d o = Eigen::Vector3d(0.5, 0, 0.5) + 0.9 * reach * out - 2.5 * u;
  EXPECT_NEAR(rayEntry(cube(0.5), o, o + 4.0 * u, 0, spread), 2.5, 0.05) << "where the footprint first touches";
}

TEST(RayTest, EachReturnMeetsTheBodyOfItsOwnTime)
{
  // a cube of 0.2 m half size moving from y = -1 (box 0, t = 0) to y = +1 (box 1, t = 0.1 s): at
  // t = 0.05 s it is at y = 0, where it shadows (3, 0, 0) from the sensor at (-2, 0, 0); neither
  // box's own pose does, and at t = 0 or 0.1 s the return is kept
  const float x = 3, y = 0, z = 0;
  CloudLayout layout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"t", 12, 7, 1}}, 1, 1, 16, 16, false, true};
  const auto cropAt = [&](float t) {
    std::vector<uint8_t> data(16), out(16);
    std::memcpy(data.data(), &x, 4);
    std::memcpy(data.data() + 4, &y, 4);
    std::memcpy(data.data() + 8, &z, 4);
    std::memcpy(data.data() + 12, &t, 4);
    std::vector<Box> boxes(2);
    for (int k = 0; k < 2; ++k)
    {
      boxes[k].min = Eigen::Vector3d::Constant(-0.2);
      boxes[k].max = Eigen::Vector3d::Constant(0.2);
      boxes[k].parts = {cube(0.2, "link")};
      boxes[k].box_from_cloud.translation() = Eigen::Vector3d(0, k == 0 ? 1 : -1, 0);  // the cube at y = -1, +1
    }
    RayOptions ray = options(0.05, 10.0);
    ray.time = PointTime{12, FieldType::Float32, 1, 0};
    ray.box_times = {0, 0.1};
    return cropCloud(data.data(), data.size(), layout, boxes, CropOptions{false, true, ray}, out.data()).removed_points;
  };
  EXPECT_EQ(cropAt(0.05f), 1u) << "the cube between its two poses";
  EXPECT_EQ(cropAt(0.0f), 0u);
  EXPECT_EQ(cropAt(0.1f), 0u);
  EXPECT_EQ(cropAt(-1.0f), 0u) << "before the first box: its pose";
}

// A cube of 0.1 m half size at y = 0 (box 0, t = 0) and y = 0.01 m (box 1, t = 0.01 s): 1 m/s.
std::vector<Box> cubeAtOneMetrePerSecond()
{
  std::vector<Box> boxes(2);
  for (int k = 0; k < 2; ++k)
  {
    boxes[k].min = Eigen::Vector3d::Constant(-0.1);
    boxes[k].max = Eigen::Vector3d::Constant(0.1);
    boxes[k].parts = {cube(0.1, "hand")};
    boxes[k].box_from_cloud.translation() = Eigen::Vector3d(0, -0.01 * k, 0);
  }
  return boxes;
}

TEST(RayTest, EachPartsMotionAllowanceIsItsTravelOverTheTolerance)
{
  std::vector<Box> boxes = cubeAtOneMetrePerSecond();
  boxes[1].box_from_cloud.linear() = Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const std::vector<std::vector<double>> turned = motionAllowances(boxes, {0, 0.01}, 0.03);
  ASSERT_EQ(turned.size(), 2u);
  // its farthest corner: 1 cm along y and 0.01 rad about z at 0.14 m from the axis
  EXPECT_GT(turned[0][0], 0.03);
  EXPECT_DOUBLE_EQ(turned[0][0], turned[1][0]) << "each box gets the fastest of its neighbours";
  boxes = cubeAtOneMetrePerSecond();
  EXPECT_NEAR(motionAllowances(boxes, {0, 0.01}, 0.03)[0][0], 0.03, 1e-9);
  EXPECT_EQ(motionAllowances(boxes, {0, 0.01}, 0)[1][0], 0) << "no tolerance";
  EXPECT_EQ(motionAllowances(boxes, {0}, 0.03)[0][0], 0) << "no times";
  boxes[1].parts[0].name = "another";
  EXPECT_EQ(motionAllowances(boxes, {0, 0.01}, 0.03)[0][0], 0) << "another part";
}

TEST(RayTest, AMovingPartIsTestedGrownByItsTravelOverTheMotionTolerance)
{
  // a noisy return 2 cm beyond the moving cube's leading side at its time (5 ms: the cube at y = 5 mm,
  // its side at 0.105 m), on its front face: the body's only when the cube grows by more than that
  const float x = -0.1f, y = 0.125f, z = 0, t = 0.005f;
  CloudLayout layout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"t", 12, 7, 1}}, 1, 1, 16, 16, false, true};
  std::vector<uint8_t> data(16), out(16);
  std::memcpy(data.data(), &x, 4);
  std::memcpy(data.data() + 4, &y, 4);
  std::memcpy(data.data() + 8, &z, 4);
  std::memcpy(data.data() + 12, &t, 4);
  const auto removedWith = [&](double tolerance) {
    RayOptions ray = options(0.05, 10.0);
    ray.time = PointTime{12, FieldType::Float32, 1, 0};
    ray.box_times = {0, 0.01};
    ray.motion_tolerance = tolerance;
    return cropCloud(data.data(), data.size(), layout, cubeAtOneMetrePerSecond(), CropOptions{false, true, ray},
                     out.data()).removed_points;
  };
  EXPECT_EQ(removedWith(0), 0u);
  EXPECT_EQ(removedWith(0.01), 0u) << "1 cm of travel";
  EXPECT_EQ(removedWith(0.03), 1u) << "3 cm of travel";
}

namespace
{
// What the ray test marks among these returns (unorganized: a band is the body's), against what each
// part's own test says of each one; returns how many are shadowed.
std::vector<uint8_t> markedAsEachPartSays(const Box& body, const RayOptions& o, const std::vector<Eigen::Vector3d>& points,
                                          std::size_t& shadowed)
{
  std::vector<float> xyz, x, y, z;
  for (const Eigen::Vector3d& p : points)
  {
    xyz.insert(xyz.end(), {float(p.x()), float(p.y()), float(p.z())});
    x.push_back(float(p.x()));
    y.push_back(float(p.y()));
    z.push_back(float(p.z()));
  }
  std::vector<uint8_t> inside(points.size(), 0);
  RayTest({body}, o).mark<float>(reinterpret_cast<const uint8_t*>(xyz.data()), uint32_t(points.size()), 12,
                                 XyzAccess{0, 4, 8}, XyzColumns<float>{x.data(), y.data(), z.data()}, inside.data());
  const std::vector<RayPart> parts = rayParts(body, o.origin, o);
  shadowed = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const Eigen::Vector3d p(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    bool expected = false;
    for (const RayPart& part : parts)
    {
      const Eigen::Vector3d origin = part.part.part_from_box * o.origin;
      expected |= !containsPoint(part.model, origin) &&
                  shadowOf(part, origin, part.part.part_from_box * p, o) != Shadow::None;
    }
    shadowed += expected;
    EXPECT_EQ(bool(inside[i]), expected) << "return " << i << " at " << p.transpose();
  }
  return inside;
}
}  // namespace

TEST(RayTest, TheRaysThroughTheRobotsBoxSkipOnlyWhatItsTestLeaves)
{
  // the robot's AABB 5 cm under the sensor; returns along rays into it, within a hair of
  // range_tolerance past where each enters it (either side), and far behind it: the float pass that
  // skips the rays entering it far in front of their return leaves each verdict as its own test
  // gives it. Without padding or footprint the pass's bound is the test's own, to a hair.
  Box robot;
  robot.min = Eigen::Vector3d(-0.4, -0.3, -0.45);
  robot.max = Eigen::Vector3d(0.4, 0.3, -0.05);
  const RayOptions o = options(0.1, 2.0, Eigen::Vector3d::Zero());
  const RayPart part = rayParts(robot, o.origin, o)[0];
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (int n = 0; n < 2000; ++n)
  {
    const Eigen::Vector3d target(robot.min.x() + unit(rng) * 0.8, robot.min.y() + unit(rng) * 0.6, -0.05 - unit(rng) * 0.4);
    const Eigen::Vector3d u = target.normalized();
    const double entry = rayEntry(part.model, o.origin, target, 0);
    ASSERT_GE(entry, 0);
    const double hair = std::pow(10.0, -6 + 3 * unit(rng)) * (n % 2 ? 1 : -1);  // 1 um to 1 mm
    for (const double range : {entry + o.range_tolerance + hair, entry + o.range_tolerance * unit(rng), entry + 1.5})
      points.push_back(range * u);
  }
  std::size_t shadowed = 0;
  markedAsEachPartSays(robot, o, points, shadowed);
  EXPECT_GT(shadowed, 1000u) << "the returns about its near side";
  EXPECT_LT(shadowed, points.size() - 2000) << "and not those behind it";
}

TEST(RayTest, TheReturnsBehindAPartsInnerAreTheBodysAsItsTestSays)
{
  // a box 0.4-0.6 m from the sensor, padded 1 cm (its inner: the box 1 cm in), no footprint; returns
  // 30 cm behind its near face along rays aimed within a hair (1 um to 1 mm, either side) of the
  // inner's near edges. Alone in their row (no scene beside them), a return is the body's only
  // where its ray meets the inner: the float pass that tells which rays may meet it leaves each
  // verdict as shadowOf gives it.
  Box body;
  body.parts = {cube(0.1)};
  body.parts[0].part_from_box.translation() = Eigen::Vector3d(-0.5, 0, 0);  // part_from_box: at x = 0.5
  std::tie(body.min, body.max) = boundsOfParts(body.parts);
  RayOptions o = options(0.05, 2.0, Eigen::Vector3d::Zero());
  o.padding = 0.01;
  const RayPart part = rayParts(body, o.origin, o)[0];
  const Eigen::Isometry3d& part_from_box = part.part.part_from_box;
  const Eigen::Vector3d origin = part_from_box * o.origin;
  const RayTest test({body}, o);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::size_t body_returns = 0;
  for (int n = 0; n < 1000; ++n)
  {
    // a point of the inner's near face, pushed to one of its edges and a hair across it
    Eigen::Vector3d target(part.inner.min.x(), part.inner.min.y() + unit(rng) * (part.inner.max.y() - part.inner.min.y()),
                           part.inner.min.z() + unit(rng) * (part.inner.max.z() - part.inner.min.z()));
    const int axis = 1 + n % 2;
    const double hair = std::pow(10.0, -6 + 3 * unit(rng)) * (n % 4 < 2 ? 1 : -1);
    target[axis] = (n % 8 < 4 ? part.inner.max[axis] + hair : part.inner.min[axis] - hair);
    const Eigen::Vector3d toward = part_from_box.inverse() * target;  // box frame
    const Eigen::Vector3d p = toward * ((toward.norm() + 0.3) / toward.norm());
    const float xyz[3] = {float(p.x()), float(p.y()), float(p.z())};
    uint8_t inside = 0;
    test.mark<float>(reinterpret_cast<const uint8_t*>(xyz), 1, 12, XyzAccess{0, 4, 8},
                     XyzColumns<float>{&xyz[0], &xyz[1], &xyz[2]}, &inside, nullptr, RowView{0, 1, 0, 1, 12});
    const Eigen::Vector3d q(xyz[0], xyz[1], xyz[2]);
    const bool expected = shadowOf(part, origin, part_from_box * q, o) == Shadow::Body;
    body_returns += expected;
    EXPECT_EQ(bool(inside), expected) << "return " << n << " aimed " << hair << " m past the inner's edge";
  }
  EXPECT_GT(body_returns, 300u) << "those whose ray meets the inner";
  EXPECT_LT(body_returns, 700u) << "and not those whose ray passes beside it, in its band";
}

TEST(RayTest, TheReturnsAlongRaysAHairFromAPartsInnerHaveTheVerdictsItsTestGives)
{
  // a turned cylinder, a sphere, a 24-sided prism and a cone 0.3-1.2 m from the sensor, padded 1 cm;
  // rays aimed a hair (0.1 um to 1 mm) either side of each one's inner's outline, their returns in
  // front of it, about it and behind it. Alone in their row, a return is the body's where its ray
  // meets the inner (or it lies about the surface): the float pass that takes the rays surely
  // through an inner leaves each verdict as shadowOf gives it. No footprint: the inner's own
  // surface is where both tests turn.
  BoxPart prism = round(PartShape::Hull, 0.05, 0.08);
  for (int k = 0; k < 24; ++k)
    prism.planes.emplace_back(std::cos(k * M_PI / 12), std::sin(k * M_PI / 12), 0, 0.05);
  prism.planes.emplace_back(0, 0, 1, 0.08);
  prism.planes.emplace_back(0, 0, -1, 0.08);
  prism.min.head<2>() *= 1 / std::cos(M_PI / 24), prism.max.head<2>() *= 1 / std::cos(M_PI / 24);
  std::vector<BoxPart> shapes = {round(PartShape::Cylinder, 0.04, 0.15), round(PartShape::Sphere, 0.06, 0.06), prism,
                                 round(PartShape::Cone, 0.05, 0.1)};
  shapes[0].part_from_box = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 2, 0).normalized()) * Eigen::Translation3d(-0.5, 0, 0);
  shapes[1].part_from_box.translation() = Eigen::Vector3d(0, -0.8, -0.1);
  shapes[2].part_from_box = Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()) * Eigen::Translation3d(0.3, 0.4, 0);
  shapes[3].part_from_box.translation() = Eigen::Vector3d(0.6, -0.9, 0.2);
  RayOptions o = options(0.1, 2.0, Eigen::Vector3d::Zero());
  o.padding = 0.01;
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const BoxPart& shape : shapes)
  {
    Box body;
    body.parts = {shape};
    std::tie(body.min, body.max) = boundsOfParts(body.parts);
    const RayPart part = rayParts(body, o.origin, o)[0];
    const Eigen::Isometry3d& part_from_box = part.part.part_from_box;
    const RayTest test({body}, o);
    std::size_t body_returns = 0, others = 0;
    for (int n = 0; n < 400; ++n)
    {
      // the ray that grazes the inner's outline from its centre across the line of sight
      // (bisection), then turned a hair in or out
      const Eigen::Vector3d origin = part_from_box * o.origin, centre = (part.inner.min + part.inner.max) / 2;
      const Eigen::Vector3d sight = (centre - origin).normalized();
      Eigen::Vector3d out = Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
      out = (out - out.dot(sight) * sight).normalized();
      const auto meets = [&](double aside) { return rayEntry(part.inner, origin, origin + 3 * (centre + out * aside - origin), 0) >= 0; };
      double in = 0, beyond = 1;
      for (int k = 0; k < 60; ++k)
        (meets((in + beyond) / 2) ? in : beyond) = (in + beyond) / 2;
      const double hair = std::pow(10.0, -7 + 4 * unit(rng)) * (n % 2 ? 1 : -1);
      const Eigen::Vector3d target = part_from_box.inverse() * (centre + out * (in + hair));
      for (const double range : {0.9, 1.0 + 0.05 * unit(rng), 1.0 + 0.3 / target.norm()})
      {
        const Eigen::Vector3d p = target * range;
        const float xyz[3] = {float(p.x()), float(p.y()), float(p.z())};
        uint8_t inside = 0;
        test.mark<float>(reinterpret_cast<const uint8_t*>(xyz), 1, 12, XyzAccess{0, 4, 8},
                         XyzColumns<float>{&xyz[0], &xyz[1], &xyz[2]}, &inside, nullptr, RowView{0, 1, 0, 1, 12});
        const Eigen::Vector3d q(xyz[0], xyz[1], xyz[2]);
        const bool expected = shadowOf(part, part_from_box * o.origin, part_from_box * q, o) == Shadow::Body;
        (expected ? body_returns : others) += 1;
        EXPECT_EQ(bool(inside), expected) << "kind " << int(shape.shape) << ", return " << n << " aimed " << hair
                                          << " m past the inner's surface, at " << range << " of its range";
      }
    }
    EXPECT_GT(body_returns, 300u) << "kind " << int(shape.shape) << ": the returns behind its inner";
    EXPECT_GT(others, 150u) << "kind " << int(shape.shape) << ": and those beside it, in its band";
  }
}

TEST(RayTest, TheConesThatSkipPartsForARunOfReturnsSkipNoneThatMeetsOne)
{
  // parts around and beside the sensor (a box 2 cm under it: its sphere holds the origin), runs of
  // returns in every direction: the test of a run against each part's cone first leaves each
  // return's verdict as its own test against every part gives it
  Box body;
  body.parts = {cube(0.05, "head"), cube(0.1, "trunk"), round(PartShape::Cylinder, 0.03, 0.2),
                round(PartShape::Sphere, 0.02, 0.02)};  // and a ball 1.5 m away, a narrow cone
  body.parts[0].part_from_box.translation() = Eigen::Vector3d(0, 0, 0.07);  // at z = -0.07: 2 cm under the sensor
  body.parts[1].part_from_box.translation() = Eigen::Vector3d(0.3, 0, 0.2);
  body.parts[2].part_from_box.translation() = Eigen::Vector3d(-0.2, 0.3, 0.3);
  body.parts[3].part_from_box.translation() = Eigen::Vector3d(0, 1.5, 0);  // part_from_box: at y = -1.5
  std::tie(body.min, body.max) = boundsOfParts(body.parts);
  RayOptions o = options(0.05, 2.0, Eigen::Vector3d::Zero());
  o.spread = footprintSpread(0.005);
  o.padding = 0.01;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), range(0.02, 3.0);
  std::vector<Eigen::Vector3d> points;
  for (int run = 0; run < 200; ++run)
  {
    // every fourth run sweeps across the ball
    const double azimuth = run % 4 ? angle(rng) : -M_PI / 2 - 0.03 * (run % 32);
    const double elevation = run % 4 ? angle(rng) / 2 : 0.0;
    for (int k = 0; k < 32; ++k)  // a run along a row, 1.7 degrees a step, any range
    {
      const double a = azimuth + 0.03 * k;
      const Eigen::Vector3d p = range(rng) * Eigen::Vector3d(std::cos(elevation) * std::cos(a),
                                                             std::cos(elevation) * std::sin(a), std::sin(elevation));
      points.push_back(p);
    }
  }
  std::size_t shadowed = 0;
  const std::vector<uint8_t> inside = markedAsEachPartSays(body, o, points, shadowed);
  EXPECT_GT(shadowed, 100u) << "the runs look at the parts";
  std::size_t behind_ball = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    behind_ball += (i / 32) % 4 == 0 && inside[i] && points[i].y() < -1.4;
  EXPECT_GT(behind_ball, 5u) << "the runs across the ball meet it";
}

TEST(RayTest, TheSkipsKeepEveryReturnWhoseRayGrazesAPartsBounds)
{
  // rays through the corners and edges of each part's bounds as the ray test grows them, a hair
  // either side, from centimetres to 100 m: the tests that skip a part for a run of returns (its
  // cone, its slabs in float) leave every verdict as the part's own test gives it
  Box body;
  body.parts = {cube(0.05, "head"), round(PartShape::Cylinder, 0.04, 0.1), cube(0.2, "trunk")};
  body.parts[0].part_from_box.translation() = Eigen::Vector3d(0, 0, 0.08);
  body.parts[1].part_from_box = Eigen::Translation3d(-0.6, 0.2, 0.1) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  body.parts[2].part_from_box = Eigen::Translation3d(0.1, -1.5, 0.3) * Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitZ());
  std::tie(body.min, body.max) = boundsOfParts(body.parts);
  RayOptions o = options(0.1, 2.0, Eigen::Vector3d::Zero());
  o.spread = footprintSpread(0.0052);
  o.padding = 0.01;
  const std::vector<RayPart> parts = rayParts(body, o.origin, o);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  for (const RayPart& part : parts)
  {
    const Eigen::Isometry3d box_from_part = part.part.part_from_box.inverse();
    for (int n = 0; n < 600; ++n)
    {
      // a point of an edge of the grown bounds (part frame), pushed out by the footprint there
      Eigen::Vector3d q;
      for (int i = 0; i < 3; ++i)
        q[i] = unit(rng) < 0.5 ? part.part.min[i] : part.part.max[i];
      const int along = n % 3;
      q[along] = part.part.min[along] + unit(rng) * (part.part.max[along] - part.part.min[along]);
      const Eigen::Vector3d edge = box_from_part * q;
      const Eigen::Vector3d out = (q - (part.part.min + part.part.max) / 2).normalized();
      const double hair = std::pow(10.0, -7 + 4 * unit(rng)) * (n % 2 ? 1 : -1);  // 0.1 um to 1 mm
      const Eigen::Vector3d through = edge + box_from_part.linear() * out * (o.spread * edge.norm() + hair);
      const Eigen::Vector3d u = through.normalized();
      for (const double range : {0.3 * through.norm(), through.norm() * (1 + 0.01 * unit(rng)),
                                 through.norm() + 0.05 + unit(rng), 3 + 97 * unit(rng)})
        points.push_back(range * u);
    }
  }
  std::size_t shadowed = 0;
  markedAsEachPartSays(body, o, points, shadowed);
  EXPECT_GT(shadowed, 500u) << "the rays meet the parts";
  EXPECT_LT(shadowed, points.size() - 500) << "and pass beside them";
}

TEST(RayTest, AReturnAtTheOriginLeavesTheReturnsBesideItTheirVerdicts)
{
  // a driver's "no return" at (0, 0, 0), among returns behind a box beside the sensor (its sphere
  // holds the origin): the run they share still meets the box
  Box body;
  body.parts = {cube(0.1, "trunk")};
  body.parts[0].part_from_box.translation() = Eigen::Vector3d(-0.12, 0, 0.05);  // centre (0.12, 0, -0.05)
  std::tie(body.min, body.max) = boundsOfParts(body.parts);
  RayOptions o = options(0.1, 2.0, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> points{Eigen::Vector3d::Zero()};
  for (int k = 0; k < 20; ++k)
    points.push_back(Eigen::Vector3d(1.0, -0.1 + 0.01 * k, -0.15));
  std::size_t shadowed = 0;
  const std::vector<uint8_t> inside = markedAsEachPartSays(body, o, points, shadowed);
  EXPECT_FALSE(inside[0]);
  EXPECT_GT(shadowed, 15u) << "the returns behind the box";
}

TEST(RayTest, ABodyBelowItsLidarIsLookedForBelowOnly)
{
  // a trunk 2 cm under the sensor and legs below it: the cone the returns must lie in to look at the
  // body is wider than 90 degrees and leaves out the sky; returns in every direction keep their verdicts
  Box body;
  body.parts = {cube(0.15, "trunk"), round(PartShape::Cylinder, 0.03, 0.2), round(PartShape::Cylinder, 0.03, 0.2)};
  body.parts[0].part_from_box.translation() = Eigen::Vector3d(0, 0, 0.17);  // its top 2 cm under the sensor
  body.parts[1].part_from_box.translation() = Eigen::Vector3d(-0.25, 0, 0.3);
  body.parts[2].part_from_box.translation() = Eigen::Vector3d(0.1, 0.25, 0.3);
  std::tie(body.min, body.max) = boundsOfParts(body.parts);
  RayOptions o = options(0.1, 2.0, Eigen::Vector3d::Zero());
  o.spread = footprintSpread(0.0052);
  o.padding = 0.01;
  std::mt19937 rng(3);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> range(0.05, 4.0);
  std::vector<Eigen::Vector3d> points;
  for (int n = 0; n < 6000; ++n)
  {
    Eigen::Vector3d u(normal(rng), normal(rng), normal(rng));
    u.z() = n % 2 ? u.z() : 0.05 * u.z() - 0.02;  // half of them about the horizontal, over the trunk's edge
    points.push_back(range(rng) * u.normalized());
  }
  std::size_t shadowed = 0;
  const std::vector<uint8_t> inside = markedAsEachPartSays(body, o, points, shadowed);
  EXPECT_GT(shadowed, 500u);
  for (std::size_t i = 0; i < points.size(); ++i)
    EXPECT_FALSE(inside[i] && points[i].z() > 0.01) << "nothing above the sensor is the body's: " << i;
}
