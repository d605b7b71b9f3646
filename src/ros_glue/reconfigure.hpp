// dynamic_reconfigure's generated configurations (any *Config type) as the core's parameter maps,
// so that a node hands the requests to the core by name and answers with what the core holds.
#pragma once

#include <dynamic_reconfigure/Config.h>

#include "aabb_body_filter/params.hpp"

namespace aabb_body_filter
{
template <typename ReconfigureConfig>
ParamMap reconfigureRequest(const ReconfigureConfig& requested)
{
  dynamic_reconfigure::Config msg;
  requested.__toMessage__(msg);
  ParamMap params;
  for (const auto& p : msg.bools)
    params[p.name] = ParamValue::of(bool(p.value));
  for (const auto& p : msg.ints)
    params[p.name] = ParamValue::of(int64_t(p.value));
  for (const auto& p : msg.doubles)
    params[p.name] = ParamValue::of(p.value);
  for (const auto& p : msg.strs)
    params[p.name] = ParamValue::of(p.value);
  return params;
}

// Sets in `answer` the values in force (names as the .cfg has them).
template <typename ReconfigureConfig>
void setReconfigureAnswer(ReconfigureConfig& answer, const ParamMap& values)
{
  dynamic_reconfigure::Config msg;
  answer.__toMessage__(msg);
  const auto set = [&values](auto& entries, auto value_of) {
    for (auto& p : entries)
      if (const auto it = values.find(p.name); it != values.end())
        p.value = value_of(it->second);
  };
  set(msg.bools, [](const ParamValue& v) { return v.boolean; });
  set(msg.ints, [](const ParamValue& v) { return int(v.integer); });
  set(msg.doubles, [](const ParamValue& v) { return v.type == ParamValue::Type::Int ? double(v.integer) : v.number; });
  set(msg.strs, [](const ParamValue& v) { return v.text; });
  answer.__fromMessage__(msg);
}

}  // namespace aabb_body_filter
