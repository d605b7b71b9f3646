// aabb_body_filter._core_testing: what only the Python tests need of the core (never installed).
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "aabb_body_filter/box.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core_testing, m)
{
  m.doc() = "Helpers of the Python tests of aabb_body_filter._core.";
  py::module::import("aabb_body_filter._core");  // BoxPart's binding
  m.def(
      "bounds_of_parts",
      [](const std::vector<aabb_body_filter::BoxPart>& parts) {
        const auto [lo, hi] = aabb_body_filter::boundsOfParts(parts);
        return py::make_tuple(lo, hi);
      },
      py::arg("parts"), "(min, max) in the box frame bounding the parts exactly, for a Box of parts.");
}
