#include "filter_stats.h"

#include <algorithm>

#include <diagnostic_msgs/DiagnosticStatus.h>

namespace aabb_body_filter
{
FilterStats::FilterStats() : last_report_(ros::WallTime::now())
{
  for (const char* reason : {"no_aabb", "stale_aabb", "invalid_aabb", "tf", "malformed_cloud", "malformed_scan"})
    drops_[reason] = 0;
}

void FilterStats::cloudIn()
{
  std::lock_guard<std::mutex> lock(mutex_);
  ++clouds_in_;
}

void FilterStats::filtered(std::size_t points_in, std::size_t points_out, double seconds)
{
  std::lock_guard<std::mutex> lock(mutex_);
  ++clouds_out_;
  points_in_ += points_in;
  points_out_ += points_out;
  seconds_total_ += seconds;
  seconds_max_ = std::max(seconds_max_, seconds);
}

void FilterStats::passed()
{
  std::lock_guard<std::mutex> lock(mutex_);
  ++clouds_out_;
  ++passed_unfiltered_;
}

void FilterStats::dropped(const std::string& reason)
{
  std::lock_guard<std::mutex> lock(mutex_);
  ++drops_[reason];
}

void FilterStats::report(diagnostic_updater::DiagnosticStatusWrapper& status)
{
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::WallTime now = ros::WallTime::now();
  const double span = std::max((now - last_report_).toSec(), 1e-9);
  std::size_t drops = 0;
  for (const auto& [reason, count] : drops_)
    drops += count;
  if (passed_unfiltered_)
    status.summary(diagnostic_msgs::DiagnosticStatus::WARN, "clouds passed through unfiltered");
  else if (drops)
    status.summaryf(diagnostic_msgs::DiagnosticStatus::WARN, "%zu clouds dropped", drops);
  else
    status.summary(diagnostic_msgs::DiagnosticStatus::OK, "filtering");
  const std::size_t filtered = clouds_out_ - passed_unfiltered_;
  status.addf("input rate (Hz)", "%.3f", (clouds_in_ - last_in_) / span);
  status.addf("output rate (Hz)", "%.3f", (clouds_out_ - last_out_) / span);
  status.add("clouds in", clouds_in_);
  status.add("clouds out", clouds_out_);
  status.add("clouds passed unfiltered", passed_unfiltered_);
  status.add("points in", points_in_);
  status.add("points out", points_out_);
  status.addf("mean processing time (ms)", "%.3f", filtered ? 1e3 * seconds_total_ / filtered : 0.0);
  status.addf("max processing time (ms)", "%.3f", 1e3 * seconds_max_);
  for (const auto& [reason, count] : drops_)
    status.add("dropped: " + reason, count);
  last_report_ = now;
  last_in_ = clouds_in_;
  last_out_ = clouds_out_;
}

}  // namespace aabb_body_filter
