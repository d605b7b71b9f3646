// _core.ShapePoser: aabb_publisher's posing and bounding of every shape, once per robot state.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

#include "aabb_body_filter/rotation.hpp"
#include "aabb_body_filter/shape_poser.hpp"

namespace py = pybind11;

namespace aabb_body_filter::python
{
namespace
{
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

void expectShape(const Array& a, std::initializer_list<py::ssize_t> shape, const char* what)
{
  bool same = a.ndim() == py::ssize_t(shape.size());
  for (std::size_t i = 0; same && i < shape.size(); ++i)
    same = shape.begin()[i] < 0 || a.shape(i) == shape.begin()[i];
  if (!same)
    throw py::value_error(std::string(what) + " has the wrong shape");
}

Eigen::Isometry3d isometryAt(const Array& m, py::ssize_t i)
{
  Eigen::Isometry3d pose;
  pose.matrix() = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(m.data(i));
  return pose;
}

std::vector<Eigen::Isometry3d> isometries(const Array& m)
{
  expectShape(m, {-1, 4, 4}, "base_from_links");
  std::vector<Eigen::Isometry3d> out(m.shape(0));
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = isometryAt(m, py::ssize_t(i));
  return out;
}

template <int N>
py::array_t<double> rows(const std::vector<Eigen::Matrix<double, N, 1>>& v)
{
  py::array_t<double> out({py::ssize_t(v.size()), py::ssize_t(N)});
  for (std::size_t i = 0; i < v.size(); ++i)
    Eigen::Map<Eigen::Matrix<double, N, 1>>(out.mutable_data(i)) = v[i];
  return out;
}

ShapePoser makePoser(const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& link_index,
                     const Array& link_from_shape, const Array& half, const Array& disc, const Array& ball,
                     const Array& pad)
{
  const py::ssize_t n = link_index.ndim() == 1 ? link_index.shape(0) : -1;
  expectShape(link_from_shape, {n, 4, 4}, "link_from_shape");
  expectShape(half, {n, 3}, "half");
  for (const Array* a : {&disc, &ball, &pad})
    expectShape(*a, {n}, "disc, ball or pad");
  std::vector<ShapeExtent> shapes(std::max<py::ssize_t>(n, 0));
  for (py::ssize_t i = 0; i < n; ++i)
  {
    if (link_index.data()[i] < 0)
      throw py::value_error("a link index is negative");
    shapes[i] = ShapeExtent{std::size_t(link_index.data()[i]), isometryAt(link_from_shape, i),
                            Eigen::Map<const Eigen::Vector3d>(half.data(i)), disc.data()[i], ball.data()[i],
                            pad.data()[i]};
  }
  return ShapePoser(std::move(shapes));
}

py::tuple pose(const ShapePoser& poser, const Array& base_from_links, double padding_scale)
{
  PosedShapes out;
  poser.pose(isometries(base_from_links), padding_scale, out);
  return py::make_tuple(rows(out.positions), rows(out.orientations), rows(out.lo), rows(out.hi),
                        Eigen::Vector3d(out.min), Eigen::Vector3d(out.max));
}
PosedBody poseBody(const ShapePoser& poser, const Array& base_from_links, double padding_scale,
                   const Eigen::Vector3d& tolerance)
{
  PosedBody out;
  poser.poseBody(isometries(base_from_links), padding_scale, tolerance, out);
  return out;
}

// withTolerance row by row: lo and hi (N, 3) or (3,).
py::tuple applyTolerance(const Array& lo, const Array& hi, const Eigen::Vector3d& tolerance)
{
  if (lo.ndim() < 1 || lo.ndim() > 2 || lo.shape(lo.ndim() - 1) != 3)
    throw py::value_error("lo must be (N, 3) or (3,)");
  if (hi.ndim() != lo.ndim() || hi.shape(0) != lo.shape(0) || hi.shape(hi.ndim() - 1) != 3)
    throw py::value_error("hi must have the shape of lo");
  Array min(std::vector<py::ssize_t>(lo.shape(), lo.shape() + lo.ndim()));
  Array size(std::vector<py::ssize_t>(lo.shape(), lo.shape() + lo.ndim()));
  for (py::ssize_t i = 0; i < lo.size() / 3; ++i)
  {
    const ToleratedBox box = withTolerance(Eigen::Map<const Eigen::Vector3d>(lo.data() + 3 * i),
                                           Eigen::Map<const Eigen::Vector3d>(hi.data() + 3 * i), tolerance);
    Eigen::Map<Eigen::Vector3d>(min.mutable_data() + 3 * i) = box.min;
    Eigen::Map<Eigen::Vector3d>(size.mutable_data() + 3 * i) = box.size;
  }
  return py::make_tuple(min, size);
}
}  // namespace

void bindShapePoser(py::module& m)
{
  py::class_<ShapePoser>(m, "ShapePoser",
                         "Every collision shape posed in the base frame and bounded there (aabb_geometry.ShapeSet's\n"
                         "work per robot state).")
      .def(py::init(&makePoser), py::arg("link_index"), py::arg("link_from_shape"), py::arg("half"), py::arg("disc"),
           py::arg("ball"), py::arg("pad"),
           "Shapes (N of each): the index of each one's link, its centre frame there (N, 4, 4), box half-extents\n"
           "(N, 3), disc and ball radii and its link's padding (m). ValueError for none or for arrays that do\n"
           "not agree.")
      .def("pose", &pose, py::arg("base_from_links"), py::arg("padding_scale"),
           "(positions (N, 3), orientations (N, 4) x y z w, lo (N, 3), hi (N, 3), min (3,), max (3,)): each\n"
           "shape's pose and bounds in the base frame, and all of theirs together, its links posed by\n"
           "base_from_links (L, 4, 4) and paddings scaled by padding_scale.")
      .def("pose_body", &poseBody, py::arg("base_from_links"), py::arg("padding_scale"), py::arg("tolerance"),
           "PosedBody: pose, the links' poses and the AABB with tolerance (3,), in one call.")
      .def("__len__", &ShapePoser::size);
  // Each array made when asked for: a turn of aabb_publisher reads only what its outputs need.
  py::class_<PosedBody>(m, "PosedBody", "One robot state: links and shapes posed in the base frame, and the AABB.")
      .def_property_readonly("aabb_min", [](const PosedBody& b) { return Eigen::Vector3d(b.aabb.min); })
      .def_property_readonly("aabb_size", [](const PosedBody& b) { return Eigen::Vector3d(b.aabb.size); })
      .def_property_readonly("link_positions",
                             [](const PosedBody& b) {
                               std::vector<Eigen::Vector3d> p;
                               for (const auto& link : b.base_from_links)
                                 p.push_back(link.translation());
                               return rows(p);
                             })
      .def_property_readonly("link_orientations",
                             [](const PosedBody& b) {
                               std::vector<Eigen::Vector4d> q;
                               for (const auto& link : b.base_from_links)
                                 q.push_back(quaternionOf(link.linear()));
                               return rows(q);
                             },
                             "quaternions x y z w (L, 4)")
      .def_property_readonly("shape_positions", [](const PosedBody& b) { return rows(b.shapes.positions); })
      .def_property_readonly("shape_orientations", [](const PosedBody& b) { return rows(b.shapes.orientations); },
                             "quaternions x y z w (N, 4)");
  m.def("apply_tolerance", &applyTolerance, py::arg("lo"), py::arg("hi"), py::arg("tolerance"),
        "The AABB's tolerance rule, row by row (lo, hi (N, 3) or (3,)): (lo - tolerance / 2, (hi - lo) + tolerance).");
}

}  // namespace aabb_body_filter::python
