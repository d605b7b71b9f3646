// Python bindings of the ROS-free core: aabb_body_filter._core.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "aabb_body_filter/crop.hpp"
#include "aabb_body_filter/rotation.hpp"
#include "aabb_body_filter/scan_filter.hpp"
#include "python/buffers.hpp"

namespace py = pybind11;
using namespace aabb_body_filter;
using namespace aabb_body_filter::python;

namespace aabb_body_filter::python
{
void bindModes(py::module& m);        // node_bindings.cpp
void bindNodeSupport(py::module& m);  // node_bindings.cpp
void bindSession(py::module& m);      // session_bindings.cpp
void bindShapePoser(py::module& m);   // shape_bindings.cpp
}

namespace
{
py::dict crop(const py::object& data, const std::vector<FieldTuple>& fields, uint32_t width, uint32_t height,
              uint32_t point_step, uint32_t row_step, bool is_bigendian, bool is_dense, const std::vector<Box>& boxes,
              bool invert, bool keep_organized, bool return_removed, const std::optional<Eigen::Vector3d>& ray_origin,
              double range_tolerance, double max_shadow, double min_range, double divergence, double ray_padding,
              CropEngine engine)
{
  const ByteView in(data);
  const RayOptions ray{bool(ray_origin), ray_origin.value_or(Eigen::Vector3d::Zero()), range_tolerance, max_shadow,
                       min_range, footprintSpread(divergence), ray_padding, 0.0, false, std::nullopt, {}};
  const CloudLayout layout = makeLayout(fields, width, height, point_step, row_step, is_bigendian, is_dense);
  validateLayout(layout, in.size());  // before allocating anything

  CropBuffers buffers(in.size(), return_removed);
  CropResult r;
  {
    py::gil_scoped_release release;
    CropOptions options{invert, keep_organized, ray};
    options.engine = engine;
    r = cropCloud(in.data(), in.size(), layout, boxes, options, buffers.out(), buffers.removed());
  }
  return buffers.result(r);
}

py::tuple filterScanPy(const py::array_t<float, py::array::c_style | py::array::forcecast>& ranges, double angle_min,
                       double angle_increment, double range_min, double range_max,
                       const std::vector<Box>& boxes, float removed_value, bool invert)
{
  const std::size_t n = std::size_t(ranges.size());
  py::array_t<float> out{py::ssize_t(n)};
  py::array_t<uint8_t> removed{py::ssize_t(n)};
  const float* in = ranges.data();
  float* out_ptr = out.mutable_data();
  uint8_t* removed_ptr = removed.mutable_data();
  std::size_t count;
  {
    py::gil_scoped_release release;
    count = filterScan(in, n, ScanLayout{angle_min, angle_increment, range_min, range_max}, boxes, removed_value,
                       out_ptr, removed_ptr, invert);
  }
  return py::make_tuple(out, removed.attr("astype")("bool"), count);
}

}  // namespace

