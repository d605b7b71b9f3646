// Whether an AABB (as the message carries it: frame, minimum corner, size) can be used.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aabb_body_filter/box.hpp"

namespace aabb_body_filter
{
// Why the box cannot be used, or an empty string when it can: an empty frame, a non-finite value,
// a negative size, or a maximum corner (min + size) that overflows.
std::string aabbProblem(const std::string& frame_id, const Eigen::Vector3d& min, const Eigen::Vector3d& size);

// One link's box as the per-link message (AABBArray) carries it: corners in the link's frame and
// the link's pose in the message's frame.
struct LinkBox
{
  std::string link;
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d orientation_xyzw = Eigen::Vector4d(0, 0, 0, 1);
  double padding = 0;  // m on every side beyond the link's shapes, which the ray test takes off
};

// As aabbProblem for a whole message: no links, a bad box, or a pose that is not finite with a
// unit quaternion (to float precision), named by its link.
std::string linkBoxesProblem(const std::string& frame_id, const std::vector<LinkBox>& links);

// The links' boxes as parts of one box in the message's frame (part <- frame); the message must
// have no problem.
std::vector<BoxPart> partsOf(const std::vector<LinkBox>& links);

// One collision shape as the exact body model (BodyShapes) carries it (part_shape.hpp's
// description), padded, posed in the message's frame.
struct PosedShape : ShapeDescription
{
  std::string link;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector4d orientation_xyzw = Eigen::Vector4d(0, 0, 0, 1);
  double padding = 0;  // m the shape was grown by on every side
};

// As linkBoxesProblem for shapes: no shapes, a description that is no part (descriptionProblem),
// a padding that is no length, or a bad pose; named by its link.
std::string bodyShapesProblem(const std::string& frame_id, const std::vector<PosedShape>& shapes);

// The shapes as parts of one box in the message's frame; the message must have no problem.
std::vector<BoxPart> partsOf(const std::vector<PosedShape>& shapes);

}  // namespace aabb_body_filter
