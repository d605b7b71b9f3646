#include "aabb_body_filter/publisher_counters.hpp"

#include <cstdio>

#include "aabb_body_filter/text_format.hpp"

namespace aabb_body_filter
{
namespace
{
std::string joined(const std::vector<std::string>& names, std::size_t at_most = 5)
{
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < at_most; ++i)
    s += (i ? ", " : "") + names[i];
  if (names.size() > at_most)
    s += " and " + std::to_string(names.size() - at_most) + " more";
  return s;
}
}  // namespace

PublisherCounters::PublisherCounters(double rate_hz, double window_s, Clock::time_point start)
  : rate_hz_(rate_hz), window_(window_s, start)
{
}

void PublisherCounters::turn(double seconds)
{
  ++totals_.turns;
  if (seconds > 1.0 / rate_hz_)
    ++totals_.late;
}

void PublisherCounters::published(double cpu_seconds, double state_age_s)
{
  ++totals_.boxes;
  cpu_total_ += cpu_seconds;
  state_age_ = state_age_s;
  missing_now_ = false;
}

void PublisherCounters::missing(const std::vector<std::string>& frames)
{
  ++totals_.missing;
  missing_frames_ = frames;
  missing_now_ = true;
}

void PublisherCounters::timeJumpedBack() { ++time_jumps_; }

void PublisherCounters::transformsAhead(std::size_t count) { transforms_ahead_ += count; }

void PublisherCounters::droppedForSlowSubscriber() { ++dropped_for_slow_subscribers_; }

DiagnosticReport PublisherCounters::report(Clock::time_point now)
{
  const auto [then, span] = window_.advance(now, totals_);

  const std::size_t turns = totals_.turns - then.turns, late = totals_.late - then.late;
  const std::size_t boxes = totals_.boxes - then.boxes, missing = totals_.missing - then.missing;
  const double box_rate = span > 0 ? boxes / span : 0.0;
  const std::string seconds = fixed(span, 1);
  DiagnosticReport r;
  if (span <= 0)
    r.summary = "starting";
  else if (boxes == 0 && missing > 0)
  {
    r.level = DiagnosticReport::ERROR;
    r.summary = "no AABB in the last " + seconds + " s: no transform to the base frame for " + joined(missing_frames_);
  }
  else if (boxes == 0)
  {
    r.level = DiagnosticReport::WARN;
    r.summary = "no AABB in the last " + seconds + " s: the robot state (tf) did not change";
  }
  else if (turns > 0 && 10 * late > turns && box_rate < 0.9 * rate_hz_)
  {
    r.level = DiagnosticReport::WARN;
    r.summary = "cannot keep ~rate " + fixed(rate_hz_, 1) + " Hz: " + fixed(box_rate, 1) + " AABB/s, " +
                std::to_string(late) + " of " + std::to_string(turns) + " turns late, " +
                fixed(1e3 * cpu_total_ / totals_.boxes, 2) + " ms CPU per AABB";
  }
  else if (missing > 0)
  {
    r.level = DiagnosticReport::WARN;
    r.summary = std::to_string(missing) + " AABB(s) not made in the last " + seconds + " s (no transform for " +
                joined(missing_frames_) + ")";
  }
  else
    r.summary = "publishing";

  r.values = {
      {"AABB rate (Hz)", fixed(box_rate)},
      {"~rate (Hz)", fixed(rate_hz_)},
      {"AABBs published", std::to_string(totals_.boxes)},
      {"robot state age at publishing (s)", fixed(state_age_)},
      {"mean CPU per AABB (ms)", fixed(totals_.boxes ? 1e3 * cpu_total_ / totals_.boxes : 0.0)},
      {"late turns", std::to_string(totals_.late)},
      {"frames missing", missing_now_ ? joined(missing_frames_, 20) : "none"},
      {"ROS time jumps back", std::to_string(time_jumps_)},
      {"transforms stamped beyond ~max_clock_skew", std::to_string(transforms_ahead_)},
      {"messages dropped for subscribers reading too slowly", std::to_string(dropped_for_slow_subscribers_)},
  };
  return r;
}

}  // namespace aabb_body_filter
