// A node's diagnostics task from the core's DiagnosticReport, published every kDiagnosticsPeriod s of
// wall time (force_update: on through jumps of ROS time and while it stands still).
#pragma once

#include <functional>
#include <memory>
#include <string>

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include "aabb_body_filter/filter_counters.hpp"
#include "ros_glue/node_settings.hpp"

namespace aabb_body_filter
{
class DiagnosticsPublisher
{
public:
  DiagnosticsPublisher(ros::NodeHandle& nh, ros::NodeHandle& pnh, const std::string& node, const std::string& task,
                       std::function<DiagnosticReport()> report)
    : updater_(nh, pnh, node)
  {
    updater_.setHardwareID("aabb_body_filter");
    updater_.add(task, [report = std::move(report)](diagnostic_updater::DiagnosticStatusWrapper& status) {
      const DiagnosticReport r = report();
      status.summary(r.level, r.summary);
      for (const auto& [key, value] : r.values)
        status.add(key, value);
    });
    timer_ = nh.createWallTimer(ros::WallDuration(kDiagnosticsPeriod),
                                [this](const ros::WallTimerEvent&) { updater_.force_update(); });
  }

private:
  diagnostic_updater::Updater updater_;
  ros::WallTimer timer_;
};

}  // namespace aabb_body_filter
