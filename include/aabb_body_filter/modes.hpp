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
enum class Verdict  // what becomes of one message
{
  Ok,      // go on: look up the queries (plan), publish the filtered message (result), box stored
  Pass,    // publish the input unfiltered (~on_missing_aabb: pass)
  Drop,    // publish nothing; counted under its reason
  Ignore,  // a box not stored, and no fault: a tighter body model is in use (Reason::Superseded)
};

enum class MessageKind  // what a filter filters
{
  Cloud,  // sensor_msgs/PointCloud2
  Scan,   // sensor_msgs/LaserScan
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
struct EnumNames<Verdict>
{
  static constexpr const char* type = "Verdict";
  static constexpr std::pair<Verdict, const char*> values[] = {
      {Verdict::Ok, "ok"}, {Verdict::Pass, "pass"}, {Verdict::Drop, "drop"}, {Verdict::Ignore, "ignore"}};
};

template <>
struct EnumNames<MessageKind>
{
  static constexpr const char* type = "MessageKind";
  static constexpr std::pair<MessageKind, const char*> values[] = {{MessageKind::Cloud, "cloud"},
                                                                    {MessageKind::Scan, "scan"}};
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

// What becomes of one message; `warning` is a line to log now (empty: none, or throttled).
struct Outcome
{
  Verdict verdict = Verdict::Ok;
  Reason reason = Reason::None;
  std::string warning;
  std::string note;  // an expected event (a tighter body model from now on), to log as INFO
};

// The reasons a message or a box is dropped, in the order the diagnostics list them.
constexpr Reason kDropReasons[] = {Reason::NoAabb,         Reason::StaleAabb,     Reason::InvalidAabb,
                                   Reason::FutureAabb,     Reason::Tf,            Reason::MalformedCloud,
                                   Reason::MalformedScan,  Reason::Queue};
inline bool isBoxReason(Reason r) { return r == Reason::InvalidAabb || r == Reason::FutureAabb; }

}  // namespace aabb_body_filter
