// The body model a filter holds (ROS-free): the boxes received, which body model wins, and what is
// forgotten when ROS time jumps back. Not thread-safe: FilterSession guards it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aabb_body_filter/aabb_check.hpp"
#include "aabb_body_filter/box_history.hpp"
#include "aabb_body_filter/modes.hpp"

namespace aabb_body_filter
{
// The body models a filter takes, loosest to tightest: it filters with the tightest it has received.
enum class BodyModel
{
  Aabb,       // the robot's one AABB (AABB)
  LinkBoxes,  // one box per link (AABBArray)
  Shapes,     // every collision shape as itself (BodyShapes)
};

template <>
struct EnumNames<BodyModel>
{
  static constexpr const char* type = "BodyModel";
  static constexpr std::pair<BodyModel, const char*> values[] = {
      {BodyModel::Aabb, "whole-robot AABBs"}, {BodyModel::LinkBoxes, "per-link AABBs"}, {BodyModel::Shapes, "body shapes"}};
};

// What became of one box message.
struct Intake
{
  Verdict verdict = Verdict::Ok;  // Ok: stored; Ignore: a tighter model is in use; Drop: cannot be used
  Reason reason = Reason::None;   // with Drop: InvalidAabb or FutureAabb; with Ignore: Superseded
  std::string why;                // with Drop: what is wrong with it
  std::string news;               // a tighter model than before: the line to log, once
};

class BodyStore
{
public:
  explicit BodyStore(int64_t history_ns) : history_ns_(history_ns), history_(history_ns) {}

  // Each stores a usable box unless it is of a looser model than one stored before (ignored) or
  // stamped more than `max_skew_ns` after ROS time `now_ns` (0: not known, not checked): one box from
  // the future would outlive every box after it.
  Intake addAabb(int64_t stamp_ns, const std::string& frame_id, const Eigen::Vector3d& min, const Eigen::Vector3d& size,
                 int64_t now_ns, int64_t max_skew_ns);
  Intake addLinkBoxes(int64_t stamp_ns, const std::string& frame_id, const std::vector<LinkBox>& links, int64_t now_ns,
                      int64_t max_skew_ns);
  Intake addBodyShapes(int64_t stamp_ns, const std::string& frame_id, const std::vector<PosedShape>& shapes,
                       int64_t now_ns, int64_t max_skew_ns);

  BoxSelection select(int64_t start_ns, int64_t end_ns, int64_t max_age_ns) const
  {
    return history_.select(start_ns, end_ns, max_age_ns);
  }
  std::optional<StampedBox> carriedOn(int64_t at_ns, int64_t horizon_ns, int64_t max_age_ns) const
  {
    return history_.carriedOn(at_ns, horizon_ns, max_age_ns);
  }
  // ROS time jumped back: every box is from a future that will not come. Returns how many went.
  std::size_t forget();

private:
  Intake add(StampedBox box, BodyModel model, const std::string& problem, int64_t now_ns, int64_t max_skew_ns);

  int64_t history_ns_;
  BoxHistory history_;
  BodyModel model_ = BodyModel::Aabb;  // the tightest received
};

}  // namespace aabb_body_filter
