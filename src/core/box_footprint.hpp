// Where a beam's footprint first touches a box (internal to the core: BoxKind::clip). Its slabs,
// each moved out by the footprint's radius, make a cube beside the box's edges and corners; the
// footprint itself touches only within its radius of the box.
#pragma once

#include <Eigen/Core>

#include "aabb_body_filter/part_shape.hpp"

namespace aabb_body_filter
{
// The first t in [t0, t1] where the box's bounds lie within spread * t of o + t u (u a unit
// vector, t0 >= 0), exactly: along the ray the distance to the box is a square root of a quadratic
// between the points where o + t u crosses a face's plane. False when there is none.
bool footprintEntry(const BoxPart& box, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double& t0,
                    double t1);
}  // namespace aabb_body_filter
