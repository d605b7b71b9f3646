// One declaration per parameter. A configuration is a struct with a table of ParamSpec rows (name,
// member, type, default = the member's initial value, range or choices, unit, tunable, doc); from
// the table follow reading and checking, the names, the tunable names, the values as the parameter
// server or dynamic_reconfigure hold them, the start-up log line and the bindings' properties.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "aabb_body_filter/modes.hpp"
#include "aabb_body_filter/params.hpp"

namespace aabb_body_filter
{
enum class ParamKind
{
  Bool,
  Int,
  Double,
  String,
  Choice,     // an enum, a string at the ROS edge
  Doubles,    // a list of `count` numbers
  Strings,    // a list of non-empty strings
  NumberMap,  // {name: number}
};

enum class Tunable : bool
{
  No = false,
  Yes = true,  // may change while the node runs (dynamic_reconfigure)
};

template <typename Config>
struct ParamSpec
{
  std::string name;
  ParamKind kind = ParamKind::Bool;
  std::string unit;  // "s", "m", "Hz" or none
  double lo = 0, hi = 0;             // Int, Double, Doubles, NumberMap
  std::size_t count = 0;             // Doubles
  std::vector<std::string> choices;  // Choice
  std::string enum_type;             // Choice: EnumNames<E>::type
  bool tunable = false;
  std::string doc;
  // Reads the parameter from the reader into the config, checked; absent, the config keeps its value.
  std::function<void(const ParamReader&, Config&)> read;
  // The config's value as the parameter server holds it.
  std::function<ParamValue(const Config&)> value;
  // Choice: the enum's value as an integer.
  std::function<int(const Config&)> enum_value;
};

template <typename Config>
using ParamTable = std::vector<ParamSpec<Config>>;

namespace param_rows
{
template <typename C>
ParamSpec<C> row(std::string name, ParamKind kind, Tunable tunable, std::string doc)
{
  ParamSpec<C> s;
  s.name = std::move(name);
  s.kind = kind;
  s.tunable = tunable == Tunable::Yes;
  s.doc = std::move(doc);
  return s;
}

inline ParamValue listOf(const std::vector<double>& v)
{
  std::vector<ParamValue> items;
  for (double d : v)
    items.push_back(ParamValue::of(d));
  return ParamValue::list(std::move(items));
}

inline ParamValue listOf(const std::vector<std::string>& v)
{
  std::vector<ParamValue> items;
  for (const std::string& s : v)
    items.push_back(ParamValue::of(s));
  return ParamValue::list(std::move(items));
}
}  // namespace param_rows

template <typename C>
ParamSpec<C> boolParam(std::string name, bool C::*m, Tunable tunable, std::string doc)
{
  auto s = param_rows::row<C>(std::move(name), ParamKind::Bool, tunable, std::move(doc));
  s.read = [n = s.name, m](const ParamReader& p, C& c) { c.*m = p.boolean(n, c.*m); };
  s.value = [m](const C& c) { return ParamValue::of(c.*m); };
  return s;
}

template <typename C>
ParamSpec<C> integerParam(std::string name, int C::*m, int lo, int hi, Tunable tunable, std::string doc)
{
  auto s = param_rows::row<C>(std::move(name), ParamKind::Int, tunable, std::move(doc));
  s.lo = lo;
  s.hi = hi;
  s.read = [n = s.name, m, lo, hi](const ParamReader& p, C& c) { c.*m = int(p.integer(n, c.*m, lo, hi)); };
  s.value = [m](const C& c) { return ParamValue::of(int64_t(c.*m)); };
  return s;
}

template <typename C>
ParamSpec<C> numberParam(std::string name, double C::*m, double lo, double hi, std::string unit, Tunable tunable,
                         std::string doc)
{
  auto s = param_rows::row<C>(std::move(name), ParamKind::Double, tunable, std::move(doc));
  s.lo = lo;
  s.hi = hi;
  s.unit = unit;
  s.read = [n = s.name, m, lo, hi, unit](const ParamReader& p, C& c) { c.*m = p.number(n, c.*m, lo, hi, unit); };
  s.value = [m](const C& c) { return ParamValue::of(c.*m); };
  return s;
}

enum class Empty : bool
{
  Refused = false,
  Allowed = true,
};

template <typename C>
ParamSpec<C> textParam(std::string name, std::string C::*m, Empty empty, Tunable tunable, std::string doc)
{
  auto s = param_rows::row<C>(std::move(name), ParamKind::String, tunable, std::move(doc));
  const bool allow = empty == Empty::Allowed;
  s.lo = allow ? 0 : 1;  // the shortest length
  s.read = [n = s.name, m, allow](const ParamReader& p, C& c) { c.*m = p.text(n, c.*m, allow); };
  s.value = [m](const C& c) { return ParamValue::of(c.*m); };
  return s;
}

template <typename C, typename E>
ParamSpec<C> choiceParam(std::string name, E C::*m, Tunable tunable, std::string doc)
{
  auto s = param_rows::row<C>(std::move(name), ParamKind::Choice, tunable, std::move(doc));
  s.choices = namesOf<E>();
  s.enum_type = EnumNames<E>::type;
  s.read = [n = s.name, m, choices = s.choices](const ParamReader& p, C& c) {
    c.*m = *enumNamed<E>(p.choice(n, nameOf(c.*m), choices));
  };
  s.value = [m](const C& c) { return ParamValue::of(std::string(nameOf(c.*m))); };
  s.enum_value = [m](const C& c) { return int(c.*m); };
  return s;
}

template <typename C>
ParamSpec<C> numbersParam(std::string name, std::vector<double> C::*m, std::size_t count, double lo, double hi,
                          std::string unit, Tunable tunable, std::string doc)
{
  auto s = param_rows::row<C>(std::move(name), ParamKind::Doubles, tunable, std::move(doc));
  s.count = count;
  s.lo = lo;
  s.hi = hi;
  s.unit = unit;
  s.read = [n = s.name, m, count, lo, hi, unit](const ParamReader& p, C& c) {
    c.*m = p.numbers(n, c.*m, count, lo, hi, unit);
  };
  s.value = [m](const C& c) { return param_rows::listOf(c.*m); };
  return s;
}

template <typename C>
ParamSpec<C> textsParam(std::string name, std::vector<std::string> C::*m, Tunable tunable, std::string doc)
{
  auto s = param_rows::row<C>(std::move(name), ParamKind::Strings, tunable, std::move(doc));
  s.read = [n = s.name, m](const ParamReader& p, C& c) { c.*m = p.texts(n, c.*m); };
  s.value = [m](const C& c) { return param_rows::listOf(c.*m); };
  return s;
}

template <typename C>
ParamSpec<C> numberMapParam(std::string name, std::map<std::string, double> C::*m, double lo, double hi,
                            std::string unit, Tunable tunable, std::string doc)
{
  auto s = param_rows::row<C>(std::move(name), ParamKind::NumberMap, tunable, std::move(doc));
  s.lo = lo;
  s.hi = hi;
  s.unit = unit;
  s.read = [n = s.name, m, lo, hi, unit](const ParamReader& p, C& c) { c.*m = p.numberMap(n, c.*m, lo, hi, unit); };
  s.value = [m](const C& c) {
    std::map<std::string, ParamValue> entries;
    for (const auto& [key, v] : c.*m)
      entries[key] = ParamValue::of(v);
    return ParamValue::dict(std::move(entries));
  };
  return s;
}

// The axes dynamic_reconfigure gives a list of three numbers, one slider each: name_x, name_y, name_z.
constexpr const char* kReconfigureAxes[] = {"_x", "_y", "_z"};

// What every configuration does with its table. Config derives from Configuration<Config> and
// defines `static const ParamTable<Config>& table()`; it may hide `static void check(const Config&)`
// for rules between parameters (throwing ParamError).
template <typename Config>
struct Configuration
{
  static void check(const Config&) {}

