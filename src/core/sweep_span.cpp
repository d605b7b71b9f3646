#include "aabb_body_filter/sweep_span.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "aabb_body_filter/field_range.hpp"

namespace aabb_body_filter
{
namespace
{
// Per-point times as seconds from the stamp, read the way the drivers write them: times from the
// stamp (ouster-ros `t`, integer ns; velodyne `time`, float s) or absolute times (Hesai and
// RoboSense `timestamp`, FLOAT64 s; Livox `timestamp`, FLOAT64 ns). The reading that lands nearest
// the stamp is the one meant; `reach` is how far from the stamp it lands.
struct Offsets
{
  double lo = 0, hi = 0, reach = 0;
  double scale = 1, shift = 0;  // a value v is v * scale + shift s after the stamp
};

Offsets offsetsFromStamp(const FieldRange& r, FieldType type, int64_t stamp_ns)
{
  const bool integer = uint8_t(type) <= uint8_t(FieldType::UInt32);
  const double stamp_s = stamp_ns * 1e-9;
  const double unit = integer ? 1e-9 : 1.0;
  std::vector<Offsets> readings = {{r.min * unit, r.max * unit, 0, unit, 0}};
  if (!integer)
    readings.push_back({r.min - stamp_s, r.max - stamp_s, 0, 1.0, -stamp_s});
  if (type == FieldType::Float64)
    readings.push_back({r.min * 1e-9 - stamp_s, r.max * 1e-9 - stamp_s, 0, 1e-9, -stamp_s});
  for (Offsets& o : readings)
    o.reach = std::max(std::abs(o.lo), std::abs(o.hi));
  return *std::min_element(readings.begin(), readings.end(),
                           [](const Offsets& a, const Offsets& b) { return a.reach < b.reach; });
}

}  // namespace

SweepSpan sweepSpan(const FilterConfig& config, int64_t t, const CloudLayout& layout, const uint8_t* data,
                    std::size_t size)
{
  SweepSpan span;
  const std::string& name = config.time_field;
  const auto field = std::find_if(layout.fields.begin(), layout.fields.end(),
                                  [&](const PointField& f) { return f.name == name; });
  if (!name.empty() && field == layout.fields.end())
    span.missing_field = name;
  else if (!name.empty())
  {
    const FieldRange r = fieldRange(data, size, layout, name);
    if (r.valid)
    {
      const Offsets o = offsetsFromStamp(r, FieldType(field->datatype), t);
      if (o.reach > kMaxSpan)
      {
        char text[160];
        std::snprintf(text, sizeof text, " spans [%g, %g], neither times from the stamp nor absolute times near it",
                      r.min, r.max);
        throw std::invalid_argument("per-point time field '" + name + "'" + text);
      }
      span.start = t + std::llround(o.lo * 1e9);
      span.end = t + std::llround(o.hi * 1e9);
      span.time = PointTime{field->offset, FieldType(field->datatype), o.scale, o.shift};
      return span;
    }
  }
  const int64_t duration = config.scanDurationNs();
  span.start = config.sweep_stamp == Sweep::Start ? t : t - duration;
  span.end = span.start + duration;
  return span;
}

}  // namespace aabb_body_filter
