#include "filter_config.h"

#include <cstdio>
#include <stdexcept>

namespace aabb_body_filter
{
FilterConfig FilterConfig::load(const ros::NodeHandle& pnh)
{
  FilterConfig c;
  pnh.param("scan_duration", c.scan_duration, c.scan_duration);
  pnh.param("sweep_stamp", c.sweep_stamp, c.sweep_stamp);
  pnh.param("tf_timeout", c.tf_timeout, c.tf_timeout);
  pnh.param("max_aabb_age", c.max_aabb_age, c.max_aabb_age);
  pnh.param("aabb_history", c.aabb_history, c.aabb_history);
  pnh.param("on_missing_aabb", c.on_missing_aabb, c.on_missing_aabb);
  pnh.param("invert", c.invert, c.invert);
  pnh.param("keep_organized", c.keep_organized, c.keep_organized);
  pnh.param("publish_removed", c.publish_removed, c.publish_removed);
  pnh.param("queue_size", c.queue_size, c.queue_size);
  pnh.param("scan_removed_value", c.scan_removed_value, c.scan_removed_value);
  pnh.param("time_field", c.time_field, c.time_field);
  if (c.sweep_stamp != "start" && c.sweep_stamp != "end")
    throw std::invalid_argument("~sweep_stamp must be 'start' or 'end', got '" + c.sweep_stamp + "'");
  if (c.on_missing_aabb != "drop" && c.on_missing_aabb != "pass")
    throw std::invalid_argument("~on_missing_aabb must be 'drop' or 'pass', got '" + c.on_missing_aabb + "'");
  for (const auto& [name, value] : {std::pair<const char*, double>{"scan_duration", c.scan_duration},
                                    {"tf_timeout", c.tf_timeout},
                                    {"max_aabb_age", c.max_aabb_age},
                                    {"aabb_history", c.aabb_history}})
    if (!(value >= 0))
      throw std::invalid_argument(std::string("~") + name + " must be >= 0 seconds");
  if (c.queue_size < 1)
    throw std::invalid_argument("~queue_size must be >= 1");
  if (c.scan_removed_value != "nan" && c.scan_removed_value != "inf")
    throw std::invalid_argument("~scan_removed_value must be 'nan' or 'inf', got '" + c.scan_removed_value + "'");
  return c;
}

std::string FilterConfig::describe() const
{
  char text[640];
  std::snprintf(text, sizeof text,
                "scan_duration %.3f s (stamp at sweep %s), tf_timeout %.3f s, max_aabb_age %.3f s, "
                "aabb_history %.1f s, on_missing_aabb %s, invert %s, keep_organized %s, publish_removed %s, "
                "queue_size %d, scan_removed_value %s, time_field '%s'",
                scan_duration, sweep_stamp.c_str(), tf_timeout, max_aabb_age, aabb_history, on_missing_aabb.c_str(),
                invert ? "True" : "False", keep_organized ? "True" : "False", publish_removed ? "True" : "False",
                queue_size, scan_removed_value.c_str(), time_field.c_str());
  return text;
}

}  // namespace aabb_body_filter
