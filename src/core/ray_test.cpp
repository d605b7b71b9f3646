#include "aabb_body_filter/ray_test.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>
#include <tuple>

#include "flag_indices.hpp"
#include "slab_clip.hpp"
#include "xyz_columns.hpp"

namespace aabb_body_filter
{
namespace
{
// Float rounding of a float32 point's squared range and direction, with room to spare.
constexpr double kLookSlack = 1e-3;
// How much wider the slabs are than clipPart's: rounding of the rays' directions taken another way.
constexpr double kSlabSlack = 1e-6;  // m

// float's rounding in the vectorized passes: of a direction's component, a few parts in 1e7 of the
// ray's length (covered by the spread's growth per metre); of a room, a few parts in 1e7 of a few metres
constexpr double kFloatRoom = 1e-5, kFloatSpread = 1e-6;  // m, m per m

// The slabs in float for the vectorized pass over a group's rays (eight at a time with AVX2), widened
// for float's rounding of the rays' directions and the rooms, so that they let through every ray
// the double slabs do.
Slabs<float> narrowed(const PartSlabs& slabs)
{
  Slabs<float> out;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
      out.r[i][j] = float(slabs.r[i][j]);
    out.below[i] = float(slabs.below[i] + kFloatRoom);
    out.above[i] = float(slabs.above[i] + kFloatRoom);
  }
  out.spread = float(slabs.spread + kFloatSpread);
  out.extend = float(slabs.extend + kFloatRoom);
  out.from = float(std::max(0.0, slabs.from - kFloatRoom));
  return out;
}

// The slabs in float shrunk by as much (and by the kSlabSlack slabsOf widens them by): a ray they let
// through meets the double bounds, and first no later than they say.
Slabs<float> shrunk(const PartSlabs& slabs)
{
  Slabs<float> out = narrowed(slabs);
  for (int i = 0; i < 3; ++i)
  {
    out.below[i] = float(slabs.below[i] - kSlabSlack - kFloatRoom);
    out.above[i] = float(slabs.above[i] - kSlabSlack - kFloatRoom);
  }
  out.spread = float(slabs.spread - kFloatSpread);
  out.extend = float(slabs.extend - kFloatRoom);
  out.from = float(slabs.from + kFloatRoom);
  return out;
}

// Whether the ray meets the part's inner: behind it the half maximum of the beam meets the body.
bool meetsInner(const RayPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, const RayOptions& options)
{
  return rayEntry(part.inner, o, p, options.range_tolerance, options.spread * kHalfMaximumShare) >= 0;
}

// What the part does to a return `behind` m past where its ray meets it; `inner_missed`: the ray
// is known to miss its inner (and so the core within it).
Shadow shadowBehind(const RayPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, const RayOptions& options,
                    double behind, bool inner_missed)
{
  if (behind <= std::max(options.range_tolerance, kRaySlack))
    return Shadow::Body;  // noise about its surface
  if (options.max_shadow > 0 && behind > options.max_shadow)
    return Shadow::None;
  if (part.part.fill == PartFill::RobotBox)
    return Shadow::None;
  if (inner_missed)
    return Shadow::Band;
  if (part.part.fill == PartFill::LinkBox && part.core && rayEntry(*part.core, o, p, 0, 0) >= 0)
    return Shadow::None;
  return meetsInner(part, o, p, options) ? Shadow::Body : Shadow::Band;
}
}  // namespace

Shadow shadowOf(const RayPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, const RayOptions& options,
                double* entry_out, bool may_meet_inner)
{
  const double range = (p - o).norm();
  bool inner_missed = !may_meet_inner;
  // A ray that meets a shape's inner meets the part in front of the return: whether the return
  // lies about its surface or behind it (within ~max_shadow_distance, as the whole range is), the
  // body's. Most returns behind a shape need this one exact test.
  if (!inner_missed && innerDecides(part) && withinMaxShadow(options, range))
  {
    if (meetsInner(part, o, p, options))
      return Shadow::Body;
    inner_missed = true;
  }
  const double within_padding = rayEntry(part.part, o, p, options.range_tolerance, options.spread);
  if (within_padding < 0)
    return Shadow::None;
  double entry = within_padding;
  // past padding / tan(kMaxPaddingAngle) from the origin the angle bounds the padding no more
  if (part.near && within_padding * std::tan(kMaxPaddingAngle) < part.padding)
  {
    entry = rayEntry(part.model, o, p, options.range_tolerance, options.spread + std::tan(kMaxPaddingAngle));
    if (entry < 0)
      return Shadow::None;
    entry = std::max(entry, within_padding);
  }
  Shadow shadow = shadowBehind(part, o, p, options, range - entry, inner_missed);
  // A ray that grazes the part enters its padding far in front of its surface: noise about the
  // surface lies within range_tolerance of where the ray meets the model itself (the footprint's
  // width, no padding). Such a return lies that near the model's bounds.
  const double noise = std::max(options.range_tolerance, kRaySlack);
  if (shadow == Shadow::Band &&
      (p - p.cwiseMax(part.model.min).cwiseMin(part.model.max)).norm() <= noise + options.spread * (range + noise))
  {
    const double on_model = rayEntry(part.model, o, p, options.range_tolerance, options.spread);
    if (on_model >= 0 && range - on_model <= noise)
      shadow = Shadow::Body;
  }
  if (entry_out && shadow == Shadow::Band)
    *entry_out = entry;
  return shadow;
}

bool meetsBeyond(const RayPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, double reach)
{
  if (part.part.fill == PartFill::RobotBox)
    return false;  // mostly air: what lies in front of it may be anything
  const double range = (p - o).norm();
  if (!(range > 0) || !(reach > 0))
    return false;
  // the centre ray alone (no footprint search): the part must lie across it
  const double entry = rayEntry(part.part, o, o + (p - o) * ((range + reach) / range), 0, 0);
  return entry > range;
}

bool containsPoint(const BoxPart& part, const Eigen::Vector3d& o)
{
  return (o.array() >= part.min.array()).all() && (o.array() <= part.max.array()).all() &&
         insideShape(part, o.x(), o.y(), o.z());
}

namespace
{
// A box's parts: its own, or the box itself (the robot's AABB) in `whole` when it has none.
const std::vector<BoxPart>& partsOf(const Box& box, std::vector<BoxPart>& whole)
{
  if (!box.parts.empty())
    return box.parts;
  whole = {BoxPart{box.min, box.max, Eigen::Isometry3d::Identity(), PartShape::Box, 0, {}, "", 0, PartFill::RobotBox}};
  return whole;
}
}  // namespace

std::vector<RayPart> rayParts(const Box& box, const Eigen::Vector3d& origin, const RayOptions& options,
                              const std::vector<double>& motion)
{
  std::vector<BoxPart> whole;
  const std::vector<BoxPart>& parts = partsOf(box, whole);
  std::vector<RayPart> out;
  for (std::size_t i = 0; i < parts.size(); ++i)
  {
    const BoxPart& part = parts[i];
    const double padding = options.padding + (i < motion.size() ? motion[i] : 0.0);
    const BoxPart model = grownBy(part, -part.padding);
    const double distance = distanceTo(model, part.part_from_box * origin);
    const double growth = kRaySlack + rayPadding(padding, distance);
    // nearer than this, the padding at the nearest point on the ray's way past the part could pass the angle
    const bool near = (distance - padding) * std::tan(kMaxPaddingAngle) < padding;
    // the model is as uncertain inside its surface as outside: what lies behind its rim only is a Band
    RayPart ray{grownBy(model, kRaySlack + padding), grownBy(model, kRaySlack), near,
                grownBy(model, kRaySlack - padding), std::nullopt, padding, padding >= 2 * kRaySlack};
    // the core: what the box's own padding (the publisher's margin for the link's motion and
    // shapes), that growth and the footprint there leave of it
    const BoxPart core = grownBy(model, -(part.padding + growth + options.spread * distance));
    if (part.fill == PartFill::LinkBox && (core.min.array() < core.max.array()).all())
      ray.core = core;
    out.push_back(std::move(ray));
  }
  return out;
}