PYBIND11_MODULE(_core, m)
{
  m.doc() = "ROS-free core of aabb_body_filter: crops PointCloud2 buffers against boxes.";
  bindModes(m);  // first: the classes below take them as defaults

  py::class_<BoxPart>(m, "BoxPart", "A box inside a Box (a link's): corners in its own frame and part <- box.")
      .def(py::init([](const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Matrix4d& part_from_box,
                       PartShape shape, double radius, const std::vector<Eigen::Vector4d>& planes) {
             BoxPart part{min, max, makeBox(min, max, part_from_box).box_from_cloud, shape, radius, planes, "", 0};
             try
             {
               validatePart(part);
             }
             catch (const std::invalid_argument& e)
             {
               throw py::value_error(e.what());
             }
             return part;
           }),
           py::arg("min"), py::arg("max"), py::arg("part_from_box") = Eigen::Matrix4d::Identity(),
           py::arg("shape") = PartShape::Box, py::arg("radius") = 0.0,
           py::arg("planes") = std::vector<Eigen::Vector4d>{},
           "A part within [min, max] of its own frame: the box itself, or a cylinder about z (radius, length\n"
           "[min.z, max.z]), a sphere about the origin (radius), a convex hull (planes (nx, ny, nz, d):\n"
           "inside where n . q <= d), a cone about z (its base of radius at min.z, its tip at max.z). Raises ValueError for a part that cannot be used.")
      .def_readonly("shape", &BoxPart::shape)
      .def_readonly("radius", &BoxPart::radius)
      .def_property_readonly("min", [](const BoxPart& p) { return Eigen::Vector3d(p.min); })
      .def_property_readonly("max", [](const BoxPart& p) { return Eigen::Vector3d(p.max); })
      .def_property_readonly("part_from_box", [](const BoxPart& p) { return Eigen::Matrix4d(p.part_from_box.matrix()); });

  m.def(
      "rotation_quaternions",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& rotations) {
        if (rotations.ndim() != 3 || rotations.shape(1) != 3 || rotations.shape(2) != 3)
          throw py::value_error("rotations must have the shape (N, 3, 3)");
        const py::ssize_t n = rotations.shape(0);
        py::array_t<double> out({n, py::ssize_t(4)});
        for (py::ssize_t i = 0; i < n; ++i)
        {
          const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> r(rotations.data(i));
          Eigen::Map<Eigen::Vector4d>(out.mutable_data(i)) = quaternionOf(r);
        }
        return out;
      },
      py::arg("rotations"), "Unit quaternions (N, 4) as x, y, z, w (w >= 0) of rotation matrices (N, 3, 3).");

  m.def(
      "pose_matrices",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& translations,
         const py::array_t<double, py::array::c_style | py::array::forcecast>& quaternions) {
        const py::ssize_t n = quaternions.ndim() == 2 ? quaternions.shape(0) : -1;
        if (n < 0 || quaternions.shape(1) != 4 || translations.ndim() != 2 || translations.shape(0) != n ||
            translations.shape(1) != 3)
          throw py::value_error("translations must have the shape (N, 3) and quaternions (N, 4)");
        py::array_t<double> out({n, py::ssize_t(4), py::ssize_t(4)});
        for (py::ssize_t i = 0; i < n; ++i)
        {
          const Eigen::Map<const Eigen::Vector4d> q(quaternions.data(i));
          const double norm = q.norm();
          if (!std::isfinite(norm) || norm < 1e-6)
            throw py::value_error("a quaternion has no direction");
          Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out.mutable_data(i)) =
              poseOf(Eigen::Map<const Eigen::Vector3d>(translations.data(i)), q).matrix();
        }
        return out;
      },
      py::arg("translations"), py::arg("quaternions"),
      "Rigid transforms (N, 4, 4) of translations (N, 3) and quaternions (N, 4) as x, y, z, w, normalized\n"
      "first as tf2 does. Raises ValueError for a quaternion without direction.");

  py::class_<Box>(m, "Box", "An axis-aligned box in its own frame and the transform box <- cloud.")
      .def(py::init([](const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Matrix4d& box_from_cloud,
                       const std::vector<BoxPart>& parts, const std::optional<Eigen::Matrix4d>& box_from_cloud_end) {
             Box box = makeBox(min, max, box_from_cloud);
             box.parts = parts;
             if (box_from_cloud_end)
               box.box_from_cloud_end = makeBox(min, max, *box_from_cloud_end).box_from_cloud;
             return box;
           }),
           py::arg("min"), py::arg("max"), py::arg("box_from_cloud") = Eigen::Matrix4d::Identity(),
           py::arg("parts") = std::vector<BoxPart>{}, py::arg("box_from_cloud_end") = py::none(),
           "min, max: inclusive corners in the box frame (metres). box_from_cloud: 4x4 rigid transform mapping\n"
           "cloud-frame points into the box frame (as pcl::CropBox::setTransform). parts: a point is inside only\n"
           "when inside one of them too. box_from_cloud_end: box <- cloud at the sweep's end when the sensor\n"
           "moves against the box (a turning laser; filter_scan interpolates it per beam). Raises ValueError for\n"
           "non-finite or inverted corners or a non-rigid transform.")
      .def_readonly("parts", &Box::parts)
      .def_property_readonly("min", [](const Box& b) { return Eigen::Vector3d(b.min); })
      .def_property_readonly("max", [](const Box& b) { return Eigen::Vector3d(b.max); })
      .def_property_readonly("box_from_cloud", [](const Box& b) { return Eigen::Matrix4d(b.box_from_cloud.matrix()); })
      .def("__repr__", [](const Box& b) {
        return "Box(min=[" + std::to_string(b.min.x()) + ", " + std::to_string(b.min.y()) + ", " +
               std::to_string(b.min.z()) + "], max=[" + std::to_string(b.max.x()) + ", " + std::to_string(b.max.y()) +
               ", " + std::to_string(b.max.z()) + "])";
      });

  m.def("filter_scan", &filterScanPy, py::arg("ranges"), py::arg("angle_min"), py::arg("angle_increment"),
        py::arg("range_min"), py::arg("range_max"), py::arg("boxes"),
        py::arg("removed_value") = std::numeric_limits<float>::quiet_NaN(), py::arg("invert") = false,
        "Replaces by removed_value the ranges of beams whose return lies inside a box (outside every box\n"
        "with invert); beams without a\n"
        "return (NaN, inf, outside [range_min, range_max]) are left as they are. A box with a pose at the\n"
        "scan's end is posed per beam between its two. Returns (ranges float32 array, removed bool array, removed count).");

  m.def("crop", &crop, py::arg("data"), py::arg("fields"), py::arg("width"), py::arg("height"), py::arg("point_step"),
        py::arg("row_step"), py::arg("is_bigendian") = false, py::arg("is_dense") = false,
        py::arg("boxes") = std::vector<Box>{}, py::arg("invert") = false, py::arg("keep_organized") = true,
        py::arg("return_removed") = false, py::arg("ray_origin") = py::none(), py::arg("range_tolerance") = 0.0,
        py::arg("max_shadow") = 0.0, py::arg("min_range") = 0.0, py::arg("divergence") = 0.0,
        py::arg("ray_padding") = 0.0, py::arg("engine") = CropEngine::Native,
        "Removes the finite points inside any box (or, with invert, all others) from a PointCloud2 buffer.\n\n"
        "fields: list of (name, offset, datatype, count) as sensor_msgs/PointField. data is read in place\n"
        "(no copy) with the GIL released. Returns a dict: data (bytes), width, height, row_step, is_dense,\n"
        "removed_count, removed_data (bytes of the removed points, compacted, or None).\n"
        "Organized clouds (height > 1) stay organized with keep_organized: removed points get NaN x, y, z.\n"
        "With ray_origin (the sensor's origin in the cloud's frame) also the ray test (ray_test.hpp) with\n"
        "range_tolerance, max_shadow (0: unlimited), min_range, divergence and ray_padding. engine: the CropEngine that\n"
        "tests the boxes' bounds (CropEngine.PCL: pcl::CropBox).\n"
        "Raises ValueError naming the problem for a malformed cloud or box.");

  m.def("pcl_engine_limits", &pclEngineLimits, "What pcl::CropBox cannot do (~crop_engine pcl), as the log says it.");

  bindNodeSupport(m);
  bindSession(m);
  bindShapePoser(m);
}
