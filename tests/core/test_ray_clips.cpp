// The ray clips of the costliest kinds, against the test's own geometry: a hull's planes (four at
// a time where the CPU can) and where a beam's footprint first touches a box.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "aabb_body_filter/part_shape.hpp"

using namespace aabb_body_filter;

namespace
{
// A hull of n planes with random unit normals, each 0.2 to 1 m from the frame's origin, in loose bounds.
BoxPart randomHull(std::mt19937& rng, int n)
{
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> offset(0.2, 1.0);
  BoxPart hull;
  hull.shape = PartShape::Hull;
  hull.min = Eigen::Vector3d::Constant(-100), hull.max = Eigen::Vector3d::Constant(100);
  for (int k = 0; k < n; ++k)
  {
    const Eigen::Vector3d unit = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    hull.planes.emplace_back(unit.x(), unit.y(), unit.z(), offset(rng));
  }
  return hull;
}

// [t0, t1] clipped to each plane moved out by spread * t, one plane at a time with a division.
bool referencePlanes(const BoxPart& hull, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double& t0,
                     double& t1)
{
  for (const Eigen::Vector4d& p : hull.planes)
  {
    const double slope = p.head<3>().dot(u) - spread, room = p[3] - p.head<3>().dot(o);
    if (std::abs(slope) < 1e-12)
    {
      if (room < 0)
        return false;
      continue;
    }
    (slope > 0 ? t1 : t0) = slope > 0 ? std::min(t1, room / slope) : std::max(t0, room / slope);
  }
  return t0 <= t1;
}

// The distance from q to the box [min, max].
double boxDistance(const BoxPart& box, const Eigen::Vector3d& q)
{
  return ((box.min - q).cwiseMax(0.0) + (q - box.max).cwiseMax(0.0)).norm();
}
}  // namespace

TEST(RayClips, AHullsPlanesClipARayAsEachPlaneAloneDoes)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> at(-1.5, 1.5);
  std::normal_distribution<double> normal;
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 4000; ++trial)
  {
    const BoxPart hull = randomHull(rng, 4 + trial % 13);  // 4 to 16 planes: every remainder of four
    const Eigen::Vector3d o(at(rng), at(rng), at(rng));
    const Eigen::Vector3d u = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const double spread = trial % 2 ? 0.0 : 0.003;
    double t0 = 0, t1 = 5, r0 = 0, r1 = 5;
    const bool expected = referencePlanes(hull, o, u, spread, r0, r1);
    const Clip clip = clipToShape(hull, o, u, spread, t0, t1);
    ASSERT_EQ(clip != Clip::Missed, expected) << "trial " << trial;
    if (!expected)
    {
      ++misses;
      continue;
    }
    ++hits;
    EXPECT_NEAR(t0, r0, 1e-12 * (1 + std::abs(r0))) << "trial " << trial;
    EXPECT_NEAR(t1, r1, 1e-12 * (1 + std::abs(r1))) << "trial " << trial;
  }
  EXPECT_GT(hits, 400);
  EXPECT_GT(misses, 400);
}

TEST(RayClips, AFootprintTouchesABoxWhereTheBoxLiesWithinItsRadius)
{
  // rays aimed past a box's edges and corners, off them by up to twice the footprint's radius there:
  // the entry is where the distance first falls to spread * t, found here by walking the ray
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  BoxPart box;
  box.shape = PartShape::Box;
  box.min = Eigen::Vector3d(-0.2, -0.1, -0.3), box.max = Eigen::Vector3d(0.2, 0.1, 0.3);
  const double spread = 0.02;
  int hits = 0, misses = 0;
  for (int trial = 0; trial < 3000; ++trial)
  {
    // a point of the box's surface near an edge or a corner, pushed out along a random outward direction
    Eigen::Vector3d corner;
    for (int i = 0; i < 3; ++i)
      corner[i] = unit(rng) < 0.5 ? box.min[i] : box.max[i];
    const int along = trial % 4;  // 3: a corner; else an edge along this axis
    if (along < 3)
      corner[along] = box.min[along] + unit(rng) * (box.max[along] - box.min[along]);
    const double range = 1 + 2 * unit(rng);
    const Eigen::Vector3d out = (corner.cwiseSign() + 0.3 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng)))
                                    .normalized();
    const Eigen::Vector3d passing = corner + out * (2 * unit(rng) * spread * range);
    const Eigen::Vector3d side = out.cross(Eigen::Vector3d(normal(rng), normal(rng), normal(rng))).normalized();
    const Eigen::Vector3d o = passing - range * side, p = passing + 0.5 * side;
    const Eigen::Vector3d u = (p - o).normalized();
    const double length = (p - o).norm();
    // the walk: the first step where the gap is <= 0, then halving to 1e-9 m
    const auto gap = [&](double t) { return boxDistance(box, o + t * u) - spread * t; };
    double least = gap(0), first = -1;
    for (int k = 1; k <= 40000 && first < 0; ++k)
    {
      const double t = length * k / 40000;
      least = std::min(least, gap(t));
      if (gap(t) <= 0)
      {
        double lo = length * (k - 1) / 40000, hi = t;
        while (hi - lo > 1e-9)
          (gap((lo + hi) / 2) <= 0 ? hi : lo) = (lo + hi) / 2;
        first = hi;
      }
    }
    const double entry = rayEntry(box, o, p, 0, spread);
    if (first >= 0)
    {
      ++hits;
      ASSERT_GE(entry, 0) << "trial " << trial;
      EXPECT_NEAR(entry, first, 1e-6) << "trial " << trial;
    }
    else if (least > 1e-6)
    {
      ++misses;
      EXPECT_LT(entry, 0) << "trial " << trial << " passes " << least << " m off";
    }
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(misses, 300);
}
