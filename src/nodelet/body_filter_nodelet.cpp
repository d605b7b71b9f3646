// aabb_body_filter/BodyFilterNodelet: body_filter for a nodelet manager, on the same core, with the
// same topics, parameters, box selection, faults and diagnostics as the rospy node.
#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "aabb_body_filter/AABB.h"
#include "aabb_body_filter/aabb_msg_check.h"
#include "aabb_body_filter/box_history.hpp"
#include "aabb_body_filter/crop.hpp"
#include "cloud_msg.h"
#include "filter_config.h"
#include "filter_stats.h"

namespace aabb_body_filter
{
namespace
{
constexpr double kLogPeriod = 5.0;  // seconds between two warnings of the same kind

// As tf2 and the rospy node do, a quaternion is taken as the rotation it points to (normalized).
Eigen::Isometry3d toIsometry(const geometry_msgs::Transform& t)
{
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  m.linear() = Eigen::Quaterniond(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z).normalized().toRotationMatrix();
  m.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return m;
}
}

class BodyFilterNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try
    {
      config_ = FilterConfig::load(pnh);
    }
    catch (const std::invalid_argument& e)
    {
      NODELET_FATAL("body_filter: %s", e.what());
      throw;
    }
    NODELET_INFO("body_filter: %s", config_.describe().c_str());
    history_ = std::make_unique<BoxHistory>(int64_t(config_.aabb_history * 1e9));
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(10.0));
    tf_listener_ = std::make_unique<tf2_ros::TransformListener>(*tf_buffer_, nh);
    pub_ = nh.advertise<sensor_msgs::PointCloud2>("cloud_out", 2);
    if (config_.publish_removed)
      removed_pub_ = nh.advertise<sensor_msgs::PointCloud2>("cloud_removed", 2);
    aabb_sub_ = nh.subscribe("aabb", 100, &BodyFilterNodelet::onAabb, this);
    cloud_sub_ = nh.subscribe("cloud_in", config_.queue_size, &BodyFilterNodelet::onCloud, this);
    updater_ = std::make_unique<diagnostic_updater::Updater>(nh, pnh, getName());
    updater_->setHardwareID("aabb_body_filter");
    updater_->add("body_filter", [this](diagnostic_updater::DiagnosticStatusWrapper& s) { stats_.report(s); });
    diagnostics_timer_ = nh.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) {
      updater_->update();
    });
  }

  void onAabb(const AABB::ConstPtr& msg)
  {
    const std::string problem = aabbProblem(*msg);
    if (!problem.empty())
    {
      stats_.dropped("invalid_aabb");
      warn("invalid_aabb", "body_filter: ignoring invalid AABB: " + problem);
      return;
    }
    StampedBox box;
    box.stamp_ns = int64_t(msg->header.stamp.toNSec());
    box.frame_id = msg->header.frame_id;
    box.min = Eigen::Vector3d(msg->aabb_min.x, msg->aabb_min.y, msg->aabb_min.z);
    box.max = box.min + Eigen::Vector3d(msg->aabb_size.x, msg->aabb_size.y, msg->aabb_size.z);
    std::lock_guard<std::mutex> lock(history_mutex_);
    history_->add(box);
  }

  // Boxes (box <- cloud) for the cloud's sweep; on failure the drop reason and why.
  bool boxesFor(const sensor_msgs::PointCloud2& cloud, std::vector<Box>& boxes, std::string& reason, std::string& why)
  {
    const int64_t t = int64_t(cloud.header.stamp.toNSec());
    const int64_t duration = int64_t(config_.scan_duration * 1e9);
    const int64_t start = config_.sweep_stamp == "start" ? t : t - duration;
    const int64_t end = start + duration;
    BoxSelection selection;
    {
      std::lock_guard<std::mutex> lock(history_mutex_);
      selection = history_->select(start, end, int64_t(config_.max_aabb_age * 1e9));
    }
    if (selection.problem != SelectionProblem::None)
    {
      reason = selection.problem == SelectionProblem::NoBox ? "no_aabb" : "stale_aabb";
      char text[128];
      std::snprintf(text, sizeof text, "no AABB within %.3f s of the cloud's sweep", config_.max_aabb_age);
      why = selection.problem == SelectionProblem::NoBox ? "no AABB received yet" : text;
      return false;
    }
    std::map<std::pair<std::string, int64_t>, Eigen::Isometry3d> transforms;
    for (const StampedBox& stamped : selection.boxes)
    {
      // The lidar may move during the sweep too: each box at its own time within the sweep.
      const int64_t when_ns = std::min(std::max(stamped.stamp_ns, start), end);
      const auto key = std::make_pair(stamped.frame_id, when_ns);
      auto it = transforms.find(key);
      if (it == transforms.end())
      {
        ros::Time when;
        when.fromNSec(uint64_t(when_ns));
        try
        {
          const auto tf = tf_buffer_->lookupTransform(stamped.frame_id, cloud.header.frame_id, when,
                                                      ros::Duration(config_.tf_timeout));
          it = transforms.emplace(key, toIsometry(tf.transform)).first;
        }
        catch (const tf2::TransformException& e)
        {
          reason = "tf";
          char text[256];
          std::snprintf(text, sizeof text, "no transform %s <- %s at %.3f: ", stamped.frame_id.c_str(),
                        cloud.header.frame_id.c_str(), when.toSec());
          why = text + std::string(e.what());
          return false;
        }
      }
      Box box;
      box.min = stamped.min;
      box.max = stamped.max;
      box.box_from_cloud = it->second;
      boxes.push_back(box);
    }
    return true;
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud)
  {
    stats_.cloudIn();
    const ros::WallTime started = ros::WallTime::now();
    std::vector<Box> boxes;
    std::string reason, why;
    if (!boxesFor(*cloud, boxes, reason, why))
    {
      if ((reason == "no_aabb" || reason == "stale_aabb") && config_.on_missing_aabb == "pass")
      {
        warn("passed", "body_filter: " + why + "; passing the cloud through UNFILTERED (~on_missing_aabb: pass)");
        stats_.passed();
        pub_.publish(cloud);
        return;
      }
      drop(reason, why);
      return;
    }
    const std::size_t size = cloud->data.size();
    auto out = out_pool_.take(*cloud, size);
    sensor_msgs::PointCloud2Ptr removed = config_.publish_removed ? removed_pool_.take(*cloud, size) : nullptr;
    CropResult r;
    try
    {
      r = cropCloud(cloud->data.data(), size, layoutOf(*cloud), boxes,
                    CropOptions{config_.invert, config_.keep_organized}, out->data.data(),
                    removed ? removed->data.data() : nullptr);
    }
    catch (const std::invalid_argument& e)
    {
      drop("malformed_cloud", std::string("malformed cloud: ") + e.what());
      return;
    }
    out->data.resize(r.data_size);
    out->width = r.width;
    out->height = r.height;
    out->row_step = r.row_step;
    out->is_dense = r.is_dense;
    const std::size_t points_in = std::size_t(cloud->width) * cloud->height;
    const std::size_t points_out = r.height > 1 ? points_in - r.removed_points : r.width;
    stats_.filtered(points_in, points_out, (ros::WallTime::now() - started).toSec());
    pub_.publish(out);
    if (removed)
    {
      removed->data.resize(r.removed_data_size);
      removed->width = uint32_t(r.removed_points);
      removed->height = 1;
      removed->row_step = uint32_t(r.removed_points * cloud->point_step);
      removed->is_dense = false;
      removed_pub_.publish(removed);
    }
  }

  void drop(const std::string& reason, const std::string& why)
  {
    stats_.dropped(reason);
    warn(reason, "body_filter: dropping cloud (" + reason + "): " + why);
  }

  // At most one warning per reason every kLogPeriod seconds, so no fault hides another.
  void warn(const std::string& reason, const std::string& text)
  {
    const ros::WallTime now = ros::WallTime::now();
    {
      std::lock_guard<std::mutex> lock(warn_mutex_);
      auto it = last_warning_.find(reason);
      if (it != last_warning_.end() && (now - it->second).toSec() < kLogPeriod)
        return;
      last_warning_[reason] = now;
    }
    NODELET_WARN("%s", text.c_str());
  }

  FilterConfig config_;
  FilterStats stats_;
  CloudPool out_pool_, removed_pool_;
  std::unique_ptr<BoxHistory> history_;
  std::mutex history_mutex_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  ros::Publisher pub_, removed_pub_;
  ros::Subscriber aabb_sub_, cloud_sub_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::WallTimer diagnostics_timer_;
  std::map<std::string, ros::WallTime> last_warning_;
  std::mutex warn_mutex_;
};

}  // namespace aabb_body_filter

PLUGINLIB_EXPORT_CLASS(aabb_body_filter::BodyFilterNodelet, nodelet::Nodelet)
