// An axis-aligned box in its own frame, and where the cloud sits relative to it.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aabb_body_filter/part_shape.hpp"

namespace aabb_body_filter
{
struct Box
{
  Eigen::Vector3d min = Eigen::Vector3d::Zero();  // inclusive lower corner, box frame, metres
  Eigen::Vector3d max = Eigen::Vector3d::Zero();  // inclusive upper corner, box frame, metres
  // Maps a point from the cloud frame into the box frame (box <- cloud), as
  // pcl::CropBox::setTransform: it moves the points, not the box.
  Eigen::Isometry3d box_from_cloud = Eigen::Isometry3d::Identity();
  // Empty: the box itself. Otherwise a point is inside only when it is inside [min, max] and inside
  // one of the parts too; [min, max] bounds the parts and is tested first, so the parts cost little.
  std::vector<BoxPart> parts;
  // When the sensor moves against the box during the sweep (a turning laser): box <- cloud at the
  // sweep's end, box_from_cloud being at its start. Each point is tested with the pose interpolated
  // at its time (CropOptions::clock).
  std::optional<Eigen::Isometry3d> box_from_cloud_end;
};

// A box's motion during the sweep, prepared once: at(f) is box <- cloud a fraction f of the way
// through it, translation linear, rotation slerp (as laser_geometry interpolates a scan's beams);
// box_from_cloud throughout for a box without a pose at the end.
struct BoxMotion
{
  explicit BoxMotion(const Box& box);
  Eigen::Isometry3d at(double f) const  // inline: per point of a scan
  {
    Eigen::Isometry3d m;
    m.linear() = q0.slerp(f, q1).toRotationMatrix();
    m.translation() = (1 - f) * t0 + f * t1;
    m.makeAffine();
    return m;
  }

  Eigen::Quaterniond q0, q1;
  Eigen::Vector3d t0, t1;
};

// Throws std::invalid_argument for non-finite or inverted corners, or a transform that is not
// rigid (rotation not orthonormal with determinant +1, or a projective last row), of the box or
// of one of its parts.
void validateBox(const Box& box);
void validatePart(const BoxPart& part);

// The axis-aligned bounds, in the box frame, of parts given with their poses (box <- part):
// what a Box of those parts needs as [min, max]. Throws std::invalid_argument as validatePart,
// and for no parts.
std::pair<Eigen::Vector3d, Eigen::Vector3d> boundsOfParts(const std::vector<BoxPart>& parts);

// Builds a box from a 4x4 homogeneous matrix (box <- cloud); validates it.
Box makeBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Matrix4d& box_from_cloud);

}  // namespace aabb_body_filter
