// The kinds of body part, each in one place: what it is, its checks, whether a point is inside it,
// how far a point is from it, where a ray enters it, how it grows, and which shape_msgs number it has.
// Adding a kind is one enum value, one struct in src/core/part_kinds.hpp and one case in its dispatch.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aabb_body_filter/modes.hpp"

namespace aabb_body_filter
{
// What a body part is, inside its bounds [min, max] in its own frame.
enum class PartShape : uint8_t
{
  Box,       // the bounds themselves
  Cylinder,  // about the frame's z axis, `radius`, its length [min.z, max.z]
  Sphere,    // about the frame's origin, `radius`
  Hull,      // a convex polytope: `planes`
  Cone,      // about the frame's z axis: its base of `radius` at min.z, its tip at max.z
};

template <>
struct EnumNames<PartShape>
{
  static constexpr const char* type = "PartShape";
  static constexpr std::pair<PartShape, const char*> values[] = {{PartShape::Box, "box"},
                                                                  {PartShape::Cylinder, "cylinder"},
                                                                  {PartShape::Sphere, "sphere"},
                                                                  {PartShape::Hull, "hull"},
                                                                  {PartShape::Cone, "cone"}};
};

// A body part inside a box: one link's box or one collision shape, in its own frame, and where the
// enclosing box's frame is relative to it (part <- box, the inverse of the part's pose). [min, max]
// bounds the shape and is tested first.
// What a part is to the ray test: the body itself, or a box around it that holds air as well.
enum class PartFill
{
  Body,      // a collision shape: it hides what lies behind it
  LinkBox,   // one link's box: the link reaches its faces, so only rays beside its outline meet the link
  RobotBox,  // the whole robot's AABB: mostly air; it hides nothing
};

struct BoxPart
{
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  Eigen::Isometry3d part_from_box = Eigen::Isometry3d::Identity();
  PartShape shape = PartShape::Box;
  double radius = 0;
  std::vector<Eigen::Vector4d> planes;  // Hull: (normal, offset), inside where normal . q <= offset
  std::string name;                     // its link, for the log
  double padding = 0;                   // m it was grown by on every side (the ray test takes it off)
  PartFill fill = PartFill::Body;
};

// Corner k (0-7: bit 0 x, bit 1 y, bit 2 z at max) of the bounds [min, max].
inline Eigen::Vector3d cornerOf(const Eigen::Vector3d& min, const Eigen::Vector3d& max, int k)
{
  return {(k & 1) ? max.x() : min.x(), (k & 2) ? max.y() : min.y(), (k & 4) ? max.z() : min.z()};
}

// Corner k of the part's bounds, in the part's frame.
inline Eigen::Vector3d cornerOf(const BoxPart& part, int k) { return cornerOf(part.min, part.max, k); }

// Whether a point q of the part's frame that lies within [min, max] lies in the part's shape
// (inclusive: the surface is inside). Inline: it runs per point.
template <typename Scalar>
inline bool insideShape(const BoxPart& part, Scalar x, Scalar y, Scalar z)
{
  switch (part.shape)
  {
    case PartShape::Box: return true;
    case PartShape::Cylinder: return double(x) * x + double(y) * y <= part.radius * part.radius;
    case PartShape::Sphere: return double(x) * x + double(y) * y + double(z) * z <= part.radius * part.radius;
    case PartShape::Hull:
      for (const Eigen::Vector4d& p : part.planes)
        if (p[0] * x + p[1] * y + p[2] * z > p[3])
          return false;
      return true;
    case PartShape::Cone:
    {
      const double r = part.radius * (part.max.z() - z) / (part.max.z() - part.min.z());
      return r >= 0 && double(x) * x + double(y) * y <= r * r;
    }
  }
  return false;
}

// Why the part's shape cannot be used ('' when it can): a round part without a finite radius above
// 0, a hull of fewer than 4 planes or planes without unit normals, a cone of no height. The bounds
// and the pose are validatePart's (box.hpp).
std::string shapeRuleProblem(const BoxPart& part);

// The distance from q (part frame) to the part; 0 inside. A hull's is to its farthest plane (exact
// off its edges).
double distanceTo(const BoxPart& part, const Eigen::Vector3d& q);

// What clipping a ray to a part's shape left.
enum class Clip
{
  Missed,  // nothing
  Final,   // the footprint meets the part first at t0
  Refine,  // beside an edge or a rim the grown shape reaches beyond the footprint: t0 is a bound,
           // distanceTo says where the footprint really first meets it
};

// Clips [t0, t1] of the ray o + t u (part frame, u a unit vector) to where it is within the part
// (its bounds, then its shape), each face moved out by `spread` per metre along the ray.
Clip clipToShape(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double& t0,
                 double& t1);

// Where the ray from o through p (both in the part's frame), extended by `extend` beyond p, first
// enters the part grown by `spread` (m per m along the ray, the footprint's): its distance from o,
// or a negative value when it misses.
double rayEntry(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, double extend,
                double spread = 0);

// The part grown on every side by `delta` (m; negative: shrunk, to no less than a point), padding 0.
BoxPart grownBy(const BoxPart& part, double delta);

// shape_msgs/SolidPrimitive's type numbers, with 0 for a convex hull (BodyShape's shape_msgs/Mesh).
std::optional<PartShape> shapeOfPrimitive(uint8_t type);
uint8_t primitiveOf(PartShape shape);

// A shape as shape_msgs carries it: dimensions as SolidPrimitive's (box x y z, sphere radius,
// cylinder and cone height radius), or a hull's vertices and outward triangles.
struct ShapeDescription
{
  uint8_t type = 1;  // a SolidPrimitive number; 0: a hull
  std::vector<double> dimensions;
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;
};

// Why the description is no part ('' when it is): an unknown type, dimensions missing, not finite
// or not above 0 (a box may be flat), a hull of fewer than 4 vertices or planes, a triangle naming
// no vertex, a hull that is not convex with outward triangles.
std::string descriptionProblem(const ShapeDescription& shape);

// The part the description is, about its frame's origin (pose and name are the caller's); the
// description must have no problem.
BoxPart partOf(const ShapeDescription& shape);

}  // namespace aabb_body_filter
