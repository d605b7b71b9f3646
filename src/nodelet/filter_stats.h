// Counters of the filter nodelet, reported as the rospy node reports them.
#pragma once

#include <map>
#include <mutex>
#include <string>

#include <diagnostic_updater/DiagnosticStatusWrapper.h>
#include <ros/time.h>

namespace aabb_body_filter
{
class FilterStats
{
public:
  FilterStats();
  void cloudIn();
  void filtered(std::size_t points_in, std::size_t points_out, double seconds);
  void passed();
  void dropped(const std::string& reason);
  // Fills a diagnostic status with every counter and the rates since the previous report.
  void report(diagnostic_updater::DiagnosticStatusWrapper& status);

private:
  std::mutex mutex_;
  std::size_t clouds_in_ = 0, clouds_out_ = 0, points_in_ = 0, points_out_ = 0, passed_unfiltered_ = 0;
  double seconds_total_ = 0, seconds_max_ = 0;
  std::map<std::string, std::size_t> drops_;
  ros::WallTime last_report_;
  std::size_t last_in_ = 0, last_out_ = 0;
};

}  // namespace aabb_body_filter
