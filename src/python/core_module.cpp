// Python bindings of the ROS-free core: aabb_body_filter._core.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <stdexcept>

#include "aabb_body_filter/box_history.hpp"
#include "aabb_body_filter/crop.hpp"
#include "aabb_body_filter/field_range.hpp"
#include "aabb_body_filter/scan_filter.hpp"
#include "buffers.hpp"

namespace py = pybind11;
using namespace aabb_body_filter;
using namespace aabb_body_filter::python;

namespace aabb_body_filter::python
{
void bindSession(py::module& m);  // session_bindings.cpp
}

namespace
{
py::dict crop(const py::object& data, const std::vector<FieldTuple>& fields, uint32_t width, uint32_t height,
              uint32_t point_step, uint32_t row_step, bool is_bigendian, bool is_dense, const std::vector<Box>& boxes,
              bool invert, bool keep_organized, bool return_removed)
{
  const ByteView in(data);
  const CloudLayout layout = makeLayout(fields, width, height, point_step, row_step, is_bigendian, is_dense);
  validateLayout(layout, in.size());  // before allocating anything

  CropBuffers buffers(in.size(), return_removed);
  CropResult r;
  {
    py::gil_scoped_release release;
    r = cropCloud(in.data(), in.size(), layout, boxes, CropOptions{invert, keep_organized}, buffers.out(),
                  buffers.removed());
  }
  return buffers.result(r);
}

py::tuple filterScanPy(const py::array_t<float, py::array::c_style | py::array::forcecast>& ranges, double angle_min,
                       double angle_increment, double range_min, double range_max,
                       const std::vector<ScanBox>& boxes, float removed_value, bool invert)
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

py::object fieldRangePy(const py::object& data, const std::vector<FieldTuple>& fields, uint32_t width,
                        uint32_t height, uint32_t point_step, uint32_t row_step, bool is_bigendian, bool is_dense,
                        const std::string& name)
{
  const ByteView in(data);
  const CloudLayout layout = makeLayout(fields, width, height, point_step, row_step, is_bigendian, is_dense);
  FieldRange r;
  {
    py::gil_scoped_release release;
    r = fieldRange(in.data(), in.size(), layout, name);
  }
  return r.valid ? py::object(py::make_tuple(r.min, r.max)) : py::none();
}

}  // namespace

