// aabb_body_filter._mesh: mesh vertex bounds through assimp, for aabb_publisher's URDF geometry.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "mesh_bounds.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_mesh, m)
{
  m.doc() = "Mesh files read with assimp, as rviz reads them.";
  m.def(
      "vertex_bounds",
      [](const std::string& path, const Eigen::Matrix4d& frame_from_mesh, const Eigen::Vector3d& scale) {
        Eigen::Isometry3d pose;
        pose.matrix() = frame_from_mesh;
        const auto [lo, hi] = aabb_body_filter::meshVertexBounds(path, pose, scale);
        return py::make_tuple(lo, hi);
      },
      py::arg("path"), py::arg("frame_from_mesh") = Eigen::Matrix4d::Identity(),
      py::arg("scale") = Eigen::Vector3d::Ones(),
      "(min, max) of frame_from_mesh * (scale * v) over the mesh's vertices v in metres (node transforms\n"
      "and COLLADA unit applied, as rviz does). Raises ValueError naming the file when it cannot be read.");
}
