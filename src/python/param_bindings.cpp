#include "python/param_bindings.hpp"

namespace aabb_body_filter
{
namespace python
{
ParamValue toParam(const py::handle& v)
{
  if (py::isinstance<py::bool_>(v))
    return ParamValue::of(v.cast<bool>());
  if (py::isinstance<py::int_>(v))
  {
    try
    {
      return ParamValue::of(v.cast<int64_t>());
    }
    catch (const py::cast_error&)
    {
      return ParamValue{};
    }
  }
  if (py::isinstance<py::float_>(v))
    return ParamValue::of(v.cast<double>());
  if (py::isinstance<py::str>(v))
    return ParamValue::of(v.cast<std::string>());
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v))
  {
    std::vector<ParamValue> items;
    for (const py::handle& item : v)
      items.push_back(toParam(item));
    return ParamValue::list(std::move(items));
  }
  if (py::isinstance<py::dict>(v))
  {
    std::map<std::string, ParamValue> entries;
    for (const auto& item : v.cast<py::dict>())
      entries[py::str(item.first).cast<std::string>()] = toParam(item.second);
    return ParamValue::dict(std::move(entries));
  }
  return ParamValue{};
}

ParamMap toParams(const py::dict& given)
{
  ParamMap params;
  for (const auto& item : given)
    params[py::str(item.first).cast<std::string>()] = toParam(item.second);
  return params;
}

py::object toPython(const ParamValue& v)
{
  switch (v.type)
  {
    case ParamValue::Type::Bool: return py::bool_(v.boolean);
    case ParamValue::Type::Int: return py::int_(v.integer);
    case ParamValue::Type::Double: return py::float_(v.number);
    case ParamValue::Type::String: return py::str(v.text);
    case ParamValue::Type::List:
    {
      py::list items;
      for (const ParamValue& item : v.items)
        items.append(toPython(item));
      return std::move(items);
    }
    case ParamValue::Type::Dict: return toPython(v.entries);
    case ParamValue::Type::Other: break;
  }
  return py::none();
}

py::dict toPython(const ParamMap& values)
{
  py::dict d;
  for (const auto& [key, value] : values)
    d[py::str(key)] = toPython(value);
  return d;
}

}  // namespace python
}  // namespace aabb_body_filter
