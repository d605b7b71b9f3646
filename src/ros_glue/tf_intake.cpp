#include "ros_glue/tf_intake.hpp"

namespace aabb_body_filter
{
TfIntake::Added TfIntake::add(const tf2_msgs::TFMessage& msg, const std::string& authority, bool is_static,
                              int64_t now_ns)
{
  std::lock_guard<std::mutex> lock(mutex_);
  Added added;
  added.jumped_back_ns = observe(now_ns);
  for (const auto& t : msg.transforms)
  {
    if (!is_static && now_ns != 0 && int64_t(t.header.stamp.toNSec()) > now_ns + max_clock_skew_ns_)
      ++added.ahead;
    else if (!buffer_.setTransform(t, authority, is_static))
      ++added.refused;
  }
  return added;
}

int64_t TfIntake::checkClock(int64_t now_ns)
{
  std::lock_guard<std::mutex> lock(mutex_);
  return observe(now_ns);
}

int64_t TfIntake::observe(int64_t now_ns)
{
  const int64_t back = clock_.observe(now_ns);
  if (back)
    buffer_.clear();
  return back;
}

}  // namespace aabb_body_filter
