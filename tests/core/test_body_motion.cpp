// A body carried on past its newest stamp (movedOn, BoxHistory::carriedOn), for ~motion_tolerance.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "aabb_body_filter/body_motion.hpp"

using namespace aabb_body_filter;

namespace
{
constexpr int64_t MS = 1'000'000;

// A 0.2 m cube on an arm 0.5 m long, turning about z at `rate` rad/s from angle 0 at t = 0.
BoxPart cubeOnArm(double t_s, double rate, const std::string& name = "hand")
{
  BoxPart part;
  part.min = Eigen::Vector3d::Constant(-0.1);
  part.max = Eigen::Vector3d::Constant(0.1);
  part.name = name;
  const Eigen::AngleAxisd turn(rate * t_s, Eigen::Vector3d::UnitZ());
  Eigen::Isometry3d box_from_part = Eigen::Isometry3d::Identity();
  box_from_part.linear() = turn.toRotationMatrix();
  box_from_part.translation() = turn * Eigen::Vector3d(0.5, 0, 0);
  part.part_from_box = box_from_part.inverse();
  return part;
}

StampedBox arm(int64_t t_ms, double rate, const std::string& name = "hand")
{
  StampedBox body{t_ms * MS, "base_link", {}, {}, {cubeOnArm(t_ms * 1e-3, rate, name)}};
  std::tie(body.min, body.max) = boundsOfParts(body.parts);
  return body;
}

StampedBox aabb(int64_t t_ms, const Eigen::Vector3d& min, const Eigen::Vector3d& max)
{
  return StampedBox{t_ms * MS, "base_link", min, max, {}};
}
}  // namespace

TEST(BodyMotion, APartTurnsOnAtItsOwnRate)
{
  const std::optional<StampedBox> moved = movedOn(arm(0, 3.0), arm(10, 3.0), 25 * MS);
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->stamp_ns, 25 * MS);
  const BoxPart& p = moved->parts[0];
  // the orientation is exact; the origin goes on along the chord, 0.8 mm off the arc
  const Eigen::Isometry3d truth = cubeOnArm(0.025, 3.0).part_from_box;
  EXPECT_TRUE(p.part_from_box.linear().isApprox(truth.linear(), 1e-9));
  EXPECT_NEAR((p.part_from_box.inverse().translation() - truth.inverse().translation()).norm(), 0.0, 1e-3);
  EXPECT_GT((p.part_from_box.inverse().translation() - arm(10, 3.0).parts[0].part_from_box.inverse().translation()).norm(),
            0.02);
  const auto [lo, hi] = boundsOfParts(moved->parts);
  EXPECT_TRUE(moved->min.isApprox(lo) && moved->max.isApprox(hi));
}

TEST(BodyMotion, AnAabbGoesOnByItsCorners)
{
  const std::optional<StampedBox> moved =
      movedOn(aabb(0, {0, 0, 0}, {1, 1, 1}), aabb(10, {0.01, 0, 0}, {1.01, 1, 1.02}), 20 * MS);
  ASSERT_TRUE(moved);
  EXPECT_TRUE(moved->min.isApprox(Eigen::Vector3d(0.02, 0, 0)));
  EXPECT_TRUE(moved->max.isApprox(Eigen::Vector3d(1.02, 1, 1.04)));
}

TEST(BodyMotion, NothingToCarryOn)
{
  EXPECT_FALSE(movedOn(arm(0, 0.0), arm(10, 0.0), 20 * MS)) << "still: the last body is its own prediction";
  EXPECT_FALSE(movedOn(arm(0, 1e-4), arm(10, 1e-4), 20 * MS)) << "moving less than 0.1 mm";
  EXPECT_FALSE(movedOn(arm(0, 3.0), arm(10, 3.0, "tool"), 20 * MS)) << "another body (a new model)";
  EXPECT_FALSE(movedOn(arm(10, 3.0), arm(0, 3.0), 20 * MS)) << "out of order";
  EXPECT_FALSE(movedOn(arm(0, 3.0), arm(10, 3.0), 10 * MS)) << "not past the last";
}

TEST(BodyMotion, TheHistoryCarriesItsNewestOnByAtMostTheHorizonFromAStepAsLong)
{
  BoxHistory h(10'000 * MS);
  for (int64_t t = 0; t <= 20; t += 5)
    h.add(aabb(t, Eigen::Vector3d(0.001 * t * t, 0, 0), Eigen::Vector3d(1 + 0.001 * t * t, 1, 1)));
  const std::optional<StampedBox> ahead = h.carriedOn(100 * MS, 10 * MS, 500 * MS);
  ASSERT_TRUE(ahead);
  EXPECT_EQ(ahead->stamp_ns, 30 * MS) << "no further than the horizon past the newest";
  // from the box at 10 ms (x 0.1) to the one at 20 ms (x 0.4): 0.3 more by 30 ms
  EXPECT_NEAR(ahead->min.x(), 0.7, 1e-12);
  EXPECT_FALSE(BoxHistory(10'000 * MS).carriedOn(100 * MS, 10 * MS, 500 * MS)) << "nothing stored";
  EXPECT_FALSE(h.carriedOn(100 * MS, 0, 500 * MS)) << "no tolerance";
  BoxHistory young(10'000 * MS);
  young.add(aabb(0, {0, 0, 0}, {1, 1, 1}));
  young.add(aabb(4, {0.004, 0, 0}, {1.004, 1, 1}));
  EXPECT_FALSE(h.carriedOn(100 * MS, 10 * MS, 5 * MS)) << "a step longer than ~max_aabb_age";
  EXPECT_NEAR(young.carriedOn(100 * MS, 10 * MS, 500 * MS)->min.x(), 0.014, 1e-12) << "the oldest when none is a horizon back";
}
