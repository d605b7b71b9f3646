// Jumps back of ROS time, told from threads reading the clock in turn.
#include <gtest/gtest.h>

#include "aabb_body_filter/time_jump.hpp"

using aabb_body_filter::TimeJumpWatch;

constexpr int64_t S = 1'000'000'000;

TEST(TimeJumpWatch, TellsAJumpBackOnce)
{
  TimeJumpWatch w;
  for (int64_t t : {int64_t(0), 100 * S, 101 * S, 101 * S - S / 20})
    EXPECT_EQ(w.observe(t), 0) << t;
  EXPECT_EQ(w.observe(71 * S), 30 * S);
  EXPECT_EQ(w.observe(71 * S + 1), 0) << "after a jump the new time is the reference";
}

TEST(TimeJumpWatch, ZeroTellsNothing)
{
  TimeJumpWatch w;
  EXPECT_EQ(w.observe(50 * S), 0);
  EXPECT_EQ(w.observe(0), 0) << "simulated time before the first /clock";
  EXPECT_EQ(w.observe(20 * S), 30 * S);
}
