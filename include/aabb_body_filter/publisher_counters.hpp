// What aabb_publisher did, counted, and its diagnostics report (ROS-free), judged on a recent
// window like the filter's: box rate against ~rate, the age of the robot state boxes are made
// of, links still missing, CPU per box.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "aabb_body_filter/diagnostic_report.hpp"
#include "aabb_body_filter/recent_window.hpp"

namespace aabb_body_filter
{
class PublisherCounters
{
public:
  using Clock = std::chrono::steady_clock;
  explicit PublisherCounters(double rate_hz, double window_s = 5.0, Clock::time_point start = Clock::now());

  // One turn of the loop and how long its work took (s); longer than 1 / ~rate is a late turn.
  void turn(double seconds);
  // A box went out: the CPU it took (s) and how old the robot state it was made of is (s of ROS time).
  void published(double cpu_seconds, double state_age_s);
  // No box could be made: these frames have no transform to the base frame.
  void missing(const std::vector<std::string>& frames);
  void timeJumpedBack();
  // Transforms left out for being stamped more than ~max_clock_skew after ROS time now.
  void transformsAhead(std::size_t count);
  // A message not sent to one subscriber: it had not read the one before.
  void droppedForSlowSubscriber();
  DiagnosticReport report(Clock::time_point now);

private:
  struct Totals
  {
    std::size_t turns = 0, late = 0, boxes = 0, missing = 0;
  };
  double rate_hz_;
  Totals totals_;
  double cpu_total_ = 0, state_age_ = 0;
  std::vector<std::string> missing_frames_;  // at the latest turn without a box
  bool missing_now_ = false;                 // that turn was the latest
  std::size_t time_jumps_ = 0;
  std::size_t transforms_ahead_ = 0;
  std::size_t dropped_for_slow_subscribers_ = 0;
  RecentWindow<Totals> window_;
};

}  // namespace aabb_body_filter
