// Jumps back of ROS time (a looped bag, a restarted simulator), told apart from threads that read
// the clock in turn (ROS-free; every node that keeps time-stamped state uses it).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace aabb_body_filter
{
class TimeJumpWatch
{
public:
  // How far ROS time jumped back from the latest time seen (ns), or 0. A now of 0 (simulated time
  // before the first /clock) tells nothing and is ignored.
  int64_t observe(int64_t now_ns);

private:
  std::optional<int64_t> latest_;
};

// The warning of a node that left out `count` transforms stamped more than ~max_clock_skew after
// ROS time now (sent before a jump back and arrived after it, or by a clock ahead).
std::string transformsAheadWarning(const std::string& node, std::size_t count, double max_clock_skew_s);

}  // namespace aabb_body_filter
