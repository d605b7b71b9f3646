#include "aabb_body_filter/publisher_config.hpp"

#include <cstdio>

namespace aabb_body_filter
{
namespace
{
constexpr double kMaxRate = 1000.0;    // Hz: beyond any joint state stream
constexpr double kMinRate = 0.1;       // Hz
constexpr double kMaxPadding = 10.0;   // m
constexpr double kMaxPaddingScale = 10.0;
constexpr double kMaxClockSkew = 3600.0;  // s, as body_filter's

void read(const ParamReader& p, PublisherConfig& c)
{
  c.base_frame = p.text("base_frame", c.base_frame, false);
  c.rate = p.number("rate", c.rate, kMinRate, kMaxRate, "Hz");
  c.mode = p.choice("mode", c.mode, {"geometry", "points"});
  c.frames = p.texts("frames", c.frames);
  c.links = p.texts("links", c.links);
  c.ignore_links = p.texts("ignore_links", c.ignore_links);
  c.tolerance = p.numbers("tolerance", c.tolerance, 3, 0, kMaxPadding, "m");
  c.padding = p.numberMap("padding", c.padding, 0, kMaxPadding, "m");
  c.padding_scale = p.number("padding_scale", c.padding_scale, 0, kMaxPaddingScale, "");
  c.max_clock_skew = p.number("max_clock_skew", c.max_clock_skew, 0, kMaxClockSkew, "s");
  c.publish_marker = p.boolean("publish_marker", c.publish_marker);
  c.boxes = p.choice("boxes", c.boxes, {"robot", "links"});
  if (c.mode == "points" && c.frames.empty())
    rejectParam("frames", ParamValue::list({}), "at least one frame in ~mode 'points' (the frames the box encloses)");
  if (c.mode == "points" && c.boxes == "links")
    rejectParam("boxes", ParamValue::of(c.boxes), "'robot' in ~mode 'points' (frame origins have no link boxes)");
}
}  // namespace

PublisherConfig PublisherConfig::fromParams(const ParamMap& given) { return readInto(PublisherConfig(), given, read); }

PublisherConfig PublisherConfig::retuned(const ParamMap& changes) const
{
  return readInto(*this, changes, read, &tunableNames());
}

const std::vector<std::string>& PublisherConfig::tunableNames()
{
  static const std::vector<std::string> names = {"tolerance", "padding_scale"};
  return names;
}

const std::vector<std::string>& PublisherConfig::parameterNames()
{
  static const std::vector<std::string> names = {"base_frame", "rate",      "mode",    "frames",        "links",
                                                 "ignore_links", "tolerance", "padding", "padding_scale", "max_clock_skew",
                                                 "publish_marker", "boxes"};
  return names;
}

std::string PublisherConfig::describe() const
{
  char text[256];
  std::snprintf(text, sizeof text, "mode %s, boxes %s, base_frame %s, rate %.1f Hz, tolerance [%g, %g, %g] m, padding_scale %g, max_clock_skew %.3f s",
                mode.c_str(), boxes.c_str(), base_frame.c_str(), rate, tolerance[0], tolerance[1], tolerance[2], padding_scale,
                max_clock_skew);
  return text;
}

}  // namespace aabb_body_filter
