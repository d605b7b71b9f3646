// FilterSession: the transforms looked up in order, typed outcomes, and its lock under boxes
// arriving while clouds are filtered.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <tuple>

#include "aabb_body_filter/filter_session.hpp"

using namespace aabb_body_filter;

namespace
{
constexpr int64_t S = 1'000'000'000;

// n points along x from 0 to n - 1 m (FLOAT32 x, y, z).
std::pair<CloudLayout, std::vector<uint8_t>> line(uint32_t n)
{
  CloudLayout layout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}}, n, 1, 12, 12 * n, false, true};
  std::vector<uint8_t> data(layout.row_step);
  for (uint32_t i = 0; i < n; ++i)
  {
    const float x = float(i);
    std::memcpy(data.data() + 12 * i, &x, 4);
  }
  return {layout, data};
}

FoundTransform identity() { return FoundTransform{}; }

// Points x, y, z and their time t (s after the stamp, FLOAT32 each).
std::pair<CloudLayout, std::vector<uint8_t>> timedPoints(const std::vector<std::array<float, 4>>& points)
{
  const auto n = uint32_t(points.size());
  CloudLayout layout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"t", 12, 7, 1}}, n, 1, 16, 16 * n, false, true};
  std::vector<uint8_t> data(layout.row_step);
  std::memcpy(data.data(), points.data(), data.size());
  return {layout, data};
}

// A session with per-point times and the box min, size at -10, 40 and 120 ms: around a sweep of 0 to 90 ms.
std::unique_ptr<FilterSession> boxesAroundTheSweep(const Eigen::Vector3d& min, const Eigen::Vector3d& size)
{
  FilterConfig config;
  config.time_field = "t";
  config.motion_tolerance = 0;  // the boxes leap 0.6 m between poses: these tests are of the poses and times alone
  auto s = std::make_unique<FilterSession>(config);
  for (int ms : {-10, 40, 120})
    EXPECT_EQ(s->addAabb(S + ms * S / 1000, "base_link", min, size).verdict, Verdict::Ok);
  return s;
}
}  // namespace

TEST(LookUpInOrder, StopsAtTheFirstTransformThatCannotBeHad)
{
  std::vector<TransformQuery> queries(4, TransformQuery{"base_link", "lidar", 0});
  int asked = 0;
  const std::vector<FoundTransform> found = lookUpInOrder(queries, [&](const TransformQuery&) {
    FoundTransform t;
    if (++asked == 2)
      t.error = "extrapolation";
    return t;
  });
  EXPECT_EQ(asked, 2) << "the ones after a failure would only be waited for in vain";
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(found[1].error, "extrapolation");
}

TEST(FilterSession, OutcomesAreTyped)
{
  FilterSession s{FilterConfig()};
  auto [layout, data] = line(10);
  Plan plan = s.planCloud(S, "base_link", layout, data.data(), data.size());
  EXPECT_EQ(plan.outcome.verdict, Verdict::Drop);
  EXPECT_EQ(plan.outcome.reason, Reason::NoAabb);
  EXPECT_EQ(s.addAabb(S, "base_link", {1.5, -1, -1}, {2, 2, 2}).verdict, Verdict::Ok);
  plan = s.planCloud(S, "base_link", layout, data.data(), data.size());
  ASSERT_EQ(plan.outcome.verdict, Verdict::Ok);
  ASSERT_EQ(plan.queries.size(), 1u);
  std::vector<uint8_t> out(data.size());
  CloudResult r = s.filterCloud(plan, {identity()}, layout, data.data(), data.size(), out.data());
  EXPECT_EQ(r.outcome.verdict, Verdict::Ok);
  EXPECT_EQ(r.crop.removed_points, 2u);  // x = 2 and 3
  FoundTransform broken;
  broken.rotation_xyzw.setZero();
  r = s.filterCloud(plan, {broken}, layout, data.data(), data.size(), out.data());
  EXPECT_EQ(r.outcome.reason, Reason::Tf);
  EXPECT_NE(r.outcome.warning.find("quaternion without direction"), std::string::npos) << r.outcome.warning;
}

