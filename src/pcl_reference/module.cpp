// aabb_body_filter._pcl_reference: pcl::CropBox from Python, for the tests only (not installed).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "python/buffers.hpp"
#include "pcl_reference.hpp"

namespace py = pybind11;
using namespace aabb_body_filter;
using namespace aabb_body_filter::python;

namespace
{
py::array_t<int> pclInside(const py::object& data, const std::vector<FieldTuple>& fields, uint32_t width,
                           uint32_t height, uint32_t point_step, uint32_t row_step, bool is_dense, const Box& box)
{
  const ByteView in(data);
  const CloudLayout layout = makeLayout(fields, width, height, point_step, row_step, false, is_dense);
  const auto cloud = toPclCloud(in.data(), in.size(), layout);
  const std::vector<int> indices = pclInsideIndices(cloud, box);
  return py::array_t<int>(py::ssize_t(indices.size()), indices.data());
}
}  // namespace

PYBIND11_MODULE(_pcl_reference, m)
{
  py::module::import("aabb_body_filter._core");  // registers Box
  m.def("pcl_inside_indices", &pclInside, py::arg("data"), py::arg("fields"), py::arg("width"), py::arg("height"),
        py::arg("point_step"), py::arg("row_step"), py::arg("is_dense"), py::arg("box"),
        "Indices of the points pcl::CropBox<pcl::PCLPointCloud2> finds inside box (a _core.Box).");
}
