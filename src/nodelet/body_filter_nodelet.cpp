// aabb_body_filter/BodyFilterNodelet: body_filter for a nodelet manager, on the same core, with the
// same topics, parameters, box selection, faults and diagnostics as the rospy node.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include <diagnostic_updater/diagnostic_updater.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/PointCloud2.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include "aabb_body_filter/AABB.h"
#include "aabb_body_filter/aabb_msg_check.h"
#include "aabb_body_filter/box_history.hpp"
#include "aabb_body_filter/crop.hpp"
#include "aabb_body_filter/field_range.hpp"
#include "aabb_body_filter/scan_filter.hpp"
#include "cloud_msg.h"
#include "scan_msg.h"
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
    scan_pub_ = nh.advertise<sensor_msgs::LaserScan>("scan_out", 2);
    if (config_.publish_removed)
      scan_removed_pub_ = nh.advertise<sensor_msgs::LaserScan>("scan_removed", 2);
    scan_sub_ = nh.subscribe("scan_in", config_.queue_size, &BodyFilterNodelet::onScan, this);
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

  // The stored boxes for [start, end] ns; on failure the drop reason and why.
  bool select(int64_t start, int64_t end, std::vector<StampedBox>& boxes, std::string& reason, std::string& why)
  {
    BoxSelection selection;
    {
      std::lock_guard<std::mutex> lock(history_mutex_);
      selection = history_->select(start, end, int64_t(config_.max_aabb_age * 1e9));
    }
    if (selection.problem == SelectionProblem::None)
    {
      boxes = std::move(selection.boxes);
      return true;
    }
    reason = selection.problem == SelectionProblem::NoBox ? "no_aabb" : "stale_aabb";
    char text[128];
    std::snprintf(text, sizeof text, "no AABB within %.3f s of the sweep", config_.max_aabb_age);
    why = selection.problem == SelectionProblem::NoBox ? "no AABB received yet" : text;
    return false;
  }

  // box <- sensor at a time in ns; throws tf2::TransformException.
  Eigen::Isometry3d lookup(const std::string& box_frame, const std::string& sensor_frame, int64_t ns)
  {
    ros::Time when;
    when.fromNSec(uint64_t(ns));
    return toIsometry(
        tf_buffer_->lookupTransform(box_frame, sensor_frame, when, ros::Duration(config_.tf_timeout)).transform);
  }

  // The sweep's [start, end] in ns: from ~time_field when the cloud has it, else ~scan_duration.
  // Throws std::invalid_argument for a malformed cloud.
  std::pair<int64_t, int64_t> sweepSpan(const sensor_msgs::PointCloud2& cloud, const CloudLayout& layout)
  {
    const int64_t t = int64_t(cloud.header.stamp.toNSec());
    if (!config_.time_field.empty())
    {
      const auto f = std::find_if(cloud.fields.begin(), cloud.fields.end(),
                                  [&](const sensor_msgs::PointField& p) { return p.name == config_.time_field; });
      if (f == cloud.fields.end())
        warn("time_field", "body_filter: the cloud has no '" + config_.time_field + "' field; using ~scan_duration");
      else
      {
        const FieldRange r = fieldRange(cloud.data.data(), cloud.data.size(), layout, config_.time_field);
        if (r.valid)
        {
          const double scale = f->datatype <= sensor_msgs::PointField::UINT32 ? 1.0 : 1e9;  // ns or s
          return {t + std::llround(r.min * scale), t + std::llround(r.max * scale)};
        }
      }
    }
    const int64_t duration = int64_t(config_.scan_duration * 1e9);
    const int64_t start = config_.sweep_stamp == "start" ? t : t - duration;
    return {start, start + duration};
  }

  // Boxes (box <- cloud) for the cloud's sweep; on failure the drop reason and why.
  bool boxesFor(const sensor_msgs::PointCloud2& cloud, const CloudLayout& layout, std::vector<Box>& boxes,
                std::string& reason, std::string& why)
  {
    int64_t start, end;
    try
    {
      std::tie(start, end) = sweepSpan(cloud, layout);
    }
    catch (const std::invalid_argument& e)
    {
      reason = "malformed_cloud";
      why = std::string("malformed cloud: ") + e.what();
      return false;
    }
    std::vector<StampedBox> selected;
    if (!select(start, end, selected, reason, why))
      return false;
    std::map<std::pair<std::string, int64_t>, Eigen::Isometry3d> transforms;
    for (const StampedBox& stamped : selected)
    {
      // The lidar may move during the sweep too: each box at its own time within the sweep.
      const int64_t when = std::min(std::max(stamped.stamp_ns, start), end);
      const auto key = std::make_pair(stamped.frame_id, when);
      auto it = transforms.find(key);
      if (it == transforms.end())
      {
        try
        {
          it = transforms.emplace(key, lookup(stamped.frame_id, cloud.header.frame_id, when)).first;
        }
        catch (const tf2::TransformException& e)
        {
          reason = "tf";
          char text[256];
          std::snprintf(text, sizeof text, "no usable transform %s <- %s at %.3f: ", stamped.frame_id.c_str(),
                        cloud.header.frame_id.c_str(), when * 1e-9);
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

  void onScan(const sensor_msgs::LaserScan::ConstPtr& scan)
  {
    stats_.cloudIn();
    const ros::WallTime started = ros::WallTime::now();
    const std::string problem = scanProblem(*scan);
    if (!problem.empty())
    {
      drop("malformed_scan", "malformed scan: " + problem, "scan");
      return;
    }
    const std::size_t n = scan->ranges.size();
    const int64_t first = int64_t(scan->header.stamp.toNSec());
    const int64_t last = first + int64_t(std::llround(double(n > 0 ? n - 1 : 0) * scan->time_increment * 1e9));
    std::vector<StampedBox> selected;
    std::string reason, why;
    if (!select(std::min(first, last), std::max(first, last), selected, reason, why))
    {
      noBoxes(reason, why, "scan", [&] { scan_pub_.publish(scan); });
      return;
    }
    std::vector<ScanBox> boxes;
    std::map<std::string, std::pair<Eigen::Isometry3d, Eigen::Isometry3d>> transforms;
    try
    {
      for (const StampedBox& stamped : selected)
      {
        auto it = transforms.find(stamped.frame_id);
        if (it == transforms.end())
        {
          const Eigen::Isometry3d at_first = lookup(stamped.frame_id, scan->header.frame_id, first);
          const Eigen::Isometry3d at_last =
              last == first ? at_first : lookup(stamped.frame_id, scan->header.frame_id, last);
          it = transforms.emplace(stamped.frame_id, std::make_pair(at_first, at_last)).first;
        }
        ScanBox box;
        box.min = stamped.min;
        box.max = stamped.max;
        box.box_from_scan_first = it->second.first;
        box.box_from_scan_last = it->second.second;
        boxes.push_back(box);
      }
    }
    catch (const tf2::TransformException& e)
    {
      drop("tf", "no usable transform for the scan in " + scan->header.frame_id + ": " + e.what(), "scan");
      return;
    }
    auto out = boost::make_shared<sensor_msgs::LaserScan>(*scan);
    std::vector<uint8_t> removed(n);
    const float removed_value = config_.scan_removed_value == "inf" ? std::numeric_limits<float>::infinity()
                                                                    : std::numeric_limits<float>::quiet_NaN();
    std::size_t count;
    try
    {
      count = filterScan(scan->ranges.data(), n,
                         ScanLayout{scan->angle_min, scan->angle_increment, scan->range_min, scan->range_max}, boxes,
                         removed_value, out->ranges.data(), removed.data());
    }
    catch (const std::invalid_argument& e)
    {
      drop("malformed_scan", std::string("malformed scan: ") + e.what(), "scan");
      return;
    }
    stats_.filtered(n, n - count, (ros::WallTime::now() - started).toSec());
    scan_pub_.publish(sensor_msgs::LaserScanConstPtr(out));
    if (config_.publish_removed)
    {
      auto gone = boost::make_shared<sensor_msgs::LaserScan>(*scan);
      for (std::size_t i = 0; i < n; ++i)
        if (!removed[i])
          gone->ranges[i] = std::numeric_limits<float>::quiet_NaN();
      scan_removed_pub_.publish(sensor_msgs::LaserScanConstPtr(gone));
    }
  }

  void onCloud(const sensor_msgs::PointCloud2::ConstPtr& cloud)
  {
    stats_.cloudIn();
    const ros::WallTime started = ros::WallTime::now();
    const CloudLayout layout = layoutOf(*cloud);
    std::vector<Box> boxes;
    std::string reason, why;
    if (!boxesFor(*cloud, layout, boxes, reason, why))
    {
      noBoxes(reason, why, "cloud", [&] { pub_.publish(cloud); });
      return;
    }
    const std::size_t size = cloud->data.size();
    auto out = out_pool_.take(*cloud, size);
    sensor_msgs::PointCloud2Ptr removed = config_.publish_removed ? removed_pool_.take(*cloud, size) : nullptr;
    CropResult r;
    try
    {
      r = cropCloud(cloud->data.data(), size, layout, boxes,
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

  // No usable box: pass the message on unfiltered if the user chose so (and say it), else drop it.
  void noBoxes(const std::string& reason, const std::string& why, const std::string& kind,
               const std::function<void()>& pass_through)
  {
    if ((reason == "no_aabb" || reason == "stale_aabb") && config_.on_missing_aabb == "pass")
    {
      warn("passed", "body_filter: " + why + "; passing the " + kind + " through UNFILTERED (~on_missing_aabb: pass)");
      stats_.passed();
      pass_through();
    }
    else
      drop(reason, why, kind);
  }

  void drop(const std::string& reason, const std::string& why, const std::string& kind = "cloud")
  {
    stats_.dropped(reason);
    warn(reason, "body_filter: dropping " + kind + " (" + reason + "): " + why);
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
  ros::Publisher pub_, removed_pub_, scan_pub_, scan_removed_pub_;
  ros::Subscriber aabb_sub_, cloud_sub_, scan_sub_;
  std::unique_ptr<diagnostic_updater::Updater> updater_;
  ros::WallTimer diagnostics_timer_;
  std::map<std::string, ros::WallTime> last_warning_;
  std::mutex warn_mutex_;
};

}  // namespace aabb_body_filter

PLUGINLIB_EXPORT_CLASS(aabb_body_filter::BodyFilterNodelet, nodelet::Nodelet)