namespace
{
// How far the part's bounds' farthest corner lies from where it lay in `other` (cloud frame).
double travel(const BoxPart& part, const Box& box, const BoxPart& other_part, const Box& other)
{
  const Eigen::Isometry3d now = (part.part_from_box * box.box_from_cloud).inverse();
  const Eigen::Isometry3d then = (other_part.part_from_box * other.box_from_cloud).inverse();
  double farthest = 0;
  for (int k = 0; k < 8; ++k)
    farthest = std::max(farthest, (now * cornerOf(part, k) - then * cornerOf(part, k)).norm());
  return farthest;
}
}  // namespace

std::vector<std::vector<double>> motionAllowances(const std::vector<Box>& boxes, const std::vector<double>& times,
                                                  double tolerance)
{
  std::vector<std::vector<double>> out;
  for (const Box& box : boxes)
    out.emplace_back(std::max<std::size_t>(box.parts.size(), 1), 0.0);
  if (!(tolerance > 0) || times.size() != boxes.size())
    return out;
  for (std::size_t k = 0; k + 1 < boxes.size(); ++k)
  {
    const double span = times[k + 1] - times[k];
    if (!(span > 0) || out[k].size() != out[k + 1].size())
      continue;
    std::vector<BoxPart> whole_a, whole_b;  // the parts are read in place: a hull's planes are not copied per cloud
    const std::vector<BoxPart>& a = partsOf(boxes[k], whole_a);
    const std::vector<BoxPart>& b = partsOf(boxes[k + 1], whole_b);
    for (std::size_t i = 0; i < a.size(); ++i)
    {
      if (a[i].shape != b[i].shape || a[i].name != b[i].name)
        continue;
      const double moved = travel(a[i], boxes[k], b[i], boxes[k + 1]) / span * tolerance;
      out[k][i] = std::max(out[k][i], moved);
      out[k + 1][i] = std::max(out[k + 1][i], moved);
    }
  }
  return out;
}

namespace
{
std::vector<Box> stillBoxes(const std::vector<Box>& boxes)
{
  std::vector<Box> still;
  std::copy_if(boxes.begin(), boxes.end(), std::back_inserter(still), [](const Box& b) { return !b.box_from_cloud_end; });
  return still;
}
}  // namespace

void RayTest::leaveOut(const std::string& name)
{
  if (std::find(left_out_.begin(), left_out_.end(), name) == left_out_.end())
    left_out_.push_back(name);
}

std::string leftOutLine(const std::vector<std::string>& parts)
{
  if (parts.empty())
    return "the ray test now tests every body part";
  std::string names;
  for (const std::string& p : parts)
    names += (names.empty() ? "" : ", ") + (p.empty() ? std::string("the whole-robot AABB") : "link '" + p + "'");
  const bool whole = std::find(parts.begin(), parts.end(), std::string()) != parts.end();
  return "the ray test leaves out the parts that contain the sensor's origin (" + names +
         "): every return would lie behind them; they still remove what lies inside them" +
         (whole ? std::string(", and in an organized cloud the whole-robot AABB also its surface's noise just past its faces")
                : std::string());
}

// A part's bounds seen from o (in the part's frame): the cone from o around the direction to their
// nearest point that holds their eight corners, widened by the footprint's spread (cloud frame). For
// a part beside the sensor its bounding sphere holds the origin and says nothing; this cone still
// leaves out most directions. None (every direction) when a corner lies at 90 degrees or more.
RayTest::Cone RayTest::cornerCone(const BoxPart& part, const Eigen::Isometry3d& cloud_from_part,
                                  const Eigen::Vector3d& o, double spread)
{
  Cone cone;
  const Eigen::Vector3d nearest = o.cwiseMax(part.min).cwiseMin(part.max);
  const double gap = (nearest - o).norm();
  if (!(gap > 0))
    return cone;
  const Eigen::Vector3d axis = (nearest - o) / gap;
  double widest = 0;  // rad
  for (int k = 0; k < 8; ++k)
  {
    const Eigen::Vector3d v = cornerOf(part, k) - o;
    widest = std::max(widest, std::atan2(axis.cross(v).norm(), axis.dot(v)));
  }
  const double half = widest + std::atan(spread) + kConeAngleSlack;
  if (half >= M_PI / 2)
    return cone;
  cone.everywhere = false;
  cone.axis = cloud_from_part.linear() * axis;
  cone.cos_half = std::cos(half);
  cone.sin_half = std::sin(half);
  return cone;
}
RayTest::RayTest(const std::vector<Box>& all_boxes, const RayOptions& options, const std::optional<SweepClock>& clock)
  : options_(options),
    jump_(options.range_tolerance * kJumpShare),
    ramp_read_{kRampSteps - 1, kFootprintLead, jump_},
    unseen_read_{1, 0.0, options.range_tolerance * kUnseenJumpShare},
    clock_(clock),
    far_side_(options.origin, options.range_tolerance, jump_)
{
  first_of_box_.push_back(0);
  if (!options.enabled)
    return;
  for (const Box& box : all_boxes)
    if (box.box_from_cloud_end)
    {
      moving_.push_back(Moving{BoxMotion(box), rayParts(box, box.box_from_cloud * options.origin, options)});
      for (const RayPart& ray : moving_.back().parts)  // at either end of the sweep
        for (const Eigen::Isometry3d& pose : {box.box_from_cloud, *box.box_from_cloud_end})
          if (containsPoint(ray.model, ray.part.part_from_box * pose * options.origin))
            leaveOut(ray.part.name);
    }
  const std::vector<Box> boxes = stillBoxes(all_boxes);
  boxes_ = boxes.size();
  by_time_ = options.time && options.box_times.size() == boxes.size() && boxes.size() > 1;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  std::vector<std::size_t> parts_of_box;
  const std::vector<std::vector<double>> motion =
      motionAllowances(boxes, by_time_ ? options.box_times : std::vector<double>{}, options.motion_tolerance);
  for (std::size_t k = 0; k < boxes.size(); ++k)
  {
    const Box& box = boxes[k];
    const std::vector<RayPart> ray_parts = rayParts(box, box.box_from_cloud * options.origin, options, motion[k]);
    parts_of_box.push_back(ray_parts.size());
    for (const RayPart& ray : ray_parts)
    {
      const BoxPart& part = ray.part;
      Part p;
      p.part = ray;
      p.part_from_cloud = part.part_from_box * box.box_from_cloud;
      p.origin = p.part_from_cloud * options.origin;
      if (part.fill == PartFill::RobotBox)
        far_side_.add(p.part_from_cloud, ray.model.min, ray.model.max);
      if (containsPoint(ray.model, p.origin))
      {
        leaveOut(part.name);
        p.tested = false;  // kept in its place: box k's part i is parts_[first_of_box_[k] + i]
        parts_.push_back(std::move(p));
        continue;
      }
      const Eigen::Isometry3d cloud_from_part = p.part_from_cloud.inverse();
      const Eigen::Vector3d centre = cloud_from_part * ((part.min + part.max) / 2);
      // the footprint's spread widens the part as seen from the origin: at most by its far side's reach
      const double half = (part.max - part.min).norm() / 2;
      const double radius = half + ((centre - options.origin).norm() + half) * options.spread;
      p.centre = centre;
      p.radius = radius;
      p.sphere = sphereOf(centre, radius);
      p.within = cornerCone(part, cloud_from_part, p.origin, options.spread);
      lo = lo.cwiseMin(centre - Eigen::Vector3d::Constant(radius));
      hi = hi.cwiseMax(centre + Eigen::Vector3d::Constant(radius));
      parts_.push_back(std::move(p));
    }
    first_of_box_.push_back(parts_.size());
  }
  if (lo.allFinite())
    all_ = sphereOf((lo + hi) / 2, (hi - lo).norm() / 2);
  any_tested_ = lo.allFinite();
  linkToNextBox(parts_of_box);
  for (Part& part : parts_)
  {
    part.cone = Cone::of(part.next != kNone ? part.swept : part.sphere);
    // shadowOf's bounds: the padded part; near the origin, the model within kMaxPaddingAngle or the part beyond
    const double tan_angle = std::tan(kMaxPaddingAngle);
    part.slabs = slabsOf(part, part.part.part, options_.spread, 0);
    part.fast = narrowed(part.slabs);
    part.model_fast = narrowed(slabsOf(part, part.part.model, options_.spread + tan_angle, 0));
    part.far_fast = narrowed(slabsOf(part, part.part.part, options_.spread, part.part.padding / tan_angle - kSlabSlack));
    PartSlabs air = slabsOf(part, part.part.model, 0, 0);
    air.extend = 0;  // to the return
    part.air = shrunk(air);
    part.inner_fast = narrowed(slabsOf(part, part.part.inner, options_.spread * kHalfMaximumShare, 0));
    // a ray through a shape's inner makes its return the body's (shadowOf's first test)
    if (part.tested && part.next == kNone && innerDecides(part.part))
      part.sure = sureShapeOf(part.part.inner, part.part_from_cloud, part.origin);
  }
  looking_ = lookingCone();
  // Of the parts a ray meets before its return, the farthest is most often the one the return lies
  // about, the body's by its test: the others it passed on the way then need none.
  for (std::size_t j = 0; j < parts_.size(); ++j)
    farthest_first_.push_back(j);
  std::stable_sort(farthest_first_.begin(), farthest_first_.end(), [&](std::size_t a, std::size_t b) {
    return parts_[a].sphere.v.norm() > parts_[b].sphere.v.norm();
  });
}

