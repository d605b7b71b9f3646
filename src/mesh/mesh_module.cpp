// aabb_body_filter._mesh: meshes through assimp and their convex hulls through qhull, for
// aabb_publisher's URDF geometry.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "convex_hull.hpp"
#include "mesh_bounds.hpp"

namespace py = pybind11;
using namespace aabb_body_filter;

namespace
{
using Rows = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::vector<Eigen::Vector3d> pointsOf(const Rows& a)
{
  if (a.ndim() != 2 || a.shape(1) != 3)
    throw py::value_error("points must have the shape (N, 3)");
  std::vector<Eigen::Vector3d> points;
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    points.emplace_back(a.at(i, 0), a.at(i, 1), a.at(i, 2));
  return points;
}

template <typename T, int N, typename Items>
py::array_t<T> rowsOf(const Items& items)
{
  py::array_t<T> out({py::ssize_t(items.size()), py::ssize_t(N)});
  auto o = out.template mutable_unchecked<2>();
  for (std::size_t i = 0; i < items.size(); ++i)
    for (int j = 0; j < N; ++j)
      o(i, j) = T(items[i][j]);
  return out;
}
}  // namespace

PYBIND11_MODULE(_mesh, m)
{
  m.doc() = "Mesh files read with assimp, as rviz reads them, and their convex hulls.";
  m.def(
      "vertices",
      [](const std::string& path, const Eigen::Vector3d& scale) {
        try
        {
          return rowsOf<double, 3>(meshVertices(path, Eigen::Isometry3d::Identity(), scale));
        }
        catch (const std::invalid_argument& e)
        {
          throw py::value_error(e.what());
        }
      },
      py::arg("path"), py::arg("scale") = Eigen::Vector3d::Ones(),
      "The mesh's vertices (N, 3) in metres, scaled (node transforms and COLLADA unit applied, as rviz does).\n"
      "Raises ValueError naming the file when it cannot be read.");
  m.def(
      "hull_planes",
      [](const Rows& points, std::size_t max_planes) {
        std::vector<HullPlane> planes;
        try
        {
          planes = hullPlanes(pointsOf(points), max_planes);
        }
        catch (const std::invalid_argument& e)
        {
          throw py::value_error(e.what());
        }
        std::vector<Eigen::Vector4d> rows;
        for (const HullPlane& p : planes)
          rows.emplace_back(p.normal.x(), p.normal.y(), p.normal.z(), p.offset);
        return rowsOf<double, 4>(rows);
      },
      py::arg("points"), py::arg("max_planes"),
      "The planes (M, 4) = (nx, ny, nz, d), inside where n . p <= d, of the convex hull of points (N, 3), at\n"
      "most max_planes of them (nearly coplanar faces merged, each plane moved out over every point).\n"
      "Raises ValueError when the points span no volume.");
  m.def(
      "polytope",
      [](const Rows& planes, double padding) {
        if (planes.ndim() != 2 || planes.shape(1) != 4)
          throw py::value_error("planes must have the shape (M, 4)");
        std::vector<HullPlane> in;
        for (py::ssize_t i = 0; i < planes.shape(0); ++i)
          in.push_back({Eigen::Vector3d(planes.at(i, 0), planes.at(i, 1), planes.at(i, 2)), planes.at(i, 3)});
        Polytope p;
        try
        {
          p = polytopeOf(in, padding);
        }
        catch (const std::invalid_argument& e)
        {
          throw py::value_error(e.what());
        }
        return py::make_tuple(rowsOf<double, 3>(p.vertices), rowsOf<uint32_t, 3>(p.triangles));
      },
      py::arg("planes"), py::arg("padding") = 0.0,
      "(vertices (K, 3), triangles (T, 3), counter-clockwise seen from outside) of the polytope of planes,\n"
      "each moved out by padding (m). Raises ValueError when they bound no volume.");
  m.def(
      "vertex_bounds",
      [](const std::string& path, const Eigen::Matrix4d& frame_from_mesh, const Eigen::Vector3d& scale) {
        Eigen::Isometry3d pose;
        pose.matrix() = frame_from_mesh;
        const auto [lo, hi] = meshVertexBounds(path, pose, scale);
        return py::make_tuple(lo, hi);
      },
      py::arg("path"), py::arg("frame_from_mesh") = Eigen::Matrix4d::Identity(),
      py::arg("scale") = Eigen::Vector3d::Ones(),
      "(min, max) of frame_from_mesh * (scale * v) over the mesh's vertices v in metres (node transforms\n"
      "and COLLADA unit applied, as rviz does). Raises ValueError naming the file when it cannot be read.");
}
