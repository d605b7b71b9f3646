#include "pcl_crop_box.hpp"

#include <pcl/filters/crop_box.h>

#include "aabb_body_filter/crop.hpp"

namespace aabb_body_filter
{
namespace
{
void configure(pcl::CropBox<pcl::PCLPointCloud2>& crop, const pcl::PCLPointCloud2::ConstPtr& cloud, const Box& box)
{
  crop.setInputCloud(cloud);
  crop.setMin(Eigen::Vector4f(box.min.x(), box.min.y(), box.min.z(), 1.0f));
  crop.setMax(Eigen::Vector4f(box.max.x(), box.max.y(), box.max.z(), 1.0f));
  crop.setTransform(Eigen::Affine3f(box.box_from_cloud.matrix().cast<float>()));
}

const PointField* field(const CloudLayout& layout, const char* name)
{
  for (const PointField& f : layout.fields)
    if (f.name == name)
      return &f;
  return nullptr;
}
}  // namespace

std::string pclEngineLimits()
{
  return "~crop_engine pcl: pcl::CropBox tests the boxes' bounds over a copy of each cloud; it reads x, y, z as "
         "three FLOAT32 in a row and no padded rows, so clouds of other layouts (and scans) are cropped by the "
         "native pass; the exact shapes, the ray test and boxes the sensor moves against are the native pass's";
}

std::string pclUnreadable(const CloudLayout& layout)
{
  const PointField *x = field(layout, "x"), *y = field(layout, "y"), *z = field(layout, "z");
  if (!x || !y || !z || x->datatype != uint8_t(FieldType::Float32))
    return "x, y, z are not FLOAT32";
  if (y->offset != x->offset + 4 || z->offset != x->offset + 8)
    return "x, y, z are not three floats in a row";
  if (layout.height > 1 && layout.row_step != layout.width * layout.point_step)
    return "its rows are padded (row_step > width * point_step)";
  return "";
}

pcl::PCLPointCloud2::Ptr toPclCloud(const uint8_t* data, std::size_t data_size, const CloudLayout& layout)
{
  validateLayout(layout, data_size);
  pcl::PCLPointCloud2::Ptr cloud_ptr(new pcl::PCLPointCloud2);  // boost's (PCL 1.10) or std's shared_ptr
  setLayout(*cloud_ptr, layout);
  cloud_ptr->data.assign(data, data + data_size);
  return cloud_ptr;
}

std::vector<std::vector<uint8_t>> pclInBounds(const pcl::PCLPointCloud2::ConstPtr& cloud, const std::vector<Box>& boxes)
{
  std::vector<std::vector<uint8_t>> masks;
  pcl::CropBox<pcl::PCLPointCloud2> crop;
  std::vector<int> indices;  // pcl::Indices from PCL 1.11 on
  for (const Box& box : boxes)
  {
    configure(crop, cloud, box);
    crop.setNegative(false);
    crop.filter(indices);
    masks.emplace_back(std::size_t(cloud->width) * cloud->height, 0);
    for (const auto i : indices)
      masks.back()[std::size_t(i)] = 1;
  }
  return masks;
}

void pclCropBox(const pcl::PCLPointCloud2::ConstPtr& cloud, const Box& box, bool negative, bool keep_organized,
                pcl::PCLPointCloud2& out)
{
  validateBox(box);
  pcl::CropBox<pcl::PCLPointCloud2> crop;
  configure(crop, cloud, box);
  crop.setNegative(negative);
  crop.setKeepOrganized(keep_organized);
  crop.filter(out);
}

}  // namespace aabb_body_filter