  // Throws ParamError naming the first parameter of the wrong type or out of range.
  static Config fromParams(const ParamMap& given)
  {
    Config c = readInto(Config(), given, readAll);
    Config::check(c);
    return c;
  }

  // This configuration with `changes` applied, by the same checks; only tunableNames() may change.
  Config retuned(const ParamMap& changes) const
  {
    const std::vector<std::string> tunable = tunableNames();
    Config c = readInto(self(), changes, readAll, &tunable);
    Config::check(c);
    return c;
  }

  static std::vector<std::string> parameterNames()
  {
    std::vector<std::string> names;
    for (const auto& spec : Config::table())
      names.push_back(spec.name);
    return names;
  }

  // Every name a node of this configuration may find among its private parameters: the table's,
  // and dynamic_reconfigure's axes of a list of three (name_x, name_y, name_z), which it writes back.
  static std::vector<std::string> knownNames()
  {
    std::vector<std::string> names;
    for (const auto& spec : Config::table())
    {
      names.push_back(spec.name);
      if (spec.tunable && spec.kind == ParamKind::Doubles && spec.count == 3)
        for (const char* axis : kReconfigureAxes)
          names.push_back(spec.name + axis);
    }
    return names;
  }

  static std::vector<std::string> tunableNames()
  {
    std::vector<std::string> names;
    for (const auto& spec : Config::table())
      if (spec.tunable)
        names.push_back(spec.name);
    return names;
  }

