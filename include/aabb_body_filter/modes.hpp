// The modes and reasons the core decides by. Each enum has one table of the names it goes by at the
// ROS edge (parameter values, diagnostics keys, Python's enum members upper-cased); inside, only
// the enums travel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace aabb_body_filter
{
enum class Sweep  // body_filter ~sweep_stamp: what a cloud's stamp is
{
  Start,  // the sweep's first point (ouster-ros)
  End,    // its last (velodyne_pointcloud)
};

enum class OnMissing  // body_filter ~on_missing_aabb: a message without a usable box
{
  Drop,
  Pass,  // published unfiltered, with a warning
};

enum class ScanRemoved  // body_filter ~scan_removed_value: the range of a removed LaserScan beam
{
  Nan,
  Inf,
};

enum class Source  // aabb_publisher ~mode: what the box encloses
{
  Geometry,  // the counted links' collision shapes
  Points,    // the origins of ~frames
};

enum class Boxes  // the body models, loosest to tightest; aabb_publisher ~boxes: what it publishes besides the AABB
{
  Robot,   // the AABB alone
  Links,   // also one box per link on aabb_links
  Shapes,  // also every collision shape as itself on body_shapes
};

enum class Verdict  // what becomes of one message
{
  Ok,    // go on: look up the queries (plan), publish the filtered message (result), box stored
  Pass,  // publish the input unfiltered (~on_missing_aabb: pass)
  Drop,  // publish nothing; counted under its reason
};

// Why a message or a box was not filtered (None: it was, or nothing to say).
enum class Reason
{
  None,
  Superseded,  // a whole-robot box ignored since per-link boxes arrive
  NoAabb,
  StaleAabb,
  InvalidAabb,  // a box, not a message
  FutureAabb,   // a box, not a message
  Tf,
  MalformedCloud,
  MalformedScan,
  Queue,  // lost before the filter (a gap in header.seq)
};

// EnumNames<E>::type is the enum's name and ::values its values with their names, in order.
template <typename E>
struct EnumNames;

template <>
struct EnumNames<Sweep>
{
  static constexpr const char* type = "Sweep";
  static constexpr std::pair<Sweep, const char*> values[] = {{Sweep::Start, "start"}, {Sweep::End, "end"}};
};

template <>
struct EnumNames<OnMissing>
{
  static constexpr const char* type = "OnMissing";
  static constexpr std::pair<OnMissing, const char*> values[] = {{OnMissing::Drop, "drop"}, {OnMissing::Pass, "pass"}};
};

template <>
struct EnumNames<ScanRemoved>
{
  static constexpr const char* type = "ScanRemoved";
  static constexpr std::pair<ScanRemoved, const char*> values[] = {{ScanRemoved::Nan, "nan"},
                                                                    {ScanRemoved::Inf, "inf"}};
};

template <>
struct EnumNames<Source>
{
  static constexpr const char* type = "Source";
  static constexpr std::pair<Source, const char*> values[] = {{Source::Geometry, "geometry"},
                                                               {Source::Points, "points"}};
};

template <>
struct EnumNames<Boxes>
{
  static constexpr const char* type = "Boxes";
  static constexpr std::pair<Boxes, const char*> values[] = {
      {Boxes::Robot, "robot"}, {Boxes::Links, "links"}, {Boxes::Shapes, "shapes"}};
};

template <>
struct EnumNames<Verdict>
{
  static constexpr const char* type = "Verdict";
  static constexpr std::pair<Verdict, const char*> values[] = {
      {Verdict::Ok, "ok"}, {Verdict::Pass, "pass"}, {Verdict::Drop, "drop"}};
};

template <>
struct EnumNames<Reason>
{
  static constexpr const char* type = "Reason";
  static constexpr std::pair<Reason, const char*> values[] = {
      {Reason::None, ""},
      {Reason::Superseded, "superseded"},
      {Reason::NoAabb, "no_aabb"},
      {Reason::StaleAabb, "stale_aabb"},
      {Reason::InvalidAabb, "invalid_aabb"},
      {Reason::FutureAabb, "future_aabb"},
      {Reason::Tf, "tf"},
      {Reason::MalformedCloud, "malformed_cloud"},
      {Reason::MalformedScan, "malformed_scan"},
      {Reason::Queue, "queue"},
  };
};

template <typename E>
const char* nameOf(E value)
{
  for (const auto& [v, name] : EnumNames<E>::values)
    if (v == value)
      return name;
  return "?";
}

template <typename E>
std::optional<E> enumNamed(const std::string& name)
{
  for (const auto& [v, n] : EnumNames<E>::values)
    if (name == n)
      return v;
  return std::nullopt;
}

template <typename E>
std::vector<std::string> namesOf()
{
  std::vector<std::string> names;
  for (const auto& entry : EnumNames<E>::values)
    names.emplace_back(entry.second);
  return names;
}

// The reasons a message or a box is dropped, in the order the diagnostics list them.
constexpr Reason kDropReasons[] = {Reason::NoAabb,         Reason::StaleAabb,     Reason::InvalidAabb,
                                   Reason::FutureAabb,     Reason::Tf,            Reason::MalformedCloud,
                                   Reason::MalformedScan,  Reason::Queue};
inline bool isBoxReason(Reason r) { return r == Reason::InvalidAabb || r == Reason::FutureAabb; }

}  // namespace aabb_body_filter