TEST(FilterSession, BoxesArriveWhileCloudsAreFilteredAndRetuned)
{
  FilterSession s{FilterConfig()};
  auto [layout, data] = line(20'000);
  s.addAabb(S, "base_link", {0, -1, -1}, {5, 2, 2});
  std::atomic<bool> done{false};
  std::thread boxes([&] {
    for (int64_t k = 1; !done; ++k)  // stamps around the clouds' sweep, ROS time steady
    {
      s.addAabb(S / 2 + (k % 100) * S / 100, "base_link", {0, -1, -1}, {double(k % 50), 2, 2},
                Arrival{10 * S, "pub", uint32_t(k)});
      s.report();
    }
  });
  std::thread tuner([&] {
    for (int k = 0; !done; ++k)
      s.reconfigure({{"invert", ParamValue::of(k % 2 == 0)}});
  });
  std::vector<uint8_t> out(data.size());
  std::size_t filtered = 0;
  for (int i = 0; i < 200; ++i)
  {
    const Plan plan = s.planCloud(S, "base_link", layout, data.data(), data.size());
    if (plan.outcome.verdict != Verdict::Ok)
      continue;
    const std::vector<FoundTransform> found(plan.queries.size(), identity());
    const CloudResult r = s.filterCloud(plan, found, layout, data.data(), data.size(), out.data());
    filtered += r.outcome.verdict == Verdict::Ok;
  }
  done = true;
  boxes.join();
  tuner.join();
  EXPECT_GT(filtered, 0u);
  // every cloud counted once, in and out, while boxes, reports and retuning raced it
  std::map<std::string, std::string> values;
  for (const auto& [key, value] : s.report().values)
    values[key] = value;
  EXPECT_EQ(values["messages in"], "200");
  EXPECT_EQ(values["messages out"], std::to_string(filtered));
}

TEST(FilterSession, TheRayTestsOwnPosesAreOptional)
{
  // per-point times, boxes at -10, 40 and 120 ms around a sweep of 0 to 90 ms: the containment
  // poses the first one at the sweep's start; the ray test asks for it at its stamp and for the box
  // after the sweep, without waiting: the cloud is filtered without them too
  const auto [layout, data] = timedPoints({{5, 0, 0, 0}, {0, 0, 0, 0.09f}});
  const auto session = boxesAroundTheSweep({1, -1, -1}, {2, 2, 2});
  FilterSession& s = *session;
  const Plan plan = s.planCloud(S, "base_link", layout, data.data(), data.size());
  ASSERT_EQ(plan.outcome.verdict, Verdict::Ok);
  std::vector<bool> waits;
  for (const TransformQuery& q : plan.queries)
    waits.push_back(q.wait);
  EXPECT_EQ(waits, (std::vector<bool>{true, true, false, false}));
  EXPECT_EQ(plan.queries[2].stamp_ns, S - S / 100);
  EXPECT_EQ(plan.queries[3].stamp_ns, S + 12 * S / 100);
  std::vector<uint8_t> out(data.size());
  for (std::size_t found : {4u, 2u})
  {
    const CloudResult r = s.filterCloud(plan, std::vector<FoundTransform>(found), layout, data.data(), data.size(),
                                        out.data());
    EXPECT_EQ(r.outcome.verdict, Verdict::Ok) << found << " transforms";
  }
  const CloudResult r = s.filterCloud(plan, std::vector<FoundTransform>(1), layout, data.data(), data.size(), out.data());
  EXPECT_EQ(r.outcome.reason, Reason::Tf) << "a pose the containment needs";
}

TEST(FilterSession, ABoxWithoutItsOwnPoseKeepsTheContainmentsPoseAndTime)
{
  // a 0.1 m cube at x = 1 m, boxes at -10, 40 and 120 ms around a sweep of 0 to 90 ms; a point 5 cm
  // in front of the cube (within ~range_tolerance: the ray test's) on its centre line at 0 ms.
  // The containment poses the first box at the sweep's start.
  CloudLayout layout;  // not a structured binding: the lambdas below capture it
  std::vector<uint8_t> data;
  std::tie(layout, data) = timedPoints({{0.9f, 0, 0, 0}, {0, 3, 0, 0.09f}});  // in front of the cube; beside it, late
  const auto session = boxesAroundTheSweep({0.95, -0.05, -0.05}, {0.1, 0.1, 0.1});
  FilterSession& s = *session;
  const Plan plan = s.planCloud(S, "base_link", layout, data.data(), data.size());
  ASSERT_EQ(plan.outcome.verdict, Verdict::Ok);
  ASSERT_EQ(plan.queries.size(), 4u);  // box 0 at 0 ms, box 1 at 40 ms; optional: box 0 at -10 ms, the box after
  const auto at_y = [](double y) {  // the cube's centre at y in the cloud's frame
    FoundTransform t;
    t.translation.y() = -y;
    return t;
  };
  const auto removed = [&](const std::vector<FoundTransform>& found) {
    std::vector<uint8_t> out(data.size());
    const CloudResult r = s.filterCloud(plan, found, layout, data.data(), data.size(), out.data());
    EXPECT_EQ(r.outcome.verdict, Verdict::Ok);
    return r.crop.removed_points;
  };
  // without the optional poses: box 0 at the sweep's start as the containment poses it, where it
  // hides the point (posed at its stamp, -10 ms, it would be a fifth of the way to box 1 at 0 ms)
  EXPECT_EQ(removed({at_y(0), at_y(0.4)}), 1u);
  EXPECT_EQ(removed({at_y(0.3), at_y(0.4)}), 0u) << "the containment's pose, elsewhere";
  // with box 0's own pose but not the box after's: box 0 at -10 ms, at 0 ms a fifth of the way to box 1
  EXPECT_EQ(removed({at_y(0.3), at_y(0.4), at_y(-0.1)}), 1u);
  EXPECT_EQ(removed({at_y(0.3), at_y(0.4), at_y(-0.2)}), 0u) << "its own pose, elsewhere";
}

TEST(FilterSession, ThePartsLeftOutOfTheRayTestAreSaidOnce)
{
  // the whole-robot AABB around the sensor's origin: said on the first cloud, not again on the next
  FilterSession s{FilterConfig()};
  auto [layout, data] = line(10);
  ASSERT_EQ(s.addAabb(S, "base_link", {-1, -1, -1}, {2, 2, 2}).verdict, Verdict::Ok);
  std::vector<uint8_t> out(data.size());
  std::vector<std::string> warnings;
  for (int k = 0; k < 2; ++k)
  {
    const Plan plan = s.planCloud(S, "base_link", layout, data.data(), data.size());
    ASSERT_EQ(plan.outcome.verdict, Verdict::Ok);
    const CloudResult r = s.filterCloud(plan, {identity()}, layout, data.data(), data.size(), out.data());
    ASSERT_EQ(r.outcome.verdict, Verdict::Ok);
    EXPECT_EQ(r.crop.removed_points, 2u) << "x = 0 and 1: inside; the rest behind the box, kept";
    warnings.push_back(r.outcome.warning);
  }
  EXPECT_NE(warnings[0].find("leaves out the parts that contain the sensor's origin (the whole-robot AABB)"),
            std::string::npos)
      << warnings[0];
  EXPECT_EQ(warnings[1], "");
}
