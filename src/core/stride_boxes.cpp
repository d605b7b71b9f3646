#include "stride_boxes.hpp"

#include <array>
#include <cstring>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace aabb_body_filter
{
namespace
{
void markScalar(const uint8_t* chunk, uint32_t first, uint32_t n, std::size_t step, uint32_t x_offset,
                const std::vector<BoxTest<float>>& boxes, uint64_t* bits)
{
  for (uint32_t i = first; i < n; ++i)
  {
    float p[3];
    std::memcpy(p, chunk + i * step + x_offset, sizeof p);
    bool in = false;
    for (const BoxTest<float>& b : boxes)
      in |= insideTest(b, p[0], p[1], p[2]);
    bits[i / 64] |= uint64_t(in) << (i % 64);
  }
}

#if defined(__x86_64__)
// The verdict of one row of box b for eight points: lo <= r . p + t <= hi.
__attribute__((target("avx2"))) inline __m256 rowInside(const BoxTest<float>& b, int i, __m256 x, __m256 y, __m256 z)
{
  const __m256 sum = _mm256_add_ps(
      _mm256_add_ps(_mm256_mul_ps(_mm256_set1_ps(b.r[i][0]), x), _mm256_mul_ps(_mm256_set1_ps(b.r[i][1]), y)),
      _mm256_mul_ps(_mm256_set1_ps(b.r[i][2]), z));
  const __m256 q = _mm256_add_ps(sum, _mm256_set1_ps(b.t[i]));
  return _mm256_and_ps(_mm256_cmp_ps(q, _mm256_set1_ps(b.lo[i]), _CMP_GE_OQ),
                       _mm256_cmp_ps(q, _mm256_set1_ps(b.hi[i]), _CMP_LE_OQ));
}

__attribute__((target("avx2"))) inline __m256 boxInside(const BoxTest<float>& b, __m256 x, __m256 y, __m256 z)
{
  return _mm256_and_ps(_mm256_and_ps(rowInside(b, 0, x, y, z), rowInside(b, 1, x, y, z)), rowInside(b, 2, x, y, z));
}

// Points k and k + 4 in one register, then the 4x4 transpose within each half: x, y, z of points
// 0-7 in order. `boxes`: a fixed count (one box: its lanes stay in registers) or any.
template <typename Boxes>
__attribute__((target("avx2"))) uint32_t markAvx2(const uint8_t* chunk, uint32_t n, std::size_t step,
                                                  uint32_t x_offset, const Boxes& boxes, uint64_t* bits)
{
  const uint8_t* base = chunk + x_offset;
  const auto load = [&](uint32_t i) { return _mm_loadu_ps(reinterpret_cast<const float*>(base + i * step)); };
  uint32_t i = 0;
  for (; i + 8 <= n; i += 8)
  {
    const __m256 r0 = _mm256_insertf128_ps(_mm256_castps128_ps256(load(i)), load(i + 4), 1);
    const __m256 r1 = _mm256_insertf128_ps(_mm256_castps128_ps256(load(i + 1)), load(i + 5), 1);
    const __m256 r2 = _mm256_insertf128_ps(_mm256_castps128_ps256(load(i + 2)), load(i + 6), 1);
    const __m256 r3 = _mm256_insertf128_ps(_mm256_castps128_ps256(load(i + 3)), load(i + 7), 1);
    const __m256 xy01 = _mm256_unpacklo_ps(r0, r1), xy23 = _mm256_unpacklo_ps(r2, r3);  // x0 x1 y0 y1, x2 x3 y2 y3
    const __m256 zw01 = _mm256_unpackhi_ps(r0, r1), zw23 = _mm256_unpackhi_ps(r2, r3);  // z0 z1 . ., z2 z3 . .
    const __m256 x = _mm256_shuffle_ps(xy01, xy23, 0x44), y = _mm256_shuffle_ps(xy01, xy23, 0xEE);
    const __m256 z = _mm256_shuffle_ps(zw01, zw23, 0x44);
    __m256 in = _mm256_setzero_ps();
    for (const BoxTest<float>& b : boxes)
      in = _mm256_or_ps(in, boxInside(b, x, y, z));
    bits[i / 64] |= uint64_t(uint32_t(_mm256_movemask_ps(in))) << (i % 64);
  }
  return i;
}

const bool kHasAvx2 = __builtin_cpu_supports("avx2");
#endif
}  // namespace

void markInsideBits(const uint8_t* chunk, uint32_t n, std::size_t step, uint32_t x_offset,
                    const std::vector<BoxTest<float>>& boxes, uint64_t* bits)
{
  std::memset(bits, 0, (n + 63) / 64 * sizeof(uint64_t));
#if defined(__x86_64__)
  uint32_t done = 0;
  if (kHasAvx2)
    done = boxes.size() == 1 ? markAvx2(chunk, n, step, x_offset, std::array<BoxTest<float>, 1>{boxes[0]}, bits)
                             : markAvx2(chunk, n, step, x_offset, boxes, bits);
#endif
  markScalar(chunk, done, n, step, x_offset, boxes, bits);
}
}  // namespace aabb_body_filter
