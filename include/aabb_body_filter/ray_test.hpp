// The ray test for real lidar returns (ROS-free). A return p is the robot's when the segment from the
// sensor's origin o to p, extended by `range_tolerance` beyond p, meets a body part, and p lies no
// farther than `max_shadow` behind where the segment enters it: noisy returns just in front of and
// behind the surface, the mixed pixels ("veil") beside its edges, and anything seen "through" the
// body, which a lidar cannot see. Boxes around the body hold air too (PartFill): a link's box hides
// only what lies behind its outline (its core is air as much as link), the robot's AABB nothing
// beyond `range_tolerance`. A part that contains the origin (the lidar's mount, an AABB around a
// robot that carries its lidar) would shadow everything: it is left out of the test (the
// whole-robot AABB's far side is tested still, as every such box's: far_side.hpp). In an organized
// cloud a mixed pixel's ramp along its row, past every band, goes too (markRampsBesideBody).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "aabb_body_filter/box.hpp"
#include "aabb_body_filter/chunk_view.hpp"
#include "aabb_body_filter/cloud_layout.hpp"
#include "aabb_body_filter/far_side.hpp"
#include "aabb_body_filter/point_time.hpp"
#include "aabb_body_filter/sure_hit.hpp"

namespace aabb_body_filter
{
struct RayOptions
{
  bool enabled = false;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the sensor's origin in the cloud's (scan's) frame
  double range_tolerance = 0;  // m beyond the return
  double max_shadow = 0;       // m behind the part; 0: unlimited
  double min_range = 0;        // m: returns nearer the origin are removed (the sensor's housing); 0: none
  double spread = 0;           // the footprint's radius per metre along the ray: footprintSpread(divergence)
  double padding = 0;          // m each part grows by for the robot's error from its model (rayPadding)
  // s (~motion_tolerance): with box_times, each part grows by its travel over this time as well (its speed
  // between the boxes beside it), for joint states that come late.
  double motion_tolerance = 0;
  bool organized = false;      // the returns beside each one are known (RayTest::mark's row)
  // With per-point times and one time per box (its stamp, s after the cloud's, ascending),
  // each point is tested against the body posed at its own time, between the boxes around it: a
  // sensor or a part that moves during the sweep would otherwise shadow with every pose it had.
  std::optional<PointTime> time;
  std::vector<double> box_times;
};

// The ray test tests each part without its padding, grown along the ray by the beam's footprint
// (its centre ray passes within distance * tan(divergence / 2) of a part the footprint touches) and
// by rayPadding, plus this (m, float rounding of a float32 point).
constexpr double kRaySlack = 1e-6;

// The angle (rad, 4 degrees) a part's padding may add to it as seen from the origin: a part a few
// centimetres from the lidar, grown by a centimetre, would put a wide cone of the scene in its band.
// A robot's parts stand a few millimetres off their model, which at the 2.5 cm from the demo's
// lidar to its head is more than 3 degrees; every degree more widens the band of the parts beside
// the sensor (the hexapod's ray test: a tenth more work at 4 degrees, two fifths at 6).
constexpr double kMaxPaddingAngle = 0.069813;

// What a part grows by `distance` m from the origin: `padding` (m), at most distance *
// tan(kMaxPaddingAngle).
inline double rayPadding(double padding, double distance)
{
  return std::min(padding, std::max(distance, 0.0) * std::tan(kMaxPaddingAngle));
}

// The footprint's radius per metre along the ray of a beam whose footprint has this full angle (rad).
inline double footprintSpread(double divergence) { return std::tan(divergence / 2); }

// A part as the ray test sees it: grown by the padding, and where the padding would reach past
// kMaxPaddingAngle (`near` the origin) met by the ray within that angle of the model as well, so the
// band is rayPadding wide where the ray passes the part's rim. Beside them the model (what the origin
// must lie outside of), the model shrunk by the padding (what surely is the body's: the real part
// stands within the padding of its model, either way; near the origin too, where the angle bounds
// only the growth, since a part's rim a few centimetres away lies farther), and for a link's box
// its core: the box shrunk by its padding and that growth (none when nothing is left). A ray
// through the core sees through the box's air.
struct RayPart
{
  BoxPart part;
  BoxPart model;
  bool near = false;
  BoxPart inner;
  std::optional<BoxPart> core;
  double padding = 0;  // m: the options' padding plus its motion allowance
  bool inner_within_model = false;  // inner lies inside model: a ray that meets inner meets model and part
};

// A Gaussian beam's width at half maximum over its width at 1/e^2 (~beam_divergence): 1 / 1.699.
// Behind the part its half maximum meets, a return is the body's; behind its tails, a mixed pixel
// only when it lies in front of the scene beside it.
constexpr double kHalfMaximumShare = 0.5887;

// A mixed pixel lies between two returns beside it by more than this share of range_tolerance each
// way (5 cm of 0.1 m: 2 sigma of a 1 cm lidar's surface carried over from two returns beyond, and
// the return on the other side must be nearer by as much).
constexpr double kJumpShare = 0.5;

// Where a mixed pixel's footprint meets the surface behind the body, it meets it on the side away
// from the body: the surface it is measured against is carried back to this share of a step of the
// grid short of the return's own direction.
constexpr double kFootprintLead = 0.25;

// How many returns beside one inFrontOfScene climbs to find the scene: a beam whose footprint's
// tails span twelve steps of the grid makes a ramp of mixed pixels that long.
constexpr int kRampSteps = 12;

// Past the grid's edge (the cloud's first or last row or column) the return on the body's side is
// unseen: the part whose band the ray is in stands for it, and the scene at the first step on the
// other side must lie farther than the return, carried back to it, by this share of range_tolerance
// (7.5 cm of 0.1 m: without the nearer return, the ground's noise seen at a grazing angle must not
// pass for a mixed pixel).
constexpr double kUnseenJumpShare = 0.75;

// The return beside a mixed pixel on the body's side lies nearer than this share of the way from
// the band to it: the body, or a mixed pixel nearer the body. The ground beside a return of the
// ground, where it meets a wall, lies about as far as the return.
constexpr double kNearerShare = 0.85;

// A return past a part's band goes on the body's ramp of mixed pixels only when the body's return
// beside it lies nearer than this share of its range (RayTest::markRampsBesideBody).
constexpr double kRampNearerShare = 0.9;

// What a part does to a return, in rising order: of several parts, the highest says.
enum class Shadow
{
  None,
  Band,  // behind the part only where the beam's tails or rayPadding meet it: the body's if a mixed pixel
  Body,  // the body's: about its surface, or behind where the beam's half maximum meets its model
};

// Whether a ray through the part's inner makes a return within ~max_shadow_distance the body's,
// whatever else it meets (shadowOf's first test): a shape's, whose inner lies within its model.
inline bool innerDecides(const RayPart& part) { return part.part.fill == PartFill::Body && part.inner_within_model; }
inline bool withinMaxShadow(const RayOptions& options, double range)
{
  return options.max_shadow <= 0 || range <= options.max_shadow;
}

// Whether p is shadowed by the part as the ray test says (o and p in the part's frame); `entry`, when
// given, is set to where the ray meets the part as it tests it (m from o) if it casts a Band.
// `may_meet_inner` false: the caller knows the ray misses the part's inner (its slabs do).
Shadow shadowOf(const RayPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, const RayOptions& options,
                double* entry = nullptr, bool may_meet_inner = true);
inline bool shadowedBy(const RayPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, const RayOptions& options)
{
  return shadowOf(part, o, p, options) != Shadow::None;
}

// How far past a return a moving part is looked for when ~max_shadow_distance is 0 (unlimited), m.
constexpr double kBeyondReach = 10.0;

// Whether the ray from o through p, up to `reach` m past p, meets the part (o and p in the part's
// frame): a return in front of a shape or a link's box, behind another part's band, is a mixed pixel
// of the two (the head's rim and the trunk behind it). The robot's AABB, mostly air, never is.
bool meetsBeyond(const RayPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, double reach);

// Whether o (in the part's frame) lies inside the part.
bool containsPoint(const BoxPart& part, const Eigen::Vector3d& o);

// A box's parts as the ray test sees them (the box itself, the robot's AABB, when it has none), each
// without its padding, grown by kRaySlack and options.padding plus motion[i] when given (m, part i's
// travel over the motion tolerance; `origin` in the box's frame); the part frames are relative to the box.
std::vector<RayPart> rayParts(const Box& box, const Eigen::Vector3d& origin, const RayOptions& options,
                              const std::vector<double>& motion = {});

// How far each part of each box travels (m, in the cloud's frame: its bounds' farthest corner) over
// `tolerance` s, at its speed between its own box and the box before and after it (the fastest), when
// they hold the same parts; 0 where no box beside it does. `times`: the boxes' (s, ascending).
std::vector<std::vector<double>> motionAllowances(const std::vector<Box>& boxes, const std::vector<double>& times,
                                                  double tolerance);


// What the log says of the parts the ray test leaves out ("" for a whole-robot box).
std::string leftOutLine(const std::vector<std::string>& parts);

// A part's bounds as the ray test clips them first (clipPart's slabs), for a group of rays at once:
// the rows of part <- cloud, the room from the origin (in the part's frame) to each bound, the
// footprint's spread and how far past a return the segment reaches.
template <typename Scalar>
struct Slabs
{
  Scalar r[3][3], below[3], above[3];
  Scalar spread, extend;
  Scalar from;  // m from the origin where the segment starts
};
using PartSlabs = Slabs<double>;

// The ray test of one cloud's boxes, prepared once: parts that contain the origin left out, the
// parts' bounding spheres as seen from the origin for the prefilter.
class RayTest
{
public:
  // Boxes with a pose at the sweep's end are posed at each point's time, read by `clock`.
  RayTest(const std::vector<Box>& boxes, const RayOptions& options, const std::optional<SweepClock>& clock = std::nullopt);

