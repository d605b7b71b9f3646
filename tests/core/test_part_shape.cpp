// The kinds of body part (part_shape.hpp), the cone the newest: its description, containment, the
// distance to it, where a ray enters it with and without a footprint, and its growth.
#include <gtest/gtest.h>

#include <cmath>

#include "aabb_body_filter/part_shape.hpp"
#include "aabb_body_filter/ray_test.hpp"

using namespace aabb_body_filter;

namespace
{
// A cone of height 1 and base radius 1/2 about z: base at z = -1/2, tip at z = +1/2.
BoxPart cone()
{
  ShapeDescription s;
  s.type = primitiveOf(PartShape::Cone);
  s.dimensions = {1.0, 0.5};
  EXPECT_EQ(descriptionProblem(s), "");
  return partOf(s);
}

bool inside(const BoxPart& part, const Eigen::Vector3d& q)
{
  return (q.array() >= part.min.array()).all() && (q.array() <= part.max.array()).all() &&
         insideShape(part, q.x(), q.y(), q.z());
}

// The distance from q to the cone, by brute force over its surface (the test's own geometry).
double sampledDistance(const Eigen::Vector3d& q)
{
  const double rho = std::hypot(q.x(), q.y()), z = q.z();
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 20000; ++i)
  {
    const double s = i / 20000.0;
    best = std::min(best, std::hypot(rho - 0.5 * s, z + 0.5));                // the base, from the axis out
    best = std::min(best, std::hypot(rho - 0.5 * (1 - s), z - (-0.5 + s)));  // the flank, up to the tip
  }
  return best;
}
}  // namespace

TEST(PartShape, EachKindHasItsSolidPrimitiveNumber)
{
  EXPECT_EQ(primitiveOf(PartShape::Hull), 0);
  EXPECT_EQ(primitiveOf(PartShape::Box), 1);
  EXPECT_EQ(primitiveOf(PartShape::Sphere), 2);
  EXPECT_EQ(primitiveOf(PartShape::Cylinder), 3);
  EXPECT_EQ(primitiveOf(PartShape::Cone), 4);  // shape_msgs/SolidPrimitive.CONE
  for (const auto& [shape, name] : EnumNames<PartShape>::values)
    EXPECT_EQ(shapeOfPrimitive(primitiveOf(shape)), shape) << name;
  EXPECT_FALSE(shapeOfPrimitive(5));
}

TEST(PartShape, ConeAsSolidPrimitiveDescribesIt)
{
  const BoxPart c = cone();
  EXPECT_EQ(c.shape, PartShape::Cone);
  EXPECT_EQ(c.min, Eigen::Vector3d(-0.5, -0.5, -0.5));
  EXPECT_EQ(c.max, Eigen::Vector3d(0.5, 0.5, 0.5));
  EXPECT_EQ(c.radius, 0.5);
  ShapeDescription flat{primitiveOf(PartShape::Cone), {0.0, 0.5}, {}, {}};
  EXPECT_EQ(descriptionProblem(flat), "dimension 0 is 0: it must be finite and above 0");
  ShapeDescription short_of_one{primitiveOf(PartShape::Cone), {1.0}, {}, {}};
  EXPECT_EQ(descriptionProblem(short_of_one), "needs 2 dimensions, got 1");
  BoxPart no_height = c;
  no_height.max.z() = no_height.min.z();
  EXPECT_EQ(shapeRuleProblem(no_height), "a cone needs a height above 0");
}

TEST(PartShape, ConeContainsItsSurfaceAndNothingBesideItsFlank)
{
  const BoxPart c = cone();
  EXPECT_TRUE(inside(c, {0, 0, 0.5})) << "the tip";
  EXPECT_TRUE(inside(c, {0.5, 0, -0.5})) << "the base's rim";
  EXPECT_TRUE(inside(c, {0.25, 0, 0})) << "the flank halfway up";
  EXPECT_FALSE(inside(c, {0.25 + 1e-9, 0, 0}));
  EXPECT_FALSE(inside(c, {0.2, 0.2, 0})) << "inside a cylinder of its radius, outside the cone";
  EXPECT_FALSE(inside(c, {0, 0, -0.5 - 1e-9})) << "below the base";
}

