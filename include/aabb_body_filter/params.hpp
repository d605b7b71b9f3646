// Node parameters as the ROS parameter server holds them (XML-RPC types), and typed reads that
// reject a wrong type or an out-of-range value with one line naming the parameter, the value and
// what is expected. Shared by every node so that each parameter is checked by one rule.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace aabb_body_filter
{
struct ParamValue
{
  enum class Type
  {
    Bool,
    Int,
    Double,
    String,
    List,
    Dict,
    Other,  // anything else the server can hold (a date, binary data)
  };
  Type type = Type::Other;
  bool boolean = false;
  int64_t integer = 0;
  double number = 0;
  std::string text;
  std::vector<ParamValue> items;                 // List
  std::map<std::string, ParamValue> entries;     // Dict

  static ParamValue of(bool v);
  static ParamValue of(int64_t v);
  static ParamValue of(double v);
  static ParamValue of(const std::string& v);
  static ParamValue list(std::vector<ParamValue> items);
  static ParamValue dict(std::map<std::string, ParamValue> entries);

  // As YAML would write it: true, 3, 2.7, 'false', [1, 2], {a: 1}.
  std::string repr() const;
  // As the start-up log shows it: numbers to the millimetre when that is exact, strings bare.
  std::string logged() const;
  // "a bool", "an integer", "a double", "a string", "a list", "a dict".
  std::string typeName() const;
};

using ParamMap = std::map<std::string, ParamValue>;

// A parameter that cannot be used; what() is the whole line to log.
class ParamError : public std::invalid_argument
{
public:
  using std::invalid_argument::invalid_argument;
};

// Reads the parameters a node was given; each read returns the default when the name is absent
// and throws ParamError when the value has the wrong type or is out of range. An integer is
// accepted where a double is expected (YAML writes 1 for 1.0); nothing else is converted.
class ParamReader
{
public:
  explicit ParamReader(const ParamMap& given) : given_(given) {}

  bool boolean(const std::string& name, bool fallback) const;
  int64_t integer(const std::string& name, int64_t fallback, int64_t lo, int64_t hi) const;
  // A finite double in [lo, hi]; `unit` is named in the error ("s", "m", "Hz").
  double number(const std::string& name, double fallback, double lo, double hi, const std::string& unit) const;
  std::string text(const std::string& name, const std::string& fallback, bool allow_empty = true) const;
  std::string choice(const std::string& name, const std::string& fallback,
                     const std::vector<std::string>& choices) const;
  std::vector<double> numbers(const std::string& name, const std::vector<double>& fallback, std::size_t count,
                              double lo, double hi, const std::string& unit) const;
  std::vector<std::string> texts(const std::string& name, const std::vector<std::string>& fallback) const;
  std::map<std::string, double> numberMap(const std::string& name, const std::map<std::string, double>& fallback,
                                          double lo, double hi, const std::string& unit) const;

private:
  const ParamValue* find(const std::string& name) const;
  const ParamMap& given_;
};

// "~name: got 2.7 (a double); expected an integer in [1, 100]"
[[noreturn]] void rejectParam(const std::string& name, const ParamValue& value, const std::string& expected);

// Rejects the first parameter in `changes` that is not one of `tunable` (set only at start-up).
void rejectUntunable(const ParamMap& changes, const std::vector<std::string>& tunable);

// `config` with what `given` holds read into it by read(reader, config), which keeps the value of
// each parameter absent; with `tunable`, only those may be given. Throws ParamError.
template <typename Config, typename Read>
Config readInto(Config config, const ParamMap& given, Read read, const std::vector<std::string>* tunable = nullptr)
{
  if (tunable)
    rejectUntunable(given, *tunable);
  read(ParamReader(given), config);
  return config;
}

}  // namespace aabb_body_filter