std::optional<Eigen::AlignedBox3d> RayTest::reach() const
{
  if (!moving_.empty() || !far_side_.empty() || (any_tested_ && !std::isfinite(all_.far2)))
    return std::nullopt;
  // markLooking's bounds on a return's squared range, widened as it widens them, and for float
  const double far = any_tested_ ? std::sqrt(all_.far2 * (1 + kLookSlack) + kLookSlack) : 0.0;
  const double near = std::sqrt(std::max(0.0, options_.min_range * options_.min_range * (1 + kLookSlack) + kLookSlack));
  const double half = std::max(far, near) * (1 + kLookSlack) + kLookSlack;
  return Eigen::AlignedBox3d(options_.origin.array() - half, options_.origin.array() + half);
}

// The directions every ray that can meet a part lies in: a cone around all the parts' own (the
// narrower of each one's two when it has no next pose), as wide as 180 degrees. A body below its
// lidar leaves out every ray above the horizontal, which the bounding sphere around it, holding
// the origin, cannot.
RayTest::Cone RayTest::lookingCone() const
{
  constexpr double kWider = 1e-3;  // rad: float rounding of markLooking's directions, with room to spare
  std::vector<const Cone*> cones;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Part& part : parts_)
  {
    if (!part.tested)
      continue;
    const bool within = part.next == kNone && !part.within.everywhere &&
                        (part.cone.everywhere || part.within.cos_half > part.cone.cos_half);
    const Cone& c = within ? part.within : part.cone;
    if (c.everywhere)
      return Cone{};
    cones.push_back(&c);
    sum += c.axis;
  }
  Cone out;
  if (cones.empty() || !(sum.norm() > 1e-6))
    return out;
  out.axis = sum.normalized();
  double half = 0;
  for (const Cone* c : cones)
    half = std::max(half, std::acos(std::clamp(out.axis.dot(c->axis), -1.0, 1.0)) +
                              std::acos(std::clamp(c->cos_half, -1.0, 1.0)));
  half += kWider;
  if (half >= M_PI)
    return out;
  out.everywhere = false;
  out.cos_half = std::cos(half);
  out.sin_half = std::sin(half);
  return out;
}

RayTest::Cone RayTest::Cone::of(const Sphere& s)
{
  Cone c;
  const double distance = s.v.norm();
  c.everywhere = s.around_origin || !(distance > 0);
  if (!c.everywhere)
  {
    c.axis = s.v / distance;
    c.cos_half = std::sqrt(std::max(s.cone2, 0.0)) / distance;
    c.sin_half = std::sqrt(std::max(0.0, 1 - c.cos_half * c.cos_half));
  }
  return c;
}

// A box's part i is the next box's part i when both boxes hold the same parts (the same robot
// model); otherwise each box's parts are tested at that box's pose only.
void RayTest::linkToNextBox(const std::vector<std::size_t>& parts_of_box)
{
  for (std::size_t k = 0; k + 1 < boxes_; ++k)
  {
    if (parts_of_box[k] != parts_of_box[k + 1])
      continue;
    for (std::size_t i = 0; i < parts_of_box[k]; ++i)
    {
      Part& part = parts_[first_of_box_[k] + i];
      const Part& next = parts_[first_of_box_[k + 1] + i];
      if (!part.tested || !next.tested || part.part.part.shape != next.part.part.shape ||
          part.part.part.name != next.part.part.name)
        continue;
      part.next = first_of_box_[k + 1] + i;
      part.swept = sphereOf((part.centre + next.centre) / 2,
                            (next.centre - part.centre).norm() / 2 + std::max(part.radius, next.radius));
    }
  }
}

RayTest::Sphere RayTest::sphereOf(const Eigen::Vector3d& centre, double radius) const
{
  Sphere s;
  s.v = centre - options_.origin;
  const double distance = s.v.norm();
  s.around_origin = distance <= radius;
  s.far_side = distance + radius;
  s.cone2 = distance * distance - radius * radius;
  const double near = std::max(0.0, distance - radius - options_.range_tolerance);
  s.near2 = near * near;
  const double far = options_.max_shadow > 0 ? distance + radius + options_.max_shadow
                                             : std::numeric_limits<double>::infinity();
  s.far2 = far * far;
  return s;
}

bool RayTest::inSphere(const Sphere& s, const Eigen::Vector3d& d, double range2) const
{
  if (range2 < s.near2 || range2 > s.far2)
    return false;
  if (s.around_origin)
    return true;
  const double along = d.dot(s.v);
  return along > 0 && along * along >= range2 * s.cone2;
}

std::optional<RayTest::When> RayTest::whenOf(const uint8_t* point) const
{
  if (!by_time_)
    return std::nullopt;
  const double t = options_.time->of(point);
  if (!std::isfinite(t))
    return std::nullopt;
  const std::vector<double>& times = options_.box_times;
  const std::size_t after = std::upper_bound(times.begin(), times.end(), t) - times.begin();
  if (after == 0)
    return When{0, 0};
  if (after == times.size())
    return When{times.size() - 1, 0};
  const double span = times[after] - times[after - 1];
  return When{after - 1, span > 0 ? (t - times[after - 1]) / span : 0};
}

// The parts a return is tested against, parts_[first, second): its box's at its time, or every box's.
std::pair<std::size_t, std::size_t> RayTest::partsAt(const std::optional<When>& when) const
{
  return when ? std::pair(first_of_box_[when->box], first_of_box_[when->box + 1]) : std::pair(std::size_t(0), parts_.size());
}

