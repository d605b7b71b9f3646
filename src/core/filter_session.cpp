#include "aabb_body_filter/filter_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "aabb_body_filter/aabb_check.hpp"
#include "aabb_body_filter/rotation.hpp"
#include "aabb_body_filter/sweep_span.hpp"
#include "aabb_body_filter/scan_filter.hpp"

namespace aabb_body_filter
{
namespace
{
using Clock = std::chrono::steady_clock;

constexpr double kWarningPeriod = 5.0;  // s between two warnings of the same kind
// A larger header.seq step is a restarted publisher, not lost messages.
constexpr uint32_t kMaxSeqGap = 10'000;

std::string format(const char* fmt, double a, double b = 0)
{
  char text[160];
  std::snprintf(text, sizeof text, fmt, a, b);
  return text;
}

// Why a found transform cannot be used: tf2 normalizes quaternions, but one without a direction is
// no rotation at all.
std::string unusable(const FoundTransform& t)
{
  const double norm = t.rotation_xyzw.norm();
  if (!std::isfinite(norm) || norm < 1e-6 || !t.translation.allFinite())
    return "the transform has a non-finite translation or a quaternion without direction";
  return "";
}

std::string lines(const std::string& a, const std::string& b)
{
  return a.empty() ? b : b.empty() ? a : a + "\n" + b;
}

std::string at(const TransformQuery& q)
{
  return q.target_frame + " <- " + q.source_frame + format(" at %.3f", q.stamp_ns * 1e-9);
}

double secondsSince(Clock::time_point started)
{
  return std::chrono::duration<double>(Clock::now() - started).count();
}
}  // namespace

std::vector<FoundTransform> lookUpInOrder(const std::vector<TransformQuery>& queries,
                                          const std::function<FoundTransform(const TransformQuery&)>& lookUp)
{
  std::vector<FoundTransform> found;
  for (const TransformQuery& q : queries)
  {
    found.push_back(lookUp(q));
    if (!found.back().error.empty() && q.wait)
      break;
  }
  return found;
}

FilterSession::FilterSession(const FilterConfig& config) : tuning_(config), history_(config.aabbHistoryNs()) {}

Outcome FilterSession::addAabb(int64_t stamp_ns, const std::string& frame_id, const Eigen::Vector3d& min,
                               const Eigen::Vector3d& size, const std::optional<Arrival>& arrival)
{
  const std::string problem = aabbProblem(frame_id, min, size);
  Guard guard(mutex_);
  const std::string jumped = arrive(guard, arrival, nullptr);
  if (!problem.empty())
  {
    counters_.dropped(Reason::InvalidAabb);
    return {Verdict::Drop, Reason::InvalidAabb,
            lines(jumped, throttled(guard, "invalid_aabb", "body_filter: ignoring invalid AABB: " + problem))};
  }
  if (model_ != Boxes::Robot)
    return {Verdict::Ok, Reason::Superseded, jumped};
  return store(guard, StampedBox{stamp_ns, frame_id, min, min + size, {}}, arrival, jumped);
}

Outcome FilterSession::addLinkBoxes(int64_t stamp_ns, const std::string& frame_id, const std::vector<LinkBox>& links,
                                    const std::optional<Arrival>& arrival)
{
  std::string problem = linkBoxesProblem(frame_id, links);
  std::vector<BoxPart> parts = problem.empty() ? partsOf(links) : std::vector<BoxPart>{};
  return addParts(stamp_ns, frame_id, std::move(problem), std::move(parts), Boxes::Links, arrival);
}

Outcome FilterSession::addBodyShapes(int64_t stamp_ns, const std::string& frame_id, const std::vector<PosedShape>& shapes,
                                     const std::optional<Arrival>& arrival)
{
  std::string problem = bodyShapesProblem(frame_id, shapes);
  std::vector<BoxPart> parts = problem.empty() ? partsOf(shapes) : std::vector<BoxPart>{};
  return addParts(stamp_ns, frame_id, std::move(problem), std::move(parts), Boxes::Shapes, arrival);
}

Outcome FilterSession::addParts(int64_t stamp_ns, const std::string& frame_id, std::string problem,
                                std::vector<BoxPart> parts, Boxes model, const std::optional<Arrival>& arrival)
{
  const bool links = model == Boxes::Links;
  const std::string what = links ? "per-link AABBs" : "body shapes";
  StampedBox box{stamp_ns, frame_id, {}, {}, std::move(parts)};
  if (problem.empty())
  {
    std::tie(box.min, box.max) = boundsOfParts(box.parts);
    if (!box.min.allFinite() || !box.max.allFinite())
      problem = "the " + what + "' bounds overflow";
  }
  Guard guard(mutex_);
  std::string jumped = arrive(guard, arrival, nullptr);
  if (!problem.empty())
  {
    counters_.dropped(Reason::InvalidAabb);
    return {Verdict::Drop, Reason::InvalidAabb,
            lines(jumped, throttled(guard, "invalid_aabb", "body_filter: ignoring invalid " + what + ": " + problem))};
  }
  if (model < model_)
    return {Verdict::Ok, Reason::Superseded, jumped};
  if (model > model_)
  {
    // The looser boxes stored so far stay: a sweep that began before the first of these is still
    // covered at its start.
    model_ = model;
    jumped = lines(jumped, "body_filter: " + what + " arrive (" + std::to_string(box.parts.size()) +
                               (links ? " links); filtering with them and ignoring whole-robot AABBs from now on"
                                      : " shapes); filtering with them and ignoring per-link and whole-robot AABBs "
                                        "from now on"));
  }
  return store(guard, std::move(box), arrival, jumped);
}

Outcome FilterSession::store(const Guard& guard, StampedBox box, const std::optional<Arrival>& arrival,
                             const std::string& jumped)
{
  const std::shared_ptr<const FilterConfig> config = tuning_.current();
  // One box from the future would outlive every box after it in the history: never store it.
  const int64_t ahead = arrival && arrival->now_ns > 0 ? box.stamp_ns - arrival->now_ns : 0;
  if (ahead > config->maxClockSkewNs())
  {
    counters_.dropped(Reason::FutureAabb);
    const std::string why = format("ignoring an AABB stamped %.3f s after ROS time now (beyond ~max_clock_skew %.3f s)",
                                   ahead * 1e-9, config->max_clock_skew);
    return {Verdict::Drop, Reason::FutureAabb, lines(jumped, throttled(guard, "future_aabb", "body_filter: " + why))};
  }
  history_.add(box);
  return {Verdict::Ok, Reason::None, jumped};
}

std::string FilterSession::arrive(const Guard& guard, const std::optional<Arrival>& arrival, const char* kind)
{
  if (kind)
    counters_.messageIn();
  if (!arrival)
    return "";
  const int64_t back = clock_.observe(arrival->now_ns);
  std::string log = back ? forgetTheFuture(guard, back, arrival->now_ns) : "";
  if (!kind || arrival->publisher.empty())
    return log;
  const std::string key = std::string(kind) + " from " + arrival->publisher;
  const auto last = last_seq_.find(key);
  if (last != last_seq_.end())
  {
    const uint32_t step = arrival->seq - last->second;  // modulo 2^32, as seq wraps
    if (step > 1 && step <= kMaxSeqGap)
    {
      counters_.lost(step - 1);
      log = lines(log, throttled(guard, "queue " + key,
                                 "body_filter: " + std::to_string(step - 1) + " " + kind + "(s) from " +
                                     arrival->publisher + " lost before the filter (header.seq " +
                                     std::to_string(last->second) + " -> " + std::to_string(arrival->seq) +
                                     "): the filter falls behind; counted as dropped (queue)"));
    }
  }
  last_seq_[key] = arrival->seq;
  return log;
}

// ROS time jumped back (a looped bag, a restarted simulator): every box and throttle is from a
// future that will not come, so it is all forgotten at once.
std::string FilterSession::forgetTheFuture(const Guard&, int64_t back_ns, int64_t now_ns)
{
  const std::size_t boxes = history_.size();
  const std::string text = "body_filter: ROS time jumped back " +
                           format("%.3f s (to %.3f); ", back_ns * 1e-9, now_ns * 1e-9) + "forgetting " +
                           std::to_string(boxes) + " stored AABB(s) and starting afresh";
  history_ = BoxHistory(tuning_.current()->aabbHistoryNs());
  last_warning_.clear();
  last_seq_.clear();
  counters_.timeJumpedBack();
  return text;
}

Plan FilterSession::planCloud(int64_t stamp_ns, const std::string& frame_id, const CloudLayout& layout,
                              const uint8_t* data, std::size_t size, const std::optional<Arrival>& arrival)
{
  const Clock::time_point started = Clock::now();
  const std::shared_ptr<const FilterConfig> config = tuning_.current();
  SweepSpan span;
  std::string malformed;
  try
  {
    validateLayout(layout, size);  // before anyone waits for a transform
    span = sweepSpan(*config, stamp_ns, layout, data, size);
  }
  catch (const std::invalid_argument& e)
  {
    malformed = e.what();
  }
  Guard guard(mutex_);
  const std::string arrived = arrive(guard, arrival, "cloud");
  Plan plan;
  if (!malformed.empty())
    plan.outcome = drop(guard, Reason::MalformedCloud, "malformed cloud: " + malformed, "cloud");
  else
  {
    const std::string no_field = span.missing_field.empty()
                                     ? ""
                                     : throttled(guard, "time_field", "body_filter: the cloud has no '" +
                                                                          span.missing_field +
                                                                          "' field; using ~scan_duration");
    plan = select(guard, *config, span.start, span.end, "cloud");
    plan.outcome.warning = lines(no_field, plan.outcome.warning);  // both when the cloud is dropped too
    if (plan.outcome.verdict == Verdict::Ok)
    {
      queryCloudPoses(plan, span, frame_id);
      if (config->shadow_test && !config->sensor_frame.empty() && config->sensor_frame != frame_id)
      {
        plan.sensor_query = plan.queries.size();
        plan.queries.push_back(TransformQuery{frame_id, config->sensor_frame, std::max<int64_t>(stamp_ns, 0)});
      }
      if (config->shadow_test && span.time)
      {
        plan.point_time = span.time;
        queryRayPoses(plan, stamp_ns, frame_id);
      }
    }
  }
  plan.started = started;
  plan.outcome.warning = lines(arrived, plan.outcome.warning);
  return plan;
}

// The lidar may move during the sweep too: each box is posed at its own time clamped into the
// sweep (the box before the sweep at its start).
void FilterSession::queryCloudPoses(Plan& plan, const SweepSpan& span, const std::string& frame_id)
{
  for (const StampedBox& box : plan.boxes)
  {
    const int64_t when = std::min(std::max(box.stamp_ns, span.start), span.end);
    plan.first_query.push_back(queryOnce(plan, TransformQuery{box.frame_id, frame_id, std::max<int64_t>(when, 0)}));
  }
  plan.last_query = plan.first_query;
}

// A box's queries: one per frame and time (boxes share them), added when the plan has none yet.
std::size_t FilterSession::queryOnce(Plan& plan, const TransformQuery& query)
{
  const auto same = [&](const TransformQuery& q) {
    return q.target_frame == query.target_frame && q.source_frame == query.source_frame && q.stamp_ns == query.stamp_ns;
  };
  const auto it = std::find_if(plan.queries.begin(), plan.queries.end(), same);
  if (it != plan.queries.end())
    return it - plan.queries.begin();
  plan.queries.push_back(query);
  return plan.queries.size() - 1;
}

// Each return meets the body of its own time, blended between the boxes around it. The sensor may
// turn as the legs move: at the footprint's scale (a millimetre at 0.5 m) a box posed even a few
// milliseconds off its stamp, or the last one held to the sweep's end, misses the veil there.
void FilterSession::queryRayPoses(Plan& plan, int64_t stamp_ns, const std::string& frame_id)
{
  const auto query = [&](const StampedBox& box) {
    plan.ray_query.push_back(queryOnce(plan, TransformQuery{box.frame_id, frame_id, std::max<int64_t>(box.stamp_ns, 0), false}));
    plan.box_times.push_back((box.stamp_ns - stamp_ns) * 1e-9);
  };
  for (const StampedBox& box : plan.boxes)
    query(box);
  if (plan.after)
    query(*plan.after);
}

Plan FilterSession::planScan(const ScanInfo& scan, const std::optional<Arrival>& arrival)
{
  const Clock::time_point started = Clock::now();
  const std::shared_ptr<const FilterConfig> config = tuning_.current();
  const double duration = double(scan.ranges > 0 ? scan.ranges - 1 : 0) * scan.time_increment;
  std::string problem;
  if (scan.intensities != 0 && scan.intensities != scan.ranges)
    problem = "ranges and intensities have different lengths (" + std::to_string(scan.ranges) + ", " +
              std::to_string(scan.intensities) + ")";
  else if (!std::isfinite(scan.angle_min) || !std::isfinite(scan.angle_increment))
    problem = "non-finite angle_min or angle_increment";
  else if (!std::isfinite(duration) || std::abs(duration) > kMaxSpan)
    problem = format("time_increment %g s over %g beams is no scan", scan.time_increment, double(scan.ranges));
  Guard guard(mutex_);
  const std::string arrived = arrive(guard, arrival, "scan");
  Plan plan;
  if (!problem.empty())
    plan.outcome = drop(guard, Reason::MalformedScan, "malformed scan: " + problem, "scan");
  else
  {
    // Clamped at 0: ROS time starts there.
    const int64_t first = scan.stamp_ns, last = std::max<int64_t>(first + std::llround(duration * 1e9), 0);
    plan = select(guard, *config, std::min(first, last), std::max(first, last), "scan");
    if (plan.outcome.verdict == Verdict::Ok)
      queryScanPoses(plan, first, last, scan.frame_id);
  }
  plan.started = started;
  plan.outcome.warning = lines(arrived, plan.outcome.warning);
  return plan;
}

// box <- laser at the first and the last beam, interpolated per beam by the core.
void FilterSession::queryScanPoses(Plan& plan, int64_t first, int64_t last, const std::string& frame_id)
{
  std::map<std::string, std::pair<std::size_t, std::size_t>> index;
  for (const StampedBox& box : plan.boxes)
  {
    auto it = index.find(box.frame_id);
    if (it == index.end())
    {
      const std::size_t i = plan.queries.size();
      plan.queries.push_back(TransformQuery{box.frame_id, frame_id, first});
      if (last != first)
        plan.queries.push_back(TransformQuery{box.frame_id, frame_id, last});
      it = index.emplace(box.frame_id, std::make_pair(i, last != first ? i + 1 : i)).first;
    }
    plan.first_query.push_back(it->second.first);
    plan.last_query.push_back(it->second.second);
  }
}

Plan FilterSession::select(const Guard& guard, const FilterConfig& config, int64_t start, int64_t end,
                           const char* kind)
{
  Plan plan;
  BoxSelection selection = history_.select(start, end, config.maxAabbAgeNs());
  if (selection.problem == SelectionProblem::None)
  {
    plan.boxes = std::move(selection.boxes);
    plan.after = std::move(selection.after);
    return plan;
  }
  const bool none = selection.problem == SelectionProblem::NoBox;
  const Reason reason = none ? Reason::NoAabb : Reason::StaleAabb;
  const std::string why = none ? "no AABB received yet" : format("no AABB within %.3f s of the sweep", config.max_aabb_age);
  if (config.on_missing_aabb != OnMissing::Pass)
  {
    plan.outcome = drop(guard, reason, why, kind);
    return plan;
  }
  counters_.passed();
  plan.outcome = {Verdict::Pass, reason,
                  throttled(guard, "passed", "body_filter: " + why + "; passing the " + kind +
                                                 " through UNFILTERED (~on_missing_aabb: pass)")};
  return plan;
}

std::string FilterSession::posesOf(const Plan& plan, const std::vector<FoundTransform>& found,
                                   std::vector<Eigen::Isometry3d>& poses, std::vector<bool>* usable)
{
  if (plan.outcome.verdict != Verdict::Ok)
    throw std::logic_error("filtering needs a plan whose verdict is Ok");
  for (std::size_t i = 0; i < plan.queries.size(); ++i)
  {
    std::string error = i < found.size() ? found[i].error : "not looked up";
    if (error.empty())
      error = unusable(found[i]);
    if (!error.empty() && plan.queries[i].wait)
      return "no usable transform " + at(plan.queries[i]) + ": " + error;
    if (usable)
      usable->push_back(error.empty());
    poses.push_back(error.empty() ? poseOf(found[i].translation, found[i].rotation_xyzw) : Eigen::Isometry3d::Identity());
  }
  return "";
}

// The ray test's body: each box at its own stamp, then the box after the sweep. Where an optional
// pose is missing, a box keeps the containment's pose and its time, and the box after is left out.
void FilterSession::rayBody(const Plan& plan, const std::vector<Box>& boxes, const std::vector<Eigen::Isometry3d>& poses,
                            const std::vector<bool>& usable, CropOptions& crop)
{
  crop.ray.time = plan.point_time;
  crop.ray_boxes = boxes;
  crop.ray.box_times.assign(plan.box_times.begin(), plan.box_times.begin() + boxes.size());
  for (std::size_t k = 0; k < boxes.size(); ++k)
    if (usable[plan.ray_query[k]])
      crop.ray_boxes[k].box_from_cloud = poses[plan.ray_query[k]];
    else
      crop.ray.box_times[k] += (plan.queries[plan.first_query[k]].stamp_ns - plan.boxes[k].stamp_ns) * 1e-9;
  if (plan.after && usable[plan.ray_query.back()])
  {
    crop.ray_boxes.push_back(Box{plan.after->min, plan.after->max, poses[plan.ray_query.back()], plan.after->parts});
    crop.ray.box_times.push_back(plan.box_times.back());
  }
}

CloudResult FilterSession::filterCloud(const Plan& plan, const std::vector<FoundTransform>& found,
                                       const CloudLayout& layout, const uint8_t* data, std::size_t size, uint8_t* out,
                                       uint8_t* removed_out)
{
  std::vector<Eigen::Isometry3d> poses;
  std::vector<bool> usable;
  const std::string no_pose = posesOf(plan, found, poses, &usable);
  CloudResult result;
  std::string malformed;
  if (no_pose.empty())
  {
    std::vector<Box> boxes;
    for (std::size_t k = 0; k < plan.boxes.size(); ++k)
      boxes.push_back(Box{plan.boxes[k].min, plan.boxes[k].max, poses[plan.first_query[k]], plan.boxes[k].parts});
    const std::shared_ptr<const FilterConfig> config = tuning_.current();
    const Eigen::Vector3d origin =
        plan.sensor_query ? poses[*plan.sensor_query].translation() : Eigen::Vector3d::Zero().eval();
    CropOptions crop{config->invert, config->keep_organized, rayOptions(*config, origin), {}};
    if (!plan.ray_query.empty())
      rayBody(plan, boxes, poses, usable, crop);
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
  result.outcome = filtered(guard, plan, no_pose, malformed, Reason::MalformedCloud, "cloud", points_in, points_out);
  if (result.outcome.verdict == Verdict::Ok)
    result.outcome.warning = lines(result.outcome.warning, rayLeftOut(guard, result.crop.ray_left_out));
  return result;
}

ScanResult FilterSession::filterScan(const Plan& plan, const std::vector<FoundTransform>& found, const ScanInfo& scan,
                                     const float* ranges, float* out, float* removed_out)
{
  std::vector<Eigen::Isometry3d> poses;
  const std::string no_pose = posesOf(plan, found, poses);
  ScanResult result;
  std::string malformed;
  std::vector<std::string> left_out;
  if (no_pose.empty())
  {
    std::vector<Box> boxes;
    for (std::size_t k = 0; k < plan.boxes.size(); ++k)
    {
      boxes.push_back(Box{plan.boxes[k].min, plan.boxes[k].max, poses[plan.first_query[k]], plan.boxes[k].parts});
      const Eigen::Isometry3d& last = poses[plan.last_query[k]];
      if (!last.isApprox(boxes.back().box_from_cloud, 1e-12))  // the laser turns during the scan
        boxes.back().box_from_cloud_end = last;
    }
    const std::shared_ptr<const FilterConfig> config = tuning_.current();
    const float removed_value = config->scan_removed_value == ScanRemoved::Inf ? std::numeric_limits<float>::infinity()
                                                                               : std::numeric_limits<float>::quiet_NaN();
    std::vector<uint8_t> removed(removed_out ? scan.ranges : 0);
    try
    {
      result.removed = aabb_body_filter::filterScan(
          ranges, scan.ranges, ScanLayout{scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max}, boxes,
          removed_value, out, removed_out ? removed.data() : nullptr, config->invert,
          rayOptions(*config, Eigen::Vector3d::Zero()), &left_out);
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
      filtered(guard, plan, no_pose, malformed, Reason::MalformedScan, "scan", scan.ranges, scan.ranges - result.removed);
  if (result.outcome.verdict == Verdict::Ok)
    result.outcome.warning = lines(result.outcome.warning, rayLeftOut(guard, left_out));
  return result;
}

Outcome FilterSession::filtered(const Guard& guard, const Plan& plan, const std::string& no_pose,
                                const std::string& malformed, Reason malformed_reason, const char* kind, std::size_t in,
                                std::size_t out)
{
  if (!no_pose.empty())
    return drop(guard, Reason::Tf, no_pose, kind);
  if (!malformed.empty())
    return drop(guard, malformed_reason, "malformed " + std::string(kind) + ": " + malformed, kind);
  counters_.filtered(in, out, secondsSince(plan.started));
  return {};
}

std::string FilterSession::transformsAhead(std::size_t count)
{
  const double skew = tuning_.current()->max_clock_skew;
  Guard guard(mutex_);
  counters_.transformsAhead(count);
  return throttled(guard, "transforms_ahead", transformsAheadWarning("body_filter", count, skew));
}

DiagnosticReport FilterSession::report()
{
  Guard guard(mutex_);
  return counters_.report(Clock::now());
}

Outcome FilterSession::drop(const Guard& guard, Reason reason, const std::string& why, const char* kind)
{
  counters_.dropped(reason);
  const std::string name = nameOf(reason);
  return {Verdict::Drop, reason,
          throttled(guard, name, "body_filter: dropping " + std::string(kind) + " (" + name + "): " + why)};
}

RayOptions FilterSession::rayOptions(const FilterConfig& config, const Eigen::Vector3d& origin)
{
  RayOptions ray;
  ray.enabled = config.shadow_test;
  ray.origin = origin;
  ray.range_tolerance = config.range_tolerance;
  ray.max_shadow = config.max_shadow_distance;
  ray.min_range = config.min_range;
  ray.spread = footprintSpread(config.beam_divergence);
  return ray;
}

std::string FilterSession::rayLeftOut(const Guard&, const std::vector<std::string>& parts)
{
  if (parts == ray_left_out_)
    return "";
  ray_left_out_ = parts;
  if (parts.empty())
    return "body_filter: the ray test now tests every body part";
  std::string names;
  for (const std::string& p : parts)
    names += (names.empty() ? "" : ", ") + (p.empty() ? std::string("the whole-robot AABB") : "link '" + p + "'");
  return "body_filter: the ray test leaves out the parts that contain the sensor's origin (" + names +
         "): every return would lie behind them; they still remove what lies inside them";
}

// At most one warning per key every kWarningPeriod seconds, so no fault hides another.
std::string FilterSession::throttled(const Guard&, const std::string& key, const std::string& text)
{
  const Clock::time_point now = Clock::now();
  const auto it = last_warning_.find(key);
  if (it != last_warning_.end() && now - it->second < std::chrono::duration<double>(kWarningPeriod))
    return "";
  last_warning_[key] = now;
  return text;
}

}  // namespace aabb_body_filter
