// body_filter's policy, ROS-free: which boxes a cloud or scan is filtered with, the transforms
// that needs, pass or drop, counters, throttled warnings and the diagnostics report. The rospy
// node, the nodelet and the bag tool are adapters around one FilterSession each.
//
// A message goes through two phases so that no callback crosses from the core into an adapter:
//   plan = session.planCloud(...)           // which transforms are needed, or why not to filter
//   found = adapter's tf2 lookups of plan.queries, in order (stop at the first failure)
//   result = session.filterCloud(plan, found, ...)   // the filtered cloud and its outcome
// Every public method is thread-safe: boxes may arrive while a cloud is being filtered.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <functional>

#include "aabb_body_filter/aabb_check.hpp"
#include "aabb_body_filter/box_history.hpp"
#include "aabb_body_filter/cloud_layout.hpp"
#include "aabb_body_filter/crop.hpp"
#include "aabb_body_filter/filter_config.hpp"
#include "aabb_body_filter/filter_counters.hpp"
#include "aabb_body_filter/modes.hpp"
#include "aabb_body_filter/ray_test.hpp"
#include "aabb_body_filter/sweep_span.hpp"
#include "aabb_body_filter/time_jump.hpp"
#include "aabb_body_filter/tuning.hpp"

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

// What becomes of one message; `warning` is a line to log now (empty: none, or throttled).
struct Outcome
{
  Verdict verdict = Verdict::Ok;
  Reason reason = Reason::None;
  std::string warning;
};

// When and from whom a message arrived: ROS time now (to reject boxes from the future and to see
// ROS time jump back) and the publisher's header.seq (to count messages lost before the callback).
struct Arrival
{
  int64_t now_ns = 0;     // 0: not known yet (simulated time before the first /clock), not checked
  std::string publisher;  // caller id; empty: sequence gaps are not counted
  uint32_t seq = 0;
};

// The parts of a sensor_msgs/LaserScan the policy reads.
struct ScanInfo
{
  int64_t stamp_ns = 0;
  std::string frame_id;
  std::size_t ranges = 0;
  std::size_t intensities = 0;
  double angle_min = 0, angle_increment = 0, time_increment = 0, range_min = 0, range_max = 0;
};

// The first phase's answer. With Verdict::Ok the adapter looks up `queries` and hands the
// plan back; the other members are the session's.
struct Plan
{
  Outcome outcome;
  std::vector<TransformQuery> queries;
  std::vector<StampedBox> boxes;
  std::vector<std::size_t> first_query, last_query;  // per box: box <- sensor at the sweep's (scan's) times
  std::optional<std::size_t> sensor_query;           // cloud <- ~sensor_frame at the stamp, for the ray test
  std::optional<PointTime> point_time;               // the points' times (~time_field), for the ray test
  // The ray test's body (with per-point times): the boxes, then the first one after the sweep when
  // it has come, each posed at its own stamp; the queries only it needs are optional (wait false).
  std::optional<StampedBox> after;
  std::vector<std::size_t> ray_query;  // per box, then the one after
  std::vector<double> box_times;       // likewise: its stamp, s after the cloud's
  std::chrono::steady_clock::time_point started;
};

struct CloudResult
{
  Outcome outcome;
  CropResult crop;  // with Verdict::Ok
};

struct ScanResult
{
  Outcome outcome;
  std::size_t removed = 0;  // beams, with Verdict::Ok
};

// Locking: one mutex guards the session's state (history_, counters_, throttles, clock_, last_seq_,
// model_). Public methods take it, never around the work on a cloud's points. Private
// methods that touch that state take the held lock (`const Guard&`) as their first argument; the
// others touch none of it. The configuration has its own lock (Tuning).
class FilterSession
{
public:
  explicit FilterSession(const FilterConfig& config);
  FilterConfig config() const { return *tuning_.current(); }
  // Applies changes to the tunable parameters (FilterConfig::retuned) from the next message on, or
  // throws ParamError and keeps the configuration. Returns the configuration now in force.
  FilterConfig retune(const ParamMap& changes) { return tuning_.retune(changes); }
  // One dynamic_reconfigure call (Tuning::reconfigure).
  ReconfigureAnswer reconfigure(const ParamMap& requested) { return tuning_.reconfigure(requested); }

  // Without an Arrival (offline, tests) the clock and sequence checks are skipped.
  //
  // Stores a box, or drops it: InvalidAabb, or FutureAabb when stamped more than
  // ~max_clock_skew after ROS time now.
  Outcome addAabb(int64_t stamp_ns, const std::string& frame_id, const Eigen::Vector3d& min,
                  const Eigen::Vector3d& size, const std::optional<Arrival>& arrival = std::nullopt);
  // Stores one box per link (an AABBArray), or drops them as addAabb.
  Outcome addLinkBoxes(int64_t stamp_ns, const std::string& frame_id, const std::vector<LinkBox>& links,
                       const std::optional<Arrival>& arrival = std::nullopt);
  // Stores the exact body (a BodyShapes), or drops it as addAabb. The tightest model wins: from the
  // first one stored on, the looser ones are ignored (Reason::Superseded): shapes over link boxes over
  // the AABB.
  Outcome addBodyShapes(int64_t stamp_ns, const std::string& frame_id, const std::vector<PosedShape>& shapes,
                        const std::optional<Arrival>& arrival = std::nullopt);