PYBIND11_MODULE(_core, m)
{
  m.doc() = "ROS-free core of aabb_body_filter: crops PointCloud2 buffers against boxes.";

  py::class_<BoxPart>(m, "BoxPart", "A box inside a Box (a link's): corners in its own frame and part <- box.")
      .def(py::init([](const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Matrix4d& part_from_box) {
             return BoxPart{min, max, makeBox(min, max, part_from_box).box_from_cloud};
           }),
           py::arg("min"), py::arg("max"), py::arg("part_from_box") = Eigen::Matrix4d::Identity())
      .def_property_readonly("min", [](const BoxPart& p) { return Eigen::Vector3d(p.min); })
      .def_property_readonly("max", [](const BoxPart& p) { return Eigen::Vector3d(p.max); })
      .def_property_readonly("part_from_box", [](const BoxPart& p) { return Eigen::Matrix4d(p.part_from_box.matrix()); });

  m.def(
      "bounds_of_parts",
      [](const std::vector<BoxPart>& parts) {
        const auto [lo, hi] = boundsOfParts(parts);
        return py::make_tuple(lo, hi);
      },
      py::arg("parts"), "(min, max) in the box frame bounding the parts exactly.");

  m.def(
      "rotation_quaternions",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& rotations) {
        if (rotations.ndim() != 3 || rotations.shape(1) != 3 || rotations.shape(2) != 3)
          throw py::value_error("rotations must have the shape (N, 3, 3)");
        const py::ssize_t n = rotations.shape(0);
        py::array_t<double> out({n, py::ssize_t(4)});
        const auto r = rotations.unchecked<3>();
        auto q = out.mutable_unchecked<2>();
        for (py::ssize_t i = 0; i < n; ++i)
        {
          Eigen::Matrix3d m;
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
              m(a, b) = r(i, a, b);
          Eigen::Quaterniond e(m);
          e.normalize();
          if (e.w() < 0)
            e.coeffs() = -e.coeffs();
          for (int k = 0; k < 4; ++k)
            q(i, k) = e.coeffs()[k];  // Eigen keeps x, y, z, w
        }
        return out;
      },
      py::arg("rotations"), "Unit quaternions (N, 4) as x, y, z, w (w >= 0) of rotation matrices (N, 3, 3).");

  py::class_<Box>(m, "Box", "An axis-aligned box in its own frame and the transform box <- cloud.")
      .def(py::init([](const Eigen::Vector3d& min, const Eigen::Vector3d& max, const Eigen::Matrix4d& box_from_cloud,
                       const std::vector<BoxPart>& parts) {
             Box box = makeBox(min, max, box_from_cloud);
             box.parts = parts;
             return box;
           }),
           py::arg("min"), py::arg("max"), py::arg("box_from_cloud") = Eigen::Matrix4d::Identity(),
           py::arg("parts") = std::vector<BoxPart>{},
           "min, max: inclusive corners in the box frame (metres). box_from_cloud: 4x4 rigid transform mapping\n"
           "cloud-frame points into the box frame (as pcl::CropBox::setTransform). parts: a point is inside only\n"
           "when inside one of them too. Raises ValueError for non-finite or inverted corners or a non-rigid\n"
           "transform.")
      .def_readonly("parts", &Box::parts)
      .def_property_readonly("min", [](const Box& b) { return Eigen::Vector3d(b.min); })
      .def_property_readonly("max", [](const Box& b) { return Eigen::Vector3d(b.max); })
      .def_property_readonly("box_from_cloud", [](const Box& b) { return Eigen::Matrix4d(b.box_from_cloud.matrix()); })
      .def("__repr__", [](const Box& b) {
        return "Box(min=[" + std::to_string(b.min.x()) + ", " + std::to_string(b.min.y()) + ", " +
               std::to_string(b.min.z()) + "], max=[" + std::to_string(b.max.x()) + ", " + std::to_string(b.max.y()) +
               ", " + std::to_string(b.max.z()) + "])";
      });

  py::class_<StampedBox>(m, "StampedBox", "An AABB as the history keeps it: stamp (ns), frame, corners (m).")
      .def(py::init([](int64_t stamp_ns, std::string frame_id, Eigen::Vector3d min, Eigen::Vector3d max) {
             return StampedBox{stamp_ns, std::move(frame_id), min, max, {}};
           }),
           py::arg("stamp_ns"), py::arg("frame_id"), py::arg("min"), py::arg("max"))
      .def_readonly("stamp_ns", &StampedBox::stamp_ns)
      .def_readonly("frame_id", &StampedBox::frame_id)
      .def_property_readonly("min", [](const StampedBox& b) { return Eigen::Vector3d(b.min); })
      .def_property_readonly("max", [](const StampedBox& b) { return Eigen::Vector3d(b.max); });

  py::class_<BoxHistory>(m, "BoxHistory",
                         "Recent AABBs and the rule choosing those that cover a sweep [start, end]: every box\n"
                         "stamped inside it plus the last one at or before its start (unless older than max_age);\n"
                         "else the first box after it within max_age.")
      .def(py::init<int64_t>(), py::arg("keep_ns"), "keep_ns: how long boxes are kept before the newest, ns.")
      .def("add", &BoxHistory::add, py::arg("box"))
      .def("__len__", &BoxHistory::size)
      .def(
          "select",
          [](const BoxHistory& h, int64_t start_ns, int64_t end_ns, int64_t max_age_ns) {
            const BoxSelection s = h.select(start_ns, end_ns, max_age_ns);
            const char* problem = s.problem == SelectionProblem::NoBox      ? "no_aabb"
                                  : s.problem == SelectionProblem::StaleBox ? "stale_aabb"
                                                                            : nullptr;
            return py::make_tuple(s.boxes, problem ? py::object(py::str(problem)) : py::none());
          },
          py::arg("start_ns"), py::arg("end_ns"), py::arg("max_age_ns"),
          "Returns (boxes, problem): problem is None, 'no_aabb' or 'stale_aabb'.");

  py::class_<ScanBox>(m, "ScanBox",
                      "A box (corners in its frame, m) and box <- scan when the first and the last beam were measured.")
      .def(py::init([](Eigen::Vector3d min, Eigen::Vector3d max, Eigen::Matrix4d first, Eigen::Matrix4d last,
                       const std::vector<BoxPart>& parts) {
             ScanBox b;
             b.min = min;
             b.max = max;
             b.box_from_scan_first = makeBox(min, max, first).box_from_cloud;
             b.box_from_scan_last = makeBox(min, max, last).box_from_cloud;
             b.parts = parts;
             return b;
           }),
           py::arg("min"), py::arg("max"), py::arg("box_from_scan_first") = Eigen::Matrix4d::Identity(),
           py::arg("box_from_scan_last") = Eigen::Matrix4d::Identity(), py::arg("parts") = std::vector<BoxPart>{},
           "Raises ValueError for non-finite or inverted corners or a non-rigid transform.");

  m.def("filter_scan", &filterScanPy, py::arg("ranges"), py::arg("angle_min"), py::arg("angle_increment"),
        py::arg("range_min"), py::arg("range_max"), py::arg("boxes"),
        py::arg("removed_value") = std::numeric_limits<float>::quiet_NaN(), py::arg("invert") = false,
        "Replaces by removed_value the ranges of beams whose return lies inside a box (outside every box\n"
        "with invert); beams without a\n"
        "return (NaN, inf, outside [range_min, range_max]) are left as they are. The transforms of each box\n"
        "are interpolated over the scan. Returns (ranges float32 array, removed bool array, removed count).");

  m.def("crop", &crop, py::arg("data"), py::arg("fields"), py::arg("width"), py::arg("height"), py::arg("point_step"),
        py::arg("row_step"), py::arg("is_bigendian") = false, py::arg("is_dense") = false,
        py::arg("boxes") = std::vector<Box>{}, py::arg("invert") = false, py::arg("keep_organized") = true,
        py::arg("return_removed") = false,
        "Removes the finite points inside any box (or, with invert, all others) from a PointCloud2 buffer.\n\n"
        "fields: list of (name, offset, datatype, count) as sensor_msgs/PointField. data is read in place\n"
        "(no copy) with the GIL released. Returns a dict: data (bytes), width, height, row_step, is_dense,\n"
        "removed_count, removed_data (bytes of the removed points, compacted, or None).\n"
        "Organized clouds (height > 1) stay organized with keep_organized: removed points get NaN x, y, z.\n"
        "Raises ValueError naming the problem for a malformed cloud or box.");

  m.def("field_range", &fieldRangePy, py::arg("data"), py::arg("fields"), py::arg("width"), py::arg("height"),
        py::arg("point_step"), py::arg("row_step"), py::arg("is_bigendian") = false, py::arg("is_dense") = false,
        py::arg("name"),
        "(min, max) of one scalar field over the cloud's finite values, or None when there is none.\n"
        "Raises ValueError for a malformed cloud or a missing or non-scalar field.");


  bindSession(m);
}
