// The exact body model: primitives and hulls as parts, their containment at the boundary, the
// checks of a BodyShapes message, and the crop with them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "aabb_body_filter/aabb_check.hpp"
#include "aabb_body_filter/crop.hpp"

using namespace aabb_body_filter;

namespace
{
PosedShape primitive(PartShape shape, std::vector<double> dimensions, Eigen::Vector3d position = Eigen::Vector3d::Zero())
{
  PosedShape s;
  s.link = "link";
  s.type = primitiveOf(shape);
  s.dimensions = std::move(dimensions);
  s.position = position;
  return s;
}

// A unit cube's hull about the origin, its triangles outward.
PosedShape cubeHull(double half)
{
  PosedShape s;
  s.link = "mesh_link";
  s.type = primitiveOf(PartShape::Hull);
  for (int i = 0; i < 8; ++i)
    s.vertices.emplace_back(i & 1 ? half : -half, i & 2 ? half : -half, i & 4 ? half : -half);
  // two outward triangles per face
  s.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                 {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return s;
}

bool inside(const BoxPart& part, const Eigen::Vector3d& q_box)
{
  const Eigen::Vector3d q = part.part_from_box * q_box;
  return (q.array() >= part.min.array()).all() && (q.array() <= part.max.array()).all() &&
         insideShape(part, q.x(), q.y(), q.z());
}

std::string problemOf(const PosedShape& s) { return bodyShapesProblem("base_link", {s}); }
}  // namespace

TEST(Shapes, CylinderContainsItsSurfaceAndNotItsBoxCorners)
{
  // radius 1/8 and length 1/2 about x = 1: the boundary in exact binary fractions
  const BoxPart c = partsOf({primitive(PartShape::Cylinder, {0.5, 0.125}, {1, 0, 0})})[0];
  EXPECT_TRUE(inside(c, {1.125, 0, 0.25})) << "the rim, at the end: inclusive";
  EXPECT_TRUE(inside(c, {1, 0, -0.25}));
  EXPECT_FALSE(inside(c, {1.125 + 1e-9, 0, 0}));
  EXPECT_FALSE(inside(c, {1, 0, 0.25 + 1e-9}));
  EXPECT_FALSE(inside(c, {1.1, 0.1, 0})) << "inside its box, outside the round";
  EXPECT_TRUE(inside(c, {1.08, 0.08, 0}));
}

TEST(Shapes, SphereAndBox)
{
  const BoxPart s = partsOf({primitive(PartShape::Sphere, {0.5})})[0];
  EXPECT_TRUE(inside(s, {0.5, 0, 0}));
  EXPECT_TRUE(inside(s, {0.25, 0.25, 0.25}));
  EXPECT_FALSE(inside(s, {0.3, 0.3, 0.3})) << "inside its box, outside the ball";
  const BoxPart b = partsOf({primitive(PartShape::Box, {0.25, 0.5, 0.0})})[0];
  EXPECT_TRUE(inside(b, {0.125, -0.25, 0})) << "a flat box is a box";
  EXPECT_FALSE(inside(b, {0.125, -0.25, 1e-9}));
}

TEST(Shapes, HullPlanesFromItsTriangles)
{
  const BoxPart h = partsOf({cubeHull(0.5)})[0];
  EXPECT_EQ(h.shape, PartShape::Hull);
  EXPECT_EQ(h.planes.size(), 6u) << "two triangles per face, one plane";
  EXPECT_TRUE(inside(h, {0.5, 0.5, 0.5}));
  EXPECT_FALSE(inside(h, {0.5, 0.5, 0.5 + 1e-9}));
  PosedShape turned = cubeHull(0.5);
  turned.orientation_xyzw = {0, 0, std::sin(M_PI / 8), std::cos(M_PI / 8)};  // 45 degrees about z
  const BoxPart t = partsOf({turned})[0];
  EXPECT_TRUE(inside(t, {0.7, 0, 0}));
  EXPECT_FALSE(inside(t, {0.5, 0.5, 0})) << "the turned cube's corner region is empty";
}

TEST(Shapes, BadShapesAreNamedByTheirLink)
{
  EXPECT_EQ(problemOf(primitive(PartShape::Cylinder, {0.4, 0.1})), "");
  EXPECT_EQ(problemOf(primitive(PartShape::Cylinder, {0.4, 0.0})),
            "link 'link': dimension 1 is 0: it must be finite and above 0");
  EXPECT_EQ(problemOf(primitive(PartShape::Sphere, {})), "link 'link': needs 1 dimensions, got 0");
  PosedShape unknown = primitive(PartShape::Box, {1, 1, 1});
  unknown.type = 6;
  EXPECT_EQ(problemOf(unknown),
            "link 'link': shape type 6 is no box (1), cylinder (3), sphere (2), hull (0) or cone (4)");
  PosedShape few = cubeHull(0.5);
  few.vertices.resize(3);
  few.triangles = {{0, 1, 2}};
  EXPECT_EQ(problemOf(few), "link 'mesh_link': a hull of 3 vertices (at least 4 that are not in one plane)");
  PosedShape inward = cubeHull(0.5);
  for (auto& t : inward.triangles)
    std::swap(t[1], t[2]);
  EXPECT_EQ(problemOf(inward), "link 'mesh_link': the hull is not convex or its triangles do not face outward");
  PosedShape flat = cubeHull(0.5);
  for (auto& v : flat.vertices)
    v.z() = 0;
  EXPECT_NE(problemOf(flat).find("spans no volume"), std::string::npos) << problemOf(flat);
  EXPECT_EQ(problemOf(cubeHull(0.5)), "");
}

TEST(Shapes, CropRemovesWhatLiesInTheShapesOnly)
{
  // x along a line through a cylinder (radius 0.1 about z at x = 1) and a sphere (radius 0.2 at x = 2),
  // and y = 0.09 at x = 1.09: inside the cylinder's box corner, outside the cylinder.
  const std::vector<Eigen::Vector3f> points = {{1.0f, 0, 0}, {1.09f, 0.09f, 0}, {1.5f, 0, 0}, {2.19f, 0, 0}, {2.3f, 0, 0}};
  CloudLayout layout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}}, uint32_t(points.size()), 1, 12,
                     uint32_t(12 * points.size()), false, true};
  std::vector<uint8_t> data(layout.row_step), out(data.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    std::memcpy(data.data() + 12 * i, points[i].data(), 12);
  Box box;
  box.parts = partsOf({primitive(PartShape::Cylinder, {0.4, 0.1}, {1, 0, 0}), primitive(PartShape::Sphere, {0.2}, {2, 0, 0})});
  std::tie(box.min, box.max) = boundsOfParts(box.parts);
  const CropResult r = cropCloud(data.data(), data.size(), layout, {box}, CropOptions{false, true}, out.data());
  ASSERT_EQ(r.width, 3u);
  float x[3];
  for (int i = 0; i < 3; ++i)
    std::memcpy(&x[i], out.data() + 12 * i, 4);
  EXPECT_FLOAT_EQ(x[0], 1.09f);
  EXPECT_FLOAT_EQ(x[1], 1.5f);
  EXPECT_FLOAT_EQ(x[2], 2.3f);
}
