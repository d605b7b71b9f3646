// Description of a sensor_msgs/PointCloud2 buffer, without ROS types.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aabb_body_filter
{
// Datatype codes as in sensor_msgs/PointField.
enum class FieldType : uint8_t
{
  Int8 = 1,
  UInt8 = 2,
  Int16 = 3,
  UInt16 = 4,
  Int32 = 5,
  UInt32 = 6,
  Float32 = 7,
  Float64 = 8,
};

struct PointField
{
  std::string name;
  uint32_t offset = 0;
  uint8_t datatype = 0;
  uint32_t count = 1;
};

struct CloudLayout
{
  std::vector<PointField> fields;
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t point_step = 0;
  uint32_t row_step = 0;
  bool is_bigendian = false;
  bool is_dense = false;

  std::size_t pointCount() const { return std::size_t(width) * height; }
};

// Gives a cloud type with PointCloud2's members (sensor_msgs::PointCloud2, pcl::PCLPointCloud2) the
// layout's shape and fields: the one place a layout is written to a message or PCL's cloud.
template <typename Cloud>
void setLayout(Cloud& cloud, const CloudLayout& layout)
{
  cloud.width = layout.width;
  cloud.height = layout.height;
  cloud.point_step = layout.point_step;
  cloud.row_step = layout.row_step;
  cloud.is_bigendian = layout.is_bigendian;
  cloud.is_dense = layout.is_dense;
  cloud.fields.resize(layout.fields.size());
  for (std::size_t i = 0; i < layout.fields.size(); ++i)
  {
    cloud.fields[i].name = layout.fields[i].name;
    cloud.fields[i].offset = layout.fields[i].offset;
    cloud.fields[i].datatype = layout.fields[i].datatype;
    cloud.fields[i].count = layout.fields[i].count;
  }
}

// Where x, y and z sit inside one point, and their common scalar type.
struct XyzAccess
{
  uint32_t x = 0;
  uint32_t y = 0;
  uint32_t z = 0;
  FieldType type = FieldType::Float32;
};

// The value of one scalar field of `type` at p (little-endian, possibly unaligned), as a double.
double readScalar(const uint8_t* p, FieldType type);

// Size in bytes of one element of a datatype, or 0 for an unknown code.
std::size_t fieldTypeSize(uint8_t datatype);

// Checks that `layout` describes a buffer of `data_size` bytes that can be read safely and
// has FLOAT32 or FLOAT64 x, y, z. Throws std::invalid_argument naming the problem.
XyzAccess validateLayout(const CloudLayout& layout, std::size_t data_size);

}  // namespace aabb_body_filter
