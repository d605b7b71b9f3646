// Settings every adapter of the filter uses alike, ROS glue (bound to Python as _core.TF_CACHE_SECONDS, ...).
#pragma once

namespace aabb_body_filter
{
constexpr double kTfCacheSeconds = 10.0;    // tf2 buffer length
constexpr double kDiagnosticsPeriod = 1.0;  // s between two diagnostics
constexpr int kAabbQueue = 100;             // boxes waiting: a second of a 100 Hz stream
// How the box is drawn (rviz display, aabb_publisher's marker): orange, faces at 30 % opacity.
constexpr int kAabbRgb[3] = {255, 140, 0};
constexpr double kAabbAlpha = 0.3;
}  // namespace aabb_body_filter