TEST(PartShape, DistanceToAConeIsToItsBaseOrItsFlank)
{
  const BoxPart c = cone();
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0.3, 0.4, -1),
                                   Eigen::Vector3d(0.9, 0, -0.9), Eigen::Vector3d(0, 0.3, 0.3)})
    EXPECT_NEAR(distanceTo(c, q), sampledDistance(q), 1e-4) << q.transpose();
  EXPECT_EQ(distanceTo(c, {0.1, 0, 0}), 0) << "inside";
}

TEST(PartShape, ARayEntersAConeAtItsFlankOrItsBase)
{
  const BoxPart c = cone();
  // along x at z = 0 the flank is at radius 1/4
  EXPECT_NEAR(rayEntry(c, {-2, 0, 0}, {2, 0, 0}, 0), 1.75, 1e-12);
  // up the axis from below: the base
  EXPECT_NEAR(rayEntry(c, {0, 0, -2}, {0, 0, 2}, 0), 1.5, 1e-12);
  // down the axis from above: the tip
  EXPECT_NEAR(rayEntry(c, {0, 0, 2}, {0, 0, -2}, 0), 1.5, 1e-12);
  // steeper than its flank, beside the axis from above: through the flank near the tip
  EXPECT_NEAR(rayEntry(c, {0.1, 0, 2}, {0.1, 0, -2}, 0), 2 - 0.3, 1e-12);
  EXPECT_LT(rayEntry(c, {-2, 0, 0.45}, {2, 0.1, 0.45}, 0), 0) << "past the tip";
  EXPECT_LT(rayEntry(c, {-2, 0.3, 0}, {2, 0.3, 0}, 0), 0) << "beside the flank, inside its box";
}

TEST(PartShape, TheFootprintMeetsAConeWhereItsRadiusReachesIt)
{
  // rays along x at height z, passing the flank, the tip and the base's rim at a distance d: the
  // footprint (radius spread * t at t along the ray) touches the cone where d <= its reach there
  const BoxPart c = cone();
  const double spread = 0.01;
  for (const Eigen::Vector3d& near : {Eigen::Vector3d(0.25, 0, 0), Eigen::Vector3d(0, 0, 0.5),
                                      Eigen::Vector3d(0.5, 0, -0.5)})
  {
    // the outward direction at that point, in the x-z plane: the flank's normal, up, the rim's diagonal
    const Eigen::Vector3d normal = near.z() > 0.4   ? Eigen::Vector3d(0, 0, 1)
                                   : near.z() < -0.4 ? Eigen::Vector3d(1, 0, -1).normalized()
                                                     : Eigen::Vector3d(1, 0, 0.5).normalized();
    for (const double d : {0.015, 0.025})
    {
      // a ray in y, passing near + d * normal at t = 2 (reach 0.02 there)
      const Eigen::Vector3d at = near + d * normal, o = at - Eigen::Vector3d(0, 2, 0);
      const double entry = rayEntry(c, o, at + Eigen::Vector3d(0, 2, 0), 0, spread);
      EXPECT_EQ(entry > 0, d < 0.02) << near.transpose() << " d " << d << " entry " << entry;
    }
  }
}

TEST(PartShape, AGrownConeKeepsItsAngleAndItsFlankMovesByTheDelta)
{
  const BoxPart c = cone();
  const BoxPart g = grownBy(c, 0.1);
  EXPECT_EQ(g.shape, PartShape::Cone);
  EXPECT_NEAR(g.min.z(), -0.6, 1e-12) << "the base moves down by the delta";
  const double sine = 0.5 / std::hypot(0.5, 1.0);
  EXPECT_NEAR(g.max.z(), 0.5 + 0.1 / sine, 1e-12) << "the tip up by delta / sin of the half angle";
  EXPECT_NEAR(g.radius / (g.max.z() - g.min.z()), 0.5, 1e-12) << "the same angle";
  // a point 0.1 beyond the flank along its normal is on the grown flank
  const Eigen::Vector3d normal = Eigen::Vector3d(1, 0, 0.5).normalized();
  const Eigen::Vector3d on = Eigen::Vector3d(0.25, 0, 0) + 0.1 * normal;
  EXPECT_NEAR(distanceTo(c, on), 0.1, 1e-12);
  EXPECT_TRUE(inside(g, on - 1e-9 * normal));
  EXPECT_FALSE(inside(g, on + 1e-9 * normal));
  const BoxPart back = grownBy(g, -0.1);  // the ray test takes a padding off so
  EXPECT_NEAR((back.min - c.min).norm() + (back.max - c.max).norm() + std::abs(back.radius - c.radius), 0, 1e-12);
}
