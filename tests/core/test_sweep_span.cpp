// sweepSpan (sweep_span.hpp): the time a sweep covers, from per-point times read the way the drivers
// write them, or from ~scan_duration and ~sweep_stamp.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "aabb_body_filter/sweep_span.hpp"

using namespace aabb_body_filter;

namespace
{
constexpr int64_t kStamp = 1'700'000'000'000'000'000;  // ns

// Points of x, y, z (FLOAT32) and one time field of `datatype` at offset 12, point_step 20.
template <typename T>
std::pair<CloudLayout, std::vector<uint8_t>> timed(const std::string& name, uint8_t datatype, std::vector<T> times)
{
  CloudLayout layout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {name, 12, datatype, 1}},
                     uint32_t(times.size()), 1, 20, uint32_t(20 * times.size()), false, true};
  std::vector<uint8_t> data(layout.row_step);
  for (std::size_t i = 0; i < times.size(); ++i)
    std::memcpy(data.data() + 20 * i + 12, &times[i], sizeof(T));
  return {layout, data};
}

FilterConfig withTimeField(const std::string& name)
{
  FilterConfig c;
  c.time_field = name;
  return c;
}
}  // namespace

TEST(SweepSpan, OusterTimesAreNanosecondsAfterTheStamp)
{
  auto [layout, data] = timed<uint32_t>("t", 6, {0, 50'000'000, 99'000'000});
  const SweepSpan s = sweepSpan(withTimeField("t"), kStamp, layout, data.data(), data.size());
  EXPECT_EQ(s.start, kStamp);
  EXPECT_EQ(s.end, kStamp + 99'000'000);
  ASSERT_TRUE(s.time);
  EXPECT_DOUBLE_EQ(s.time->of(data.data() + 20), 0.05);
}

TEST(SweepSpan, VelodyneTimesAreSecondsBeforeTheStamp)
{
  auto [layout, data] = timed<float>("time", 7, {-0.1f, -0.05f, 0.0f});
  const SweepSpan s = sweepSpan(withTimeField("time"), kStamp, layout, data.data(), data.size());
  EXPECT_NEAR(double(s.start - kStamp), -1e8, 10);
  EXPECT_EQ(s.end, kStamp);
}

TEST(SweepSpan, HesaiTimesAreAbsoluteSecondsAndLivoxAbsoluteNanoseconds)
{
  const double stamp_s = kStamp * 1e-9;
  auto [seconds, s_data] = timed<double>("timestamp", 8, {stamp_s, stamp_s + 0.1});
  const SweepSpan s = sweepSpan(withTimeField("timestamp"), kStamp, seconds, s_data.data(), s_data.size());
  EXPECT_NEAR(double(s.end - kStamp), 1e8, 1e3);
  EXPECT_NEAR(s.time->of(s_data.data() + 20), 0.1, 1e-6);
  auto [nanoseconds, ns_data] = timed<double>("timestamp", 8, {double(kStamp), double(kStamp) + 1e8});
  const SweepSpan n = sweepSpan(withTimeField("timestamp"), kStamp, nanoseconds, ns_data.data(), ns_data.size());
  EXPECT_NEAR(double(n.end - kStamp), 1e8, 1e3);
}

TEST(SweepSpan, WithoutATimeFieldTheStampStartsOrEndsTheScanDuration)
{
  auto [layout, data] = timed<float>("intensity", 7, {1.0f});
  FilterConfig c;
  c.scan_duration = 0.1;
  SweepSpan s = sweepSpan(c, kStamp, layout, data.data(), data.size());
  EXPECT_EQ(s.start, kStamp);
  EXPECT_EQ(s.end, kStamp + 100'000'000);
  EXPECT_FALSE(s.time);
  c.sweep_stamp = Sweep::End;
  s = sweepSpan(c, kStamp, layout, data.data(), data.size());
  EXPECT_EQ(s.end, kStamp);
  c.time_field = "t";
  s = sweepSpan(c, kStamp, layout, data.data(), data.size());
  EXPECT_EQ(s.missing_field, "t") << "named, so that the node can say so";
}

TEST(SweepSpan, TimesFarFromTheStampAreRefused)
{
  auto [layout, data] = timed<float>("time", 7, {1e6f, 2e6f});
  EXPECT_THROW(sweepSpan(withTimeField("time"), kStamp, layout, data.data(), data.size()), std::invalid_argument);
}