  bool active() const { return options_.enabled || options_.min_range > 0; }
  // The box (cloud frame, about the origin) that holds every return mark may take, when there is
  // one: a chunk with no point in it, nor in a box, needs no ray test. None with a part posed at
  // each point's time, the robot's AABB's far side, or no bound on how far behind a part a
  // return is taken (~max_shadow_distance 0).
  std::optional<Eigen::AlignedBox3d> reach() const;
  // Sets inside[i] for the points of a chunk (`columns`: their x, y, z) the ray test (or ~min_range) removes. `moving_poses`:
  // the chunk's points' poses of the boxes with a pose at the sweep's end, poses[i * boxes + k], when
  // the caller has them (none: made here).
  // `row`: where the chunk lies, when the cloud is organized: a return behind a part's band is the
  // body's only when it lies in front of the scene beside it (inFrontOfScene; none: always).
  template <typename Scalar>
  void mark(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz, const XyzColumns<Scalar>& columns,
            uint8_t* inside,
            const Eigen::Isometry3d* moving_poses = nullptr, const std::optional<RowView>& row = std::nullopt) const;
  // The names of the parts left out for containing the origin ("" for a whole-robot box).
  const std::vector<std::string>& leftOut() const { return left_out_; }

private:
  struct Sphere
  {
    Eigen::Vector3d v;                // centre - origin, cloud frame
    double near2 = 0, far2 = 0;       // the returns' squared ranges that can meet it: [near2, far2]
    double cone2 = 0;                 // (D^2 - R^2): inside the cone when (d . v)^2 >= |d|^2 cone2, d . v > 0
    bool around_origin = false;       // the origin is inside the sphere: every direction
    double far_side = 0;              // how far from the origin its far side lies
  };
  static constexpr std::size_t kNone = std::size_t(-1);
  static constexpr double kConeAngleSlack = 1e-6;  // rad: float rounding of a float32 point's direction
  static constexpr double kConeSlack = 1e-9;  // float rounding of the directions

