// Parameters between Python and the core: values as rospy.get_param gives them, the enums, and a
// configuration's class made from its table (every parameter a property, no name written here).
#pragma once

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cctype>
#include <cstring>
#include <string>

#include "aabb_body_filter/diagnostic_report.hpp"
#include "aabb_body_filter/modes.hpp"
#include "aabb_body_filter/param_table.hpp"
#include "aabb_body_filter/params.hpp"
#include "aabb_body_filter/tuning.hpp"

namespace aabb_body_filter
{
namespace python
{
namespace py = pybind11;

// A Python value as the parameter server would hold it (rospy.get_param's result).
ParamValue toParam(const py::handle& v);
ParamMap toParams(const py::dict& given);
// A value as rospy would give it: bool, int, float, str, list or dict.
py::object toPython(const ParamValue& v);
py::dict toPython(const ParamMap& values);

// A Python enum of E, its members named as at the ROS edge, upper-cased ("no_aabb" -> NO_AABB,
// "" -> NONE); str(member.name.lower()) is that name again.
// A DiagnosticReport as Python gets it: (level, summary, [(key, value)]).
inline py::tuple reportTuple(const DiagnosticReport& r) { return py::make_tuple(r.level, r.summary, r.values); }

template <typename E>
py::enum_<E> bindEnum(py::module& m)
{
  py::enum_<E> e(m, EnumNames<E>::type);
  for (const auto& [value, name] : EnumNames<E>::values)
  {
    std::string upper = *name ? name : "none";
    for (char& c : upper)
      c = char(std::toupper(static_cast<unsigned char>(c)));
    e.value(strdup(upper.c_str()), value);  // pybind11 keeps the pointer
  }
  return e;
}

// Config's class: from_params, retuned, describe, the names, the values as the parameter server and
// dynamic_reconfigure hold them, the table itself (for the docs and their checks), and one property
// per parameter (an enum member for a choice; for a duration in s, also name_ns in integer ns).
template <typename Config>
py::class_<Config> bindConfig(py::module& m, const char* name, const char* doc)
{
  py::class_<Config> c(m, name, doc);
  c.def_static(
       "from_params", [](const py::dict& given) { return Config::fromParams(toParams(given)); }, py::arg("params"),
       "From {name: value} as rospy.get_param gives them (without '~'); absent names take their default.\n"
       "Raises ValueError with one line naming the parameter, its value and what is expected.")
      .def(
          "retuned", [](const Config& config, const py::dict& changes) { return config.retuned(toParams(changes)); },
          py::arg("changes"), "This configuration with the tunable parameters in changes set, checked as at start.")
      .def_static("parameter_names", &Config::parameterNames)
      .def_static("tunable_names", &Config::tunableNames)
      .def_static("known_names", &Config::knownNames,
                  "The parameter names, with dynamic_reconfigure's name_x, name_y, name_z of a list of three.")
      .def("describe", &Config::describe, "One line with every value and its unit, for the start-up log.")
      .def(
          "values", [](const Config& config) { return toPython(config.values()); },
          "{name: value} as the parameter server holds them.")
      .def(
          "reconfigure_values", [](const Config& config) { return toPython(config.reconfigureValues()); },
          "The tunable parameters as the .cfg names them (a list of 3 numbers as name_x, name_y, name_z).")
      .def_static(
          "from_reconfigure", [](const py::dict& requested) { return toPython(Config::fromReconfigure(toParams(requested))); },
          py::arg("requested"), "The changes a dynamic_reconfigure request asks for, as retuned() takes them.")
      .def_static(
          "table",
          []() {
            py::list rows;
            const Config defaults;
            for (const auto& spec : Config::table())
            {
              py::dict row;
              row["name"] = spec.name;
              row["kind"] = int(spec.kind);
              row["unit"] = spec.unit;
              row["lo"] = spec.lo;
              row["hi"] = spec.hi;
              row["count"] = spec.count;
              row["choices"] = spec.choices;
              row["tunable"] = spec.tunable;
              row["doc"] = spec.doc;
              row["default"] = toPython(spec.value(defaults));
              rows.append(row);
            }
            return rows;
          },
          "The parameters' declarations: name, kind (ParamKind), unit, lo, hi, count, choices, tunable, doc, default.");
  for (const ParamSpec<Config>& spec : Config::table())
  {
    const ParamSpec<Config>* row = &spec;  // the table lives as long as the program
    if (spec.kind == ParamKind::Choice)
    {
      const py::object type = m.attr(spec.enum_type.c_str());
      c.def_property_readonly(spec.name.c_str(), [row, type](const Config& config) {
        return type(row->enum_value(config));
      });
      continue;
    }
    c.def_property_readonly(spec.name.c_str(), [row](const Config& config) { return toPython(row->value(config)); });
    if (spec.kind == ParamKind::Double && spec.unit == "s")
      c.def_property_readonly(strdup((spec.name + "_ns").c_str()), [row](const Config& config) {
        return int64_t(row->value(config).number * 1e9);
      });
  }
  return c;
}

// A ReconfigureAnswer as Python sees it: (values in force, line to log or '', refused).
inline py::tuple answerTuple(const ReconfigureAnswer& a) { return py::make_tuple(toPython(a.values), a.log, a.refused); }

// Tuning<Config> as `name`: the configuration in force and dynamic_reconfigure's calls.
template <typename Config>
void bindTuning(py::module& m, const char* name)
{
  py::class_<Tuning<Config>>(m, name, "A node's configuration while it runs, changed by dynamic_reconfigure.")
      .def(py::init<const Config&>(), py::arg("config"))
      .def_property_readonly("config", [](const Tuning<Config>& t) { return *t.current(); })
      .def(
          "reconfigure",
          [](Tuning<Config>& t, const py::dict& requested) { return answerTuple(t.reconfigure(toParams(requested))); },
          py::arg("requested"),
          "One dynamic_reconfigure call ({name: value} as the .cfg names them): the first only reads. Returns\n"
          "(the values in force, a line to log or '', whether the request was refused).");
}

}  // namespace python
}  // namespace aabb_body_filter
