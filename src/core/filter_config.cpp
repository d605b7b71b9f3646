#include "aabb_body_filter/filter_config.hpp"

#include <cstdio>

namespace aabb_body_filter
{
namespace
{
// Upper bounds keep every duration well inside what ros::Duration and int64 nanoseconds hold.
constexpr double kMaxSweep = 60.0;       // s: even a nodding 2D lidar sweeps faster
constexpr double kMaxTfTimeout = 10.0;   // s: longer only stalls the callback
constexpr double kMaxBoxTime = 3600.0;   // s

// Reads what `p` holds into c, each value checked; what it lacks keeps c's value.
void read(const ParamReader& p, FilterConfig& c)
{
  c.scan_duration = p.number("scan_duration", c.scan_duration, 0, kMaxSweep, "s");
  c.sweep_stamp = p.choice("sweep_stamp", c.sweep_stamp, {"start", "end"});
  c.time_field = p.text("time_field", c.time_field);
  c.tf_timeout = p.number("tf_timeout", c.tf_timeout, 0, kMaxTfTimeout, "s");
  c.max_aabb_age = p.number("max_aabb_age", c.max_aabb_age, 0, kMaxBoxTime, "s");
  c.aabb_history = p.number("aabb_history", c.aabb_history, 0, kMaxBoxTime, "s");
  c.max_clock_skew = p.number("max_clock_skew", c.max_clock_skew, 0, kMaxBoxTime, "s");
  c.on_missing_aabb = p.choice("on_missing_aabb", c.on_missing_aabb, {"drop", "pass"});
  c.invert = p.boolean("invert", c.invert);
  c.keep_organized = p.boolean("keep_organized", c.keep_organized);
  c.publish_removed = p.boolean("publish_removed", c.publish_removed);
  c.queue_size = int(p.integer("queue_size", c.queue_size, 1, 100));
  c.scan_removed_value = p.choice("scan_removed_value", c.scan_removed_value, {"nan", "inf"});
}
}  // namespace

FilterConfig FilterConfig::fromParams(const ParamMap& given) { return readInto(FilterConfig(), given, read); }

FilterConfig FilterConfig::retuned(const ParamMap& changes) const
{
  return readInto(*this, changes, read, &tunableNames());
}

const std::vector<std::string>& FilterConfig::tunableNames()
{
  static const std::vector<std::string> names = {"max_aabb_age", "on_missing_aabb", "invert"};
  return names;
}

const std::vector<std::string>& FilterConfig::parameterNames()
{
  static const std::vector<std::string> names = {
      "scan_duration", "sweep_stamp",    "time_field",     "tf_timeout", "max_aabb_age", "aabb_history", "max_clock_skew",
      "on_missing_aabb", "invert", "keep_organized", "publish_removed", "queue_size", "scan_removed_value"};
  return names;
}

std::string FilterConfig::describe() const
{
  char text[704];
  std::snprintf(text, sizeof text,
                "scan_duration %.3f s (stamp at sweep %s), time_field '%s', tf_timeout %.3f s, max_aabb_age %.3f s, "
                "aabb_history %.1f s, max_clock_skew %.3f s, on_missing_aabb %s, invert %s, keep_organized %s, publish_removed %s, "
                "queue_size %d, scan_removed_value %s",
                scan_duration, sweep_stamp.c_str(), time_field.c_str(), tf_timeout, max_aabb_age, aabb_history, max_clock_skew,
                on_missing_aabb.c_str(), invert ? "true" : "false", keep_organized ? "true" : "false",
                publish_removed ? "true" : "false", queue_size, scan_removed_value.c_str());
  return text;
}

}  // namespace aabb_body_filter
