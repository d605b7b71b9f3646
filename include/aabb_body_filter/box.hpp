// An axis-aligned box in its own frame, and where the cloud sits relative to it.
#pragma once

#include <Eigen/Geometry>

namespace aabb_body_filter
{
struct Box
{
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  // inclusive lower corner, box frame, metres
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  // inclusive upper corner, box frame, metres
  // Maps a point from the cloud frame into the box frame (box <- cloud), as
  // pcl::CropBox::setTransform: it moves the points, not the box.
  Eigen::Isometry3d box_from_cloud = Eigen::Isometry3d::Identity();
};

// Throws std::invalid_argument for non-finite or inverted corners, or a transform that is not
// rigid (rotation not orthonormal with determinant +1, or a projective last row).
void validateBox(const Box& box);

// Builds a box from a 4x4 homogeneous matrix (box <- cloud); validates it.
Box makeBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Matrix4d& box_from_cloud);

}  // namespace aabb_body_filter
