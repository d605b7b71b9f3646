#include "aabb_body_filter/publisher_config.hpp"

namespace aabb_body_filter
{
namespace
{
constexpr double kMaxRate = 1000.0;  // Hz: beyond any joint state stream
constexpr double kMinRate = 0.1;     // Hz
constexpr double kMaxPadding = 10.0;  // m
constexpr double kMaxPaddingScale = 10.0;
constexpr double kMaxClockSkew = 3600.0;  // s, as body_filter's
}  // namespace

const ParamTable<PublisherConfig>& PublisherConfig::table()
{
  using C = PublisherConfig;
  static const ParamTable<C> rows = {
      textParam("base_frame", &C::base_frame, Empty::Refused, Tunable::No,
                "The frame the box is axis-aligned and published in."),
      numberParam("rate", &C::rate, kMinRate, kMaxRate, "Hz", Tunable::No, "How often a box is made."),
      choiceParam("mode", &C::mode, Tunable::No,
                  "geometry: the counted links' collision shapes; points: the origins of ~frames."),
      textsParam("frames", &C::frames, Tunable::No, "The frames whose origins the box encloses (~mode points)."),
      textsParam("links", &C::links, Tunable::No, "The links counted (~mode geometry); empty: every link with "
                                                  "collision geometry."),
      textsParam("ignore_links", &C::ignore_links, Tunable::No, "Links left out (the lidar's own link)."),
      numbersParam("tolerance", &C::tolerance, 3, 0, kMaxPadding, "m", Tunable::Yes,
                   "Added in total along x, y, z (half on each side)."),
      numberMapParam("padding", &C::padding, 0, kMaxPadding, "m", Tunable::No,
                     "{link: metres} added on every side of that link's shapes."),
      numberParam("padding_scale", &C::padding_scale, 0, kMaxPaddingScale, "", Tunable::Yes,
                  "Multiplies every link's ~padding."),
      numberParam("max_clock_skew", &C::max_clock_skew, 0, kMaxClockSkew, "s", Tunable::No,
                  "Transforms stamped later than this after ROS time now are left out."),
      boolParam("publish_marker", &C::publish_marker, Tunable::No, "Also publish the box as a Marker on ~marker."),
      choiceParam("boxes", &C::boxes, Tunable::No,
                  "robot: the AABB; links: also one box per link on aabb_links; shapes: also every collision "
                  "shape as itself on body_shapes (~mode geometry; frame origins have only the AABB)."),
      numberParam("shape_padding", &C::shape_padding, 0, kMaxPadding, "m", Tunable::Yes,
                  "~boxes shapes: added on every side of every shape, besides its link's ~padding."),
      integerParam("max_hull_planes", &C::max_hull_planes, 4, 1024, Tunable::No,
                   "~boxes shapes: the most planes of a mesh's convex hull (nearly coplanar faces merged)."),
  };
  return rows;
}

// Frame origins (~mode points) have only the AABB, whatever ~boxes says.
void PublisherConfig::check(const PublisherConfig& c)
{
  if (c.mode == Source::Points && c.frames.empty())
    rejectParam("frames", ParamValue::list({}), "at least one frame in ~mode 'points' (the frames the box encloses)");
}

}  // namespace aabb_body_filter
