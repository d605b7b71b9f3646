// Reused output clouds of the nodelet (ROS glue).
#pragma once

#include <sensor_msgs/PointCloud2.h>

#include <vector>

namespace aabb_body_filter
{
// Output clouds whose buffers are reused once no subscriber holds them any more, so that a 12 MB
// cloud costs neither fresh pages nor zero-filling every time.
class CloudPool
{
public:
  // A cloud with the template's header and fields, data sized `capacity`, to be filled and shrunk.
  sensor_msgs::PointCloud2Ptr take(const sensor_msgs::PointCloud2& tmpl, std::size_t capacity)
  {
    sensor_msgs::PointCloud2Ptr out;
    for (const auto& cloud : pool_)
      if (cloud.use_count() == 1)  // only the pool holds it: every subscriber is done with it
      {
        out = cloud;
        break;
      }
    if (!out)
    {
      out = boost::make_shared<sensor_msgs::PointCloud2>();
      if (pool_.size() < kMaxPooled)
        pool_.push_back(out);
    }
    out->header = tmpl.header;
    out->fields = tmpl.fields;
    out->is_bigendian = tmpl.is_bigendian;
    out->point_step = tmpl.point_step;
    out->data.resize(capacity);
    return out;
  }

private:
  static constexpr std::size_t kMaxPooled = 3;
  std::vector<sensor_msgs::PointCloud2Ptr> pool_;
};

}  // namespace aabb_body_filter
