// The ray test for real lidar returns (ROS-free). A return p is the robot's when the segment from the
// sensor's origin o to p, extended by `range_tolerance` beyond p, meets a body part, and p lies no
// farther than `max_shadow` behind where the segment enters it: noisy returns just in front of and
// behind the surface, the mixed pixels ("veil") beside its edges, and anything seen "through" the
// body, which a lidar cannot see. A part that contains the origin (the lidar's mount, an AABB
// around a robot that carries its lidar) would shadow everything: it is left out of the test.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "aabb_body_filter/box.hpp"
#include "aabb_body_filter/cloud_layout.hpp"

namespace aabb_body_filter
{
// A point's time from its per-point time field: raw * scale + shift, seconds after the cloud's stamp.
struct PointTime
{
  uint32_t offset = 0;  // of the field in a point
  FieldType type = FieldType::Float32;
  double scale = 1, shift = 0;
};

struct RayOptions
{
  bool enabled = false;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // the sensor's origin in the cloud's (scan's) frame
  double range_tolerance = 0;  // m beyond the return
  double max_shadow = 0;       // m behind the part; 0: unlimited
  double min_range = 0;        // m: returns nearer the origin are removed (the sensor's housing); 0: none
  double divergence = 0;       // rad, the beam's footprint: each part grows by it at its distance
  // With per-point times and one time per box (s after the stamp, as the box is posed), each point is
  // tested against the box nearest its time only: a sensor or a part that moves during the sweep
  // would otherwise shadow with every pose it had.
  std::optional<PointTime> time;
  std::vector<double> box_times;
};

// The ray test tests each part without its padding, grown by the beam's footprint at its distance
// from the sensor (a footprint that touches the part has its centre ray within that) plus this (m,
// float rounding): near the sensor even a millimetre would shadow a wide cone of returns behind a
// part (1 mm at the 7 cm from the demo's lidar to its head is 0.8 degrees: 1.7% of the scene).
constexpr double kRaySlack = 0.0001;

// Where the ray from o through p (both in the part's frame), extended by `extend` beyond p, first
// enters the part: its distance from o, or a negative value when it misses.
double rayEntry(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, double extend);

// Whether p is shadowed by the part as the ray test says (o and p in the part's frame).
bool shadowedBy(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, const RayOptions& options);

// Whether o (in the part's frame) lies inside the part.
bool containsPoint(const BoxPart& part, const Eigen::Vector3d& o);

// A box's parts as the ray test sees them (the box itself when it has none), each without its
// padding and grown by the slack for its distance from `origin` (in the box's frame); the part
// frames are relative to the box.
std::vector<BoxPart> rayParts(const Box& box, const Eigen::Vector3d& origin, const RayOptions& options);

// The part grown on every side by `delta` (m, negative: shrunk, to no less than a point).
BoxPart grownBy(const BoxPart& part, double delta);

// The ray test of one cloud's boxes, prepared once: parts that contain the origin left out, the
// parts' bounding spheres as seen from the origin for the prefilter.
class RayTest
{
public:
  RayTest(const std::vector<Box>& boxes, const RayOptions& options);

  bool active() const { return options_.enabled || options_.min_range > 0; }
  // Sets inside[i] for the points of a chunk the ray test (or ~min_range) removes.
  template <typename Scalar>
  void mark(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz, uint8_t* inside) const;
  // The names of the parts left out for containing the origin ("" for a whole-robot box).
  const std::vector<std::string>& leftOut() const { return left_out_; }

private:
  struct Sphere
  {
    Eigen::Vector3d v;                // centre - origin, cloud frame
    double near2 = 0, far2 = 0;       // the returns' squared ranges that can meet it: [near2, far2]
    double cone2 = 0;                 // (D^2 - R^2): inside the cone when (d . v)^2 >= |d|^2 cone2, d . v > 0
    bool around_origin = false;       // the origin is inside the sphere: every direction
  };
  struct Part
  {
    std::size_t box = 0;  // which of the boxes it belongs to
    BoxPart part;
    Eigen::Isometry3d part_from_cloud;
    Eigen::Vector3d origin;  // in the part's frame
    Sphere sphere;
  };
  Sphere sphereOf(const Eigen::Vector3d& centre, double radius) const;
  bool inSphere(const Sphere& s, const Eigen::Vector3d& d, double range2) const;

  // The box nearest a point's time, or boxes.size() for every box.
  std::size_t boxOf(const uint8_t* point) const;

  RayOptions options_;
  std::size_t boxes_ = 0;
  bool by_time_ = false;
  std::vector<Part> parts_;
  Sphere all_;  // around every part tested
  std::vector<std::string> left_out_;
};

}  // namespace aabb_body_filter
