// Counts over a recent window (ROS-free): the diagnostics judge what happened in the last few
// seconds, so one fault at start-up does not leave a warning for good.
#pragma once

#include <chrono>
#include <deque>
#include <utility>

namespace aabb_body_filter
{
template <typename Totals>
class RecentWindow
{
public:
  using Clock = std::chrono::steady_clock;
  // Counting starts at `start` from zero totals, so what happens before the first report counts.
  RecentWindow(double window_s, Clock::time_point start) : window_(window_s) { past_.emplace_back(start, Totals{}); }

  // The totals as they were at the window's start and the window's length so far (s); remembers
  // `now_totals` for the reports to come.
  std::pair<Totals, double> advance(Clock::time_point now, const Totals& now_totals)
  {
    while (past_.size() > 1 && now - past_[1].first >= window_)
      past_.pop_front();
    const Totals then = past_.front().second;
    const double span = std::chrono::duration<double>(now - past_.front().first).count();
    past_.emplace_back(now, now_totals);
    return {then, span};
  }

private:
  std::chrono::duration<double> window_;
  std::deque<std::pair<Clock::time_point, Totals>> past_;  // one per report, the oldest within the window
};

}  // namespace aabb_body_filter
