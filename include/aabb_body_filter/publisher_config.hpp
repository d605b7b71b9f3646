// aabb_publisher's parameters: declared once, in PublisherConfig::table() (publisher_config.cpp).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "aabb_body_filter/modes.hpp"
#include "aabb_body_filter/param_table.hpp"

namespace aabb_body_filter
{
enum class Source  // aabb_publisher ~mode: what the box encloses
{
  Geometry,  // the counted links' collision shapes
  Points,    // the origins of ~frames
};

enum class Boxes  // aabb_publisher ~boxes: what it publishes besides the AABB, loosest to tightest
{
  Robot,   // the AABB alone
  Links,   // also one box per link on aabb_links
  Shapes,  // also every collision shape as itself on body_shapes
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

struct PublisherConfig : Configuration<PublisherConfig>
{
  std::string base_frame = "base_link";
  double rate = 20.0;  // Hz
  Source mode = Source::Geometry;
  std::vector<std::string> frames;
  std::vector<std::string> links;
  std::vector<std::string> ignore_links;
  std::vector<double> tolerance = {0.05, 0.05, 0.05};  // m, total along x, y, z
  std::map<std::string, double> padding;              // m, per link, on every side
  double padding_scale = 1.0;
  double max_clock_skew = 2.0;  // s
  bool publish_marker = true;
  Boxes boxes = Boxes::Shapes;
  double shape_padding = 0.025;  // m
  int max_hull_planes = 64;

  static const ParamTable<PublisherConfig>& table();
  // The rules between parameters (~mode points needs ~frames).
  static void check(const PublisherConfig& c);
};

}  // namespace aabb_body_filter
