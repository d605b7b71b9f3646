// The first phase of filtering one message (ROS-free): which boxes it is filtered with and the
// transforms each needs, then, once the adapter has looked them up, the boxes posed for the crop
// and the ray test. FilterSession makes and uses plans; adapters only look up their queries.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aabb_body_filter/box_history.hpp"
#include "aabb_body_filter/crop.hpp"
#include "aabb_body_filter/modes.hpp"
#include "aabb_body_filter/point_time.hpp"
#include "aabb_body_filter/sweep_span.hpp"

namespace aabb_body_filter
{
// A transform to look up, in tf2's order: target <- source at a time.
struct TransformQuery
{
  std::string target_frame;
  std::string source_frame;
  int64_t stamp_ns = 0;
  bool wait = true;  // false: the filter does without it (the ray test's own poses); look it up without waiting

  // How long to wait for it, given the adapter's ~tf_timeout.
  int64_t timeoutNs(int64_t tf_timeout_ns) const { return wait ? tf_timeout_ns : 0; }
};

// What the adapter found for one query: the transform as tf2 gives it, or why there is none.
struct FoundTransform
{
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector4d rotation_xyzw = Eigen::Vector4d(0, 0, 0, 1);  // normalized here, as tf2 does
  std::string error;  // empty when found
};

// The queries' transforms in order, up to and with the first required one that cannot be had: the
// ones after it would only be waited for in vain. `lookUp` is the adapter's tf2 (it may wait).
std::vector<FoundTransform> lookUpInOrder(const std::vector<TransformQuery>& queries,
                                          const std::function<FoundTransform(const TransformQuery&)>& lookUp);

// One box of a plan and where its poses are among the plan's queries.
struct PlannedBox
{
  StampedBox box;
  std::size_t start = 0, end = 0;  // box <- sensor at the sweep's start and end (a cloud's: one, at its time)
  std::optional<std::size_t> own;  // the ray test's: box <- sensor at the box's own stamp (an optional query)
  double time = 0;                 // the box's stamp, s after the message's
};

// The first phase's answer. With Verdict::Ok the adapter looks up `queries` and hands the plan
// back; the other members are the session's.
struct Plan
{
  Outcome outcome;
  std::vector<TransformQuery> queries;
  std::vector<PlannedBox> boxes;
  std::optional<PlannedBox> after;     // the ray test's first box after the sweep, when it has come
  std::optional<std::size_t> sensor;   // cloud <- ~sensor_frame at the stamp, for the ray test's origin
  std::optional<PointTime> point_time;  // the points' times (~time_field), for the ray test
  std::chrono::steady_clock::time_point started;
};

// The plan's boxes (from `selection`) posed for a cloud: each box <- cloud at its own time clamped
// into the sweep (the box before the sweep at its start: the lidar may move during the sweep too).
void planCloudPoses(Plan& plan, BoxSelection selection, const SweepSpan& span, const std::string& frame_id);
// The ray test's queries: cloud <- `sensor_frame` at the stamp for its origin (none when empty or
// the cloud's frame), and with per-point times each box also at its own stamp and the box after
// the sweep, as optional queries.
void planRayTest(Plan& plan, const SweepSpan& span, int64_t stamp_ns, const std::string& frame_id,
                 const std::string& sensor_frame);
// The plan's boxes posed for a scan: box <- laser at its first and its last beam.
void planScanPoses(Plan& plan, BoxSelection selection, int64_t first, int64_t last, const std::string& frame_id);

// The transforms the adapter found, one per query; `problem` says why the plan's required ones
// cannot be used ('' when they can); an optional one that is missing is not `usable`.
struct FoundPoses
{
  std::vector<Eigen::Isometry3d> poses;
  std::vector<bool> usable;
  std::string problem;
};
FoundPoses posesOf(const Plan& plan, const std::vector<FoundTransform>& found);

// The boxes the containment tests: each at its start pose, and with its end pose when that differs
// (the sensor turning against it during the sweep).
std::vector<Box> containmentBoxes(const Plan& plan, const FoundPoses& found);

// The ray test's body for per-point times: each box at its own stamp, then the box after the sweep.
// Where an optional pose is missing, a box keeps the containment's pose and its time, and the box
// after is left out.
void rayBody(const Plan& plan, const std::vector<Box>& boxes, const FoundPoses& found, CropOptions& crop);

}  // namespace aabb_body_filter
