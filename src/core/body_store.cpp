#include "aabb_body_filter/body_store.hpp"

#include <cstdio>

namespace aabb_body_filter
{
Intake BodyStore::addAabb(int64_t stamp_ns, const std::string& frame_id, const Eigen::Vector3d& min,
                          const Eigen::Vector3d& size, int64_t now_ns, int64_t max_skew_ns)
{
  return add(StampedBox{stamp_ns, frame_id, min, min + size, {}}, BodyModel::Aabb, aabbProblem(frame_id, min, size),
             now_ns, max_skew_ns);
}

Intake BodyStore::addLinkBoxes(int64_t stamp_ns, const std::string& frame_id, const std::vector<LinkBox>& links,
                               int64_t now_ns, int64_t max_skew_ns)
{
  const std::string problem = linkBoxesProblem(frame_id, links);
  StampedBox box{stamp_ns, frame_id, {}, {}, problem.empty() ? partsOf(links) : std::vector<BoxPart>{}};
  return add(std::move(box), BodyModel::LinkBoxes, problem, now_ns, max_skew_ns);
}

Intake BodyStore::addBodyShapes(int64_t stamp_ns, const std::string& frame_id, const std::vector<PosedShape>& shapes,
                                int64_t now_ns, int64_t max_skew_ns)
{
  const std::string problem = bodyShapesProblem(frame_id, shapes);
  StampedBox box{stamp_ns, frame_id, {}, {}, problem.empty() ? partsOf(shapes) : std::vector<BoxPart>{}};
  return add(std::move(box), BodyModel::Shapes, problem, now_ns, max_skew_ns);
}

Intake BodyStore::add(StampedBox box, BodyModel model, const std::string& problem, int64_t now_ns, int64_t max_skew_ns)
{
  const std::string what = model == BodyModel::Aabb ? "AABB" : nameOf(model);
  std::string why = problem;
  if (why.empty() && !box.parts.empty())
  {
    std::tie(box.min, box.max) = boundsOfParts(box.parts);
    if (!box.min.allFinite() || !box.max.allFinite())
      why = "the " + what + "' bounds overflow";
  }
  if (!why.empty())
    return {Verdict::Drop, Reason::InvalidAabb, "ignoring invalid " + what + ": " + why, ""};
  if (model < model_)
    return {Verdict::Ignore, Reason::Superseded, "", ""};
  Intake intake;
  if (model > model_)
  {
    // The looser boxes stored so far stay: a sweep that began before the first of these is still
    // covered at its start.
    model_ = model;
    intake.news = what + " arrive (" + std::to_string(box.parts.size()) +
                  (model == BodyModel::LinkBoxes
                       ? " links); filtering with them and ignoring whole-robot AABBs from now on"
                       : " shapes); filtering with them and ignoring per-link and whole-robot AABBs from now on");
  }
  const int64_t ahead = now_ns > 0 ? box.stamp_ns - now_ns : 0;
  if (ahead > max_skew_ns)
  {
    char text[160];
    std::snprintf(text, sizeof text,
                  "ignoring an AABB stamped %.3f s after ROS time now (beyond ~max_clock_skew %.3f s)", ahead * 1e-9,
                  max_skew_ns * 1e-9);
    return {Verdict::Drop, Reason::FutureAabb, text, intake.news};
  }
  history_.add(box);
  return intake;
}

std::size_t BodyStore::forget()
{
  const std::size_t boxes = history_.size();
  history_ = BoxHistory(history_ns_);
  return boxes;
}

}  // namespace aabb_body_filter
