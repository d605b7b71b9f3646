// The rays of a group that surely meet a part's shape (float, vectorized): most returns of a body
// seen from its lidar lie on or behind a part, and the ray test need not test them exactly. A ray
// counts only when it meets the shape shrunk by a margin that float's rounding cannot cross, so
// every ray this says meets it, the exact test (rayEntry) says meets it too; the others are left
// to that test.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "aabb_body_filter/part_shape.hpp"

namespace aabb_body_filter
{
// A part's shape in float, shrunk by kSureRoom: boxes, cylinders, spheres and hulls (a cone is
// left to the exact test: `usable` false).
struct SureShape
{
  bool usable = false;
  PartShape shape = PartShape::Box;
  float r[3][3] = {};          // part <- cloud
  float o[3] = {};             // the ray's origin in the part's frame
  float lo[3] = {}, hi[3] = {};  // the bounds, shrunk
  float radius = 0;            // shrunk (cylinder, sphere)
  std::vector<float> planes;   // a hull's: normal x, y, z and its offset, shrunk
};

// m: how far inside a shape a ray must pass to count, and that per metre of the ray (float's
// rounding of its direction), with room to spare.
constexpr double kSureRoom = 1e-4, kSureSpread = 1e-6;

// The part (in its frame; origin: the ray's, in it) as markSurelyMet tests it.
SureShape sureShapeOf(const BoxPart& part, const Eigen::Isometry3d& part_from_cloud, const Eigen::Vector3d& origin);

// met[k] = whether the segment from the origin along d_k = (dx, dy, dz)[k] (cloud frame, |d_k| =
// length[k]) out to `extend` m past its end surely meets the shape; 0 for every ray when the shape
// is not usable.
void markSurelyMet(const SureShape& shape, const float* dx, const float* dy, const float* dz, const float* length,
                   uint32_t n, float extend, uint8_t* met);
}  // namespace aabb_body_filter
