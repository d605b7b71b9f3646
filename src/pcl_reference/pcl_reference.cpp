#include "pcl_reference.hpp"

#include <pcl/filters/crop_box.h>

#include <cstring>

namespace aabb_body_filter
{
namespace
{
void configure(pcl::CropBox<pcl::PCLPointCloud2>& crop, const pcl::PCLPointCloud2::ConstPtr& cloud, const Box& box)
{
  validateBox(box);
  crop.setInputCloud(cloud);
  crop.setMin(Eigen::Vector4f(box.min.x(), box.min.y(), box.min.z(), 1.0f));
  crop.setMax(Eigen::Vector4f(box.max.x(), box.max.y(), box.max.z(), 1.0f));
  crop.setTransform(Eigen::Affine3f(box.box_from_cloud.matrix().cast<float>()));
}
}  // namespace

pcl::PCLPointCloud2::Ptr toPclCloud(const uint8_t* data, std::size_t data_size, const CloudLayout& layout)
{
  validateLayout(layout, data_size);
  auto cloud_ptr = pcl::make_shared<pcl::PCLPointCloud2>();
  pcl::PCLPointCloud2& cloud = *cloud_ptr;
  setLayout(cloud, layout);
  cloud.data.assign(data, data + data_size);
  return cloud_ptr;
}

std::vector<int> pclInsideIndices(const pcl::PCLPointCloud2::ConstPtr& cloud, const Box& box)
{
  pcl::CropBox<pcl::PCLPointCloud2> crop;
  configure(crop, cloud, box);
  crop.setNegative(false);
  pcl::Indices indices;
  crop.filter(indices);
  return std::vector<int>(indices.begin(), indices.end());
}

void pclCropBox(const pcl::PCLPointCloud2::ConstPtr& cloud, const Box& box, bool negative, bool keep_organized,
                pcl::PCLPointCloud2& out)
{
  pcl::CropBox<pcl::PCLPointCloud2> crop;
  configure(crop, cloud, box);
  crop.setNegative(negative);
  crop.setKeepOrganized(keep_organized);
  crop.filter(out);
}

}  // namespace aabb_body_filter
