#include "aabb_body_filter/crop.hpp"

#include <algorithm>
#include <cstring>
#include <limits>

namespace aabb_body_filter
{
namespace
{
// Points tested before their bytes are copied: small enough that the copy reads from cache.
constexpr uint32_t kChunkPoints = 512;

template <typename Scalar>
struct BoxTest
{
  Eigen::Matrix<Scalar, 3, 3> rotation;
  Eigen::Matrix<Scalar, 3, 1> translation, min, max;
};

template <typename Scalar>
std::vector<BoxTest<Scalar>> prepareBoxes(const std::vector<Box>& boxes)
{
  std::vector<BoxTest<Scalar>> tests;
  tests.reserve(boxes.size());
  for (const Box& b : boxes)
    tests.push_back({b.box_from_cloud.linear().cast<Scalar>(), b.box_from_cloud.translation().cast<Scalar>(),
                     b.min.cast<Scalar>(), b.max.cast<Scalar>()});
  return tests;
}

template <typename Scalar>
inline Scalar load(const uint8_t* p)
{
  Scalar v;
  std::memcpy(&v, p, sizeof(Scalar));  // the Velodyne layout has unaligned floats
  return v;
}

template <typename Scalar>
inline bool insideAny(const uint8_t* point, const XyzAccess& xyz, const std::vector<BoxTest<Scalar>>& boxes)
{
  const Eigen::Matrix<Scalar, 3, 1> p(load<Scalar>(point + xyz.x), load<Scalar>(point + xyz.y),
                                      load<Scalar>(point + xyz.z));
  if (!p.allFinite())
    return false;
  for (const auto& b : boxes)
  {
    const Eigen::Matrix<Scalar, 3, 1> q = b.rotation * p + b.translation;
    if ((q.array() >= b.min.array()).all() && (q.array() <= b.max.array()).all())
      return true;
  }
  return false;
}

template <typename Scalar>
inline void setXyzNaN(uint8_t* point, const XyzAccess& xyz)
{
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  std::memcpy(point + xyz.x, &nan, sizeof(Scalar));
  std::memcpy(point + xyz.y, &nan, sizeof(Scalar));
  std::memcpy(point + xyz.z, &nan, sizeof(Scalar));
}

template <typename Scalar>
CropResult cropTyped(const uint8_t* data, const CloudLayout& layout, const XyzAccess& xyz,
                     const std::vector<Box>& boxes, const CropOptions& options, uint8_t* out, uint8_t* removed_out)
{
  const auto tests = prepareBoxes<Scalar>(boxes);
  const std::size_t step = layout.point_step;
  const bool organized = layout.height > 1 && options.keep_organized;
  bool remove[kChunkPoints];

  uint8_t* out_cursor = out;
  uint8_t* removed_cursor = removed_out;
  std::size_t removed = 0;

  for (uint32_t row = 0; row < layout.height; ++row)
  {
    const uint8_t* row_in = data + std::size_t(row) * layout.row_step;
    for (uint32_t first = 0; first < layout.width; first += kChunkPoints)
    {
      const uint32_t n = std::min(kChunkPoints, layout.width - first);
      const uint8_t* chunk = row_in + std::size_t(first) * step;
      for (uint32_t i = 0; i < n; ++i)
        remove[i] = insideAny(chunk + i * step, xyz, tests) != options.invert;

      if (organized)
      {
        uint8_t* chunk_out = out + std::size_t(row) * layout.row_step + std::size_t(first) * step;
        std::memcpy(chunk_out, chunk, n * step);
        for (uint32_t i = 0; i < n; ++i)
          if (remove[i])
            setXyzNaN<Scalar>(chunk_out + i * step, xyz);
      }
      else
      {
        // Copy runs of kept points in one memcpy each: a box removes few, contiguous points.
        uint32_t run_start = 0;
        for (uint32_t i = 0; i <= n; ++i)
        {
          if (i < n && !remove[i])
            continue;
          const std::size_t run_bytes = std::size_t(i - run_start) * step;
          std::memcpy(out_cursor, chunk + run_start * step, run_bytes);
          out_cursor += run_bytes;
          run_start = i + 1;
        }
      }

      for (uint32_t i = 0; i < n; ++i)
      {
        if (!remove[i])
          continue;
        ++removed;
        if (removed_cursor)
        {
          std::memcpy(removed_cursor, chunk + i * step, step);
          removed_cursor += step;
        }
      }
    }
    if (organized)  // bytes between width * point_step and row_step
    {
      const std::size_t used = std::size_t(layout.width) * step;
      std::memcpy(out + std::size_t(row) * layout.row_step + used, row_in + used, layout.row_step - used);
    }
  }

  CropResult result;
  result.removed_points = removed;
  result.removed_data_size = removed_cursor ? std::size_t(removed_cursor - removed_out) : 0;
  if (organized)
  {
    result.width = layout.width;
    result.height = layout.height;
    result.row_step = layout.row_step;
    result.is_dense = layout.is_dense && removed == 0;
    result.data_size = std::size_t(layout.row_step) * layout.height;
  }
  else
  {
    const std::size_t kept = layout.pointCount() - removed;
    result.width = uint32_t(kept);
    result.height = 1;
    result.row_step = uint32_t(kept * step);
    // With invert every kept point is finite; otherwise removing points adds no NaN.
    result.is_dense = layout.is_dense || options.invert;
    result.data_size = std::size_t(out_cursor - out);
  }
  return result;
}
}  // namespace

CropResult cropCloud(const uint8_t* data, std::size_t data_size, const CloudLayout& layout,
                     const std::vector<Box>& boxes, const CropOptions& options, uint8_t* out, uint8_t* removed_out)
{
  const XyzAccess xyz = validateLayout(layout, data_size);
  for (const Box& b : boxes)
    validateBox(b);
  if (xyz.type == FieldType::Float64)
    return cropTyped<double>(data, layout, xyz, boxes, options, out, removed_out);
  return cropTyped<float>(data, layout, xyz, boxes, options, out, removed_out);
}

}  // namespace aabb_body_filter
