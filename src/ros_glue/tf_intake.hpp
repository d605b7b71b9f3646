// What every adapter does with each TFMessage it receives, written once. A jump back of ROS time
// since the last message clears the buffer (static transforms stay), as tf2_ros's listener does;
// then a moving transform stamped more than max_clock_skew after ROS time now is left out. /tf and
// /clock come on different connections, so a transform sent before a jump back can arrive after
// the jump's clear; kept, it would stay the frame's newest pose and tf2 would refuse the new ones
// older than it by more than the cache.
#pragma once

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>

#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

#include "aabb_body_filter/time_jump.hpp"

namespace aabb_body_filter
{
class TfIntake
{
public:
  struct Added
  {
    int64_t jumped_back_ns = 0;  // the buffer was cleared first
    std::size_t refused = 0;     // by tf2 (it logs why)
    std::size_t ahead = 0;       // stamped beyond max_clock_skew, left out
  };

  TfIntake(tf2::BufferCore& buffer, int64_t max_clock_skew_ns)
    : buffer_(buffer), max_clock_skew_ns_(max_clock_skew_ns)
  {
  }

  // now_ns: ROS time now; 0 (simulated time before the first /clock) checks nothing.
  Added add(const tf2_msgs::TFMessage& msg, const std::string& authority, bool is_static, int64_t now_ns);
  // The jump check alone, for a node that acts between messages: how far time jumped back (ns) or 0.
  int64_t checkClock(int64_t now_ns);

private:
  int64_t observe(int64_t now_ns);  // with the lock held

  tf2::BufferCore& buffer_;
  const int64_t max_clock_skew_ns_;
  std::mutex mutex_;  // a jump's clear and the adds around it happen in turn
  TimeJumpWatch clock_;
};

}  // namespace aabb_body_filter
