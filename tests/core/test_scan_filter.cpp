// filterScan (scan_filter.hpp): a scan's returns through the cloud engine, a laser that turns during
// the scan, beams without a return, invert, the minimum range and the ray test from the laser.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "aabb_body_filter/scan_filter.hpp"

using namespace aabb_body_filter;

namespace
{
const ScanLayout kHalfTurn{-M_PI / 2, M_PI / 180, 0.05, 20.0};  // 181 beams over half a turn
constexpr std::size_t kBeams = 181;

Box box(const Eigen::Vector3d& min, const Eigen::Vector3d& max) { return makeBox(min, max, Eigen::Matrix4d::Identity()); }

// A box that is a body shape (not a bound: the ray test shadows behind it).
Box shapeBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max)
{
  Box b = box(min, max);
  b.parts = {BoxPart{min, max, Eigen::Isometry3d::Identity(), PartShape::Box, 0, {}, "cube", 0}};
  return b;
}

std::vector<uint8_t> removedBeams(const std::vector<float>& ranges, const std::vector<Box>& boxes, bool invert = false,
                                  const RayOptions& ray = {})
{
  std::vector<float> out(ranges.size());
  std::vector<uint8_t> removed(ranges.size());
  const std::size_t count = filterScan(ranges.data(), ranges.size(), kHalfTurn, boxes,
                                       std::numeric_limits<float>::quiet_NaN(), out.data(), removed.data(), invert, ray);
  std::size_t marked = 0;
  for (std::size_t i = 0; i < ranges.size(); ++i)
  {
    marked += removed[i];
    if (removed[i])
      EXPECT_TRUE(std::isnan(out[i])) << i;
    else
      EXPECT_EQ(std::memcmp(&out[i], &ranges[i], sizeof(float)), 0) << "beam " << i << " keeps its range";
  }
  EXPECT_EQ(count, marked);
  return removed;
}
}  // namespace

TEST(ScanFilter, BeamsWhoseReturnsLieInABoxAreRemovedTheOthersKept)
{
  // beam 90 points along x; at 1 m everything: the box [0.9, 1.1] x [-0.1, 0.1] holds beams 85..95
  const std::vector<float> ranges(kBeams, 1.0f);
  const std::vector<uint8_t> removed = removedBeams(ranges, {box({0.9, -0.1, -0.1}, {1.1, 0.1, 0.1})});
  for (std::size_t i = 0; i < kBeams; ++i)
  {
    const double angle = kHalfTurn.angle_min + double(i) * kHalfTurn.angle_increment;
    EXPECT_EQ(bool(removed[i]), std::abs(std::sin(angle)) <= 0.1 && std::cos(angle) >= 0.9) << i;
  }
}

TEST(ScanFilter, BeamsWithoutAReturnAreLeftAloneEvenInverted)
{
  std::vector<float> ranges(kBeams, 1.0f);
  ranges[90] = std::numeric_limits<float>::quiet_NaN();
  ranges[91] = std::numeric_limits<float>::infinity();
  ranges[92] = 30.0f;   // beyond range_max
  ranges[93] = 0.01f;   // below range_min
  const std::vector<uint8_t> removed = removedBeams(ranges, {box({0.9, -0.1, -0.1}, {1.1, 0.1, 0.1})}, true);
  for (std::size_t i : {90, 91, 92, 93})
    EXPECT_FALSE(removed[i]) << i;
  EXPECT_TRUE(removed[0]) << "inverted: a return outside the box goes";
  EXPECT_FALSE(removed[89]) << "inverted: a return inside the box stays";
}

TEST(ScanFilter, ALaserThatTurnsDuringTheScanIsPosedPerBeam)
{
  // box <- scan turns by -90 degrees about z over the scan; the box lies along the box frame's +x. Beam
  // i (at -90 + i degrees in the laser) lies at -90 + i / 2 degrees in the box frame: only the last few
  // beams find the box. Posed with the first pose alone, beam 90 would.
  Box b = box({0.9, -0.05, -0.1}, {1.1, 0.05, 0.1});
  Eigen::Isometry3d end = Eigen::Isometry3d::Identity();
  end.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.box_from_cloud_end = end;
  const std::vector<float> ranges(kBeams, 1.0f);
  const std::vector<uint8_t> removed = removedBeams(ranges, {b});
  std::vector<std::size_t> gone;
  for (std::size_t i = 0; i < kBeams; ++i)
    if (removed[i])
      gone.push_back(i);
  for (std::size_t i : gone)
    EXPECT_LE(std::abs(-90.0 + i / 2.0), 2.9) << i;
  EXPECT_FALSE(gone.empty());
  EXPECT_FALSE(removed[90]);
}

TEST(ScanFilter, TheRayTestAndTheMinimumRangeWorkOnScansToo)
{
  // returns 0.3 m behind the box along x are shadowed by it; one at 2 cm is the housing
  std::vector<float> ranges(kBeams, 5.0f);
  ranges[90] = 1.4f;  // 0.3 m behind the box's far face
  ranges[0] = 0.02f;
  RayOptions ray;
  ray.enabled = true;
  ray.range_tolerance = 0.1;
  ray.max_shadow = 2.0;
  ray.min_range = 0.05;
  ScanLayout near = kHalfTurn;
  near.range_min = 0.0;
  std::vector<float> out(kBeams);
  std::vector<uint8_t> removed(kBeams);
  filterScan(ranges.data(), kBeams, near, {shapeBox({0.9, -0.1, -0.1}, {1.1, 0.1, 0.1})},
             std::numeric_limits<float>::quiet_NaN(), out.data(), removed.data(), false, ray);
  EXPECT_TRUE(removed[90]) << "seen through the box";
  EXPECT_TRUE(removed[0]) << "within the minimum range";
  EXPECT_FALSE(removed[45]) << "beside the box, 5 m away";
}

TEST(ScanFilter, BadScansAndBoxesThrow)
{
  const std::vector<float> ranges(3, 1.0f);
  std::vector<float> out(3);
  ScanLayout bad = kHalfTurn;
  bad.angle_increment = std::nan("");
  EXPECT_THROW(filterScan(ranges.data(), 3, bad, {}, 0.0f, out.data()), std::invalid_argument);
  bad = kHalfTurn;
  bad.range_min = 2 * bad.range_max;
  EXPECT_THROW(filterScan(ranges.data(), 3, bad, {}, 0.0f, out.data()), std::invalid_argument);
  Box inverted = box({0, 0, 0}, {1, 1, 1});
  inverted.max.x() = -1;
  const std::vector<float> none(3, std::nanf(""));
  EXPECT_THROW(filterScan(none.data(), 3, kHalfTurn, {inverted}, 0.0f, out.data()), std::invalid_argument)
      << "a bad box even when no beam has a return";
}
