// The rays that surely meet a part (float): never one the exact test (rayEntry) says misses it, and
// every one that passes a millimetre inside it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "aabb_body_filter/part_shape.hpp"
#include "aabb_body_filter/sure_hit.hpp"

using namespace aabb_body_filter;

namespace
{
BoxPart partOfKind(PartShape shape, std::mt19937& rng)
{
  std::uniform_real_distribution<double> size(0.02, 0.3);
  BoxPart part;
  part.shape = shape;
  const double r = size(rng), h = size(rng);
  switch (shape)
  {
    case PartShape::Box: part.max = Eigen::Vector3d(size(rng), size(rng), size(rng)); break;
    case PartShape::Sphere: part.radius = r, part.max = Eigen::Vector3d::Constant(r); break;
    case PartShape::Cylinder:
    case PartShape::Cone: part.radius = r, part.max = Eigen::Vector3d(r, r, h); break;
    case PartShape::Hull:
      // a prism of n sides and its two ends
      for (int k = 0, n = 5 + int(rng() % 30); k < n; ++k)
      {
        const double a = 2 * M_PI * k / n;
        part.planes.emplace_back(std::cos(a), std::sin(a), 0, r);
      }
      part.planes.emplace_back(0, 0, 1, h);
      part.planes.emplace_back(0, 0, -1, h);
      part.max = Eigen::Vector3d(r / std::cos(M_PI / 5), r / std::cos(M_PI / 5), h);
      break;
  }
  part.min = -part.max;
  return part;
}

struct Counts
{
  int met = 0, well_inside = 0;
};

// Rays from origins 5 cm to 5 m away to points about the part's surface (within 3 mm either way) or
// inside it, ending in front of it, within it or behind it: `met` how many markSurelyMet took, each
// checked against rayEntry.
Counts checkKind(PartShape shape, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0), angle(-M_PI, M_PI);
  Counts counts;
  for (int body = 0; body < 20; ++body)
  {
    const BoxPart part = partOfKind(shape, rng);
    const Eigen::Isometry3d part_from_cloud =
        Eigen::Translation3d(unit(rng), unit(rng), unit(rng)) *
        Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(unit(rng), unit(rng), 1).normalized());
    const Eigen::Isometry3d cloud_from_part = part_from_cloud.inverse();
    const Eigen::Vector3d dir(std::cos(angle(rng)), std::sin(angle(rng)), 2 * unit(rng) - 1);
    const Eigen::Vector3d origin_part = dir.normalized() * (part.max.norm() + 0.05 + 5 * unit(rng) * unit(rng));
    const Eigen::Vector3d origin = cloud_from_part * origin_part;
    const SureShape sure = sureShapeOf(part, part_from_cloud, origin_part);
    const BoxPart shrunk = grownBy(part, -1e-3);
    constexpr int kRays = 32;
    float dx[kRays], dy[kRays], dz[kRays], length[kRays];
    Eigen::Vector3d points[kRays];
    for (int k = 0; k < kRays; ++k)
    {
      // a point of the bounds pulled towards the centre, about the surface or well inside
      Eigen::Vector3d q = part.min + (part.max - part.min).cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
      const double reach = distanceTo(part, q);
      if (reach > 0)
        q *= std::max(0.0, 1 - (reach - 0.003 * (2 * unit(rng) - 1)) / q.norm());
      const Eigen::Vector3d toward = q - origin_part;
      const double range = toward.norm() * (0.7 + 0.6 * unit(rng));
      points[k] = cloud_from_part * (origin_part + toward.normalized() * range);
      const Eigen::Vector3d d = (points[k] - origin).cast<float>().cast<double>();
      dx[k] = float(d.x()), dy[k] = float(d.y()), dz[k] = float(d.z()), length[k] = float(d.norm());
    }
    const float extend = float(0.1 * unit(rng));
    uint8_t met[kRays];
    markSurelyMet(sure, dx, dy, dz, length, kRays, extend, met);
    for (int k = 0; k < kRays; ++k)
    {
      const Eigen::Vector3d p = part_from_cloud * (origin + Eigen::Vector3d(dx[k], dy[k], dz[k]));
      const bool meets = rayEntry(part, origin_part, p, extend, 0) >= 0;
      EXPECT_TRUE(meets || !met[k]) << "a ray the exact test says misses the part, of kind " << int(shape);
      const bool inside = rayEntry(shrunk, origin_part, p, extend - 1e-3, 0) >= 0;
      if (shape != PartShape::Cone)
      {
        EXPECT_TRUE(met[k] || !inside) << "a ray a millimetre inside the part, of kind " << int(shape);
      }
      counts.met += met[k];
      counts.well_inside += inside;
    }
  }
  return counts;
}
}  // namespace

TEST(SureHit, TheRaysThatSurelyMeetAPartMeetItAndEveryOneWellInsideIsAmongThem)
{
  for (const PartShape shape : {PartShape::Box, PartShape::Cylinder, PartShape::Sphere, PartShape::Hull})
  {
    const Counts counts = checkKind(shape, 11 + unsigned(shape));
    EXPECT_GT(counts.well_inside, 100) << "rays through the part, of kind " << int(shape);
    EXPECT_GE(counts.met, counts.well_inside);
  }
}

TEST(SureHit, AConeIsLeftToTheExactTest)
{
  const Counts counts = checkKind(PartShape::Cone, 3);
  EXPECT_EQ(counts.met, 0);
  EXPECT_GT(counts.well_inside, 100);
}
