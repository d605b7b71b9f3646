// The crop's box stage by pcl::CropBox<pcl::PCLPointCloud2> (~crop_engine pcl), and the pcl_ros
// CropBox nodelet's own call for the benchmark's baseline. Private to the core: its public headers
// include no PCL.
#pragma once

#include <pcl/PCLPointCloud2.h>

#include <string>
#include <vector>

#include "aabb_body_filter/box.hpp"
#include "aabb_body_filter/cloud_layout.hpp"

namespace aabb_body_filter
{
// Why pcl::CropBox cannot read this layout ('' when it can): it reads x, y, z as three FLOAT32 in a
// row at x's offset, and point i at i * point_step (no padding at the rows' ends).
std::string pclUnreadable(const CloudLayout& layout);

// Copies the buffer into a PCLPointCloud2 (PCL owns its data).
pcl::PCLPointCloud2::Ptr toPclCloud(const uint8_t* data, std::size_t data_size, const CloudLayout& layout);

// Per box, one byte per point (row-major): 1 where pcl::CropBox finds the point within the box's
// bounds [min, max] (box <- cloud as setTransform).
std::vector<std::vector<uint8_t>> pclInBounds(const pcl::PCLPointCloud2::ConstPtr& cloud, const std::vector<Box>& boxes);

// What pcl_ros's CropBox nodelet does: setTransform(box <- cloud), setNegative(negative).
void pclCropBox(const pcl::PCLPointCloud2::ConstPtr& cloud, const Box& box, bool negative, bool keep_organized,
                pcl::PCLPointCloud2& out);

}  // namespace aabb_body_filter
