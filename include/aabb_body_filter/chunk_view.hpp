// A chunk of a cloud as the tests of its points see it (ROS-free): its x, y, z as columns, and its
// place in the grid of an organized cloud.
#pragma once

#include <cstddef>
#include <cstdint>

namespace aabb_body_filter
{
// A chunk's x, y, z, read once from its points into three arrays for every test of them.
template <typename Scalar>
struct XyzColumns
{
  const Scalar* x;
  const Scalar* y;
  const Scalar* z;
};

// A chunk's place in an organized cloud (or a scan: one row), for the returns beside each point.
struct RowView
{
  uint32_t first = 0;  // the chunk's first column
  uint32_t width = 0;
  uint32_t row = 0;
  uint32_t height = 1;
  std::size_t row_step = 0;
};

}  // namespace aabb_body_filter