  // Directions from the origin within a half angle of an axis (a part's, or a group of returns').
  struct Cone
  {
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    double cos_half = -1, sin_half = 0;
    bool everywhere = true;
    static Cone of(const Sphere& s);
    // Whether a direction within the cone of `other` and that half angle can lie within this one:
    // the angle between the axes at most the sum of the half angles.
    bool meets(const Eigen::Vector3d& other, double cos_other, double sin_other) const
    {
      if (everywhere)
        return true;
      const double cos_sum = cos_half * cos_other - sin_half * sin_other;  // cos(a + b)
      const double sin_sum = sin_half * cos_other + cos_half * sin_other;
      return sin_sum < 0 || axis.dot(other) >= cos_sum - kConeSlack;  // a + b past pi: every direction
    }
    // whether direction d (|d|^2 = range2) lies in it
    bool holds(const Eigen::Vector3d& d, double range2) const
    {
      const double along = d.dot(axis);
      return everywhere || (along >= 0 && along * along >= range2 * cos_half * cos_half);  // under 90 degrees wide
    }
  };
  // Returns tested together against each part's cone first: a run along a row looks at few parts.
  static constexpr uint32_t kGroup = 32;
  struct Part
  {
    RayPart part;
    Eigen::Isometry3d part_from_cloud;
    Eigen::Vector3d origin;  // in the part's frame
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // of its bounding sphere, cloud frame
    double radius = 0;
    Sphere sphere;
    std::size_t next = kNone;  // the same part in the next box (in parts_), when it has it
    Sphere swept;              // around it and its next pose: all the poses in between
    bool tested = true;          // false: it contains the origin
    Cone cone;                   // of sphere, or of swept when it has a next
    Cone within;                 // its corners' at its own pose (cornerCone): every ray that meets it
    PartSlabs slabs;             // its bounds at its own pose
    Slabs<float> fast, model_fast, far_fast;  // its slabs, and a near part's: its model's within
                                              // kMaxPaddingAngle, its own beyond (narrowed)
    Slabs<float> air;  // its model's, shrunk, up to the return: a ray through the robot's AABB
    Slabs<float> inner_fast;  // its inner's with the half maximum's spread (narrowed)
    SureShape sure;           // its inner, when a ray through it makes a return the body's (shadowOf)
  };
  PartSlabs slabsOf(const Part& part, const BoxPart& bounds, double spread, double from) const;
  void meetPart(const Part& part, const float* dx, const float* dy, const float* dz, const float* length,
                uint32_t count, uint8_t* meets, uint8_t* meets_inner) const;
  // Where a point's time falls: after box `box`, a fraction `towards_next` of the way to the next.
  struct When
  {
    std::size_t box = 0;
    double towards_next = 0;
  };
  Sphere sphereOf(const Eigen::Vector3d& centre, double radius) const;
  static Cone cornerCone(const BoxPart& part, const Eigen::Isometry3d& cloud_from_part, const Eigen::Vector3d& o,
                         double spread);
  bool inSphere(const Sphere& s, const Eigen::Vector3d& d, double range2) const;
  std::optional<When> whenOf(const uint8_t* point) const;  // none: test every box
  std::pair<std::size_t, std::size_t> partsAt(const std::optional<When>& when) const;
  Shadow shadows(const Part& part, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double range2,
                 double towards_next, double* entry, bool may_meet_inner) const;
  void linkToNextBox(const std::vector<std::size_t>& parts_of_box);
  void leaveOut(const std::string& name);
  bool meetsBeyond(const Part& part, const Eigen::Vector3d& p, const Eigen::Vector3d& d, double towards_next) const;
  void mayMeetBeyond(const Part& part, const float* dx, const float* dy, const float* dz, const float* length,
                     uint32_t count, uint8_t* meets) const;
  // The part posed a fraction towards_next of the way to its next pose, when it has one: (origin,
  // p) in its frame.
  std::pair<Eigen::Vector3d, Eigen::Vector3d> posed(const Part& part, const Part* next, const Eigen::Vector3d& p,
                                                    double towards_next) const;
  template <typename Scalar, typename MeetsBeyond>
  bool isBody(Shadow shadow, const uint8_t* chunk, uint32_t i, std::size_t step, const XyzAccess& xyz,
              const std::optional<RowView>& row, double range, double band_entry,
              const MeetsBeyond& meets_beyond) const;
  template <typename Scalar>
  bool inFrontOfScene(const uint8_t* chunk, uint32_t i, std::size_t step, const XyzAccess& xyz, const RowView& row,
                      double range, double band_entry) const;
  template <typename Scalar>
  bool unseenSideFarther(const uint8_t* chunk, uint32_t i, std::size_t step, const XyzAccess& xyz, const RowView& row,
                         double range, double band_entry) const;
  template <typename Scalar>
  double rangeBeside(const uint8_t* chunk, uint32_t i, std::size_t step, const XyzAccess& xyz, const RowView& row,
                     int64_t dc, int64_t dr) const;
  // How sceneFarther reads the scene past a return: the steps it may climb up a ramp, the share of a
  // step short of the return the scene is carried back to, and how much farther than the return it lies.
  struct SceneRead
  {
    int climb;
    double lead;
    double margin;  // m
  };
  template <typename Scalar>
  bool sceneFarther(const uint8_t* chunk, uint32_t i, std::size_t step, const XyzAccess& xyz, const RowView& row,
                    int dc, int dr, double range, double nearer, const SceneRead& read) const;
  template <typename Scalar>
  void markRampsBesideBody(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz,
                           const RowView& row, uint8_t* inside) const;
  template <typename Scalar>
  void markBetweenBody(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz,
                       const std::vector<uint32_t>& in_band, uint8_t* inside) const;
  // What markGroup keeps between groups: the parts a group may meet, and for each the rays that meet its bounds.
  struct GroupScratch
  {
    std::vector<std::size_t> candidates;
    std::vector<std::size_t> in_cone;  // the parts whose cones meet the group's (the candidates among them)
    std::vector<uint8_t> meets;  // meets[c * kGroup + k]: ray k, part candidates[c]
    std::vector<uint8_t> meets_inner;  // as meets, for the part's inner
    std::vector<std::size_t> beyond;  // the parts a group's returns may lie in front of (meetsBeyond)
    std::vector<uint8_t> meets_beyond;  // as meets, for beyond's parts past each return (mayMeetBeyond)
    std::vector<uint32_t> in_band;  // the chunk's returns kept in a band, for markBetweenBody
  };
  struct GroupRay
  {
    uint32_t i;
    Eigen::Vector3d p, d;  // the point and its direction from the origin, cloud frame
    double range2, range;
  };
  void markThroughInner(const GroupRay* rays, uint32_t count, const float* fx, const float* fy, const float* fz,
                        const float* flength, const uint8_t* chunk, std::size_t step, const GroupScratch& scratch,
                        uint8_t* through) const;
  template <typename Scalar>
  void markGroup(const GroupRay* rays, uint32_t count, const Eigen::Vector3d& sum, const uint8_t* chunk,
                 std::size_t step, const XyzAccess& xyz, uint8_t* inside, const std::optional<RowView>& row,
                 GroupScratch& scratch) const;
  template <typename Scalar>
  void markStill(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz,
                 const XyzColumns<Scalar>& columns, uint8_t* inside, const std::optional<RowView>& row,
                 GroupScratch& scratch) const;
  template <typename Scalar>
  void markMoving(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz, uint8_t* inside,
                  const Eigen::Isometry3d* poses, const std::optional<RowView>& row,
                  std::vector<uint32_t>& in_band) const;

