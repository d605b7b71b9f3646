// Removes the points of a PointCloud2-layout buffer that lie inside any of a set of boxes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aabb_body_filter/box.hpp"
#include "aabb_body_filter/cloud_layout.hpp"
#include "aabb_body_filter/modes.hpp"
#include "aabb_body_filter/point_time.hpp"
#include "aabb_body_filter/ray_test.hpp"

namespace aabb_body_filter
{
// What tests the boxes' bounds (~crop_engine): the native single pass, or pcl::CropBox over a copy
// of the cloud (its exact shapes and the ray test then run on what CropBox found, as in the native
// pass). Both give the same bytes; CropBox cannot read every layout (pclEngineLimits).
enum class CropEngine
{
  Native,
  Pcl,
};

template <>
struct EnumNames<CropEngine>
{
  static constexpr const char* type = "CropEngine";
  static constexpr std::pair<CropEngine, const char*> values[] = {{CropEngine::Native, "native"},
                                                                   {CropEngine::Pcl, "pcl"}};
};

// What pcl::CropBox cannot do, for the start-up log: the clouds the native pass crops instead.
std::string pclEngineLimits();

struct CropOptions
{
  bool invert = false;          // keep only the points inside a box instead of removing them
  bool keep_organized = true;   // organized input (height > 1) keeps its shape: removed x, y, z become NaN
  RayOptions ray;               // the ray test too: the points it says are the robot's count as inside
  std::vector<Box> ray_boxes;   // the body the ray test meets when posed apart (ray.box_times); empty: the boxes
  std::optional<SweepClock> clock;  // each point's place in the sweep, for boxes with a pose at its end
  CropEngine engine = CropEngine::Native;
};

struct CropResult
{
  uint32_t width = 0;
  uint32_t height = 0;
  uint32_t row_step = 0;
  bool is_dense = false;
  std::size_t data_size = 0;          // bytes written to `out`
  std::size_t removed_points = 0;
  std::size_t removed_data_size = 0;  // bytes written to `removed_out` (compacted, height 1)
  std::vector<std::string> ray_left_out;  // the parts the ray test left out for containing its origin
};

// A point is inside when x, y, z are all finite and, mapped into a box's frame, lie within
// [min, max] on every axis (inclusive, as pcl::CropBox) and, for a box with parts, within one of
// the parts as well. Removed points are the inside ones,
// or with `invert` the others. Every byte of every kept point is copied unchanged.
//
// A box with a pose at the sweep's end (the sensor moving against it) tests each point with its pose
// at the point's time, read by options.clock, which it needs.
//
// `out` must hold layout.row_step * layout.height bytes; so must `removed_out` when given
// (removed points, compacted). Neither may overlap `data`. The layout is validated first;
// bad input throws std::invalid_argument and writes nothing.
CropResult cropCloud(const uint8_t* data, std::size_t data_size, const CloudLayout& layout,
                     const std::vector<Box>& boxes, const CropOptions& options, uint8_t* out,
                     uint8_t* removed_out = nullptr);

// The layouts of what cropCloud wrote: the kept points (as the input's, reshaped) and the removed
// ones (compacted, height 1, not dense).
CloudLayout keptLayout(const CloudLayout& in, const CropResult& r);
CloudLayout removedLayout(const CloudLayout& in, const CropResult& r);

}  // namespace aabb_body_filter
