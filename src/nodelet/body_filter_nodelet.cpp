// aabb_body_filter/BodyFilterNodelet: body_filter for a nodelet manager. The policy is the core's
// FilterSession; this adapter reads parameters, looks up transforms, converts and publishes.
#include <functional>
#include <memory>

#include <dynamic_reconfigure/server.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include "aabb_body_filter/BodyFilterConfig.h"
#include "ros_glue/node_settings.hpp"
#include "nodelet/cloud_pool.hpp"
#include "aabb_body_filter/unknown_params.hpp"
#include "ros_glue/conversions.hpp"
#include "ros_glue/diagnostics.hpp"
#include "ros_glue/reconfigure.hpp"
#include "nodelet/tf_listener.hpp"

namespace aabb_body_filter
{
class BodyFilterNodelet : public nodelet::Nodelet
{
private:
  void onInit() override
  {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    try
    {
      const ParamMap given = givenParams(pnh, FilterConfig::parameterNames());
      session_ = std::make_unique<FilterSession>(FilterConfig::fromParams(given));
    }
    catch (const ParamError& e)
    {
      NODELET_FATAL("body_filter: %s", e.what());
      throw;  // the manager unloads this nodelet and goes on with the others
    }
    const FilterConfig config = session_->config();
    const std::string unknown =
        unknownParametersLine(unknownParameters(FilterConfig::knownNames(), privateParamNames(pnh)));
    if (!unknown.empty())
      NODELET_WARN("body_filter: %s", unknown.c_str());
    NODELET_INFO("body_filter: %s", config.describe().c_str());
    if (!config.startupNote().empty())
      NODELET_INFO("body_filter: %s", config.startupNote().c_str());
    tf_timeout_ = ros::Duration(config.tf_timeout);
    publish_removed_ = config.publish_removed;
    tf_buffer_ = std::make_unique<tf2_ros::Buffer>(ros::Duration(kTfCacheSeconds));
    tf_listener_ = std::make_unique<TfListener>(*tf_buffer_, config.maxClockSkewNs(), [this](std::size_t count) {
      const std::string warning = session_->transformsAhead(count);
      if (!warning.empty())
        NODELET_WARN("%s", warning.c_str());
    });
    pub_ = nh.advertise<sensor_msgs::PointCloud2>("cloud_out", 2);
    scan_pub_ = nh.advertise<sensor_msgs::LaserScan>("scan_out", 2);
    if (config.publish_removed)
    {
      removed_pub_ = nh.advertise<sensor_msgs::PointCloud2>("cloud_removed", 2);
      scan_removed_pub_ = nh.advertise<sensor_msgs::LaserScan>("scan_removed", 2);
    }
    // MessageEvent callbacks: the publisher's name comes with each message (for header.seq gaps).
    box_subs_ = {nh.subscribe("aabb", kAabbQueue, &BodyFilterNodelet::guarded<AABB, &BodyFilterNodelet::onBoxes>, this),
                 nh.subscribe("aabb_links", kAabbQueue,
                              &BodyFilterNodelet::guarded<AABBArray, &BodyFilterNodelet::onBoxes>, this),
                 nh.subscribe("body_shapes", kAabbQueue,
                              &BodyFilterNodelet::guarded<BodyShapes, &BodyFilterNodelet::onBoxes>, this)};
    cloud_sub_ = nh.subscribe("cloud_in", config.queue_size,
                              &BodyFilterNodelet::guarded<sensor_msgs::PointCloud2, &BodyFilterNodelet::onCloud>, this);
    scan_sub_ = nh.subscribe("scan_in", config.queue_size,
                             &BodyFilterNodelet::guarded<sensor_msgs::LaserScan, &BodyFilterNodelet::onScan>, this);
    diagnostics_ = std::make_unique<DiagnosticsPublisher>(nh, pnh, getName(), "body_filter",
                                                          [this] { return session_->report(); });
    // After the checks above: the server reads the (valid) parameters and calls back at once.
    reconfigure_ = std::make_unique<dynamic_reconfigure::Server<BodyFilterConfig>>(reconfigure_mutex_, pnh);
    reconfigure_->setCallback([this](BodyFilterConfig& requested, uint32_t) { onReconfigure(requested); });
  }

  // dynamic_reconfigure: the core checks the request as at start-up; the answer is what is in force.
  void onReconfigure(BodyFilterConfig& requested)
  {
    const ReconfigureAnswer answer = session_->reconfigure(reconfigureRequest(requested));
    if (answer.refused)
      NODELET_ERROR("body_filter: %s", answer.log.c_str());
    else if (!answer.log.empty())
      NODELET_INFO("body_filter: %s", answer.log.c_str());
    setReconfigureAnswer(requested, answer.values);
  }