// Whether the part, posed a fraction `towards_next` of the way to its pose in the next box (the
// boxes are milliseconds apart: a linear blend of the point and the origin in the part's frame),
// shadows p (d = p - origin, in the cloud's frame).
Shadow RayTest::shadows(const Part& part, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double range2,
                        double towards_next, double* entry, bool may_meet_inner) const
{
  if (!part.tested)
    return Shadow::None;
  const Part* next = towards_next > 0 && part.next != kNone ? &parts_[part.next] : nullptr;
  if (!next && !part.within.holds(d, range2))
    return Shadow::None;  // outside the cone its corners span
  if (!inSphere(next ? part.swept : part.sphere, d, range2))
    return Shadow::None;
  const auto [o, q] = posed(part, next, p, towards_next);
  return shadowOf(part.part, o, q, options_, entry, may_meet_inner);
}

std::pair<Eigen::Vector3d, Eigen::Vector3d> RayTest::posed(const Part& part, const Part* next, const Eigen::Vector3d& p,
                                                           double towards_next) const
{
  Eigen::Vector3d q = part.part_from_cloud * p, o = part.origin;
  if (next)
  {
    q += towards_next * (next->part_from_cloud * p - q);
    o += towards_next * (next->origin - o);
  }
  return {o, q};
}

// Whether the ray through p (d = p - origin, cloud frame), past p, meets the part posed as shadows()
// poses it; the caller found it may in float (mayMeetBeyond).
bool RayTest::meetsBeyond(const Part& part, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double towards_next) const
{
  if (!part.tested || part.part.part.fill == PartFill::RobotBox)
    return false;
  const Part* next = towards_next > 0 && part.next != kNone ? &parts_[part.next] : nullptr;
  const double range2 = d.squaredNorm();
  if (!next && !part.within.holds(d, range2))
    return false;  // outside the cone its corners span
  const Sphere& s = next ? part.swept : part.sphere;
  const double along = d.dot(s.v);
  if (!s.around_origin && !(along > 0 && along * along >= range2 * s.cone2))
    return false;  // its cone misses the ray
  const double reach = s.far_side - std::sqrt(range2);
  if (!(reach > 0))
    return false;  // wholly nearer than the return: most returns behind the body
  const auto [o, q] = posed(part, next, p, towards_next);
  return aabb_body_filter::meetsBeyond(part.part, o, q, reach);
}

namespace
{
// Whether return i's neighbour (dc, dr) steps along the grid lies within the cloud.
bool onGrid(const RowView& row, uint32_t i, int64_t dc, int64_t dr)
{
  const int64_t c = int64_t(row.first) + i + dc, r = int64_t(row.row) + dr;
  return c >= 0 && c < int64_t(row.width) && r >= 0 && r < int64_t(row.height);
}

// Whether return i lies in the cloud's first or last row or column: a neighbour past the grid.
bool onGridEdge(const RowView& row, uint32_t i)
{
  const uint32_t c = row.first + i;
  return c == 0 || c + 1 == row.width || row.row == 0 || row.row + 1 == row.height;
}
}  // namespace

// The range of return i's neighbour (dc, dr) steps along the grid; NaN past the cloud or for none.
template <typename Scalar>
double RayTest::rangeBeside(const uint8_t* chunk, uint32_t i, std::size_t step, const XyzAccess& xyz,
                            const RowView& row, int64_t dc, int64_t dr) const
{
  if (!onGrid(row, i, dc, dr))
    return std::numeric_limits<double>::quiet_NaN();
  const uint8_t* point = chunk + std::size_t(i) * step;
  const Eigen::Vector3d q = pointAt<Scalar>(point + dc * int64_t(step) + dr * int64_t(row.row_step), xyz);
  return (q - options_.origin).norm();  // NaN for a missing return
}

// Whether, past the ramp of returns rising from return i (at `range`) in the grid's direction (dc,
// dr), climbed at most read.climb steps, the first returns that are one surface (two as near as
// jump = range_tolerance * kJumpShare, or three in a line), carried back (to read.lead of a step
// short of this return), lie farther than this return by more than read.margin and than `nearer`,
// the return on its other side, by more than jump: a mixed pixel's ramp, not a surface seen past
// the body.
template <typename Scalar>
bool RayTest::sceneFarther(const uint8_t* chunk, uint32_t i, std::size_t step, const XyzAccess& xyz,
                           const RowView& row, int dc, int dr, double range, double nearer,
                           const SceneRead& read) const
{
  const auto rangeAt = [&](int k) { return rangeBeside<Scalar>(chunk, i, step, xyz, row, k * dc, k * dr); };
  // the returns beyond, read as the climb needs them: most climbs stop at the first step
  double r[kRampSteps + 2] = {range, rangeAt(1), rangeAt(2)};
  for (int k = 1; k <= read.climb && r[k] > r[k - 1]; ++k)  // up the ramp while it rises
  {
    r[k + 2] = rangeAt(k + 2);
    const double a = r[k], b = r[k + 1], c = r[k + 2];
    const bool in_line = std::abs(c - 2 * b + a) <= jump_;
    if (in_line || std::abs(b - a) <= jump_)
    {
      const double slope = in_line ? (c - a) / 2 : b - a;  // over two steps when it can: half the noise
      return a - (k - read.lead) * slope - range > read.margin && a - (k + 1) * slope - nearer > jump_;
    }
  }
  return false;  // the nearest surface beyond lies where this one is
}

