#include "aabb_body_filter/time_jump.hpp"

#include <cstdio>

namespace aabb_body_filter
{
namespace
{
// A step back smaller than this is two threads reading the clock in turn, not a jump.
constexpr int64_t kJumpBackNs = 100'000'000;
}  // namespace

int64_t TimeJumpWatch::observe(int64_t now_ns)
{
  if (now_ns <= 0)
    return 0;
  const int64_t back = latest_ ? *latest_ - now_ns : 0;
  if (!latest_ || now_ns > *latest_ || back > kJumpBackNs)
    latest_ = now_ns;
  return back > kJumpBackNs ? back : 0;
}

std::string transformsAheadWarning(const std::string& node, std::size_t count, double max_clock_skew_s)
{
  char text[256];
  std::snprintf(text, sizeof text,
                "%s: ignoring %zu transform(s) stamped more than ~max_clock_skew %.3f s after ROS time now (sent "
                "before ROS time jumped back, or by a clock ahead)",
                node.c_str(), count, max_clock_skew_s);
  return text;
}

}  // namespace aabb_body_filter