  Plan planCloud(int64_t stamp_ns, const std::string& frame_id, const CloudLayout& layout, const uint8_t* data,
                 std::size_t size, const std::optional<Arrival>& arrival = std::nullopt);
  // Writes the kept points to `out` (and the removed ones to `removed_out`, when given), each of
  // `size` bytes, as cropCloud.
  CloudResult filterCloud(const Plan& plan, const std::vector<FoundTransform>& found, const CloudLayout& layout,
                          const uint8_t* data, std::size_t size, uint8_t* out, uint8_t* removed_out = nullptr);

  Plan planScan(const ScanInfo& scan, const std::optional<Arrival>& arrival = std::nullopt);
  // Writes scan.ranges ranges to `out`, and when given to `removed_out` the ranges of the removed
  // beams (NaN for the others).
  ScanResult filterScan(const Plan& plan, const std::vector<FoundTransform>& found, const ScanInfo& scan,
                        const float* ranges, float* out, float* removed_out = nullptr);

  // The adapter's tf left out `count` transforms stamped more than ~max_clock_skew after ROS time
  // now: counted; returns the line to log ('' when throttled).
  std::string transformsAhead(std::size_t count);

  DiagnosticReport report();

private:
  using Guard = std::lock_guard<std::mutex>;
  // The transforms each box needs, box <- sensor at its time clamped into the span.
  static void queryCloudPoses(Plan& plan, const SweepSpan& span, const std::string& frame_id);
  static void queryScanPoses(Plan& plan, int64_t first, int64_t last, const std::string& frame_id);
  static void queryRayPoses(Plan& plan, int64_t stamp_ns, const std::string& frame_id);
  static std::size_t queryOnce(Plan& plan, const TransformQuery& query);
  // Why the plan's required transforms cannot be used ('' when they can), and them, one per query;
  // `usable` says which can be (an optional one, the ray test's own, may be missing: identity).
  static std::string posesOf(const Plan& plan, const std::vector<FoundTransform>& found,
                             std::vector<Eigen::Isometry3d>& poses, std::vector<bool>* usable = nullptr);
  static void rayBody(const Plan& plan, const std::vector<Box>& boxes, const std::vector<Eigen::Isometry3d>& poses,
                      const std::vector<bool>& usable, CropOptions& crop);
  Plan select(const Guard&, const FilterConfig& config, int64_t start, int64_t end, const char* kind);
  // Counts a message in (kind "cloud" or "scan"; none for a box) and the ones its publisher's
  // header.seq says were lost; on a jump back of ROS time forgets every time-stamped state.
  // Returns the lines to log.
  std::string arrive(const Guard&, const std::optional<Arrival>& arrival, const char* kind);
  std::string forgetTheFuture(const Guard&, int64_t back_ns, int64_t now_ns);
  // addLinkBoxes and addBodyShapes: a box of parts of `model`, or why it cannot be used.
  Outcome addParts(int64_t stamp_ns, const std::string& frame_id, std::string problem, std::vector<BoxPart> parts,
                   Boxes model, const std::optional<Arrival>& arrival);
  // addAabb, addLinkBoxes and addBodyShapes once the box is valid: the clock check, then the history.
  Outcome store(const Guard&, StampedBox box, const std::optional<Arrival>& arrival, const std::string& jumped);
  Outcome drop(const Guard&, Reason reason, const std::string& why, const char* kind);
  // A message filtered (`in` and `out` points or beams, counted), or dropped: no usable transform
  // (`no_pose`) or rejected by the crop (`malformed`, counted under `malformed_reason`).
  Outcome filtered(const Guard&, const Plan& plan, const std::string& no_pose, const std::string& malformed,
                   Reason malformed_reason, const char* kind, std::size_t in, std::size_t out);
  std::string throttled(const Guard&, const std::string& key, const std::string& text);
  // The ray test's options for a message whose sensor origin is `origin` (its frame's).
  static RayOptions rayOptions(const FilterConfig& config, const Eigen::Vector3d& origin);
  // A line when the parts the ray test leaves out change (once, not throttled), else "".
  std::string rayLeftOut(const Guard&, const std::vector<std::string>& parts);

  Tuning<FilterConfig> tuning_;
  mutable std::mutex mutex_;  // guards what follows
  BoxHistory history_;
  FilterCounters counters_;
  std::map<std::string, std::chrono::steady_clock::time_point> last_warning_;
  TimeJumpWatch clock_;
  std::map<std::string, uint32_t> last_seq_;  // per message kind and publisher
  Boxes model_ = Boxes::Robot;                 // the tightest body model received
  std::vector<std::string> ray_left_out_;      // the parts the ray test last left out
};

}  // namespace aabb_body_filter
