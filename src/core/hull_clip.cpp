#include "hull_clip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "part_kinds.hpp"

namespace aabb_body_filter
{
namespace
{
using part_kinds::kParallel;

// What the planes clipped so far have left of the ray, and whether one parallel to it leaves it outside.
struct PlaneClip
{
  double near, far;
  bool outside;
};

// One plane: its slope along the ray (moved out by spread per metre) and its room from o.
inline void clipOne(const Eigen::Vector4d& p, const Eigen::Vector3d& o, const Eigen::Vector3d& u, double spread,
                    PlaneClip& c)
{
  const double slope = (p[0] * u.x() + p[1] * u.y()) + p[2] * u.z() - spread;
  const double room = p[3] - ((p[0] * o.x() + p[1] * o.y()) + p[2] * o.z());
  part_kinds::clipLinearAlways(slope, room, c.near, c.far, c.outside);
}

bool clipScalar(const std::vector<Eigen::Vector4d>& planes, const Eigen::Vector3d& o, const Eigen::Vector3d& u,
                double spread, double& t0, double& t1)
{
  PlaneClip c{t0, t1, false};
  for (const Eigen::Vector4d& p : planes)
    clipOne(p, o, u, spread, c);
  t0 = c.near, t1 = c.far;
  return !c.outside && t0 <= t1;
}

#if defined(__x86_64__)
// Four planes a step: loaded as rows (n, d), turned into columns, and reduced once at the end.
// Products and sums in the scalar order, without fused multiply-adds: the same bits.
__attribute__((target("avx2"))) bool clipAvx2(const std::vector<Eigen::Vector4d>& planes, const Eigen::Vector3d& o,
                                              const Eigen::Vector3d& u, double spread, double& t0, double& t1)
{
  const std::size_t n = planes.size(), whole = n / 4 * 4;
  const double* data = planes.data()->data();
  const __m256d ux = _mm256_set1_pd(u.x()), uy = _mm256_set1_pd(u.y()), uz = _mm256_set1_pd(u.z());
  const __m256d ox = _mm256_set1_pd(o.x()), oy = _mm256_set1_pd(o.y()), oz = _mm256_set1_pd(o.z());
  const __m256d grow = _mm256_set1_pd(spread), parallel = _mm256_set1_pd(kParallel);
  const __m256d minus_parallel = _mm256_set1_pd(-kParallel), zero = _mm256_setzero_pd();
  const __m256d sign = _mm256_set1_pd(-0.0);
  __m256d near = _mm256_set1_pd(-std::numeric_limits<double>::infinity());
  __m256d far = _mm256_set1_pd(std::numeric_limits<double>::infinity());
  __m256d outside = zero;
  for (std::size_t k = 0; k < whole; k += 4)
  {
    const __m256d r0 = _mm256_loadu_pd(data + 4 * k), r1 = _mm256_loadu_pd(data + 4 * k + 4);
    const __m256d r2 = _mm256_loadu_pd(data + 4 * k + 8), r3 = _mm256_loadu_pd(data + 4 * k + 12);
    const __m256d a = _mm256_unpacklo_pd(r0, r1), b = _mm256_unpackhi_pd(r0, r1);  // x0 x1 z0 z1, y0 y1 d0 d1
    const __m256d c = _mm256_unpacklo_pd(r2, r3), d = _mm256_unpackhi_pd(r2, r3);
    const __m256d nx = _mm256_permute2f128_pd(a, c, 0x20), nz = _mm256_permute2f128_pd(a, c, 0x31);
    const __m256d ny = _mm256_permute2f128_pd(b, d, 0x20), off = _mm256_permute2f128_pd(b, d, 0x31);
    const __m256d slope = _mm256_sub_pd(
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(nx, ux), _mm256_mul_pd(ny, uy)), _mm256_mul_pd(nz, uz)), grow);
    const __m256d room = _mm256_sub_pd(
        off, _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(nx, ox), _mm256_mul_pd(ny, oy)), _mm256_mul_pd(nz, oz)));
    const __m256d t = _mm256_div_pd(room, slope);
    const __m256d leaving = _mm256_cmp_pd(slope, parallel, _CMP_GE_OQ);
    const __m256d entering = _mm256_cmp_pd(slope, minus_parallel, _CMP_LE_OQ);
    far = _mm256_blendv_pd(far, _mm256_min_pd(far, t), leaving);
    near = _mm256_blendv_pd(near, _mm256_max_pd(near, t), entering);
    const __m256d flat = _mm256_cmp_pd(_mm256_andnot_pd(sign, slope), parallel, _CMP_LT_OQ);
    outside = _mm256_or_pd(outside, _mm256_and_pd(flat, _mm256_cmp_pd(room, zero, _CMP_LT_OQ)));
  }
  alignas(32) double nears[4], fars[4];
  _mm256_store_pd(nears, near);
  _mm256_store_pd(fars, far);
  PlaneClip clip{std::max({t0, nears[0], nears[1], nears[2], nears[3]}),
                 std::min({t1, fars[0], fars[1], fars[2], fars[3]}), _mm256_movemask_pd(outside) != 0};
  for (std::size_t k = whole; k < n; ++k)
    clipOne(planes[k], o, u, spread, clip);
  t0 = clip.near, t1 = clip.far;
  return !clip.outside && t0 <= t1;
}

const bool kHasAvx2 = __builtin_cpu_supports("avx2");
#endif
}  // namespace

bool clipToPlanes(const std::vector<Eigen::Vector4d>& planes, const Eigen::Vector3d& o, const Eigen::Vector3d& u,
                  double spread, double& t0, double& t1)
{
#if defined(__x86_64__)
  if (kHasAvx2)
    return clipAvx2(planes, o, u, spread, t0, t1);
#endif
  return clipScalar(planes, o, u, spread, t0, t1);
}
}  // namespace aabb_body_filter
