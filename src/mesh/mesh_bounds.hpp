// Bounds of a mesh file's vertices as rviz shows the mesh: every format assimp reads (STL, DAE, OBJ,
// PLY, ...), each mesh posed by the scene's node transforms except the root node's (assimp's
// conversion to y-up, which rviz leaves out), a COLLADA <unit meter> applied.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

namespace aabb_body_filter
{
// frame_from_mesh * (scale * v) of the file's finite vertices v (in metres, after the unit). Throws
// std::invalid_argument naming the file when it cannot be read or has no vertex.
std::vector<Eigen::Vector3d> meshVertices(const std::string& path, const Eigen::Isometry3d& frame_from_mesh,
                                          const Eigen::Vector3d& scale);

// (min, max) of meshVertices.
std::pair<Eigen::Vector3d, Eigen::Vector3d> meshVertexBounds(const std::string& path,
                                                             const Eigen::Isometry3d& frame_from_mesh,
                                                             const Eigen::Vector3d& scale);

}  // namespace aabb_body_filter
