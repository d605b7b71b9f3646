#include "aabb_body_filter/far_side.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aabb_body_filter/ray_test.hpp"
#include "box_test.hpp"
#include "flag_indices.hpp"
#include "xyz_columns.hpp"

namespace aabb_body_filter
{
namespace
{
// How much wider the pass that finds the returns near a box's faces is than range_tolerance: float
// rounding of a point a few metres out.
constexpr double kNearSlack = 1e-4;  // m

// Sets near[i] for the returns of a chunk that inside[] keeps and that lie within the grown box
// (every return up to range_tolerance past the box lies within it). Branch-free, so that the
// compiler vectorizes it (AVX2 where the CPU has it).
template <typename Scalar>
__attribute__((target_clones("avx2", "default"))) void markNear(const Scalar* __restrict__ x,
                                                                const Scalar* __restrict__ y,
                                                                const Scalar* __restrict__ z, uint32_t n,
                                                                const BoxTest<Scalar> grown,
                                                                const uint8_t* __restrict__ inside,
                                                                uint8_t* __restrict__ near)
{
  for (uint32_t i = 0; i < n; ++i)
    near[i] = (inside[i] == 0) & insideTest(grown, x[i], y[i], z[i]);
}
}  // namespace

FarSideTest::FarSideTest(const Eigen::Vector3d& origin, double range_tolerance, double jump)
  : origin_(origin), range_tolerance_(range_tolerance), jump_(jump)
{
}

void FarSideTest::add(const Eigen::Isometry3d& box_from_cloud, const Eigen::Vector3d& min, const Eigen::Vector3d& max)
{
  if (range_tolerance_ > 0)
    boxes_.push_back(Around{box_from_cloud, BoxPart{min, max}, box_from_cloud * origin_});
}

bool FarSideTest::holds(const Around& box, const Eigen::Vector3d& p) const
{
  return containsPoint(box.box, box.box_from_cloud * p);
}

// How far p (cloud frame) lies past where its ray from the origin leaves the box; -infinity when the
// ray misses it.
double FarSideTest::pastExit(const Around& box, const Eigen::Vector3d& p) const
{
  const Eigen::Vector3d d = box.box_from_cloud * p - box.origin;
  const double range = d.norm();
  double enter = 0, exit = std::numeric_limits<double>::infinity();
  if (!(range > 0) || clipToShape(box.box, box.origin, d / range, 0, enter, exit) == Clip::Missed)
    return -std::numeric_limits<double>::infinity();
  return range - exit;
}

// Whether, in one of the four directions of the grid from return i (`range` m from the origin), the
// next two returns lie outside the box, the next as far as it and both in a line with it: a surface
// that goes on out of the box (a ramp of mixed pixels climbs away faster).
template <typename Scalar>
bool FarSideTest::reachesOut(const Around& box, const uint8_t* chunk, uint32_t i, std::size_t step,
                             const XyzAccess& xyz, const RowView& row, double range) const
{
  const uint8_t* point = chunk + std::size_t(i) * step;
  const int64_t column = int64_t(row.first) + i;
  for (const auto& [dc, dr] : {std::pair<int, int>{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
  {
    const int64_t c = column + 2 * dc, r = int64_t(row.row) + 2 * dr;
    if (c < 0 || c >= int64_t(row.width) || r < 0 || r >= int64_t(row.height))
      continue;
    const int64_t offset = dc * int64_t(step) + dr * int64_t(row.row_step);
    const Eigen::Vector3d next = pointAt<Scalar>(point + offset, xyz), after = pointAt<Scalar>(point + 2 * offset, xyz);
    if (!next.allFinite() || !after.allFinite() || holds(box, next) || holds(box, after))
      continue;
    const double a = (next - origin_).norm(), b = (after - origin_).norm();
    if (std::abs(a - range) <= jump_ && std::abs(b - 2 * a + range) <= jump_)
      return true;
  }
  return false;
}

template <typename Scalar>
void FarSideTest::mark(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz,
                       const XyzColumns<Scalar>& columns, uint8_t* inside, const RowView& row) const
{
  constexpr uint32_t kBlock = 512;
  uint8_t near[kBlock];
  uint32_t index[kBlock];
  for (const Around& box : boxes_)
  {
    const Eigen::Vector3d grow = Eigen::Vector3d::Constant(range_tolerance_ + kNearSlack);
    const BoxTest<Scalar> grown = prepareTest<Scalar>(box.box_from_cloud, box.box.min - grow, box.box.max + grow);
    for (uint32_t block = 0; block < n; block += kBlock)
    {
      const uint32_t m = std::min(kBlock, n - block);
      markNear<Scalar>(columns.x + block, columns.y + block, columns.z + block, m, grown, inside + block, near);
      const uint32_t count = flaggedIndices(near, m, false, index);
      for (uint32_t k = 0; k < count; ++k)
      {
        const uint32_t i = block + index[k];
        const Eigen::Vector3d p(columns.x[i], columns.y[i], columns.z[i]);
        if (holds(box, p))
          continue;  // inside: the containment's
        const double past = pastExit(box, p);
        if (past > 0 && past <= range_tolerance_ && !reachesOut<Scalar>(box, chunk, i, step, xyz, row, (p - origin_).norm()))
          inside[i] = 1;
      }
    }
  }
}

template void FarSideTest::mark<float>(const uint8_t*, uint32_t, std::size_t, const XyzAccess&,
                                       const XyzColumns<float>&, uint8_t*, const RowView&) const;
template void FarSideTest::mark<double>(const uint8_t*, uint32_t, std::size_t, const XyzAccess&,
                                        const XyzColumns<double>&, uint8_t*, const RowView&) const;

}  // namespace aabb_body_filter
