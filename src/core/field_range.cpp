#include "aabb_body_filter/field_range.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace aabb_body_filter
{
namespace
{
template <typename T>
void accumulate(const uint8_t* data, const CloudLayout& layout, uint32_t offset, FieldRange& range)
{
  for (uint32_t row = 0; row < layout.height; ++row)
  {
    const uint8_t* p = data + std::size_t(row) * layout.row_step + offset;
    for (uint32_t i = 0; i < layout.width; ++i, p += layout.point_step)
    {
      T raw;
      std::memcpy(&raw, p, sizeof raw);
      const double v = double(raw);
      if (!std::isfinite(v))
        continue;
      range.min = range.valid ? std::min(range.min, v) : v;
      range.max = range.valid ? std::max(range.max, v) : v;
      range.valid = true;
    }
  }
}
}  // namespace

FieldRange fieldRange(const uint8_t* data, std::size_t data_size, const CloudLayout& layout, const std::string& name)
{
  validateLayout(layout, data_size);
  const auto it = std::find_if(layout.fields.begin(), layout.fields.end(),
                               [&](const PointField& f) { return f.name == name; });
  if (it == layout.fields.end())
    throw std::invalid_argument("cloud has no '" + name + "' field");
  if (it->count != 1)
    throw std::invalid_argument("field '" + name + "' has count " + std::to_string(it->count) + ", not 1");
  FieldRange range;
  switch (FieldType(it->datatype))
  {
    case FieldType::Int8: accumulate<int8_t>(data, layout, it->offset, range); break;
    case FieldType::UInt8: accumulate<uint8_t>(data, layout, it->offset, range); break;
    case FieldType::Int16: accumulate<int16_t>(data, layout, it->offset, range); break;
    case FieldType::UInt16: accumulate<uint16_t>(data, layout, it->offset, range); break;
    case FieldType::Int32: accumulate<int32_t>(data, layout, it->offset, range); break;
    case FieldType::UInt32: accumulate<uint32_t>(data, layout, it->offset, range); break;
    case FieldType::Float32: accumulate<float>(data, layout, it->offset, range); break;
    case FieldType::Float64: accumulate<double>(data, layout, it->offset, range); break;
  }
  return range;
}

}  // namespace aabb_body_filter