// Whether point i of the chunk lies in front of the scene beside it: in one of the four directions
// of the grid, something nearer lies on one side (the body, or another mixed pixel: nearer than
// kNearerShare of the way from where the ray meets the band, band_entry, to this return), and on the
// other, past a ramp of returns rising from it (the mixed pixels of a footprint wider than the
// grid's step), the scene lies farther (sceneFarther). A mixed pixel between the body and what lies
// behind it does; a return of a surface seen past the body (the ground, even at a grazing angle, or
// where it meets a wall) lies on that surface, as does the return beside it, and does not. At the
// grid's edge, where the side toward the body is unseen (the lowest row seeing the trunk the lidar
// stands on), the band's part stands for the nearer return, and the scene must lie farther at the
// first step, by kUnseenJumpShare of range_tolerance.
template <typename Scalar>
bool RayTest::inFrontOfScene(const uint8_t* chunk, uint32_t i, std::size_t step, const XyzAccess& xyz,
                             const RowView& row, double range, double band_entry) const
{
  const double body_side = std::max(band_entry + jump_, band_entry + kNearerShare * (range - band_entry));
  for (const auto& [dc, dr] : {std::pair<int, int>{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
  {
    const double nearer = rangeBeside<Scalar>(chunk, i, step, xyz, row, -dc, -dr);
    if (!(nearer < range - jump_) || !(nearer < body_side))
      continue;  // no body beside it: nothing nearer, or only what lies about as far as the return (NaN: false)
    if (sceneFarther<Scalar>(chunk, i, step, xyz, row, dc, dr, range, nearer, ramp_read_))
      return true;
  }
  return unseenSideFarther<Scalar>(chunk, i, step, xyz, row, range, band_entry);
}

// inFrontOfScene's test at the grid's edge, where the side toward the body lies past the grid (the
// lowest row grazing the trunk the lidar stands on): the band's part stands for the nearer return,
// and the scene at the first step on the other side must lie farther by kUnseenJumpShare of
// range_tolerance.
template <typename Scalar>
bool RayTest::unseenSideFarther(const uint8_t* chunk, uint32_t i, std::size_t step, const XyzAccess& xyz,
                                const RowView& row, double range, double band_entry) const
{
  if (!onGridEdge(row, i) || !(band_entry < range - jump_))
    return false;  // most returns: every side seen
  for (const auto& [dc, dr] : {std::pair<int, int>{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
    if (!onGrid(row, i, -dc, -dr) &&
        sceneFarther<Scalar>(chunk, i, step, xyz, row, dc, dr, range, band_entry, unseen_read_))
      return true;
  return false;
}

// A mixed pixel's footprint reaches past the band of the part beside it (a Gaussian beam's tails
// go on past 1/e^2): its ramp of returns rising from the body to the scene along a row goes on
// outside every band. Each return of an organized chunk next to one of the body's (inside already)
// in its row, nearer than it by more than jump and than kRampNearerShare of its range (where the
// ground meets a wall, the return beside it lies about as far), is the body's when the scene past
// it lies farther (sceneFarther), and then so is the next one out. Along the row only: across
// rows, the ground at a grazing angle climbs as a ramp would.
template <typename Scalar>
void RayTest::markRampsBesideBody(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz,
                                  const RowView& row, uint8_t* inside) const
{
  const auto rangeAt = [&](uint32_t i) {
    return (pointAt<Scalar>(chunk + std::size_t(i) * step, xyz) - options_.origin).norm();
  };
  // whether return i, outside, goes on the ramp rising from the body's return beside it (dc away from it)
  const auto onRamp = [&](uint32_t i, int dc) {
    const double range = rangeAt(i), nearer = rangeAt(i - dc);
    return nearer < range - jump_ && nearer < kRampNearerShare * range &&
           sceneFarther<Scalar>(chunk, i, step, xyz, row, dc, 0, range, nearer, ramp_read_);
  };
  // each run of the body's returns: the ramps on its right first, then (the runs as those leave
  // them) on its left
  for (const int dc : {1, -1})
    for (uint32_t i = 0;;)
    {
      const void* body = std::memchr(inside + i, 1, n - i);  // most chunks: none of the body
      if (!body)
        break;
      const uint32_t first = uint32_t(static_cast<const uint8_t*>(body) - inside);
      for (i = first; i < n && inside[i];)
        ++i;
      if (dc > 0)
        for (; i < n && !inside[i] && onRamp(i, 1); ++i)
          inside[i] = 1;
      else
        for (uint32_t k = first; k-- > 0 && !inside[k] && onRamp(k, -1);)
          inside[k] = 1;
    }
}

// Whether a return the parts cast `shadow` on is the body's: behind the band only when it lies in
// front of the scene beside it, which a cloud without its grid cannot tell (then it is), or in front
// of another part (meets_beyond(): a mixed pixel of two parts).
template <typename Scalar, typename MeetsBeyond>
bool RayTest::isBody(Shadow shadow, const uint8_t* chunk, uint32_t i, std::size_t step, const XyzAccess& xyz,
                     const std::optional<RowView>& row, double range, double band_entry,
                     const MeetsBeyond& meets_beyond) const
{
  if (shadow != Shadow::Band)
    return shadow == Shadow::Body;
  return !row || inFrontOfScene<Scalar>(chunk, i, step, xyz, *row, range, band_entry) || meets_beyond();
}

// The returns of an organized chunk (one run of a row) kept in a band (in_band) whose neighbours in
// the row are both the body's (inside it, or by the ray test) and lie as far (within
// range_tolerance * kJumpShare): the body's too. A part's noise seen at a grazing angle, just past
// its padding, between returns that are not. No verdict here depends on another: a return it takes
// is read only by its neighbours' tests, and they are the body's already.
template <typename Scalar>
void RayTest::markBetweenBody(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz,
                              const std::vector<uint32_t>& in_band, uint8_t* inside) const
{
  const auto rangeAt = [&](uint32_t i) {
    return (pointAt<Scalar>(chunk + std::size_t(i) * step, xyz) - options_.origin).norm();
  };
  for (const uint32_t i : in_band)
  {
    if (i == 0 || i + 1 >= n || !inside[i - 1] || !inside[i + 1])
      continue;
    const double range = rangeAt(i);
    inside[i] |= std::abs(rangeAt(i - 1) - range) <= jump_ && std::abs(rangeAt(i + 1) - range) <= jump_;
  }
}

// Each box posed at the point's own time, every part tested (a scan's few beams need no prefilter).
template <typename Scalar>
void RayTest::markMoving(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz, uint8_t* inside,
                         const Eigen::Isometry3d* poses, const std::optional<RowView>& row,
                         std::vector<uint32_t>& in_band) const
{
  std::vector<Eigen::Isometry3d> box_from_cloud(moving_.size());  // each box at the point's time
  for (uint32_t i = 0; i < n; ++i)
  {
    const uint8_t* point = chunk + i * step;
    const Eigen::Vector3d p = pointAt<Scalar>(point, xyz);
    if (inside[i] || !p.allFinite())
      continue;
    const double f = poses ? 0 : clock_->fraction(point);
    for (std::size_t k = 0; k < moving_.size(); ++k)
      box_from_cloud[k] = poses ? poses[i * moving_.size() + k] : moving_[k].motion.at(f);
    double entry = 0;  // the farthest band's
    // each part of each box with the origin and p in the part's frame
    const auto each_part = [&](const auto& visit) {
      for (std::size_t k = 0; k < moving_.size(); ++k)
      {
        const Eigen::Vector3d p_box = box_from_cloud[k] * p, o_box = box_from_cloud[k] * options_.origin;
        for (const RayPart& ray : moving_[k].parts)
          if (visit(ray, ray.part.part_from_box * o_box, ray.part.part_from_box * p_box))
            return true;
      }
      return false;
    };
    Shadow most = Shadow::None;
    each_part([&](const RayPart& ray, const Eigen::Vector3d& o, const Eigen::Vector3d& q) {
      double e = 0;
      const Shadow s = containsPoint(ray.model, o) ? Shadow::None : shadowOf(ray, o, q, options_, &e);
      most = std::max(most, s);
      entry = std::max(entry, e);
      return s == Shadow::Body;
    });
    const auto meets_beyond = [&] {
      return each_part([&](const RayPart& ray, const Eigen::Vector3d& o, const Eigen::Vector3d& q) {
        return aabb_body_filter::meetsBeyond(ray, o, q, options_.max_shadow > 0 ? options_.max_shadow : kBeyondReach);
      });
    };
    inside[i] = isBody<Scalar>(most, chunk, i, step, xyz, row, (p - options_.origin).norm(), entry, meets_beyond);
    if (most == Shadow::Band && !inside[i])
      in_band.push_back(i);
  }
}

namespace
{
// The bounds a return's squared range and direction must meet for the exact tests, widened for
// float rounding: every return the exact tests could take passes, a few more do.
template <typename Scalar>
struct LookTest
{
  Scalar o[3], v[3];
  Scalar near2, far2, cone2, min2;
  bool around;
  Scalar axis[3], cos2;  // the looking cone: its unit axis, cos |cos| of its half angle (up to 180 degrees)
  bool everywhere;
};

// Sets looks[i] for the returns of a chunk that the ray test or ~min_range may remove: most returns
// do not look at the robot. Branch-free, so that the compiler vectorizes it (AVX2 where the CPU
// has it); a NaN coordinate fails every comparison.
template <typename Scalar>
__attribute__((target_clones("avx2", "default"))) void markLooking(const Scalar* __restrict__ x,
                                                                    const Scalar* __restrict__ y,
                                                                    const Scalar* __restrict__ z, uint32_t n,
                                                                    const LookTest<Scalar> t,
                                                                    const uint8_t* __restrict__ inside,
                                                                    uint8_t* __restrict__ looks)
{
  for (uint32_t i = 0; i < n; ++i)
  {
    const Scalar dx = x[i] - t.o[0], dy = y[i] - t.o[1], dz = z[i] - t.o[2];
    const Scalar range2 = dx * dx + dy * dy + dz * dz, along = dx * t.v[0] + dy * t.v[1] + dz * t.v[2];
    const Scalar toward = dx * t.axis[0] + dy * t.axis[1] + dz * t.axis[2];
    const bool in_cone = (t.around | (along * std::abs(along) >= range2 * t.cone2)) &
                         (t.everywhere | (toward * std::abs(toward) >= range2 * t.cos2));
    looks[i] = (inside[i] == 0) & ((range2 < t.min2) | ((range2 >= t.near2) & (range2 <= t.far2) & in_cone));
  }
}

}  // namespace

namespace
{

// A ray's direction d (cloud frame) in the part's frame, as the rows of its slabs turn it: every
// slab of one part shares them.
inline void turned(const Slabs<float>& t, float dx, float dy, float dz, float (&v)[3])
{
  for (int i = 0; i < 3; ++i)
    v[i] = t.r[i][0] * dx + t.r[i][1] * dy + t.r[i][2] * dz;
}

// Clips [near, far] (shares of d = p - origin, turned to v, |d| = length) to the slabs' bounds grown
// by spread per metre.
inline void clipBetween(const Slabs<float>& t, const float (&v)[3], float length, float& near, float& far,
                        int& outside)
{
  const float grow = t.spread * length;
  for (int i = 0; i < 3; ++i)
  {
    clipSlab(-(v[i] + grow), t.below[i], near, far, outside);  // its min
    clipSlab(v[i] - grow, t.above[i], near, far, outside);     // its max
  }
}

// Clips the segment of a ray (v: d = p - origin turned, |d| = length), from `from` m of the origin
// out to `extend` past p, to the slabs' bounds grown by spread per metre: [near, far] along s =
// distance / length, so that no ray is normalized; `outside` when a slab holds none of it.
inline void clipToSlabs(const Slabs<float>& t, const float (&v)[3], float length, float& near, float& far,
                        int& outside)
{
  near = t.from / length, far = 1 + t.extend / length;
  clipBetween(t, v, length, near, far, outside);
}

// Whether the ray between near and far (shares of d, as clipToSlabs's) can meet the bounds.
inline bool meetsSlabsBetween(const Slabs<float>& t, const float (&v)[3], float length, float near, float far)
{
  int outside = 0;
  clipBetween(t, v, length, near, far, outside);
  return (outside == 0) & (near <= far);
}

// Whether the segment can meet the bounds: every ray clipPart's slabs let through, a few more.
inline bool meetsSlabs(const Slabs<float>& t, const float (&v)[3], float length)
{
  float near, far;
  int outside = 0;
  clipToSlabs(t, v, length, near, far, outside);
  return (outside == 0) & (near <= far);
}

// Sets meets[k] for the rays that can meet the part's slabs, and meets_inner[k] for those that can
// meet its inner's. Branch-free, so that the compiler vectorizes it (AVX2 where the CPU has it).
__attribute__((target_clones("avx2", "default"))) void meetSlabs(const float* __restrict__ dx,
                                                                 const float* __restrict__ dy,
                                                                 const float* __restrict__ dz,
                                                                 const float* __restrict__ length, uint32_t n,
                                                                 const Slabs<float> t, const Slabs<float> inner,
                                                                 uint8_t* __restrict__ meets,
                                                                 uint8_t* __restrict__ meets_inner)
{
  for (uint32_t k = 0; k < n; ++k)
  {
    float v[3];
    turned(t, dx[k], dy[k], dz[k], v);
    meets[k] = meetsSlabs(t, v, length[k]);
    meets_inner[k] = meetsSlabs(inner, v, length[k]);
  }
}

// Clears meets[k] for a part near the origin where the ray meets neither its model's slabs within
// kMaxPaddingAngle nor its own beyond them (as shadowOf tests it).
__attribute__((target_clones("avx2", "default"))) void meetNearSlabs(const float* __restrict__ dx,
                                                                     const float* __restrict__ dy,
                                                                     const float* __restrict__ dz,
                                                                     const float* __restrict__ length, uint32_t n,
                                                                     const Slabs<float> model,
                                                                     const Slabs<float> farther,
                                                                     uint8_t* __restrict__ meets)
{
  for (uint32_t k = 0; k < n; ++k)
  {
    float v[3];
    turned(model, dx[k], dy[k], dz[k], v);
    meets[k] &= meetsSlabs(model, v, length[k]) | meetsSlabs(farther, v, length[k]);
  }
}

// Clears meets[k] for the rays that surely enter the bounds (`inside`, shrunk: no later than they
// say) more than `before` m in front of their return: a box of air says nothing of them.
__attribute__((target_clones("avx2", "default"))) void clearThroughAir(const float* __restrict__ dx,
                                                                       const float* __restrict__ dy,
                                                                       const float* __restrict__ dz,
                                                                       const float* __restrict__ length, uint32_t n,
                                                                       const Slabs<float> inside, float before,
                                                                       uint8_t* __restrict__ meets)
{
  for (uint32_t k = 0; k < n; ++k)
  {
    float v[3], near, far;
    int outside = 0;
    turned(inside, dx[k], dy[k], dz[k], v);
    clipToSlabs(inside, v, length[k], near, far, outside);
    meets[k] &= !((outside == 0) & (near <= far) & (length[k] * (1 - near) >= before));
  }
}

// Fills rays [n, the next multiple of 8, at most `room`) of a group's float columns with its last
// ray, n > 0: the vectorized passes then run no scalar tail. Returns that count.
uint32_t toWholeVectors(float* x, float* y, float* z, float* length, uint32_t n, uint32_t room)
{
  const uint32_t lanes = std::min(room, (n + 7) / 8 * 8);
  for (uint32_t k = n; k < lanes; ++k)
    x[k] = x[n - 1], y[k] = y[n - 1], z[k] = z[n - 1], length[k] = length[n - 1];
  return lanes;
}

// Sets meets[k] for the rays that, from `room` m short of their return out to `far` m from the
// origin, can meet the slabs.
__attribute__((target_clones("avx2", "default"))) void meetSlabsPast(const float* __restrict__ dx,
                                                                     const float* __restrict__ dy,
                                                                     const float* __restrict__ dz,
                                                                     const float* __restrict__ length, uint32_t n,
                                                                     const Slabs<float> t, float far, float room,
                                                                     uint8_t* __restrict__ meets)
{
  for (uint32_t k = 0; k < n; ++k)
  {
    float v[3];
    turned(t, dx[k], dy[k], dz[k], v);
    meets[k] = meetsSlabsBetween(t, v, length[k], 1 - room / length[k], far / length[k]);
  }
}

// Whether any ray of a group (unit directions within half angle g of `axis`: cos_g, sin_g; the
// longest `length` m) can meet the slabs: meetSlabs over every direction of the group at once, each
// bound with the direction that favours it most, so it lets through every ray meetSlabs would.
bool groupMeetsSlabs(const PartSlabs& t, const Eigen::Vector3d& axis, double cos_g, double sin_g, double length)
{
  constexpr double kWider = 1e-9;  // rounding of the rays' own directions
  double near = t.from, far = length + t.extend;
  int outside = 0;
  for (int i = 0; i < 3; ++i)
  {
    // the range of a unit direction's component along row i within the cone: cos(angle -+ g)
    const double c = t.r[i][0] * axis.x() + t.r[i][1] * axis.y() + t.r[i][2] * axis.z();
    const double s = std::sqrt(std::max(0.0, 1 - c * c));
    const double hi = c >= cos_g ? 1.0 : c * cos_g + s * sin_g;
    const double lo = c <= -cos_g ? -1.0 : c * cos_g - s * sin_g;
    clipSlab(-(hi + kWider + t.spread), t.below[i], near, far, outside);
    clipSlab(lo - kWider - t.spread, t.above[i], near, far, outside);
  }
  return outside == 0 && near <= far;
}
}  // namespace

PartSlabs RayTest::slabsOf(const Part& part, const BoxPart& bounds, double spread, double from) const
{
  PartSlabs slabs;
  const Eigen::Matrix3d r = part.part_from_cloud.linear();
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
      slabs.r[i][j] = r(i, j);
    slabs.below[i] = part.origin[i] - bounds.min[i] + kSlabSlack;
    slabs.above[i] = bounds.max[i] - part.origin[i] + kSlabSlack;
  }
  slabs.spread = spread;
  slabs.extend = options_.range_tolerance;
  slabs.from = from;
  return slabs;
}

// Whether each ray of a group can meet the part as shadowOf tests it: its padded bounds, and for a
// part near the origin, where the ray meets them within padding / tan(kMaxPaddingAngle), the
// model's bounds within that angle as well; and whether it can meet the part's inner.
void RayTest::meetPart(const Part& part, const float* dx, const float* dy, const float* dz, const float* length,
                       uint32_t count, uint8_t* meets, uint8_t* meets_inner) const
{
  meetSlabs(dx, dy, dz, length, count, part.fast, part.inner_fast, meets, meets_inner);
  if (part.part.near && std::find(meets, meets + count, 1) != meets + count)
    meetNearSlabs(dx, dy, dz, length, count, part.model_fast, part.far_fast, meets);
  // the robot's AABB: what lies more than range_tolerance past where a ray enters it is not its
  // (shadowBehind); float's rounding kept off that bound
  if (part.part.part.fill == PartFill::RobotBox)
    clearThroughAir(dx, dy, dz, length, count, part.air, float(options_.range_tolerance + 1e-4), meets);
}

// Sets meets[k] for the rays of a group (float, cloud frame) that, past their return out to the
// part's far side, can meet its bounds as meetsBeyond tests them: the part's slabs in float, wider
// than its own bounds. A part posed between two boxes: every ray (its bounds at its own pose say nothing).
void RayTest::mayMeetBeyond(const Part& part, const float* dx, const float* dy, const float* dz,
                            const float* length, uint32_t count, uint8_t* meets) const
{
  if (part.next != kNone)
  {
    std::fill(meets, meets + count, 1);
    return;
  }
  constexpr float kRoom = 1e-4f;  // m: float's rounding of the range and the far side, with room to spare
  meetSlabsPast(dx, dy, dz, length, count, part.fast, float(part.sphere.far_side + kRoom), kRoom, meets);
}

// Sets through[k] for the rays of a group (within ~max_shadow_distance) that surely pass through
// the inner of a candidate of their box: shadowOf finds their returns the body's at its first test.
// Each part tests only the rays its inner's slabs let through and no part before it took.
void RayTest::markThroughInner(const GroupRay* rays, uint32_t count, const float* fx, const float* fy,
                               const float* fz, const float* flength, const uint8_t* chunk, std::size_t step,
                               const GroupScratch& scratch, uint8_t* through) const
{
  std::fill(through, through + count, 0);
  std::size_t first[kGroup], last[kGroup];  // each ray's parts, at its time: found when a part needs them
  bool found = false;
  uint32_t index[kGroup];
  float x[kGroup], y[kGroup], z[kGroup], length[kGroup];
  uint8_t met[kGroup];
  for (std::size_t c = 0; c < scratch.candidates.size(); ++c)
  {
    const std::size_t j = scratch.candidates[c];
    const SureShape& inner = parts_[j].sure;
    if (!inner.usable)
      continue;
    const uint8_t* meets_inner = scratch.meets_inner.data() + c * kGroup;
    if (!std::memchr(meets_inner, 1, count))
      continue;  // most parts: no ray of the group near their inner
    for (uint32_t k = 0; k < count && !found; ++k)
      std::tie(first[k], last[k]) = partsAt(whenOf(chunk + rays[k].i * step));
    found = true;
    uint32_t m = 0;
    for (uint32_t k = 0; k < count; ++k)
      if (meets_inner[k] && !through[k] && j >= first[k] && j < last[k] && withinMaxShadow(options_, rays[k].range))
      {
        index[m] = k;
        x[m] = fx[k], y[m] = fy[k], z[m] = fz[k], length[m] = flength[k];
        ++m;
      }
    if (m == 0)
      continue;
    const uint32_t lanes = toWholeVectors(x, y, z, length, m, kGroup);
    markSurelyMet(inner, x, y, z, length, lanes, float(options_.range_tolerance), met);
    for (uint32_t t = 0; t < m; ++t)
      through[index[t]] = met[t];
  }
}

// The exact tests of a group of returns (rays[k]: point k, its direction d and squared range; `sum`
// the sum of their unit directions): the parts whose cone meets the group's first, the rays that
// meet each one's bounds next, then each return against those.
template <typename Scalar>
void RayTest::markGroup(const GroupRay* rays, uint32_t count, const Eigen::Vector3d& sum, const uint8_t* chunk,
                        std::size_t step, const XyzAccess& xyz, uint8_t* inside, const std::optional<RowView>& row,
                        GroupScratch& scratch) const
{
  const Eigen::Vector3d axis = sum.normalized();
  double cos_spread = 1;
  double length[kGroup];
  float fx[kGroup], fy[kGroup], fz[kGroup], flength[kGroup];  // for the slabs
  for (uint32_t k = 0; k < count; ++k)
  {
    length[k] = rays[k].range;
    cos_spread = std::min(cos_spread, axis.dot(rays[k].d) / length[k]);
    fx[k] = float(rays[k].d.x()), fy[k] = float(rays[k].d.y()), fz[k] = float(rays[k].d.z());
    flength[k] = float(length[k]);
  }
  // the float passes run over whole vectors of 8 rays, the last ray standing in for the missing ones
  const uint32_t lanes = toWholeVectors(fx, fy, fz, flength, count, kGroup);
  const double sin_spread = std::sqrt(std::max(0.0, 1 - cos_spread * cos_spread));
  const double longest = *std::max_element(length, length + count);
  std::vector<std::size_t>& candidates = scratch.candidates;
  std::vector<std::size_t>& in_cone = scratch.in_cone;
  candidates.clear();
  in_cone.clear();
  // whether some ray of the group may meet the part: its cones, then its bounds out to `reach` m
  // (a part posed between two boxes: its bounds at its own pose say nothing)
  const auto conesMeet = [&](const Part& part) {
    return part.tested && part.cone.meets(axis, cos_spread, sin_spread) &&
           (part.next != kNone || part.within.meets(axis, cos_spread, sin_spread));
  };
  const auto boundsMeet = [&](const Part& part, double reach) {
    return part.next != kNone || groupMeetsSlabs(part.slabs, axis, cos_spread, sin_spread, reach);
  };
  for (const std::size_t j : farthest_first_)
    if (conesMeet(parts_[j]))
    {
      in_cone.push_back(j);
      if (boundsMeet(parts_[j], longest))
        candidates.push_back(j);
    }
  if (candidates.empty())
    return;  // most groups: their returns look past every part
  // The parts a return's ray may meet past it, out to the farthest part (meetsBeyond): found for
  // the group when a return first needs them. Not the candidates: those lie within the group's
  // longest ray, and a return's verdict must not hang on the returns beside it.
  // Each with the rays of the group that may meet it past their return, in float (most rays past
  // a return miss the parts beside it).
  bool beyond_found = false;
  const auto partsBeyond = [&]() -> const std::vector<std::size_t>& {
    if (!beyond_found)
    {
      scratch.beyond.clear();
      for (const std::size_t j : in_cone)
        if (parts_[j].part.part.fill != PartFill::RobotBox && boundsMeet(parts_[j], all_.far_side))
          scratch.beyond.push_back(j);
      scratch.meets_beyond.resize(scratch.beyond.size() * kGroup);
      for (std::size_t b = 0; b < scratch.beyond.size(); ++b)
        mayMeetBeyond(parts_[scratch.beyond[b]], fx, fy, fz, flength, lanes, scratch.meets_beyond.data() + b * kGroup);
      beyond_found = true;
    }
    return scratch.beyond;
  };
  scratch.meets.resize(candidates.size() * kGroup);
  scratch.meets_inner.resize(candidates.size() * kGroup);
  for (std::size_t c = 0; c < candidates.size(); ++c)
  {
    uint8_t* meets = scratch.meets.data() + c * kGroup;
    uint8_t* meets_inner = scratch.meets_inner.data() + c * kGroup;
    const Part& part = parts_[candidates[c]];
    if (part.next != kNone)
    {
      std::fill(meets, meets + count, 1);  // posed between two boxes: its bounds at its own pose say nothing
      std::fill(meets_inner, meets_inner + count, 1);
    }
    else
      meetPart(part, fx, fy, fz, flength, lanes, meets, meets_inner);
  }
  uint8_t through[kGroup];
  markThroughInner(rays, count, fx, fy, fz, flength, chunk, step, scratch, through);
  // read once: the stores to inside[] below may alias any byte, the vectors' own pointers too
  const std::size_t n_candidates = candidates.size();
  const std::size_t* const candidate = candidates.data();
  const uint8_t* const meets = scratch.meets.data();
  const uint8_t* const meets_inner = scratch.meets_inner.data();
  for (uint32_t k = 0; k < count; ++k)
  {
    const auto& [i, p, d, range2, range] = rays[k];
    if (through[k])
    {
      inside[i] = 1;  // most returns of the body: shadowOf says so at its first test
      continue;
    }
    bool meets_any = false;
    for (std::size_t c = 0; c < n_candidates; ++c)
      meets_any |= meets[c * kGroup + k] != 0;
    if (!meets_any)
      continue;  // no part's bounds in its way: neither shadowed nor in front of one
    const std::optional<When> when = whenOf(chunk + i * step);
    const auto [begin_k, end_k] = partsAt(when);
    const double towards_next = when ? when->towards_next : 0;
    Shadow most = Shadow::None;
    double entry = 0;  // the farthest band's
    for (std::size_t c = 0; c < n_candidates && most != Shadow::Body; ++c)
    {
      const std::size_t j = candidate[c];
      if (j < begin_k || j >= end_k || !meets[c * kGroup + k])
        continue;
      double e = 0;
      most = std::max(most, shadows(parts_[j], p, d, range2, towards_next, &e, meets_inner[c * kGroup + k]));
      entry = std::max(entry, e);
    }
    const auto meets_beyond = [&] {
      if (range2 > all_.far_side * all_.far_side)
        return false;  // beyond every part: most returns behind the body
      const std::vector<std::size_t>& beyond = partsBeyond();
      for (std::size_t b = 0; b < beyond.size(); ++b)
      {
        const std::size_t j = beyond[b];
        if (scratch.meets_beyond[b * kGroup + k] && j >= begin_k && j < end_k && meetsBeyond(parts_[j], p, d, towards_next))
          return true;
      }
      return false;
    };
    inside[i] = isBody<Scalar>(most, chunk, i, step, xyz, row, length[k], entry, meets_beyond);
    if (most == Shadow::Band && !inside[i])
      scratch.in_band.push_back(i);
  }
}

template <typename Scalar>
void RayTest::mark(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz,
                   const XyzColumns<Scalar>& columns, uint8_t* inside,
                   const Eigen::Isometry3d* moving_poses, const std::optional<RowView>& row) const
{
  GroupScratch& scratch = scratch_;
  scratch.in_band.clear();
  if (!moving_.empty())
    markMoving<Scalar>(chunk, n, step, xyz, inside, moving_poses, row, scratch.in_band);
  if (any_tested_ || options_.min_range > 0)
    markStill<Scalar>(chunk, n, step, xyz, columns, inside, row, scratch);
  if (row && !scratch.in_band.empty())
    markBetweenBody<Scalar>(chunk, n, step, xyz, scratch.in_band, inside);
  if (row && !far_side_.empty())
    far_side_.mark<Scalar>(chunk, n, step, xyz, columns, inside, *row);
  if (row && options_.enabled)
    markRampsBesideBody<Scalar>(chunk, n, step, xyz, *row, inside);
}

// mark's parts that do not move during the sweep: the returns that look at them in groups.
template <typename Scalar>
void RayTest::markStill(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz,
                        const XyzColumns<Scalar>& columns, uint8_t* inside, const std::optional<RowView>& row,
                        GroupScratch& scratch) const
{
  const double min_range2 = options_.min_range * options_.min_range;
  LookTest<Scalar> look;
  for (int k = 0; k < 3; ++k)
  {
    look.o[k] = Scalar(options_.origin[k]);
    look.v[k] = Scalar(all_.v[k]);
  }
  const double wide = 1 + kLookSlack, narrow = 1 - kLookSlack, tiny = kLookSlack * 1e-3;
  look.min2 = options_.min_range > 0 ? Scalar(min_range2 * wide + tiny) : Scalar(-1);
  look.near2 = any_tested_ ? Scalar(all_.near2 * narrow - tiny) : std::numeric_limits<Scalar>::infinity();
  look.far2 = Scalar(all_.far2 * wide + tiny);
  look.cone2 = Scalar(all_.cone2 * narrow - tiny);
  look.around = all_.around_origin;
  for (int k = 0; k < 3; ++k)
    look.axis[k] = Scalar(looking_.axis[k]);
  look.cos2 = Scalar(looking_.cos_half * std::abs(looking_.cos_half));
  look.everywhere = looking_.everywhere;

  GroupRay rays[kGroup];
  constexpr uint32_t kBlock = 512;
  uint8_t looks[kBlock];
  uint32_t index[kBlock];
  for (uint32_t block = 0; block < n; block += kBlock)
  {
    const uint32_t m = std::min(kBlock, n - block);
    markLooking<Scalar>(columns.x + block, columns.y + block, columns.z + block, m, look, inside + block, looks);
    const uint32_t looking = flaggedIndices(looks, m, false, index);
    for (uint32_t k = 0; k < looking; ++k)
      index[k] += block;
    for (uint32_t next = 0; next < looking;)
    {
      // a group: the returns of kGroup columns that look at the robot, and the cone around their directions
      uint32_t count = 0;
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (const uint32_t first = index[next]; next < looking && index[next] < first + kGroup; ++next)
      {
        const uint32_t i = index[next];
        const Eigen::Vector3d p(columns.x[i], columns.y[i], columns.z[i]);
        if (!p.allFinite())
          continue;
        const Eigen::Vector3d d = p - options_.origin;
        const double range2 = d.squaredNorm();
        if (range2 < min_range2)
        {
          inside[i] = 1;
          continue;
        }
        // a return at the origin (some drivers' "no return") has no direction: it would make the
        // group's none, and the group would skip every part
        if (!any_tested_ || !(range2 > 0) || !inSphere(all_, d, range2))
          continue;
        const double range = std::sqrt(range2);
        rays[count++] = GroupRay{i, p, d, range2, range};
        sum += d * (1 / range);
      }
      if (count > 0)
        markGroup<Scalar>(rays, count, sum, chunk, step, xyz, inside, row, scratch);
    }
  }
}

template void RayTest::mark<float>(const uint8_t*, uint32_t, std::size_t, const XyzAccess&, const XyzColumns<float>&,
                                   uint8_t*,
                                   const Eigen::Isometry3d*, const std::optional<RowView>&) const;
template void RayTest::mark<double>(const uint8_t*, uint32_t, std::size_t, const XyzAccess&,
                                    const XyzColumns<double>&, uint8_t*,
                                    const Eigen::Isometry3d*, const std::optional<RowView>&) const;

}  // namespace aabb_body_filter
