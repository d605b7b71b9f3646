// What a node reports of itself, as diagnostic_msgs/DiagnosticStatus (ROS-free): level, message,
// key/values. Made by FilterCounters and PublisherCounters.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace aabb_body_filter
{
struct DiagnosticReport
{
  enum Level : uint8_t
  {
    OK = 0,
    WARN = 1,
    ERROR = 2,
  };
  uint8_t level = OK;
  std::string summary;
  std::vector<std::pair<std::string, std::string>> values;
};

}  // namespace aabb_body_filter
