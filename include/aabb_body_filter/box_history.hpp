// Which boxes cover a sweep's time span (ROS-free; stamps in integer nanoseconds).
//
// For a sweep over [start, end] the boxes used are every box stamped inside the span and the last
// box stamped at or before `start` (the robot's shape when the sweep began), so a limb that moves
// during the sweep stays covered. A box older than `max_age` before `start` is not used. When no
// box qualifies, the first box after the sweep is used if it is within `max_age` of `end`.
#pragma once

#include <cstdint>
#include <string>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "aabb_body_filter/box.hpp"

namespace aabb_body_filter
{
struct StampedBox
{
  int64_t stamp_ns = 0;
  std::string frame_id;
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
  std::vector<BoxPart> parts;  // per-link boxes, bounded by [min, max]; empty: the box itself
};

enum class SelectionProblem
{
  None,
  NoBox,     // nothing received yet
  StaleBox,  // nothing close enough in time
};

struct BoxSelection
{
  std::vector<StampedBox> boxes;  // oldest first
  std::optional<StampedBox> after;  // the first box stamped after the sweep, when there is one yet
  SelectionProblem problem = SelectionProblem::None;
};

class BoxHistory
{
public:
  explicit BoxHistory(int64_t keep_ns) : keep_ns_(keep_ns) {}

  // Stores a box; out-of-order stamps are inserted in place, a repeated stamp replaces. Boxes
  // older than keep_ns before the newest are forgotten.
  void add(const StampedBox& box);
  BoxSelection select(int64_t start_ns, int64_t end_ns, int64_t max_age_ns) const;
  // The newest box carried on to `at_ns`, at most `horizon_ns` past its stamp, as it moved since the
  // last box at least `horizon_ns` before it (movedOn); none when there is nothing to carry on or
  // that box is more than `max_age_ns` older.
  std::optional<StampedBox> carriedOn(int64_t at_ns, int64_t horizon_ns, int64_t max_age_ns) const;
  std::size_t size() const { return boxes_.size(); }

private:
  int64_t keep_ns_;
  std::vector<StampedBox> boxes_;  // ascending stamps
};

}  // namespace aabb_body_filter
