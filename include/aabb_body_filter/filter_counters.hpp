// What a filter did, counted, and the diagnostics report made of it (ROS-free). Levels are judged
// on a recent window, so one drop at start-up does not leave a warning for good.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "aabb_body_filter/diagnostic_report.hpp"
#include "aabb_body_filter/modes.hpp"
#include "aabb_body_filter/recent_window.hpp"

namespace aabb_body_filter
{
class FilterCounters
{
public:
  using Clock = std::chrono::steady_clock;
  explicit FilterCounters(double window_s = 5.0, Clock::time_point start = Clock::now());

  void messageIn();
  void filtered(std::size_t points_in, std::size_t points_out, double seconds);
  void passed();
  // A message, or with a box reason (isBoxReason) a box.
  void dropped(Reason reason);
  // Messages that never reached the filter (a gap in the publisher's header.seq): in and dropped (queue).
  void lost(std::size_t messages);
  void timeJumpedBack();
  // Transforms tf left out for being stamped more than ~max_clock_skew after ROS time now.
  void transformsAhead(std::size_t count);
  DiagnosticReport report(Clock::time_point now);

private:
  struct Totals
  {
    std::size_t in = 0, out = 0, passed = 0, dropped = 0, boxes_dropped = 0;
    std::map<Reason, std::size_t> drops;
  };
  Totals totals_;
  std::size_t points_in_ = 0, points_out_ = 0;
  double seconds_total_ = 0, seconds_max_ = 0;
  std::size_t time_jumps_ = 0, transforms_ahead_ = 0;
  RecentWindow<Totals> window_;
};

}  // namespace aabb_body_filter
