#include "aabb_body_filter/cloud_layout.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace aabb_body_filter
{
namespace
{
[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument(why); }

const PointField& findField(const CloudLayout& layout, const char* name)
{
  for (const auto& f : layout.fields)
    if (f.name == name)
      return f;
  fail(std::string("cloud has no '") + name + "' field");
}
}  // namespace

std::size_t fieldTypeSize(uint8_t datatype)
{
  switch (datatype)
  {
    case 1: case 2: return 1;
    case 3: case 4: return 2;
    case 5: case 6: case 7: return 4;
    case 8: return 8;
    default: return 0;
  }
}

XyzAccess validateLayout(const CloudLayout& layout, std::size_t data_size)
{
  if (layout.is_bigendian)
    fail("big-endian clouds are not supported (is_bigendian is true)");

  const uint64_t expected = uint64_t(layout.row_step) * layout.height;
  if (expected != data_size)
    fail("data length " + std::to_string(data_size) + " != row_step * height (" +
         std::to_string(layout.row_step) + " * " + std::to_string(layout.height) + " = " +
         std::to_string(expected) + ")");
  // Rows of no bytes cost a loop each and hold nothing: reject the claim, not loop over it.
  if (layout.row_step == 0 && layout.height > 1)
    fail("height " + std::to_string(layout.height) + " rows of row_step 0 bytes");
  if (uint64_t(layout.width) * layout.point_step > layout.row_step)
    fail("row_step " + std::to_string(layout.row_step) + " < width * point_step (" +
         std::to_string(layout.width) + " * " + std::to_string(layout.point_step) + ")");

  for (auto f = layout.fields.begin(); f != layout.fields.end(); ++f)
    if (std::find_if(layout.fields.begin(), f, [&](const PointField& g) { return g.name == f->name; }) != f)
      fail("field '" + f->name + "' appears twice");
  for (const auto& f : layout.fields)
  {
    const std::size_t size = fieldTypeSize(f.datatype);
    if (size == 0)
      fail("field '" + f.name + "' has unknown datatype " + std::to_string(f.datatype));
    if (uint64_t(f.offset) + uint64_t(size) * f.count > layout.point_step)
      fail("field '" + f.name + "' (offset " + std::to_string(f.offset) + ", " + std::to_string(size * f.count) +
           " bytes) does not fit in point_step " + std::to_string(layout.point_step));
  }

  const PointField& x = findField(layout, "x");
  const PointField& y = findField(layout, "y");
  const PointField& z = findField(layout, "z");
  for (const PointField* f : {&x, &y, &z})
  {
    if (f->datatype != uint8_t(FieldType::Float32) && f->datatype != uint8_t(FieldType::Float64))
      fail("field '" + f->name + "' has datatype " + std::to_string(f->datatype) +
           "; x, y, z must be FLOAT32 (7) or FLOAT64 (8)");
    if (f->count != 1)
      fail("field '" + f->name + "' has count " + std::to_string(f->count) + "; x, y, z must have count 1");
  }
  if (y.datatype != x.datatype || z.datatype != x.datatype)
    fail("x, y, z must share one datatype (got " + std::to_string(x.datatype) + ", " + std::to_string(y.datatype) +
         ", " + std::to_string(z.datatype) + ")");
  return XyzAccess{x.offset, y.offset, z.offset, FieldType(x.datatype)};
}

namespace
{
template <typename T>
double as(const uint8_t* p)
{
  T v;
  std::memcpy(&v, p, sizeof v);
  return double(v);
}
}  // namespace

double readScalar(const uint8_t* p, FieldType type)
{
  switch (type)
  {
    case FieldType::Int8: return as<int8_t>(p);
    case FieldType::UInt8: return as<uint8_t>(p);
    case FieldType::Int16: return as<int16_t>(p);
    case FieldType::UInt16: return as<uint16_t>(p);
    case FieldType::Int32: return as<int32_t>(p);
    case FieldType::UInt32: return as<uint32_t>(p);
    case FieldType::Float32: return as<float>(p);
    case FieldType::Float64: return as<double>(p);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace aabb_body_filter
