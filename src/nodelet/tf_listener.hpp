// The nodelet's tf: /tf and /tf_static into a tf2_ros::Buffer on a thread of their own (as
// tf2_ros::TransformListener does, so a callback waiting for a transform never blocks them), each
// message taken in as every adapter does (tf_intake.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>

#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <tf2_msgs/TFMessage.h>
#include <tf2_ros/buffer.h>

#include "ros_glue/tf_intake.hpp"

namespace aabb_body_filter
{
class TfListener
{
public:
  // on_ahead(count) runs on the listener's thread for the transforms of a message left out.
  TfListener(tf2_ros::Buffer& buffer, int64_t max_clock_skew_ns, std::function<void(std::size_t)> on_ahead);
  ~TfListener();

private:
  void onMessage(const ros::MessageEvent<const tf2_msgs::TFMessage>& event, bool is_static);

  TfIntake intake_;
  const std::function<void(std::size_t)> on_ahead_;
  ros::CallbackQueue queue_;
  ros::NodeHandle nh_;
  ros::Subscriber tf_sub_, static_sub_;
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace aabb_body_filter
