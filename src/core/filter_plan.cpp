#include "aabb_body_filter/filter_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "aabb_body_filter/rotation.hpp"

namespace aabb_body_filter
{
namespace
{
// Why a found transform cannot be used: tf2 normalizes quaternions, but one without a direction is
// no rotation at all.
std::string unusable(const FoundTransform& t)
{
  const double norm = t.rotation_xyzw.norm();
  if (!std::isfinite(norm) || norm < 1e-6 || !t.translation.allFinite())
    return "the transform has a non-finite translation or a quaternion without direction";
  return "";
}

std::string at(const TransformQuery& q)
{
  char text[48];
  std::snprintf(text, sizeof text, " at %.3f", q.stamp_ns * 1e-9);
  return q.target_frame + " <- " + q.source_frame + text;
}

// A query's index: one per frame and time (boxes share them), added when the plan has none yet.
std::size_t queryOnce(Plan& plan, const TransformQuery& query)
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

void planCloudPoses(Plan& plan, BoxSelection selection, const SweepSpan& span, const std::string& frame_id)
{
  for (StampedBox& box : selection.boxes)
  {
    const int64_t when = std::min(std::max(box.stamp_ns, span.start), span.end);
    const std::size_t q = queryOnce(plan, TransformQuery{box.frame_id, frame_id, std::max<int64_t>(when, 0)});
    plan.boxes.push_back(PlannedBox{std::move(box), q, q, std::nullopt, 0});
  }
  if (selection.after)
    plan.after = PlannedBox{std::move(*selection.after), 0, 0, std::nullopt, 0};
}

// Each return meets the body of its own time, blended between the boxes around it. The sensor may
// turn as the legs move: at the footprint's scale (a millimetre at 0.5 m) a box posed even a few
// milliseconds off its stamp, or the last one held to the sweep's end, misses the veil there.
void planRayTest(Plan& plan, const SweepSpan& span, int64_t stamp_ns, const std::string& frame_id,
                 const std::string& sensor_frame)
{
  if (!sensor_frame.empty() && sensor_frame != frame_id)
  {
    plan.sensor = plan.queries.size();
    plan.queries.push_back(TransformQuery{frame_id, sensor_frame, std::max<int64_t>(stamp_ns, 0)});
  }
  if (!span.time)
    return;
  plan.point_time = span.time;
  const auto query = [&](PlannedBox& b) {
    b.own = queryOnce(plan, TransformQuery{b.box.frame_id, frame_id, std::max<int64_t>(b.box.stamp_ns, 0), false});
    b.time = (b.box.stamp_ns - stamp_ns) * 1e-9;
  };
  for (PlannedBox& b : plan.boxes)
    query(b);
  if (plan.after)
    query(*plan.after);
}

// box <- laser at the first and the last beam, interpolated per beam by the crop.
void planScanPoses(Plan& plan, BoxSelection selection, int64_t first, int64_t last, const std::string& frame_id)
{
  for (StampedBox& box : selection.boxes)
  {
    const std::size_t start = queryOnce(plan, TransformQuery{box.frame_id, frame_id, first});
    const std::size_t end = last == first ? start : queryOnce(plan, TransformQuery{box.frame_id, frame_id, last});
    plan.boxes.push_back(PlannedBox{std::move(box), start, end, std::nullopt, 0});
  }
}

FoundPoses posesOf(const Plan& plan, const std::vector<FoundTransform>& found)
{
  if (plan.outcome.verdict != Verdict::Ok)
    throw std::logic_error("filtering needs a plan whose verdict is Ok");
  FoundPoses out;
  for (std::size_t i = 0; i < plan.queries.size(); ++i)
  {
    std::string error = i < found.size() ? found[i].error : "not looked up";
    if (error.empty())
      error = unusable(found[i]);
    if (!error.empty() && plan.queries[i].wait)
    {
      out.problem = "no usable transform " + at(plan.queries[i]) + ": " + error;
      return out;
    }
    out.usable.push_back(error.empty());
    out.poses.push_back(error.empty() ? poseOf(found[i].translation, found[i].rotation_xyzw)
                                      : Eigen::Isometry3d::Identity());
  }
  return out;
}

std::vector<Box> containmentBoxes(const Plan& plan, const FoundPoses& found)
{
  std::vector<Box> boxes;
  for (const PlannedBox& b : plan.boxes)
  {
    boxes.push_back(Box{b.box.min, b.box.max, found.poses[b.start], b.box.parts});
    const Eigen::Isometry3d& end = found.poses[b.end];
    if (!end.isApprox(boxes.back().box_from_cloud, 1e-12))  // the sensor turns against it during the sweep
      boxes.back().box_from_cloud_end = end;
  }
  return boxes;
}

void rayBody(const Plan& plan, const std::vector<Box>& boxes, const FoundPoses& found, CropOptions& crop)
{
  crop.ray.time = plan.point_time;
  crop.ray_boxes = boxes;
  crop.ray.box_times.clear();
  for (std::size_t k = 0; k < boxes.size(); ++k)
  {
    const PlannedBox& b = plan.boxes[k];
    crop.ray.box_times.push_back(b.time);
    if (found.usable[*b.own])
      crop.ray_boxes[k].box_from_cloud = found.poses[*b.own];
    else
      crop.ray.box_times.back() += (plan.queries[b.start].stamp_ns - b.box.stamp_ns) * 1e-9;
  }
  if (plan.after && found.usable[*plan.after->own])
  {
    const StampedBox& a = plan.after->box;
    crop.ray_boxes.push_back(Box{a.min, a.max, found.poses[*plan.after->own], a.parts});
    crop.ray.box_times.push_back(plan.after->time);
  }
}

}  // namespace aabb_body_filter
