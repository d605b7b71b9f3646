#include "aabb_body_filter/box_history.hpp"

#include <algorithm>

#include "aabb_body_filter/body_motion.hpp"

namespace aabb_body_filter
{
namespace
{
bool stampLess(const StampedBox& box, int64_t stamp) { return box.stamp_ns < stamp; }
bool lessStamp(int64_t stamp, const StampedBox& box) { return stamp < box.stamp_ns; }
}  // namespace

void BoxHistory::add(const StampedBox& box)
{
  auto it = std::lower_bound(boxes_.begin(), boxes_.end(), box.stamp_ns, stampLess);
  if (it != boxes_.end() && it->stamp_ns == box.stamp_ns)
    *it = box;
  else
    boxes_.insert(it, box);
  const auto cut = std::lower_bound(boxes_.begin(), boxes_.end(), boxes_.back().stamp_ns - keep_ns_, stampLess);
  boxes_.erase(boxes_.begin(), cut);
}

BoxSelection BoxHistory::select(int64_t start_ns, int64_t end_ns, int64_t max_age_ns) const
{
  BoxSelection selection;
  if (boxes_.empty())
  {
    selection.problem = SelectionProblem::NoBox;
    return selection;
  }
  const auto first_in = std::lower_bound(boxes_.begin(), boxes_.end(), start_ns, stampLess);
  const auto after = std::upper_bound(boxes_.begin(), boxes_.end(), end_ns, lessStamp);
  auto lo = std::upper_bound(boxes_.begin(), boxes_.end(), start_ns, lessStamp);  // past the last <= start
  if (lo == boxes_.begin() || start_ns - std::prev(lo)->stamp_ns > max_age_ns)
    lo = first_in;  // none before the sweep, or too old to describe its start
  else
    --lo;
  selection.boxes.assign(lo, after);
  if (after != boxes_.end())
    selection.after = *after;
  if (!selection.boxes.empty())
    return selection;
  if (after != boxes_.end() && after->stamp_ns - end_ns <= max_age_ns)
    selection.boxes.push_back(*after);  // only a box just after the sweep: the nearest
  else
    selection.problem = SelectionProblem::StaleBox;
  return selection;
}

std::optional<StampedBox> BoxHistory::carriedOn(int64_t at_ns, int64_t horizon_ns, int64_t max_age_ns) const
{
  if (boxes_.size() < 2 || horizon_ns <= 0)
    return std::nullopt;
  const StampedBox& last = boxes_.back();
  // a step at least as long as the horizon: a prediction no longer than what it is drawn from
  auto before = std::upper_bound(boxes_.begin(), boxes_.end(), last.stamp_ns - horizon_ns, lessStamp);
  before = before == boxes_.begin() ? before : std::prev(before);
  if (last.stamp_ns - before->stamp_ns > max_age_ns)
    return std::nullopt;
  return movedOn(*before, last, std::min(at_ns, last.stamp_ns + horizon_ns));
}

}  // namespace aabb_body_filter