  // A box the sensor moves against, and its parts as the ray test sees them.
  struct Moving
  {
    BoxMotion motion;
    std::vector<RayPart> parts;
  };

  RayOptions options_;
  // m: how far a mixed pixel lies from the returns beside it (range_tolerance * kJumpShare)
  double jump_;
  // the scene beside a return, read where the nearer side is seen (up a ramp), and past the grid's edge
  SceneRead ramp_read_, unseen_read_;
  std::optional<SweepClock> clock_;
  std::vector<Moving> moving_;
  std::size_t boxes_ = 0;
  bool by_time_ = false;
  std::vector<Part> parts_;                // every box's, box by box
  std::vector<std::size_t> first_of_box_;  // parts_[first_of_box_[k], first_of_box_[k + 1]) are box k's
  std::vector<std::size_t> farthest_first_;  // parts_'s indices, the farthest from the origin first
  bool any_tested_ = false;
  Sphere all_;  // around every part tested
  Cone looking_;  // around every part tested's cone (lookingCone): its half angle may pass 90 degrees
  FarSideTest far_side_;  // the whole-robot AABBs' far sides
  Cone lookingCone() const;
  std::vector<std::string> left_out_;
  // mark's vectors, kept from chunk to chunk for their memory alone (each group sets what it reads,
  // mark empties in_band): allocating them per chunk cost 2% of the ray test. One crop at a time.
  mutable GroupScratch scratch_;
};

}  // namespace aabb_body_filter
