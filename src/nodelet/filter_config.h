// body_filter's parameters, with the same names, defaults and checks as the rospy node.
#pragma once

#include <string>

#include <ros/node_handle.h>

namespace aabb_body_filter
{
struct FilterConfig
{
  double scan_duration = 0.1;   // s
  std::string sweep_stamp = "start";
  double tf_timeout = 0.1;      // s
  double max_aabb_age = 1.0;    // s
  double aabb_history = 5.0;    // s
  std::string on_missing_aabb = "drop";
  bool invert = false;
  bool keep_organized = true;
  bool publish_removed = false;
  int queue_size = 1;
  std::string scan_removed_value = "nan";
  std::string time_field;  // per-point time field giving the sweep's span; empty: scan_duration

  // Reads ~parameters; throws std::invalid_argument for a bad value.
  static FilterConfig load(const ros::NodeHandle& private_nh);
  std::string describe() const;
};

}  // namespace aabb_body_filter
