#include "nodelet/tf_listener.hpp"

namespace aabb_body_filter
{
namespace
{
constexpr uint32_t kTfQueue = 100;  // as tf2_ros::TransformListener
}  // namespace

TfListener::TfListener(tf2_ros::Buffer& buffer, int64_t max_clock_skew_ns, std::function<void(std::size_t)> on_ahead)
  : intake_(buffer, max_clock_skew_ns), on_ahead_(std::move(on_ahead))
{
  nh_.setCallbackQueue(&queue_);
  tf_sub_ = nh_.subscribe<tf2_msgs::TFMessage>(
      "/tf", kTfQueue, [this](const ros::MessageEvent<const tf2_msgs::TFMessage>& e) { onMessage(e, false); });
  static_sub_ = nh_.subscribe<tf2_msgs::TFMessage>(
      "/tf_static", kTfQueue, [this](const ros::MessageEvent<const tf2_msgs::TFMessage>& e) { onMessage(e, true); });
  buffer.setUsingDedicatedThread(true);  // lookups with a timeout wait for this thread
  spinner_ = std::make_unique<ros::AsyncSpinner>(1, &queue_);
  spinner_->start();
}

TfListener::~TfListener()
{
  spinner_->stop();
  tf_sub_.shutdown();
  static_sub_.shutdown();
}

void TfListener::onMessage(const ros::MessageEvent<const tf2_msgs::TFMessage>& event, bool is_static)
{
  const TfIntake::Added added =
      intake_.add(*event.getMessage(), event.getPublisherName(), is_static, int64_t(ros::Time::now().toNSec()));
  if (added.jumped_back_ns)
    ROS_WARN("body_filter: ROS time jumped back %.3f s; cleared the tf buffer and starting afresh",
             added.jumped_back_ns * 1e-9);
  if (added.ahead)
    on_ahead_(added.ahead);
}

}  // namespace aabb_body_filter