  // Nothing a message does may abort the manager and the other nodelets it holds (a lidar
  // driver's): a failure the session did not foresee drops that message, logged.
  template <typename Message, void (BodyFilterNodelet::*handle)(const ros::MessageEvent<const Message>&)>
  void guarded(const ros::MessageEvent<const Message>& event)
  {
    try
    {
      (this->*handle)(event);
    }
    catch (const std::exception& e)
    {
      NODELET_ERROR_THROTTLE(5.0, "body_filter: dropping a %s message: %s",
                             ros::message_traits::datatype<Message>(), e.what());
    }
  }

  template <typename Message>
  void onBoxes(const ros::MessageEvent<const Message>& event)
  {
    proceed(addBoxes(*session_, *event.getMessage(), arrivalOf(event)));
  }

  void onCloud(const ros::MessageEvent<const sensor_msgs::PointCloud2>& event)
  {
    const sensor_msgs::PointCloud2::ConstPtr cloud = event.getMessage();
    const CloudLayout layout = layoutOf(*cloud);
    const std::size_t size = cloud->data.size();
    const Plan plan = session_->planCloud(int64_t(cloud->header.stamp.toNSec()), cloud->header.frame_id, layout,
                                          cloud->data.data(), size, arrivalOf(event));
    if (!proceed(plan.outcome, [&] { pub_.publish(cloud); }))
      return;
    auto out = out_pool_.take(*cloud, size);
    auto removed = publish_removed_ ? removed_pool_.take(*cloud, size) : nullptr;
    const CloudResult r = session_->filterCloud(plan, lookUp(plan), layout, cloud->data.data(), size,
                                                out->data.data(), removed ? removed->data.data() : nullptr);
    if (!proceed(r.outcome))
      return;
    out->data.resize(r.crop.data_size);
    setLayout(*out, keptLayout(layout, r.crop));
    pub_.publish(out);
    if (removed)
    {
      removed->data.resize(r.crop.removed_data_size);
      setLayout(*removed, removedLayout(layout, r.crop));
      removed_pub_.publish(removed);
    }
  }

  void onScan(const ros::MessageEvent<const sensor_msgs::LaserScan>& event)
  {
    const sensor_msgs::LaserScan::ConstPtr scan = event.getMessage();
    const ScanInfo info = scanInfoOf(*scan);
    const Plan plan = session_->planScan(info, arrivalOf(event));
    if (!proceed(plan.outcome, [&] { scan_pub_.publish(scan); }))
      return;
    auto out = boost::make_shared<sensor_msgs::LaserScan>(*scan);
    auto removed = publish_removed_ ? boost::make_shared<sensor_msgs::LaserScan>(*scan) : nullptr;
    const ScanResult r = session_->filterScan(plan, lookUp(plan), info, scan->ranges.data(), out->ranges.data(),
                                              removed ? removed->ranges.data() : nullptr);
    if (!proceed(r.outcome))
      return;
    scan_pub_.publish(sensor_msgs::LaserScanConstPtr(out));
    if (removed)
      scan_removed_pub_.publish(sensor_msgs::LaserScanConstPtr(removed));
  }

  std::vector<FoundTransform> lookUp(const Plan& plan)
  {
    return lookUpInOrder(plan.queries, [this](const TransformQuery& q) {
      try
      {
        ros::Time when;
        when.fromNSec(uint64_t(q.stamp_ns));
        ros::Duration timeout;
        timeout.fromNSec(q.timeoutNs(tf_timeout_.toNSec()));
        return foundOf(tf_buffer_->lookupTransform(q.target_frame, q.source_frame, when, timeout));
      }
      catch (const std::exception& e)  // tf2::TransformException, or a time ros::Time cannot hold
      {
        FoundTransform missing;
        missing.error = e.what();
        return missing;
      }
    });
  }

  // Logs the outcome's note and warning and publishes the input unfiltered when the verdict is Pass;
  // true when the message goes on to be filtered (or was).
  bool proceed(const Outcome& outcome, const std::function<void()>& pass_through = {})
  {
    if (!outcome.note.empty())
      NODELET_INFO("%s", outcome.note.c_str());
    if (!outcome.warning.empty())
      NODELET_WARN("%s", outcome.warning.c_str());
    if (outcome.verdict == Verdict::Pass && pass_through)
      pass_through();
    return outcome.verdict == Verdict::Ok;
  }

  std::unique_ptr<FilterSession> session_;
  ros::Duration tf_timeout_;
  bool publish_removed_ = false;
  CloudPool out_pool_, removed_pool_;
  std::unique_ptr<tf2_ros::Buffer> tf_buffer_;
  std::unique_ptr<TfListener> tf_listener_;
  ros::Publisher pub_, removed_pub_, scan_pub_, scan_removed_pub_;
  std::vector<ros::Subscriber> box_subs_;
  ros::Subscriber cloud_sub_, scan_sub_;
  std::unique_ptr<DiagnosticsPublisher> diagnostics_;
  boost::recursive_mutex reconfigure_mutex_;
  std::unique_ptr<dynamic_reconfigure::Server<BodyFilterConfig>> reconfigure_;
};

}  // namespace aabb_body_filter

PLUGINLIB_EXPORT_CLASS(aabb_body_filter::BodyFilterNodelet, nodelet::Nodelet)
