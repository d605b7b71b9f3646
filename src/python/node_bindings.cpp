// Bindings of what every node shares besides the filter session: the modes, the parameter reads and
// their checks, aabb_publisher's configuration and counters, and the adapters' common settings.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <optional>

#include "aabb_body_filter/crop.hpp"
#include "aabb_body_filter/filter_config.hpp"
#include "aabb_body_filter/modes.hpp"
#include "aabb_body_filter/part_shape.hpp"
#include "aabb_body_filter/publisher_config.hpp"
#include "aabb_body_filter/publisher_counters.hpp"
#include "aabb_body_filter/unknown_params.hpp"
#include "aabb_body_filter/time_jump.hpp"
#include "python/param_bindings.hpp"
#include "ros_glue/node_settings.hpp"

namespace aabb_body_filter
{
namespace python
{
namespace
{
// The parameters a node was given, read with the core's checks (ParamReader keeps a reference).
struct GivenParams
{
  ParamMap given;
  ParamReader reader() const { return ParamReader(given); }
};

// Seconds of the steady clock (Python's time.monotonic) as a time point; none: now.
std::chrono::steady_clock::time_point steadyTime(std::optional<double> s)
{
  if (!s)
    return std::chrono::steady_clock::now();
  return std::chrono::steady_clock::time_point(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(*s)));
}

}  // namespace

void bindModes(py::module& m)
{
  bindEnum<Sweep>(m);
  bindEnum<OnMissing>(m);
  bindEnum<ScanRemoved>(m);
  bindEnum<Source>(m);
  bindEnum<Boxes>(m);
  bindEnum<Verdict>(m);
  bindEnum<Reason>(m);
  bindEnum<CropEngine>(m);
  bindEnum<PartShape>(m)
      .def_property_readonly("primitive", &primitiveOf,
                             "Its shape_msgs/SolidPrimitive type number (0: a hull, BodyShape's mesh).")
      .def_static(
          "of_primitive",
          [](uint8_t type) {
            const std::optional<PartShape> shape = shapeOfPrimitive(type);
            if (!shape)
              throw py::value_error("shape type " + std::to_string(type) + " is no PartShape");
            return *shape;
          },
          py::arg("type"), "The kind of a shape_msgs/SolidPrimitive type number (0: a hull).");
  py::enum_<ParamKind>(m, "ParamKind")
      .value("BOOL", ParamKind::Bool)
      .value("INT", ParamKind::Int)
      .value("DOUBLE", ParamKind::Double)
      .value("STRING", ParamKind::String)
      .value("CHOICE", ParamKind::Choice)
      .value("DOUBLES", ParamKind::Doubles)
      .value("STRINGS", ParamKind::Strings)
      .value("NUMBER_MAP", ParamKind::NumberMap);
}

void bindNodeSupport(py::module& m)
{
  m.attr("TF_CACHE_SECONDS") = kTfCacheSeconds;
  m.attr("DIAGNOSTICS_PERIOD") = kDiagnosticsPeriod;
  m.attr("AABB_QUEUE") = kAabbQueue;
  m.attr("AABB_COLOR") = py::make_tuple(kAabbRgb[0] / 255.0, kAabbRgb[1] / 255.0, kAabbRgb[2] / 255.0, kAabbAlpha);


  py::class_<GivenParams>(m, "ParamReader",
                          "Typed reads of a node's parameters {name: value} with the checks every node uses: each\n"
                          "returns the fallback when the name is absent and raises ValueError with one line naming\n"
                          "the parameter, its value and what is expected for a wrong type or range.")
      .def(py::init([](const py::dict& given) { return GivenParams{toParams(given)}; }), py::arg("params"))
      .def(
          "boolean", [](const GivenParams& g, const std::string& name, bool fallback) {
            return g.reader().boolean(name, fallback);
          },
          py::arg("name"), py::arg("fallback"))
      .def(
          "integer",
          [](const GivenParams& g, const std::string& name, int64_t fallback, int64_t lo, int64_t hi) {
            return g.reader().integer(name, fallback, lo, hi);
          },
          py::arg("name"), py::arg("fallback"), py::arg("lo"), py::arg("hi"))
      .def(
          "number",
          [](const GivenParams& g, const std::string& name, double fallback, double lo, double hi,
             const std::string& unit) { return g.reader().number(name, fallback, lo, hi, unit); },
          py::arg("name"), py::arg("fallback"), py::arg("lo"), py::arg("hi"), py::arg("unit") = "")
      .def(
          "text",
          [](const GivenParams& g, const std::string& name, const std::string& fallback, bool allow_empty) {
            return g.reader().text(name, fallback, allow_empty);
          },
          py::arg("name"), py::arg("fallback"), py::arg("allow_empty") = true)
      .def(
          "choice",
          [](const GivenParams& g, const std::string& name, const std::string& fallback,
             const std::vector<std::string>& choices) { return g.reader().choice(name, fallback, choices); },
          py::arg("name"), py::arg("fallback"), py::arg("choices"))
      .def(
          "texts",
          [](const GivenParams& g, const std::string& name, const std::vector<std::string>& fallback) {
            return g.reader().texts(name, fallback);
          },
          py::arg("name"), py::arg("fallback"));

  bindConfig<PublisherConfig>(m, "PublisherConfig", "aabb_publisher's parameters, checked.");
  bindTuning<PublisherConfig>(m, "PublisherTuning");

  py::class_<PublisherCounters>(m, "PublisherCounters", "aabb_publisher's counters and its diagnostics over a recent window.")
      .def(py::init([](double rate_hz, double window_s, std::optional<double> start_s) {
             return PublisherCounters(rate_hz, window_s, steadyTime(start_s));
           }),
           py::arg("rate_hz"), py::arg("window_s") = 5.0, py::arg("start_s") = py::none())
      .def("turn", &PublisherCounters::turn, py::arg("seconds"))
      .def("published", &PublisherCounters::published, py::arg("cpu_seconds"), py::arg("state_age_s"))
      .def("missing", &PublisherCounters::missing, py::arg("frames"))
      .def("time_jumped_back", &PublisherCounters::timeJumpedBack)
      .def("transforms_ahead", &PublisherCounters::transformsAhead, py::arg("count"))
      .def("dropped_for_slow_subscriber", &PublisherCounters::droppedForSlowSubscriber)
      .def(
          "report",
          [](PublisherCounters& c, std::optional<double> now_s) { return reportTuple(c.report(steadyTime(now_s))); },
          py::arg("now_s") = py::none(), "(level, summary, [(key, value)]) at a steady-clock time in s (default: now).");

  m.def("unknown_parameters", &unknownParameters, py::arg("known"), py::arg("given"),
        "Each name of given that known lacks, as '~name', with ' (did you mean ~other?)' for a typo.");
  m.def("unknown_parameters_line", &unknownParametersLine, py::arg("unknown"),
        "The line to log for unknown_parameters' answer ('' for none).");
  m.def("transforms_ahead_warning", &transformsAheadWarning, py::arg("node"), py::arg("count"),
        py::arg("max_clock_skew_s"), "The warning of a node whose tf left out transforms stamped beyond ~max_clock_skew.");

}

}  // namespace python
}  // namespace aabb_body_filter
