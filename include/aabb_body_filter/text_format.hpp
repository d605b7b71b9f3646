// Numbers as the diagnostics and log lines show them.
#pragma once

#include <cstdio>
#include <string>

namespace aabb_body_filter
{
// v with `digits` decimals: fixed(0.1234) is "0.123".
inline std::string fixed(double v, int digits = 3)
{
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, v);
  return text;
}

}  // namespace aabb_body_filter
