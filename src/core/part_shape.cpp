#include "aabb_body_filter/part_shape.hpp"

#include <cmath>

#include "part_kinds.hpp"

namespace aabb_body_filter
{
using namespace part_kinds;

namespace
{
// Each bound moving out by spread * t grows a part as a cube around it: beside a cylinder's rim or a
// cone's tip it reaches up to sqrt(3) times the footprint's radius (a box's own edges are solved
// exactly: box_footprint.cpp). The footprint touches the part where distance(o + t u) <= spread * t;
// the difference is convex in t (a convex part), so a golden-section search on [t0, t1] finds
// whether it does, and a bisection where it first does.
double exactEntry(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double t0,
                  double t1)
{
  constexpr double kTolerance = 1e-12, kPrecision = 1e-7;  // m
  const auto gap = [&](double t) { return distanceOf(part, o + t * u) - spread * t; };
  if (gap(t0) <= kTolerance)
    return t0;  // entered through a face: the cube and the footprint agree there
  const double golden = (std::sqrt(5.0) - 1) / 2;
  // gap changes by at most this per metre along the ray: a distance by 1 (a hull's planes' normals
  // are unit to kUnitTolerance), the footprint by spread
  const double steepest = 1 + 10 * kUnitTolerance + spread;
  double a = t0, b = t1, c = b - golden * (b - a), d = a + golden * (b - a), gc = gap(c), gd = gap(d);
  while (b - a > kPrecision && std::min(gc, gd) > kTolerance)
  {
    // the least gap lies in [a, b], within b - a of c and d: when even that cannot reach kTolerance,
    // the ray misses (most rays the slabs let through pass a few millimetres off a round part)
    if (std::min(gc, gd) - steepest * (b - a) > kTolerance)
      return -1;
    if (gc < gd)
    {
      b = d, d = c, gd = gc;
      c = b - golden * (b - a), gc = gap(c);
    }
    else
    {
      a = c, c = d, gc = gd;
      d = a + golden * (b - a), gd = gap(d);
    }
  }
  double inside = gc <= gd ? c : d;
  if (gap(inside) > kTolerance)
    return -1;
  double outside = t0;
  while (inside - outside > kPrecision)
  {
    const double mid = (inside + outside) / 2;
    (gap(mid) <= kTolerance ? inside : outside) = mid;
  }
  return inside;
}
}  // namespace

double rayEntry(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& p, double extend, double spread)
{
  const Eigen::Vector3d d = p - o;
  const double length = d.norm();
  if (!(length > 0))
    return -1;
  const Eigen::Vector3d u = d * (1 / length);  // one division
  double t0 = 0, t1 = length + extend;
  switch (clipPart(part, o, u, spread, t0, t1))
  {
    case Clip::Missed: return -1;
    case Clip::Final: return t0;
    case Clip::Refine: return exactEntry(part, o, u, spread, t0, t1);
  }
  return -1;
}

std::string shapeRuleProblem(const BoxPart& part)
{
  return withKind(part.shape, [&](auto k) { return decltype(k)::rule(part); });
}

double distanceTo(const BoxPart& part, const Eigen::Vector3d& q) { return distanceOf(part, q); }

Clip clipToShape(const BoxPart& part, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double& t0,
                 double& t1)
{
  return clipPart(part, o, u, spread, t0, t1);
}

BoxPart grownBy(const BoxPart& part, double delta)
{
  BoxPart out = part;
  withKind(part.shape, [&](auto kind) { decltype(kind)::grow(out, delta); });
  out.padding = 0;
  return out;
}

}  // namespace aabb_body_filter
