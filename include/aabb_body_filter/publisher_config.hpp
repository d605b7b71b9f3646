// aabb_publisher's parameters: names, defaults, units and ranges, checked once.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "aabb_body_filter/params.hpp"

namespace aabb_body_filter
{
struct PublisherConfig
{
  std::string base_frame = "base_link";  // the box is axis-aligned and published in it
  double rate = 20.0;                    // Hz
  std::string mode = "geometry";         // "geometry": collision shapes; "points": origins of `frames`
  std::vector<std::string> frames;       // points mode
  std::vector<std::string> links;        // geometry mode; empty: every link with collision geometry
  std::vector<std::string> ignore_links;
  std::vector<double> tolerance = {0.05, 0.05, 0.05};  // m, total padding along x, y, z
  std::map<std::string, double> padding;              // m, per link, on every side
  double padding_scale = 1.0;                         // multiplies every link's padding
  double max_clock_skew = 2.0;                        // s, how far after ROS time now a transform may be stamped

  bool publish_marker = true;
  std::string boxes = "robot";  // "robot": the AABB; "links": also one box per link on aabb_links

  // Throws ParamError naming the first parameter of the wrong type or out of range.
  static PublisherConfig fromParams(const ParamMap& given);
  static const std::vector<std::string>& parameterNames();
  // This configuration with `changes` applied, by the same checks; only tunableNames() may change
  // while the node runs (dynamic_reconfigure). Throws ParamError.
  PublisherConfig retuned(const ParamMap& changes) const;
  static const std::vector<std::string>& tunableNames();
  std::string describe() const;
  int64_t maxClockSkewNs() const { return int64_t(max_clock_skew * 1e9); }
};

}  // namespace aabb_body_filter
