// pcl::CropBox<pcl::PCLPointCloud2> on the same input: the reference the tests compare
// cropCloud with, point for point, and the baseline the benchmark times it against.
#pragma once

#include <pcl/PCLPointCloud2.h>

#include <vector>

#include "aabb_body_filter/box.hpp"
#include "aabb_body_filter/cloud_layout.hpp"

namespace aabb_body_filter
{
// Copies the buffer into a PCLPointCloud2 (PCL owns its data).
pcl::PCLPointCloud2::Ptr toPclCloud(const uint8_t* data, std::size_t data_size, const CloudLayout& layout);

// Indices (row-major) of the points pcl::CropBox finds inside `box`.
std::vector<int> pclInsideIndices(const pcl::PCLPointCloud2::ConstPtr& cloud, const Box& box);

// What pcl_ros's CropBox nodelet does: setTransform(box <- cloud), setNegative(negative).
void pclCropBox(const pcl::PCLPointCloud2::ConstPtr& cloud, const Box& box, bool negative, bool keep_organized,
                pcl::PCLPointCloud2& out);

}  // namespace aabb_body_filter
