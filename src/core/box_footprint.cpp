#include "box_footprint.hpp"

#include <algorithm>
#include <cmath>

#include "part_kinds.hpp"

namespace aabb_body_filter
{
namespace
{
constexpr double kTouch = 1e-12;  // m: as near as touching (exactEntry's tolerance)

// The first t in [lo, hi] where a t^2 + 2 h t + c <= 0, given that it is > 0 at lo; none: -1.
double firstRoot(double a, double h, double c, double lo, double hi)
{
  const double disc = h * h - a * c;
  if (std::abs(a) < 1e-15)
  {
    if (!(h < 0))
      return -1;  // rising or flat: stays above 0
    const double t = -c / (2 * h);
    return t <= hi ? std::max(t, lo) : -1;
  }
  if (disc < 0)
    return -1;  // a > 0: above 0 everywhere (a < 0 would be below at lo)
  const double root = std::sqrt(disc);
  // the roots without cancellation: q = -(h + sign(h) root), roots q / a and c / q
  const double q = h >= 0 ? -(h + root) : -(h - root);
  double r1 = q / a, r2 = q != 0 ? c / q : r1;
  if (r1 > r2)
    std::swap(r1, r2);
  // a > 0: below 0 between the roots, entered at r1; a < 0: below outside them, from r2 on
  const double t = a > 0 ? r1 : r2;
  return t >= lo - kTouch && t <= hi ? std::max(t, lo) : -1;
}
}  // namespace

bool footprintEntry(const BoxPart& box, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread, double& t0,
                    double t1)
{
  const Eigen::Vector3d &min = box.min, &max = box.max;
  if (part_kinds::outside(box, o + t0 * u).norm() - spread * t0 <= kTouch)
    return true;  // entered through a face: the cube and the footprint agree there (most rays)
  // where o + t u crosses the faces' planes: the distance's pieces between them
  double cuts[8];
  int n = 0;
  cuts[n++] = t0;
  for (int i = 0; i < 3; ++i)
    if (u[i] != 0)
      for (const double bound : {min[i], max[i]})
      {
        const double t = (bound - o[i]) * (1 / u[i]);  // one division an axis
        if (t > t0 && t < t1)
          cuts[n++] = t;
      }
  for (int k = 2; k < n; ++k)  // at most six: in order by insertion
    for (int j = k; j > 1 && cuts[j] < cuts[j - 1]; --j)
      std::swap(cuts[j], cuts[j - 1]);
  cuts[n++] = t1;
  const double s2 = spread * spread;
  for (int k = 0; k + 1 < n; ++k)
  {
    const double lo = cuts[k], hi = cuts[k + 1], mid = (lo + hi) / 2;
    // on this piece, the faces o + t u lies beyond: distance^2 = sum of (o_i + t u_i - bound_i)^2
    double a = -s2, h = 0, c = 0;
    for (int i = 0; i < 3; ++i)
    {
      const double q = o[i] + mid * u[i];
      const double bound = q < min[i] ? min[i] : q > max[i] ? max[i] : q;
      if (bound == q)
        continue;  // within this slab
      const double off = o[i] - bound;
      a += u[i] * u[i], h += off * u[i], c += off * off;
    }
    // distance <= spread t where distance^2 - spread^2 t^2 <= 0 (t >= 0: both sides >= 0)
    const double distance = std::sqrt(std::max(0.0, ((a + s2) * lo + 2 * h) * lo + c));
    if (distance - spread * lo <= kTouch)
    {
      t0 = lo;
      return true;
    }
    const double t = firstRoot(a, h, c, lo, hi);
    if (t >= 0)
    {
      t0 = t;
      return true;
    }
  }
  return false;
}
}  // namespace aabb_body_filter
