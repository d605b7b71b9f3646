#include "tf_intake.h"

namespace aabb_body_filter
{
TfIntake addTransforms(tf2::BufferCore& buffer, const tf2_msgs::TFMessage& msg, const std::string& authority,
                       bool is_static, int64_t newest_ns)
{
  TfIntake intake;
  for (const auto& t : msg.transforms)
  {
    if (!is_static && newest_ns != 0 && int64_t(t.header.stamp.toNSec()) > newest_ns)
      ++intake.ahead;
    else if (!buffer.setTransform(t, authority, is_static))
      ++intake.refused;
  }
  return intake;
}

}  // namespace aabb_body_filter
