// Convex hulls of mesh vertices for the exact body model (qhull, ROS-free): a mesh link is tested
// as its convex hull, as robot_body_filter and MoveIt do, with a capped number of planes.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace aabb_body_filter
{
// The points p with normal . p <= offset (normal of unit length).
struct HullPlane
{
  Eigen::Vector3d normal;
  double offset = 0;
};

struct Polytope
{
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise seen from outside
};

// The planes of the convex hull of `points`, at most `max_planes` (>= 4): qhull merges nearly
// coplanar facets until there are no more, and every plane is moved out to hold every point, so
// the hull never cuts into the mesh. Throws std::invalid_argument when the points span no volume
// (fewer than 4 that are not in one plane).
std::vector<HullPlane> hullPlanes(const std::vector<Eigen::Vector3d>& points, std::size_t max_planes);

// The polytope of `planes`, each moved out by `padding` (m, >= 0), as vertices and outward
// triangles. Throws std::invalid_argument when the planes bound no volume.
Polytope polytopeOf(const std::vector<HullPlane>& planes, double padding);

}  // namespace aabb_body_filter
