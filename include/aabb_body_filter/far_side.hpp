// The far side of a robot's AABB (ROS-free, the ray test's). The ray test says nothing of what lies
// more than range_tolerance behind where a ray enters such a box, mostly air, and leaves it out when
// it holds the lidar (every return lies behind it). So a robot of one AABB kept the noise of its own
// surface where the box's faces touch it: a leg's tip, a centimetre of range noise past the face. A
// return up to `range_tolerance` past where its ray leaves the box is that noise, unless a surface
// reaches out of the box through it: in one of the four directions of the grid, the next two
// returns lie outside the box, the next about as far as it, and the three in a line (the ground
// beside the feet, a wall). Organized clouds and scans only: without the grid, the ground beside the
// box would go too.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "aabb_body_filter/chunk_view.hpp"
#include "aabb_body_filter/cloud_layout.hpp"
#include "aabb_body_filter/part_shape.hpp"

namespace aabb_body_filter
{
class FarSideTest
{
public:
  FarSideTest() = default;
  // origin: the sensor's, in the cloud's frame; jump (m): how far apart two returns of one surface
  // side by side may lie, and how far off a line three.
  FarSideTest(const Eigen::Vector3d& origin, double range_tolerance, double jump);
  // A whole-robot AABB: box_from_cloud, its bounds in its frame.
  void add(const Eigen::Isometry3d& box_from_cloud, const Eigen::Vector3d& min, const Eigen::Vector3d& max);
  bool empty() const { return boxes_.empty(); }
  // Sets inside[i] for the returns of a chunk (one run of a row at `row`) that lie on a box's far side.
  template <typename Scalar>
  void mark(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz,
            const XyzColumns<Scalar>& columns, uint8_t* inside, const RowView& row) const;

private:
  struct Around
  {
    Eigen::Isometry3d box_from_cloud;
    BoxPart box;             // its bounds in its frame
    Eigen::Vector3d origin;  // the sensor's, in the box's frame
  };
  bool holds(const Around& box, const Eigen::Vector3d& p) const;
  double pastExit(const Around& box, const Eigen::Vector3d& p) const;
  template <typename Scalar>
  bool reachesOut(const Around& box, const uint8_t* chunk, uint32_t i, std::size_t step, const XyzAccess& xyz,
                  const RowView& row, double range) const;

  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  double range_tolerance_ = 0, jump_ = 0;
  std::vector<Around> boxes_;
};

}  // namespace aabb_body_filter
