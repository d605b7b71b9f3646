#include "aabb_body_filter/filter_counters.hpp"

#include <algorithm>
#include <cstdio>

#include "aabb_body_filter/text_format.hpp"

namespace aabb_body_filter
{
namespace
{
// "tf" or "tf, no_aabb": the reasons that grew between two totals, most frequent first.
std::string grownReasons(const std::map<Reason, std::size_t>& now, const std::map<Reason, std::size_t>& then,
                         bool boxes = false)
{
  std::vector<std::pair<std::size_t, std::string>> grown;  // sorted by count, then name
  for (const auto& [reason, count] : now)
  {
    const auto it = then.find(reason);
    const std::size_t before = it == then.end() ? 0 : it->second;
    if (count > before && isBoxReason(reason) == boxes)
      grown.emplace_back(count - before, nameOf(reason));
  }
  std::sort(grown.rbegin(), grown.rend());
  std::string s;
  for (const auto& g : grown)
    s += (s.empty() ? "" : ", ") + g.second;
  return s;
}
}  // namespace

FilterCounters::FilterCounters(double window_s, Clock::time_point start) : window_(window_s, start)
{
  for (Reason reason : kDropReasons)
    totals_.drops[reason] = 0;
}

void FilterCounters::messageIn() { ++totals_.in; }

void FilterCounters::filtered(std::size_t points_in, std::size_t points_out, double seconds)
{
  ++totals_.out;
  points_in_ += points_in;
  points_out_ += points_out;
  seconds_total_ += seconds;
  seconds_max_ = std::max(seconds_max_, seconds);
}

void FilterCounters::passed()
{
  ++totals_.out;
  ++totals_.passed;
}

void FilterCounters::dropped(Reason reason)
{
  ++totals_.drops[reason];
  if (isBoxReason(reason))
    ++totals_.boxes_dropped;
  else
    ++totals_.dropped;
}

void FilterCounters::lost(std::size_t messages)
{
  totals_.in += messages;
  totals_.dropped += messages;
  totals_.drops[Reason::Queue] += messages;
}

void FilterCounters::timeJumpedBack() { ++time_jumps_; }

void FilterCounters::transformsAhead(std::size_t count) { transforms_ahead_ += count; }

DiagnosticReport FilterCounters::report(Clock::time_point now)
{
  const auto [then, span] = window_.advance(now, totals_);

  const std::size_t in = totals_.in - then.in, out = totals_.out - then.out, dropped = totals_.dropped - then.dropped;
  const std::size_t passed = totals_.passed - then.passed, bad_boxes = totals_.boxes_dropped - then.boxes_dropped;
  const std::string seconds = fixed(span, 1);
  DiagnosticReport r;
  char text[256];
  if (span <= 0)
    r.summary = "starting";
  else if (in == 0)
  {
    r.level = DiagnosticReport::WARN;
    r.summary = "no clouds or scans received in the last " + seconds + " s";
  }
  else if (out == 0)
  {
    r.level = DiagnosticReport::ERROR;
    r.summary = "every message dropped in the last " + seconds + " s (" + grownReasons(totals_.drops, then.drops) + ")";
  }
  else if (passed)
  {
    r.level = DiagnosticReport::WARN;
    std::snprintf(text, sizeof text, "%zu of %zu messages passed through UNFILTERED in the last %s s", passed, in,
                  seconds.c_str());
    r.summary = text;
  }
  else if (dropped)
  {
    r.level = DiagnosticReport::WARN;
    std::snprintf(text, sizeof text, "%zu of %zu messages dropped in the last %s s (%s)", dropped, in,
                  seconds.c_str(), grownReasons(totals_.drops, then.drops).c_str());
    r.summary = text;
  }
  else if (bad_boxes)
  {
    r.level = DiagnosticReport::WARN;
    std::snprintf(text, sizeof text, "%zu AABBs ignored in the last %s s (%s)", bad_boxes, seconds.c_str(),
                  grownReasons(totals_.drops, then.drops, true).c_str());
    r.summary = text;
  }
  else
    r.summary = "filtering";

  const std::size_t filtered = totals_.out - totals_.passed;
  r.values = {
      {"input rate (Hz)", fixed(span > 0 ? in / span : 0.0)},
      {"output rate (Hz)", fixed(span > 0 ? out / span : 0.0)},
      {"messages in", std::to_string(totals_.in)},
      {"messages out", std::to_string(totals_.out)},
      {"messages passed unfiltered", std::to_string(totals_.passed)},
      {"points or beams in", std::to_string(points_in_)},
      {"points or beams out", std::to_string(points_out_)},
      {"mean processing time (ms)", fixed(filtered ? 1e3 * seconds_total_ / filtered : 0.0)},
      {"max processing time (ms)", fixed(1e3 * seconds_max_)},
      {"ROS time jumps back", std::to_string(time_jumps_)},
      {"transforms stamped beyond ~max_clock_skew", std::to_string(transforms_ahead_)},
  };
  for (Reason reason : kDropReasons)
    r.values.emplace_back(std::string("dropped: ") + nameOf(reason), std::to_string(totals_.drops[reason]));
  return r;
}

}  // namespace aabb_body_filter
