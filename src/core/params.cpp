#include "aabb_body_filter/params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "aabb_body_filter/text_format.hpp"

namespace aabb_body_filter
{
namespace
{
// The shortest text that reads back as the same double, as Python's repr writes it (plain
// digits between 1e-4 and 1e16), YAML-style for the special values.
std::string formatNumber(double v)
{
  if (std::isnan(v))
    return ".nan";
  if (std::isinf(v))
    return v > 0 ? ".inf" : "-.inf";
  const bool plain = v == 0 || (std::abs(v) >= 1e-4 && std::abs(v) < 1e16);
  char text[64];
  for (int digits = plain ? 0 : 1; digits <= 17; ++digits)
  {
    std::snprintf(text, sizeof text, plain ? "%.*f" : "%.*g", digits, v);
    if (std::strtod(text, nullptr) == v)
      break;
  }
  std::string s = text;
  if (s.find_first_of(".e") == std::string::npos)
    s += ".0";
  return s;
}

std::string interval(double lo, double hi, const std::string& unit)
{
  const std::string suffix = unit.empty() ? "" : " " + unit;
  if (std::isinf(hi))
    return ">= " + formatNumber(lo) + suffix;
  return "in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]" + suffix;
}

// The value of an integer or double within [lo, hi], or false.
bool numberIn(const ParamValue& v, double lo, double hi, double& out)
{
  if (v.type != ParamValue::Type::Int && v.type != ParamValue::Type::Double)
    return false;
  out = v.type == ParamValue::Type::Int ? double(v.integer) : v.number;
  return std::isfinite(out) && out >= lo && out <= hi;
}
}  // namespace

ParamValue ParamValue::of(bool v)
{
  ParamValue p;
  p.type = Type::Bool;
  p.boolean = v;
  return p;
}

ParamValue ParamValue::of(int64_t v)
{
  ParamValue p;
  p.type = Type::Int;
  p.integer = v;
  return p;
}

ParamValue ParamValue::of(double v)
{
  ParamValue p;
  p.type = Type::Double;
  p.number = v;
  return p;
}

ParamValue ParamValue::of(const std::string& v)
{
  ParamValue p;
  p.type = Type::String;
  p.text = v;
  return p;
}

ParamValue ParamValue::list(std::vector<ParamValue> items)
{
  ParamValue p;
  p.type = Type::List;
  p.items = std::move(items);
  return p;
}

ParamValue ParamValue::dict(std::map<std::string, ParamValue> entries)
{
  ParamValue p;
  p.type = Type::Dict;
  p.entries = std::move(entries);
  return p;
}

namespace
{
// As the start-up log shows a number: to the millimetre (or millisecond) when that is exact, else in full.
std::string loggedNumber(double v)
{
  const std::string short_form = fixed(v);
  return std::strtod(short_form.c_str(), nullptr) == v ? short_form : formatNumber(v);
}

// The one walk over a value: as YAML reads it back (repr) or as the log shows it (strings bare).
std::string written(const ParamValue& v, bool logged)
{
  switch (v.type)
  {
    case ParamValue::Type::Bool: return v.boolean ? "true" : "false";
    case ParamValue::Type::Int: return std::to_string(v.integer);
    case ParamValue::Type::Double: return logged ? loggedNumber(v.number) : formatNumber(v.number);
    case ParamValue::Type::String: return logged && !v.text.empty() ? v.text : "'" + v.text + "'";
    case ParamValue::Type::List:
    {
      std::string s = "[";
      for (std::size_t i = 0; i < v.items.size(); ++i)
        s += (i ? ", " : "") + written(v.items[i], logged);
      return s + "]";
    }
    case ParamValue::Type::Dict:
    {
      std::string s = "{";
      for (const auto& [key, value] : v.entries)
        s += (s.size() > 1 ? ", " : "") + key + ": " + written(value, logged);
      return s + "}";
    }
    case ParamValue::Type::Other: break;
  }
  return "(a value of an unsupported type)";
}
}  // namespace

std::string ParamValue::repr() const { return written(*this, false); }

std::string ParamValue::logged() const { return written(*this, true); }

std::string ParamValue::typeName() const
{
  switch (type)
  {
    case Type::Bool: return "a bool";
    case Type::Int: return "an integer";
    case Type::Double: return "a double";
    case Type::String: return "a string";
    case Type::List: return "a list";
    case Type::Dict: return "a dict";
    case Type::Other: break;
  }
  return "an unsupported type";
}

void rejectParam(const std::string& name, const ParamValue& value, const std::string& expected)
{
  throw ParamError("~" + name + ": got " + value.repr() + " (" + value.typeName() + "); expected " + expected);
}

void rejectUntunable(const ParamMap& changes, const std::vector<std::string>& tunable)
{
  for (const auto& [name, value] : changes)
    if (std::find(tunable.begin(), tunable.end(), name) == tunable.end())
    {
      std::string names;
      for (const std::string& t : tunable)
        names += (names.empty() ? "" : ", ") + t;
      rejectParam(name, value, "no change while the node runs (tunable: " + names + ")");
    }
}

const ParamValue* ParamReader::find(const std::string& name) const
{
  const auto it = given_.find(name);
  return it == given_.end() ? nullptr : &it->second;
}

bool ParamReader::boolean(const std::string& name, bool fallback) const
{
  const ParamValue* v = find(name);
  if (!v)
    return fallback;
  if (v->type != ParamValue::Type::Bool)
    rejectParam(name, *v, "true or false (a bool)");
  return v->boolean;
}

int64_t ParamReader::integer(const std::string& name, int64_t fallback, int64_t lo, int64_t hi) const
{
  const ParamValue* v = find(name);
  if (!v)
    return fallback;
  if (v->type != ParamValue::Type::Int || v->integer < lo || v->integer > hi)
    rejectParam(name, *v, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v->integer;
}

double ParamReader::number(const std::string& name, double fallback, double lo, double hi,
                           const std::string& unit) const
{
  const ParamValue* v = find(name);
  double d = fallback;
  if (v && !numberIn(*v, lo, hi, d))
    rejectParam(name, *v, "a number " + interval(lo, hi, unit));
  return d;
}

std::string ParamReader::text(const std::string& name, const std::string& fallback, bool allow_empty) const
{
  const ParamValue* v = find(name);
  if (!v)
    return fallback;
  if (v->type != ParamValue::Type::String || (!allow_empty && v->text.empty()))
    rejectParam(name, *v, allow_empty ? "a string" : "a non-empty string");
  return v->text;
}

std::string ParamReader::choice(const std::string& name, const std::string& fallback,
                                const std::vector<std::string>& choices) const
{
  const ParamValue* v = find(name);
  if (!v)
    return fallback;
  for (const std::string& c : choices)
    if (v->type == ParamValue::Type::String && v->text == c)
      return c;
  std::string expected = "one of";
  for (std::size_t i = 0; i < choices.size(); ++i)
    expected += (i ? ", '" : " '") + choices[i] + "'";
  rejectParam(name, *v, expected);
}

std::vector<double> ParamReader::numbers(const std::string& name, const std::vector<double>& fallback,
                                         std::size_t count, double lo, double hi, const std::string& unit) const
{
  const ParamValue* v = find(name);
  if (!v)
    return fallback;
  const std::string expected = "a list of " + std::to_string(count) + " numbers " + interval(lo, hi, unit);
  if (v->type != ParamValue::Type::List || v->items.size() != count)
    rejectParam(name, *v, expected);
  std::vector<double> out;
  for (const ParamValue& item : v->items)
  {
    double d;
    if (!numberIn(item, lo, hi, d))
      rejectParam(name, *v, expected);
    out.push_back(d);
  }
  return out;
}

std::vector<std::string> ParamReader::texts(const std::string& name, const std::vector<std::string>& fallback) const
{
  const ParamValue* v = find(name);
  if (!v)
    return fallback;
  if (v->type != ParamValue::Type::List)
    rejectParam(name, *v, "a list of non-empty strings");
  std::vector<std::string> out;
  for (const ParamValue& item : v->items)
  {
    if (item.type != ParamValue::Type::String || item.text.empty())
      rejectParam(name, *v, "a list of non-empty strings");
    out.push_back(item.text);
  }
  return out;
}

std::map<std::string, double> ParamReader::numberMap(const std::string& name,
                                                     const std::map<std::string, double>& fallback, double lo,
                                                     double hi, const std::string& unit) const
{
  const ParamValue* v = find(name);
  if (!v)
    return fallback;
  const std::string expected = "a dict of names to numbers " + interval(lo, hi, unit);
  if (v->type != ParamValue::Type::Dict)
    rejectParam(name, *v, expected);
  std::map<std::string, double> out;
  for (const auto& [key, item] : v->entries)
    if (!numberIn(item, lo, hi, out[key]))
      rejectParam(name, *v, expected);
  return out;
}

}  // namespace aabb_body_filter
