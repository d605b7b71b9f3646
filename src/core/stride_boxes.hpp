// Plain boxes tested straight from the points' bytes (internal to the core). Where every box is
// its bounds alone and nothing else reads a chunk's x, y, z (one AABB, link boxes), the columns
// need not be written out: eight points are loaded and transposed in registers, and the verdicts
// come out as bits, most of them zero, not as bytes to scan.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "box_test.hpp"

namespace aabb_body_filter
{
// Whether float x, y, z lie side by side at x_offset with room for one 16-byte load in each point.
inline bool loadableXyz(uint32_t x_offset, uint32_t y_offset, uint32_t z_offset, std::size_t step)
{
  return y_offset == x_offset + 4 && z_offset == x_offset + 8 && x_offset + 16 <= step;
}

// Sets bit i % 64 of bits[i / 64] for the points i < n of the chunk inside any of the boxes, and
// clears the others (bits: (n + 63) / 64 words). Eight points a step where the CPU has AVX2, with
// the products and sums of insideTest: the same verdicts.
void markInsideBits(const uint8_t* chunk, uint32_t n, std::size_t step, uint32_t x_offset,
                    const std::vector<BoxTest<float>>& boxes, uint64_t* bits);
}  // namespace aabb_body_filter
