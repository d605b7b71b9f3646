// Checks and copies of sensor_msgs/LaserScan for the nodelet (as ros_conversions.scan_problem).
#pragma once

#include <cmath>
#include <string>

#include <sensor_msgs/LaserScan.h>

namespace aabb_body_filter
{
inline std::string scanProblem(const sensor_msgs::LaserScan& scan)
{
  if (!scan.intensities.empty() && scan.intensities.size() != scan.ranges.size())
    return "ranges and intensities have different lengths (" + std::to_string(scan.ranges.size()) + ", " +
           std::to_string(scan.intensities.size()) + ")";
  if (!std::isfinite(scan.angle_min))
    return "non-finite angle_min";
  if (!std::isfinite(scan.angle_increment))
    return "non-finite angle_increment";
  if (!std::isfinite(scan.time_increment))
    return "non-finite time_increment";
  return "";
}

}  // namespace aabb_body_filter
