// The kinds of body part, one struct each, and the one dispatch on them (private to the core:
// part_shape.cpp and shape_description.cpp). Each kind says its rule, the distance to it, how a
// ray is clipped to it, how it grows, and its SolidPrimitive number and dimensions; the bounds
// [min, max] are everyone's and are checked and clipped by the callers.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "aabb_body_filter/part_shape.hpp"
#include "box_footprint.hpp"
#include "hull_clip.hpp"

namespace aabb_body_filter
{
namespace part_kinds
{
constexpr double kParallel = 1e-12;
constexpr double kUnitTolerance = 1e-4;  // a hull plane's normal, through float32 or a few products
constexpr double kSmallest = 1e-9;       // m: what a part shrinks to at most

// Clips [t0, t1] to [s0, s1]; false when empty.
inline bool clip(double& t0, double& t1, double s0, double s1)
{
  t0 = std::max(t0, s0);
  t1 = std::min(t1, s1);
  return t0 <= t1;
}

// Clips [t0, t1] to slope * t <= room.
inline bool clipLinear(double slope, double room, double& t0, double& t1)
{
  if (std::abs(slope) < kParallel)
    return room >= 0;
  const double t = room / slope, inf = std::numeric_limits<double>::infinity();
  return slope > 0 ? clip(t0, t1, -inf, t) : clip(t0, t1, t, inf);
}

// Clips [t0, t1] to a t^2 + 2 b t + c <= 0, where that set within [t0, t1] is known to be one
// interval (a convex shape): with a < 0 the nearer of the two sides it leaves.
inline bool clipQuadratic(double a, double b, double c, double& t0, double& t1)
{
  if (std::abs(a) < kParallel)
    return clipLinear(2 * b, -c, t0, t1);
  const double disc = b * b - a * c;
  if (disc < 0)
    return a < 0;  // a < 0: everywhere; a > 0: nowhere
  const double root = std::sqrt(disc), s0 = (-b - root) / a, s1 = (-b + root) / a;
  if (a > 0)
    return clip(t0, t1, s0, s1);
  const double inf = std::numeric_limits<double>::infinity(), near_t0 = t0, near_t1 = t1;
  if (clip(t0, t1, -inf, s1))  // a < 0: s1 <= s0, the set is t <= s1 or t >= s0
    return true;
  t0 = near_t0, t1 = near_t1;
  return clip(t0, t1, s0, inf);
}

// |(o + t u)_xy| <= k0 + k1 t where k0 + k1 t >= 0: a radius that changes linearly along the ray.
inline bool clipRound(const Eigen::Vector3d& o, const Eigen::Vector3d& u, double k0, double k1, double& t0, double& t1)
{
  if ((k0 < 0 || k1 < 0) && !clipLinear(-k1, k0, t0, t1))  // a radius growing from >= 0 stays so (t >= 0)
    return false;
  const double a = u.x() * u.x() + u.y() * u.y(), b = o.x() * u.x() + o.y() * u.y(), c = o.x() * o.x() + o.y() * o.y();
  return clipQuadratic(a - k1 * k1, b - k0 * k1, c - k0 * k0, t0, t1);
}

// The distance from (x, y) to the segment a-b (2D).
inline double segmentDistance(double x, double y, double ax, double ay, double bx, double by)
{
  const double dx = bx - ax, dy = by - ay, length2 = dx * dx + dy * dy;
  const double s = length2 > 0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / length2, 0.0, 1.0) : 0.0;
  return std::hypot(x - ax - s * dx, y - ay - s * dy);
}

// How far q lies outside the bounds along each axis.
inline Eigen::Vector3d outside(const BoxPart& part, const Eigen::Vector3d& q)
{
  return (part.min - q).cwiseMax(0.0) + (q - part.max).cwiseMax(0.0);
}

// The bounds grown by delta, to no less than their centre.
inline void growBounds(BoxPart& part, double delta)
{
  const Eigen::Vector3d centre = (part.min + part.max) / 2;
  part.min = (part.min.array() - delta).min(centre.array());
  part.max = (part.max.array() + delta).max(centre.array());
}

// Each kind of part: its rule, distance, ray clipping and growth; its SolidPrimitive number and
// dimensions. The bounds [min, max] are everyone's and are checked and clipped by the callers.
struct BoxKind
{
  static constexpr uint8_t kPrimitive = 1;
  static constexpr std::size_t kDimensions = 3;  // x, y, z
  static std::string rule(const BoxPart&) { return ""; }
  static double distance(const BoxPart& part, const Eigen::Vector3d& q) { return outside(part, q).norm(); }
  // each bound moving out is a cube beside the edges: where the footprint itself first touches
  static Clip clip(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double& t0,
                   double& t1)
  {
    if (!(spread > 0))
      return Clip::Final;
    return footprintEntry(part, o, u, spread, t0, t1) ? Clip::Final : Clip::Missed;
  }
  static void grow(BoxPart& part, double delta) { growBounds(part, delta); }
  static void describe(BoxPart& part, const ShapeDescription& s)
  {
    part.max = Eigen::Vector3d(s.dimensions[0], s.dimensions[1], s.dimensions[2]) / 2;
    part.min = -part.max;
  }
};

struct CylinderKind
{
  static constexpr uint8_t kPrimitive = 3;
  static constexpr std::size_t kDimensions = 2;  // height, radius
  static std::string rule(const BoxPart& part)
  {
    return std::isfinite(part.radius) && part.radius > 0 ? "" : "a round part needs a finite radius above 0";
  }
  static double distance(const BoxPart& part, const Eigen::Vector3d& q)
  {
    return std::hypot(std::max(std::hypot(q.x(), q.y()) - part.radius, 0.0), outside(part, q).z());
  }
  static Clip clip(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double& t0,
                   double& t1)
  {
    if (!clipRound(o, u, part.radius, spread, t0, t1))
      return Clip::Missed;
    return spread > 0 ? Clip::Refine : Clip::Final;  // beside its rims
  }
  static void grow(BoxPart& part, double delta)
  {
    growBounds(part, delta);
    part.radius = std::max(part.radius + delta, kSmallest);
  }
  static void describe(BoxPart& part, const ShapeDescription& s)
  {
    part.radius = s.dimensions[1];
    part.max = Eigen::Vector3d(part.radius, part.radius, s.dimensions[0] / 2);
    part.min = -part.max;
  }
};

struct SphereKind
{
  static constexpr uint8_t kPrimitive = 2;
  static constexpr std::size_t kDimensions = 1;  // radius
  static std::string rule(const BoxPart& part) { return CylinderKind::rule(part); }
  static double distance(const BoxPart& part, const Eigen::Vector3d& q) { return std::max(q.norm() - part.radius, 0.0); }
  static Clip clip(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double& t0,
                   double& t1)
  {
    // |o + t u| <= radius + spread t: the footprint's own condition, no edge to refine
    const bool hit = clipQuadratic(1.0 - spread * spread, o.dot(u) - spread * part.radius,
                                   o.squaredNorm() - part.radius * part.radius, t0, t1);
    return hit ? Clip::Final : Clip::Missed;
  }
  static void grow(BoxPart& part, double delta) { CylinderKind::grow(part, delta); }
  static void describe(BoxPart& part, const ShapeDescription& s)
  {
    part.radius = s.dimensions[0];
    part.max = Eigen::Vector3d::Constant(part.radius);
    part.min = -part.max;
  }
};

struct HullKind
{
  static constexpr uint8_t kPrimitive = 0;
  static constexpr std::size_t kDimensions = 0;
  static std::string rule(const BoxPart& part)
  {
    if (part.planes.size() < 4)
      return "a hull of " + std::to_string(part.planes.size()) + " planes spans no volume (at least 4)";
    for (const Eigen::Vector4d& p : part.planes)
      if (!p.allFinite() || std::abs(p.head<3>().norm() - 1) > kUnitTolerance)
        return "a hull plane needs a finite unit normal and a finite offset";
    return "";
  }
  // To its farthest plane: exact off its edges (the ray test moves its planes out instead).
  static double distance(const BoxPart& part, const Eigen::Vector3d& q)
  {
    double d = 0;
    for (const Eigen::Vector4d& p : part.planes)
      d = std::max(d, p.head<3>().dot(q) - p[3]);
    return d;
  }
  // Every plane moved out by spread * t (hull_clip.cpp): beside an edge, as wide as its planes moved.
  static Clip clip(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double& t0,
                   double& t1)
  {
    return clipToPlanes(part.planes, o, u, spread, t0, t1) ? Clip::Final : Clip::Missed;
  }
  static void grow(BoxPart& part, double delta)
  {
    growBounds(part, delta);
    for (Eigen::Vector4d& plane : part.planes)
      plane[3] += delta;
  }
  // Its planes from its outward triangles, each plane once.
  static std::vector<Eigen::Vector4d> planesOf(const ShapeDescription& s)
  {
    std::vector<Eigen::Vector4d> planes;
    for (const auto& t : s.triangles)
    {
      const Eigen::Vector3d a = s.vertices[t[0]], b = s.vertices[t[1]], c = s.vertices[t[2]];
      Eigen::Vector3d n = (b - a).cross(c - a);
      if (n.norm() < 1e-12)
        continue;  // a sliver: its neighbours hold the plane
      n.normalize();
      const Eigen::Vector4d plane(n.x(), n.y(), n.z(), n.dot(a));
      const bool known = std::any_of(planes.begin(), planes.end(), [&](const Eigen::Vector4d& p) {
        return (p - plane).cwiseAbs().maxCoeff() < 1e-9;
      });
      if (!known)
        planes.push_back(plane);
    }
    return planes;
  }
  static void describe(BoxPart& part, const ShapeDescription& s)
  {
    part.planes = planesOf(s);
    part.min = part.max = s.vertices[0];
    for (const Eigen::Vector3d& v : s.vertices)
    {
      part.min = part.min.cwiseMin(v);
      part.max = part.max.cwiseMax(v);
    }
  }
};

// A cone about z: base of `radius` at min.z, tip at max.z. Its flank is slanted: growing it by d
// moves the flank out by d along its normal (d / cos of the half angle sideways) and the tip up by
// d / sin of it, a cone of the same angle.
struct ConeKind
{
  static constexpr uint8_t kPrimitive = 4;
  static constexpr std::size_t kDimensions = 2;  // height, radius
  static double height(const BoxPart& part) { return part.max.z() - part.min.z(); }
  static std::string rule(const BoxPart& part)
  {
    const std::string round = CylinderKind::rule(part);
    if (!round.empty())
      return round;
    return height(part) > 0 ? "" : "a cone needs a height above 0";
  }
  // In the (distance from the axis, z) half-plane: to the base or to the flank.
  static double distance(const BoxPart& part, const Eigen::Vector3d& q)
  {
    const double rho = std::hypot(q.x(), q.y()), z = q.z(), zb = part.min.z(), zt = part.max.z();
    if (z >= zb && insideShape(part, q.x(), q.y(), q.z()))
      return 0;
    return std::min(segmentDistance(rho, z, 0, zb, part.radius, zb), segmentDistance(rho, z, part.radius, zb, 0, zt));
  }
  static Clip clip(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double& t0,
                   double& t1)
  {
    const double h = height(part), slope = part.radius / h, secant = std::hypot(1.0, slope);
    // radius at o + t u: slope (zt - o.z - t u.z), the flank moved out by spread t along its normal
    const double k0 = slope * (part.max.z() - o.z()), k1 = spread * secant - slope * u.z();
    if (!clipRound(o, u, k0, k1, t0, t1))
      return Clip::Missed;
    return spread > 0 ? Clip::Refine : Clip::Final;  // beside its rim and its tip
  }
  static void grow(BoxPart& part, double delta)
  {
    const double h = height(part), sine = part.radius / std::hypot(part.radius, h);
    const double top = part.max.z() + delta / sine;
    const double grown = std::max(h + delta + delta / sine, kSmallest);
    part.radius = std::max(part.radius * grown / h, kSmallest);
    part.min = Eigen::Vector3d(-part.radius, -part.radius, top - grown);
    part.max = Eigen::Vector3d(part.radius, part.radius, top);
  }
  static void describe(BoxPart& part, const ShapeDescription& s)
  {
    part.radius = s.dimensions[1];
    part.max = Eigen::Vector3d(part.radius, part.radius, s.dimensions[0] / 2);
    part.min = -part.max;
  }
};

// The one dispatch on the kind.
template <typename F>
inline __attribute__((always_inline)) decltype(auto) withKind(PartShape shape, F&& f)
{
  switch (shape)
  {
    case PartShape::Box: return f(BoxKind{});
    case PartShape::Cylinder: return f(CylinderKind{});
    case PartShape::Sphere: return f(SphereKind{});
    case PartShape::Hull: return f(HullKind{});
    case PartShape::Cone: return f(ConeKind{});
  }
  return f(BoxKind{});
}

// The dispatched calls the hot paths inline (part_shape.hpp's distanceTo and clipToShape).
inline double distanceOf(const BoxPart& part, const Eigen::Vector3d& q)
{
  return withKind(part.shape, [&](auto k) { return decltype(k)::distance(part, q); });
}

// clipLinear without a branch: most rays the ray test clips pass a part's bounds unpredictably.
inline void clipLinearAlways(double slope, double room, double& t0, double& t1, bool& outside)
{
  const double t = room / slope;
  t1 = slope >= kParallel ? std::min(t1, t) : t1;
  t0 = slope <= -kParallel ? std::max(t0, t) : t0;
  outside |= std::abs(slope) < kParallel && room < 0;
}

// Clips [t0, t1] to the bounds, each moving out by spread * t along the ray: its slabs; false when
// nothing is left. clipLinearAlways on each, the two of an axis side by side where SSE2 is (every
// x86-64 CPU): one division for two, no branch, the same bits.
inline bool clipBounds(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread,
                       double& t0, double& t1)
{
#if defined(__SSE2__)
  const __m128d grow = _mm_set1_pd(spread), parallel = _mm_set1_pd(kParallel);
  const __m128d minus_parallel = _mm_set1_pd(-kParallel), sign = _mm_set1_pd(-0.0), zero = _mm_setzero_pd();
  __m128d near = _mm_set1_pd(t0), far = _mm_set1_pd(t1), outside = zero;
  for (int i = 0; i < 3; ++i)
  {
    // lane 0 the lower bound's slab, lane 1 the upper's
    const __m128d slope = _mm_sub_pd(_mm_xor_pd(_mm_set1_pd(u[i]), _mm_set_pd(0.0, -0.0)), grow);
    const __m128d room = _mm_sub_pd(_mm_set_pd(part.max[i], o[i]), _mm_set_pd(o[i], part.min[i]));
    const __m128d t = _mm_div_pd(room, slope);
    const __m128d leaving = _mm_cmpge_pd(slope, parallel), entering = _mm_cmple_pd(slope, minus_parallel);
    far = _mm_or_pd(_mm_and_pd(leaving, _mm_min_pd(t, far)), _mm_andnot_pd(leaving, far));
    near = _mm_or_pd(_mm_and_pd(entering, _mm_max_pd(t, near)), _mm_andnot_pd(entering, near));
    const __m128d flat = _mm_cmplt_pd(_mm_andnot_pd(sign, slope), parallel);
    outside = _mm_or_pd(outside, _mm_and_pd(flat, _mm_cmplt_pd(room, zero)));
  }
  t0 = _mm_cvtsd_f64(_mm_max_pd(_mm_unpackhi_pd(near, near), near));
  t1 = _mm_cvtsd_f64(_mm_min_pd(_mm_unpackhi_pd(far, far), far));
  return _mm_movemask_pd(outside) == 0 && t0 <= t1;
#else
  bool outside = false;
  for (int i = 0; i < 3; ++i)
  {
    clipLinearAlways(-(u[i] + spread), o[i] - part.min[i], t0, t1, outside);
    clipLinearAlways(u[i] - spread, part.max[i] - o[i], t0, t1, outside);
  }
  return !outside && t0 <= t1;
#endif
}

inline Clip clipPart(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double& t0,
                     double& t1)
{
  if (!clipBounds(part, o, u, spread, t0, t1))
    return Clip::Missed;
  return withKind(part.shape, [&](auto k) { return decltype(k)::clip(part, o, u, spread, t0, t1); });
}

}  // namespace part_kinds
}  // namespace aabb_body_filter
