// The indices of a chunk's flagged points (internal to the core): the points to remove, the returns
// that look at the body. Eight flags a load (or 64, as bits): most chunks flag none or few.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>

namespace aabb_body_filter
{
// The indices i (ascending) where flags[i] (0 or 1) is set, or clear with `invert`, into `index`; how many.
inline uint32_t flaggedIndices(const uint8_t* flags, uint32_t n, bool invert, uint32_t* index)
{
  constexpr uint64_t kOnes = 0x0101010101010101ull;  // one per byte: flags[i] is bit 8 * (i % 8)
  uint32_t m = 0;
  for (uint32_t i = 0; i < n; i += 8)
  {
    const uint32_t count = std::min(8u, n - i);
    uint64_t word = 0;
    if (count == 8)
      std::memcpy(&word, flags + i, 8);  // one load
    else
      for (uint32_t k = 0; k < count; ++k)
        word |= uint64_t(flags[i + k]) << (8 * k);
    if (invert)
      word ^= kOnes >> (8 * (8 - count));
    for (; word; word &= word - 1)
      index[m++] = i + uint32_t(__builtin_ctzll(word)) / 8;
  }
  return m;
}

// The same from flags as bits: point i is bit i % 64 of bits[i / 64] (the bits past n clear).
inline uint32_t flaggedBitIndices(const uint64_t* bits, uint32_t n, bool invert, uint32_t* index)
{
  uint32_t m = 0;
  for (uint32_t i = 0; i < n; i += 64)
  {
    const uint32_t count = std::min(64u, n - i);
    uint64_t word = bits[i / 64];
    if (invert)
      word ^= ~uint64_t(0) >> (64 - count);
    for (; word; word &= word - 1)
      index[m++] = i + uint32_t(__builtin_ctzll(word));
  }
  return m;
}
}  // namespace aabb_body_filter
