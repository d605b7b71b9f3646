// Boxes' bounds tested straight from the points' bytes (internal to the core). Where nothing else
// reads a chunk's x, y, z (one AABB; the bounds of boxes with parts, before their parts), the
// columns need not be written out: eight points are loaded and transposed in registers, and the
// verdicts come out as bits, most of them zero, not as bytes to scan. For the points' layouts that
// loadableXyz (xyz_columns.hpp) holds.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "box_test.hpp"

namespace aabb_body_filter
{
// Sets bit i % 64 of bits[i / 64] for the points i < n of the chunk inside any of the boxes, and
// clears the others (bits: (n + 63) / 64 words). Eight points a step where the CPU has AVX2, with
// the products and sums of insideTest: the same verdicts.
void markInsideBits(const uint8_t* chunk, uint32_t n, std::size_t step, uint32_t x_offset,
                    const std::vector<BoxTest<float>>& boxes, uint64_t* bits);
}  // namespace aabb_body_filter
