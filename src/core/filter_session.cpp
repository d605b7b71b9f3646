#include "aabb_body_filter/filter_session.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aabb_body_filter/sweep_span.hpp"
#include "aabb_body_filter/text_format.hpp"

namespace aabb_body_filter
{
namespace
{
using Clock = std::chrono::steady_clock;

constexpr double kWarningPeriod = 5.0;  // s between two warnings of the same kind

std::string lines(const std::string& a, const std::string& b)
{
  return a.empty() ? b : b.empty() ? a : a + "\n" + b;
}

double secondsSince(Clock::time_point started)
{
  return std::chrono::duration<double>(Clock::now() - started).count();
}

}  // namespace

FilterSession::FilterSession(const FilterConfig& config)
  : tuning_(config), store_(config.aabbHistoryNs()), throttled_(kWarningPeriod)
{
}

// A box message: the clock check first (a jump back forgets the boxes), then the store's intake.
template <typename Add>
Outcome FilterSession::intake(const std::optional<Arrival>& arrival, Add&& add)
{
  const int64_t skew = tuning_.current()->maxClockSkewNs();
  Guard guard(mutex_);
  const std::string jumped = arrive(guard, arrival, std::nullopt);
  const Intake in = add(arrival ? arrival->now_ns : 0, skew);
  const std::string note = in.news.empty() ? "" : "body_filter: " + in.news;
  if (in.verdict != Verdict::Drop)
    return {in.verdict, in.reason, jumped, note};
  counters_.dropped(in.reason);
  return {Verdict::Drop, in.reason, lines(jumped, throttled_(nameOf(in.reason), "body_filter: " + in.why)), note};
}

Outcome FilterSession::addAabb(int64_t stamp_ns, const std::string& frame_id, const Eigen::Vector3d& min,
                               const Eigen::Vector3d& size, const std::optional<Arrival>& arrival)
{
  return intake(arrival, [&](int64_t now, int64_t skew) { return store_.addAabb(stamp_ns, frame_id, min, size, now, skew); });
}

Outcome FilterSession::addLinkBoxes(int64_t stamp_ns, const std::string& frame_id, const std::vector<LinkBox>& links,
                                    const std::optional<Arrival>& arrival)
{
  return intake(arrival, [&](int64_t now, int64_t skew) { return store_.addLinkBoxes(stamp_ns, frame_id, links, now, skew); });
}

Outcome FilterSession::addBodyShapes(int64_t stamp_ns, const std::string& frame_id, const std::vector<PosedShape>& shapes,
                                     const std::optional<Arrival>& arrival)
{
  return intake(arrival,
                [&](int64_t now, int64_t skew) { return store_.addBodyShapes(stamp_ns, frame_id, shapes, now, skew); });
}

std::string FilterSession::arrive(const Guard& guard, const std::optional<Arrival>& arrival,
                                  std::optional<MessageKind> kind)
{
  if (kind)
    counters_.messageIn();
  if (!arrival)
    return "";
  const int64_t back = clock_.observe(arrival->now_ns);
  std::string log = back ? forgetTheFuture(guard, back, arrival->now_ns) : "";
  if (!kind || arrival->publisher.empty())
    return log;
  const std::string key = std::string(nameOf(*kind)) + " from " + arrival->publisher;
  const uint32_t lost = seq_gaps_.lostBefore(key, arrival->seq);
  if (lost == 0)
    return log;
  counters_.lost(lost);
  return lines(log, throttled_("queue " + key,
                              "body_filter: " + std::to_string(lost) + " " + nameOf(*kind) + "(s) from " +
                                  arrival->publisher + " lost before the filter (header.seq " +
                                  std::to_string(arrival->seq - lost - 1) + " -> " + std::to_string(arrival->seq) +
                                  "): the filter falls behind; counted as dropped (queue)"));
}

// ROS time jumped back (a looped bag, a restarted simulator): every box and throttle is from a
// future that will not come, so it is all forgotten at once.
std::string FilterSession::forgetTheFuture(const Guard&, int64_t back_ns, int64_t now_ns)
{
  const std::size_t boxes = store_.forget();
  throttled_.clear();
  seq_gaps_.clear();
  counters_.timeJumpedBack();
  return "body_filter: ROS time jumped back " + fixed(back_ns * 1e-9) + " s (to " + fixed(now_ns * 1e-9) +
         "); forgetting " + std::to_string(boxes) + " stored AABB(s) and starting afresh";
}

namespace
{
// A message's stamp moved by ~stamp_offset, clamped at 0 (ROS time starts there).
int64_t shiftedStamp(int64_t stamp_ns, const FilterConfig& config)
{
  return std::max<int64_t>(stamp_ns + config.stampOffsetNs(), 0);
}
}  // namespace

Plan FilterSession::planCloud(int64_t stamp_ns, const std::string& frame_id, const CloudLayout& layout,
                              const uint8_t* data, std::size_t size, const std::optional<Arrival>& arrival)
{
  const Clock::time_point started = Clock::now();
  const std::shared_ptr<const FilterConfig> config = tuning_.current();
  const int64_t stamp = shiftedStamp(stamp_ns, *config);
  SweepSpan span;
  std::string malformed;
  try
  {
    validateLayout(layout, size);  // before anyone waits for a transform
    span = sweepSpan(*config, stamp, layout, data, size);
  }
  catch (const std::invalid_argument& e)
  {
    malformed = e.what();
  }
  Guard guard(mutex_);
  const std::string arrived = arrive(guard, arrival, MessageKind::Cloud);
  Plan plan;
  if (!malformed.empty())
    plan.outcome = drop(guard, Reason::MalformedCloud, "malformed cloud: " + malformed, MessageKind::Cloud);
  else
  {
    const std::string no_field = span.missing_field.empty()
                                     ? ""
                                     : throttled_("time_field", "body_filter: the cloud has no '" +
                                                                          span.missing_field +
                                                                          "' field; using ~scan_duration");
    BoxSelection selection;
    plan.outcome = select(guard, *config, span.start, span.end, MessageKind::Cloud, selection);
    plan.outcome.warning = lines(no_field, plan.outcome.warning);  // both when the cloud is dropped too
    if (plan.outcome.verdict == Verdict::Ok)
    {
      planCloudPoses(plan, std::move(selection), span, frame_id);
      if (config->shadow_test)
        planRayTest(plan, span, stamp, frame_id, config->sensor_frame);
    }
  }
  plan.started = started;
  plan.outcome.warning = lines(arrived, plan.outcome.warning);
  return plan;
}

Plan FilterSession::planScan(const ScanInfo& scan, const std::optional<Arrival>& arrival)
{
  const Clock::time_point started = Clock::now();
  const std::shared_ptr<const FilterConfig> config = tuning_.current();
  const std::string problem = scanProblem(scan);
  Guard guard(mutex_);
  const std::string arrived = arrive(guard, arrival, MessageKind::Scan);
  Plan plan;
  if (!problem.empty())
    plan.outcome = drop(guard, Reason::MalformedScan, "malformed scan: " + problem, MessageKind::Scan);
  else
  {
    // Clamped at 0: ROS time starts there.
    const int64_t first = shiftedStamp(scan.stamp_ns, *config);
    const int64_t last = std::max<int64_t>(first + std::llround(scanDuration(scan) * 1e9), 0);
    BoxSelection selection;
    plan.outcome = select(guard, *config, std::min(first, last), std::max(first, last), MessageKind::Scan, selection);
    if (plan.outcome.verdict == Verdict::Ok)
      planScanPoses(plan, std::move(selection), first, last, scan.frame_id);
  }
  plan.started = started;
  plan.outcome.warning = lines(arrived, plan.outcome.warning);
  return plan;
}

Outcome FilterSession::select(const Guard& guard, const FilterConfig& config, int64_t start, int64_t end,
                              MessageKind kind, BoxSelection& selection)
{
  // ~motion_tolerance: the body of a little before and after the sweep too, for joint states that
  // come late (or early); past the newest body, that body carried on at its own speed.
  const int64_t slack = config.motionToleranceNs();
  selection = store_.select(start - slack, end + slack, config.maxAabbAgeNs());
  if (selection.problem == SelectionProblem::None)
  {
    if (!selection.after)
      if (std::optional<StampedBox> ahead = store_.carriedOn(end + slack, slack, config.maxAabbAgeNs()))
        selection.boxes.push_back(std::move(*ahead));
    return {};
  }
  const bool none = selection.problem == SelectionProblem::NoBox;
  const Reason reason = none ? Reason::NoAabb : Reason::StaleAabb;
  const std::string why = none ? "no AABB received yet" : "no AABB within " + fixed(config.max_aabb_age) + " s of the sweep";
  if (config.on_missing_aabb != OnMissing::Pass)
    return drop(guard, reason, why, kind);
  counters_.passed();
  return {Verdict::Pass, reason,
          throttled_("passed", "body_filter: " + why + "; passing the " + nameOf(kind) +
                                         " through UNFILTERED (~on_missing_aabb: pass)")};
}

CloudResult FilterSession::filterCloud(const Plan& plan, const std::vector<FoundTransform>& found,
                                       const CloudLayout& layout, const uint8_t* data, std::size_t size, uint8_t* out,
                                       uint8_t* removed_out)
{
  const FoundPoses poses = posesOf(plan, found);
  CloudResult result;
  std::string malformed;
  if (poses.problem.empty())
  {
    const std::vector<Box> boxes = containmentBoxes(plan, poses);
    const std::shared_ptr<const FilterConfig> config = tuning_.current();
    const Eigen::Vector3d origin = plan.sensor ? poses.poses[*plan.sensor].translation() : Eigen::Vector3d::Zero().eval();
    CropOptions crop{config->invert, config->keep_organized, config->rayOptions(origin), {}, std::nullopt,
                     config->crop_engine};
    if (plan.point_time)
      rayBody(plan, boxes, poses, crop);
    try
    {
      result.crop = cropCloud(data, size, layout, boxes, crop, out, removed_out);
    }
    catch (const std::invalid_argument& e)
    {
      malformed = e.what();
    }
  }
  const std::size_t points_in = layout.pointCount();
  const std::size_t points_out = result.crop.height > 1 ? points_in - result.crop.removed_points : result.crop.width;
  Guard guard(mutex_);
  result.outcome = filtered(guard, plan, poses.problem, malformed, MessageKind::Cloud, points_in, points_out);
  if (result.outcome.verdict == Verdict::Ok)
    result.outcome.warning = lines(result.outcome.warning, rayLeftOut(guard, result.crop.ray_left_out));
  return result;
}

ScanResult FilterSession::filterScan(const Plan& plan, const std::vector<FoundTransform>& found, const ScanInfo& scan,
                                     const float* ranges, float* out, float* removed_out)
{
  const FoundPoses poses = posesOf(plan, found);
  ScanResult result;
  std::string malformed;
  std::vector<std::string> left_out;
  if (poses.problem.empty())
  {
    const std::shared_ptr<const FilterConfig> config = tuning_.current();
    std::vector<uint8_t> removed(removed_out ? scan.ranges : 0);
    try
    {
      result.removed = aabb_body_filter::filterScan(
          ranges, scan.ranges, ScanLayout{scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max},
          containmentBoxes(plan, poses), config->scanRemovedValue(), out, removed_out ? removed.data() : nullptr,
          config->invert, config->rayOptions(Eigen::Vector3d::Zero()), &left_out);
      for (std::size_t i = 0; removed_out && i < scan.ranges; ++i)
        removed_out[i] = removed[i] ? ranges[i] : std::numeric_limits<float>::quiet_NaN();
    }
    catch (const std::invalid_argument& e)
    {
      malformed = e.what();
    }
  }
  Guard guard(mutex_);
  result.outcome =
      filtered(guard, plan, poses.problem, malformed, MessageKind::Scan, scan.ranges, scan.ranges - result.removed);
  if (result.outcome.verdict == Verdict::Ok)
    result.outcome.warning = lines(result.outcome.warning, rayLeftOut(guard, left_out));
  return result;
}

Outcome FilterSession::filtered(const Guard& guard, const Plan& plan, const std::string& no_pose,
                                const std::string& malformed, MessageKind kind, std::size_t in, std::size_t out)
{
  if (!no_pose.empty())
    return drop(guard, Reason::Tf, no_pose, kind);
  if (!malformed.empty())
    return drop(guard, kind == MessageKind::Cloud ? Reason::MalformedCloud : Reason::MalformedScan,
                "malformed " + std::string(nameOf(kind)) + ": " + malformed, kind);
  counters_.filtered(in, out, secondsSince(plan.started));
  return {};
}

std::string FilterSession::transformsAhead(std::size_t count)
{
  const double skew = tuning_.current()->max_clock_skew;
  Guard guard(mutex_);
  counters_.transformsAhead(count);
  return throttled_("transforms_ahead", transformsAheadWarning("body_filter", count, skew));
}

DiagnosticReport FilterSession::report()
{
  Guard guard(mutex_);
  return counters_.report(Clock::now());
}

Outcome FilterSession::drop(const Guard&, Reason reason, const std::string& why, MessageKind kind)
{
  counters_.dropped(reason);
  const std::string name = nameOf(reason);
  return {Verdict::Drop, reason,
          throttled_(name, "body_filter: dropping " + std::string(nameOf(kind)) + " (" + name + "): " + why)};
}

std::string FilterSession::rayLeftOut(const Guard&, const std::vector<std::string>& parts)
{
  if (parts == ray_left_out_)
    return "";
  ray_left_out_ = parts;
  return "body_filter: " + leftOutLine(parts);
}

}  // namespace aabb_body_filter