  // Every parameter as the server would hold it.
  ParamMap values() const
  {
    ParamMap v;
    for (const auto& spec : Config::table())
      v[spec.name] = spec.value(self());
    return v;
  }

  // The tunable parameters as dynamic_reconfigure holds them (a list of 3 numbers as name_x, _y, _z).
  ParamMap reconfigureValues() const
  {
    ParamMap v;
    for (const auto& spec : Config::table())
    {
      if (!spec.tunable)
        continue;
      const ParamValue value = spec.value(self());
      if (spec.kind == ParamKind::Doubles && spec.count == 3)
        for (std::size_t i = 0; i < 3; ++i)
          v[spec.name + kReconfigureAxes[i]] = value.items[i];
      else
        v[spec.name] = value;
    }
    return v;
  }

  // The changes a dynamic_reconfigure request asks for, as retuned() takes them: the tunable
  // parameters found in `requested` (names as reconfigureValues()), the others ignored.
  static ParamMap fromReconfigure(const ParamMap& requested)
  {
    ParamMap changes;
    for (const auto& spec : Config::table())
    {
      if (!spec.tunable)
        continue;
      if (spec.kind == ParamKind::Doubles && spec.count == 3)
      {
        std::vector<ParamValue> items;
        for (const char* axis : kReconfigureAxes)
        {
          const auto it = requested.find(spec.name + axis);
          if (it != requested.end())
            items.push_back(it->second);
        }
        if (items.size() == 3)
          changes[spec.name] = ParamValue::list(std::move(items));
      }
      else if (const auto it = requested.find(spec.name); it != requested.end())
        changes[spec.name] = it->second;
    }
    return changes;
  }

  // One line with every value and its unit, for the start-up log.
  std::string describe() const
  {
    std::string line;
    for (const auto& spec : Config::table())
    {
      line += (line.empty() ? "" : ", ") + spec.name + " " + spec.value(self()).logged();
      if (!spec.unit.empty())
        line += " " + spec.unit;
    }
    return line;
  }

private:
  static void readAll(const ParamReader& p, Config& c)
  {
    for (const auto& spec : Config::table())
      spec.read(p, c);
  }

  const Config& self() const { return static_cast<const Config&>(*this); }
};

}  // namespace aabb_body_filter
