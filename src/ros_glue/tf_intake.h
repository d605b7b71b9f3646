// How every adapter puts a TFMessage into its tf2 buffer: a moving transform stamped after
// newest_ns is left out. /tf and /clock come on different connections, so a transform sent before
// ROS time jumped back can arrive after the jump's clear; kept, it would stay the frame's newest
// pose and tf2 would refuse the new ones older than it by more than the cache.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <tf2/buffer_core.h>
#include <tf2_msgs/TFMessage.h>

namespace aabb_body_filter
{
struct TfIntake
{
  std::size_t refused = 0;  // by tf2 (it logs why)
  std::size_t ahead = 0;    // stamped after newest_ns, left out
};

// newest_ns 0: no limit. Static transforms are timeless and always go in.
TfIntake addTransforms(tf2::BufferCore& buffer, const tf2_msgs::TFMessage& msg, const std::string& authority,
                       bool is_static, int64_t newest_ns);

}  // namespace aabb_body_filter
