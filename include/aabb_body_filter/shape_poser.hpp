// Every collision shape posed in the base frame and bounded there, once per robot state (ROS-free):
// aabb_publisher's work for each box it publishes, in one pass.
//
// A shape is a centre frame in its link, half-extents of a box in that frame, a disc radius in its
// x-y plane (a cylinder's round part), a ball radius (a sphere) and its link's padding. Posed by
// R, t in the base frame, its axis-aligned half-size on base axis i is
//
//     sum_j |R_ij| * half_j  +  disc * sqrt(1 - R_i2^2)  +  ball  +  padding * padding_scale
//
// which is exact for a box (its corners), a cylinder (two discs and a segment) and a sphere.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

namespace aabb_body_filter
{
struct ShapeExtent
{
  std::size_t link = 0;  // its link's index among the poses given to ShapePoser::pose
  Eigen::Isometry3d link_from_shape = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  double disc = 0, ball = 0, pad = 0;  // m
};

// What ShapePoser::pose gives, row per shape.
struct PosedShapes
{
  std::vector<Eigen::Vector3d> positions;     // the shape's centre in the base frame
  std::vector<Eigen::Vector4d> orientations;  // its axes, a quaternion x, y, z, w (w >= 0)
  std::vector<Eigen::Vector3d> lo, hi;        // its axis-aligned bounds
  Eigen::Vector3d min, max;                   // every shape's bounds together
};

// The AABB's tolerance rule, `tolerance` the total along each axis (m): the corner min - tolerance / 2
// and the size (max - min) + tolerance.
struct ToleratedBox
{
  Eigen::Vector3d min, size;
};
ToleratedBox withTolerance(const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Vector3d& tolerance);

// One robot state as aabb_publisher publishes it: every link's pose in the base frame, every shape
// posed and bounded, and the AABB of them all with the tolerance.
struct PosedBody
{
  std::vector<Eigen::Isometry3d> base_from_links;
  PosedShapes shapes;
  ToleratedBox aabb;
};

class ShapePoser
{
public:
  // std::invalid_argument when there is no shape.
  explicit ShapePoser(std::vector<ShapeExtent> shapes);

  // The shapes posed by base <- link (`links` of them, the indices ShapeExtent::link counts) and
  // bounded with their paddings scaled by `padding_scale`; std::invalid_argument for a shape whose
  // link is not among them.
  void pose(const std::vector<Eigen::Isometry3d>& base_from_links, double padding_scale, PosedShapes& out) const;

  // pose, kept with the links' poses, and the AABB with `tolerance` (withTolerance): a box's work.
  void poseBody(std::vector<Eigen::Isometry3d> base_from_links, double padding_scale,
                const Eigen::Vector3d& tolerance, PosedBody& out) const;

  std::size_t size() const { return shapes_.size(); }

private:
  std::vector<ShapeExtent> shapes_;
};

}  // namespace aabb_body_filter
