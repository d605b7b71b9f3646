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
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aabb_body_filter/aabb_check.hpp"
#include "aabb_body_filter/body_store.hpp"
#include "aabb_body_filter/cloud_layout.hpp"
#include "aabb_body_filter/crop.hpp"
#include "aabb_body_filter/diagnostic_report.hpp"
#include "aabb_body_filter/filter_config.hpp"
#include "aabb_body_filter/filter_counters.hpp"
#include "aabb_body_filter/filter_plan.hpp"
#include "aabb_body_filter/modes.hpp"
#include "aabb_body_filter/scan_filter.hpp"
#include "aabb_body_filter/sequence_gaps.hpp"
#include "aabb_body_filter/throttle.hpp"
#include "aabb_body_filter/time_jump.hpp"
#include "aabb_body_filter/tuning.hpp"

namespace aabb_body_filter
{
// When and from whom a message arrived: ROS time now (to reject boxes from the future and to see
// ROS time jump back) and the publisher's header.seq (to count messages lost before the callback).
struct Arrival
{
  int64_t now_ns = 0;     // 0: not known yet (simulated time before the first /clock), not checked
  std::string publisher;  // caller id; empty: sequence gaps are not counted
  uint32_t seq = 0;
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

// Locking: one mutex guards the session's state (store_, counters_, throttles, clock_, seq_gaps_).
// Public methods take it, never around the work on a cloud's points. Private methods that touch
// that state take the held lock (`const Guard&`) as their first argument; the others touch none of
// it. The configuration has its own lock (Tuning).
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
  // Each stores a box (BodyStore): Verdict::Ok; or ignores it for a tighter body model received
  // before (Verdict::Ignore, Reason::Superseded: shapes over link boxes over the AABB); or drops it:
  // InvalidAabb, or FutureAabb when stamped more than ~max_clock_skew after ROS time now.
  Outcome addAabb(int64_t stamp_ns, const std::string& frame_id, const Eigen::Vector3d& min,
                  const Eigen::Vector3d& size, const std::optional<Arrival>& arrival = std::nullopt);
  Outcome addLinkBoxes(int64_t stamp_ns, const std::string& frame_id, const std::vector<LinkBox>& links,
                       const std::optional<Arrival>& arrival = std::nullopt);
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
  // A box message through the store (`add(now_ns, max_skew_ns)`), counted: the line to log when it
  // is dropped or a tighter model arrives.
  template <typename Add>
  Outcome intake(const std::optional<Arrival>& arrival, Add&& add);
  // The boxes for a sweep over [start, end], or why there are none (dropped or passed).
  Outcome select(const Guard&, const FilterConfig& config, int64_t start, int64_t end, MessageKind kind,
                 BoxSelection& selection);
  // Counts a message in (none for a box) and the ones its publisher's header.seq says were lost; on
  // a jump back of ROS time forgets every time-stamped state. Returns the lines to log.
  std::string arrive(const Guard&, const std::optional<Arrival>& arrival, std::optional<MessageKind> kind);
  std::string forgetTheFuture(const Guard&, int64_t back_ns, int64_t now_ns);
  Outcome drop(const Guard&, Reason reason, const std::string& why, MessageKind kind);
  // A message filtered (`in` and `out` points or beams, counted), or dropped: no usable transform
  // (`no_pose`) or rejected by the crop (`malformed`).
  Outcome filtered(const Guard&, const Plan& plan, const std::string& no_pose, const std::string& malformed,
                   MessageKind kind, std::size_t in, std::size_t out);
  // A line when the parts the ray test leaves out change (once, not throttled), else "".
  std::string rayLeftOut(const Guard&, const std::vector<std::string>& parts);

  Tuning<FilterConfig> tuning_;
  mutable std::mutex mutex_;  // guards what follows
  BodyStore store_;
  FilterCounters counters_;
  Throttle throttled_;
  TimeJumpWatch clock_;
  SequenceGaps seq_gaps_;  // per message kind and publisher
  std::vector<std::string> ray_left_out_;      // the parts the ray test last left out
};

}  // namespace aabb_body_filter
