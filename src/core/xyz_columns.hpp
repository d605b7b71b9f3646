// A chunk's x, y, z read once from the points into three arrays (internal to the core). The tests
// that follow run over contiguous arrays and vectorize without gathers: read at the points' stride
// (48 bytes in an Ouster cloud), a compiler gathers lane by lane, which on some CPUs (AMD's) costs
// as much as the copy of the cloud itself.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <Eigen/Core>

#include "aabb_body_filter/cloud_layout.hpp"

namespace aabb_body_filter
{
template <typename Scalar>
inline Scalar load(const uint8_t* p)
{
  Scalar v;
  std::memcpy(&v, p, sizeof(Scalar));  // the Velodyne layout has unaligned floats
  return v;
}

// A point's x, y, z (possibly unaligned, as in the Velodyne layout), for the tests of one point.
template <typename Scalar>
inline Eigen::Vector3d pointAt(const uint8_t* point, const XyzAccess& xyz)
{
  return Eigen::Vector3d(load<Scalar>(point + xyz.x), load<Scalar>(point + xyz.y), load<Scalar>(point + xyz.z));
}

// Whether float x, y, z lie side by side with room for one 16-byte load in each point (Ouster's,
// Velodyne's and most drivers' layouts): then a point's x, y, z come in one load.
inline bool loadableXyz(const XyzAccess& xyz, std::size_t step)
{
  return xyz.type == FieldType::Float32 && xyz.y == xyz.x + 4 && xyz.z == xyz.x + 8 && xyz.x + 16 <= step;
}

template <typename Scalar>
void readXyz(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz, Scalar* x, Scalar* y,
             Scalar* z)
{
  uint32_t i = 0;
#if defined(__SSE2__)
  // float x, y, z side by side, with 4 bytes after z inside the point: one 16-byte load per point,
  // four points transposed at a time (SSE2, every x86-64 CPU has it)
  if constexpr (sizeof(Scalar) == 4)
    if (loadableXyz(xyz, step))
      for (; i + 4 <= n; i += 4)
      {
        const uint8_t* p = chunk + i * step + xyz.x;
        const __m128 a = _mm_loadu_ps(reinterpret_cast<const float*>(p));
        const __m128 b = _mm_loadu_ps(reinterpret_cast<const float*>(p + step));
        const __m128 c = _mm_loadu_ps(reinterpret_cast<const float*>(p + 2 * step));
        const __m128 d = _mm_loadu_ps(reinterpret_cast<const float*>(p + 3 * step));
        const __m128 ab_lo = _mm_unpacklo_ps(a, b), cd_lo = _mm_unpacklo_ps(c, d);  // x0 x1 y0 y1, x2 x3 y2 y3
        const __m128 ab_hi = _mm_unpackhi_ps(a, b), cd_hi = _mm_unpackhi_ps(c, d);  // z0 z1 . ., z2 z3 . .
        _mm_storeu_ps(reinterpret_cast<float*>(x + i), _mm_movelh_ps(ab_lo, cd_lo));
        _mm_storeu_ps(reinterpret_cast<float*>(y + i), _mm_movehl_ps(cd_lo, ab_lo));
        _mm_storeu_ps(reinterpret_cast<float*>(z + i), _mm_movelh_ps(ab_hi, cd_hi));
      }
#endif
  for (; i < n; ++i)
  {
    const uint8_t* p = chunk + i * step;
    x[i] = load<Scalar>(p + xyz.x);
    y[i] = load<Scalar>(p + xyz.y);
    z[i] = load<Scalar>(p + xyz.z);
  }
}

}  // namespace aabb_body_filter
