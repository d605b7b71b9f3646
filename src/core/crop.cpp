#include "aabb_body_filter/crop.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "box_test.hpp"
#include "flag_indices.hpp"
#include "pcl_crop_box.hpp"
#include "stride_boxes.hpp"
#include "xyz_columns.hpp"

namespace aabb_body_filter
{
namespace
{
// Points tested before their bytes are copied. An organized chunk is copied first: few enough
// points that the copy is still in L1 when they are read from it (6 KB of Ouster points), which
// takes about a tenth off 512-point chunks on an AMD EPYC. A packed cloud is copied in runs after
// its points are tested: there more points a chunk cost less.
constexpr uint32_t kChunkPoints = 512;
constexpr uint32_t kOrganizedChunkPoints = 128;

// A box and its parts, each test mapping cloud points into its own frame; `shapes` the parts
// themselves, for those that are more than their bounds.
template <typename Scalar>
struct BoxTests
{
  BoxTest<Scalar> bound;
  std::vector<BoxTest<Scalar>> parts;
  std::vector<const BoxPart*> shapes;
  std::vector<Eigen::AlignedBox3d> reach;  // each part's bounds in the cloud's frame, widened by kReachSlack
};

// The relative float rounding a point's test may have (a few parts in 1e7 of the coordinates it
// sums), with room to spare: a part whose reach misses every candidate's, so widened, takes none.
constexpr double kReachSlack = 1e-5;

inline Eigen::AlignedBox3d widened(Eigen::AlignedBox3d box)
{
  const double scale = std::max(box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff());
  const Eigen::Vector3d by = Eigen::Vector3d::Constant(kReachSlack * (1 + scale));
  return Eigen::AlignedBox3d(box.min() - by, box.max() + by);
}

// [min, max] of a frame, in the cloud's frame: the box around its corners, widened.
Eigen::AlignedBox3d boundsInCloud(const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                                  const Eigen::Isometry3d& frame_from_cloud)
{
  const Eigen::Isometry3d cloud_from_frame = frame_from_cloud.inverse();
  Eigen::AlignedBox3d bounds;
  for (int k = 0; k < 8; ++k)
    bounds.extend(cloud_from_frame * cornerOf(min, max, k));
  return widened(bounds);
}

// The part's bounds in the cloud's frame.
Eigen::AlignedBox3d reachInCloud(const BoxPart& part, const Box& box)
{
  return boundsInCloud(part.min, part.max, part.part_from_box * box.box_from_cloud);
}

template <typename Scalar>
std::vector<BoxTests<Scalar>> prepareBoxes(const std::vector<Box>& boxes)
{
  std::vector<BoxTests<Scalar>> tests(boxes.size());
  for (std::size_t k = 0; k < boxes.size(); ++k)
  {
    const Box& box = boxes[k];
    tests[k].bound = prepareTest<Scalar>(box.box_from_cloud, box.min, box.max);
    for (const BoxPart& part : box.parts)
    {
      tests[k].parts.push_back(prepareTest<Scalar>(part.part_from_box * box.box_from_cloud, part.min, part.max));
      tests[k].shapes.push_back(&part);
      tests[k].reach.push_back(reachInCloud(part, box));
    }
  }
  return tests;
}

// Sets inside[i] for the points (x, y, z: a chunk's columns, or the candidates gathered from them)
// that lie in box `b`. Branch-free so that the compiler vectorizes it (AVX2 where the CPU has it).
// No explicit finiteness check is needed: with finite bounds, a NaN or infinite coordinate makes
// every transformed coordinate NaN or infinite, and every comparison fails (IEEE 754; never build
// this file with -ffast-math).
template <typename Scalar>
__attribute__((target_clones("avx2", "default"))) void markInside(const Scalar* __restrict__ x,
                                                                  const Scalar* __restrict__ y,
                                                                  const Scalar* __restrict__ z, uint32_t n,
                                                                  const BoxTest<Scalar> b,
                                                                  uint8_t* __restrict__ inside)
{
  for (uint32_t i = 0; i < n; ++i)
    inside[i] |= insideTest(b, x[i], y[i], z[i]);
}

// A chunk's columns (read once), and what markInsideParts keeps for a box with parts: the bound
// first, then the parts for the points inside it only, gathered from the columns.
template <typename Scalar>
struct ChunkScratch
{
  Scalar x[kChunkPoints], y[kChunkPoints], z[kChunkPoints];
  uint8_t candidate[kChunkPoints], hit[kChunkPoints], bound[kChunkPoints];
  uint32_t index[kChunkPoints], in_bound[kChunkPoints];
  Scalar cx[kChunkPoints], cy[kChunkPoints], cz[kChunkPoints];  // the candidates'
};

// `in_bound`: the chunk's points within the bound as pcl::CropBox found them (none: tested here).
template <typename Scalar>
void markInsideParts(uint32_t n, const BoxTests<Scalar>& box, ChunkScratch<Scalar>& s, uint8_t* inside,
                     const uint8_t* in_bound)
{
  if (in_bound)
    std::memcpy(s.candidate, in_bound, n);
  else
  {
    std::memset(s.candidate, 0, n);
    markInside<Scalar>(s.x, s.y, s.z, n, box.bound, s.candidate);
  }
  if (!std::memchr(s.candidate, 1, n))
    return;  // most chunks: nothing near the robot
  const uint32_t c = flaggedIndices(s.candidate, n, false, s.index);
  Scalar lo[3] = {s.x[s.index[0]], s.y[s.index[0]], s.z[s.index[0]]}, hi[3] = {lo[0], lo[1], lo[2]};
  for (uint32_t j = 0; j < c; ++j)
  {
    s.cx[j] = s.x[s.index[j]];
    s.cy[j] = s.y[s.index[j]];
    s.cz[j] = s.z[s.index[j]];
    lo[0] = std::min(lo[0], s.cx[j]), hi[0] = std::max(hi[0], s.cx[j]);
    lo[1] = std::min(lo[1], s.cy[j]), hi[1] = std::max(hi[1], s.cy[j]);
    lo[2] = std::min(lo[2], s.cz[j]), hi[2] = std::max(hi[2], s.cz[j]);
  }
  // the candidates of a chunk lie near a few parts: the others' reach misses theirs
  const Eigen::AlignedBox3d candidates = widened(Eigen::AlignedBox3d(Eigen::Vector3d(lo[0], lo[1], lo[2]),
                                                                     Eigen::Vector3d(hi[0], hi[1], hi[2])));
  std::memset(s.hit, 0, c);
  for (std::size_t k = 0; k < box.parts.size(); ++k)
  {
    if (!box.reach[k].intersects(candidates))
      continue;
    const BoxTest<Scalar>& bound = box.parts[k];
    if (box.shapes[k]->shape == PartShape::Box)
    {
      markInside<Scalar>(s.cx, s.cy, s.cz, c, bound, s.hit);
      continue;
    }
    // A round part or a hull: its bounds first (vectorized), then the shape for what lies in them.
    std::memset(s.bound, 0, c);
    markInside<Scalar>(s.cx, s.cy, s.cz, c, bound, s.bound);
    const uint32_t m = flaggedIndices(s.bound, c, false, s.in_bound);  // few: a part's bounds hold little
    for (uint32_t t = 0; t < m; ++t)
    {
      const uint32_t j = s.in_bound[t];
      if (!s.hit[j])
      {
        const InFrame<Scalar> q = inFrame(bound, s.cx[j], s.cy[j], s.cz[j]);
        s.hit[j] = insideShape(*box.shapes[k], q.x, q.y, q.z);
      }
    }
  }
  for (uint32_t j = 0; j < c; ++j)
    inside[s.index[j]] |= s.hit[j];
}

// Each point of a chunk's pose of each box the sensor moves against, at the point's own time
// (poses[i * boxes + k]): once per point for the containment and the ray test.
void posesDuring(const uint8_t* chunk, uint32_t n, std::size_t step, const std::vector<BoxMotion>& motions,
                 const SweepClock& clock, std::vector<Eigen::Isometry3d>& poses)
{
  poses.resize(std::size_t(n) * motions.size());
  for (uint32_t i = 0; i < n; ++i)
  {
    const double f = clock.fraction(chunk + i * step);
    for (std::size_t k = 0; k < motions.size(); ++k)
      poses[i * motions.size() + k] = motions[k].at(f);
  }
}

// Marks the points of a chunk inside boxes the sensor moves against, each box posed at the point's
// own time: per point, for the few points of a scan.
template <typename Scalar>
void markInsideMoving(const uint8_t* chunk, uint32_t n, std::size_t step, const XyzAccess& xyz,
                      const std::vector<const Box*>& boxes, const std::vector<Eigen::Isometry3d>& poses,
                      uint8_t* inside)
{
  const auto within = [](const Eigen::Vector3d& q, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    return (q.array() >= lo.array()).all() && (q.array() <= hi.array()).all();
  };
  for (uint32_t i = 0; i < n; ++i)
  {
    const uint8_t* point = chunk + i * step;
    const Eigen::Vector3d p(load<Scalar>(point + xyz.x), load<Scalar>(point + xyz.y), load<Scalar>(point + xyz.z));
    if (inside[i] || !p.allFinite())
      continue;
    for (std::size_t k = 0; k < boxes.size(); ++k)
    {
      const Box* box = boxes[k];
      const Eigen::Vector3d q = poses[i * boxes.size() + k] * p;  // the box's frame at the point's time
      const bool in = within(q, box->min, box->max) &&
                      (box->parts.empty() || std::any_of(box->parts.begin(), box->parts.end(), [&](const BoxPart& part) {
                         return containsPoint(part, part.part_from_box * q);
                       }));
      if (in)
      {
        inside[i] = 1;
        break;
      }
    }
  }
}

// memcpy for a chunk's bytes. glibc copies a few kilobytes with `rep movsb`, which on AMD's CPUs
// runs four times slower when the destination lies 16 bytes past the source modulo 4096 (4K
// aliasing): two buffers of one size from malloc often do. A loop of 16-byte loads and stores
// does not care.
inline void copyBytes(uint8_t* out, const uint8_t* in, std::size_t bytes)
{
  std::size_t i = 0;
#if defined(__SSE2__)
  for (; i + 64 <= bytes; i += 64)
  {
    const __m128i a = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i));
    const __m128i b = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i + 16));
    const __m128i c = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i + 32));
    const __m128i d = _mm_loadu_si128(reinterpret_cast<const __m128i*>(in + i + 48));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i), a);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i + 16), b);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i + 32), c);
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + i + 48), d);
  }
#endif
  std::memcpy(out + i, in + i, bytes - i);
}


template <typename Scalar>
inline void setXyzNaN(uint8_t* point, const XyzAccess& xyz)
{
  const Scalar nan = std::numeric_limits<Scalar>::quiet_NaN();
  std::memcpy(point + xyz.x, &nan, sizeof(Scalar));
  std::memcpy(point + xyz.y, &nan, sizeof(Scalar));
  std::memcpy(point + xyz.z, &nan, sizeof(Scalar));
}

// What decides which points of a chunk go: the boxes (still, or moving with the sweep), the ray
// test, and where they are read from.
template <typename Scalar>
class ChunkVerdicts
{
public:
  ChunkVerdicts(const uint8_t* data, const CloudLayout& layout, const XyzAccess& xyz, const std::vector<Box>& boxes,
                const CropOptions& options)
    : layout_(layout), xyz_(xyz), options_(options), ray_options_(rayOptionsFor(options.ray, layout)),
      ray_(options.ray_boxes.empty() ? boxes : options.ray_boxes, ray_options_, options.clock)
  {
    for (const Box& box : boxes)
      if (box.box_from_cloud_end)
      {
        moving_.push_back(&box);
        motions_.emplace_back(box);
      }
      else
        still_.push_back(box);
    tests_ = prepareBoxes<Scalar>(still_);
    // ~crop_engine pcl: pcl::CropBox finds what lies in each box's bounds, over the whole cloud first
    if (options.engine == CropEngine::Pcl && pclUnreadable(layout).empty() && !still_.empty())
      in_bounds_ = pclInBounds(toPclCloud(data, std::size_t(layout.row_step) * layout.height, layout), still_);
    // Without a moving box, the boxes' bounds (and the box the ray test's returns lie in) test the
    // points' bytes themselves first, the verdicts as bits: they decide for plain boxes (one AABB),
    // and for every chunk with no point in a bound; the parts' tests and the ray test read the
    // columns of the others.
    if constexpr (std::is_same_v<Scalar, float>)
    {
      const std::optional<Eigen::AlignedBox3d> ray_reach = ray_.active() ? ray_.reach() : std::nullopt;
      if (in_bounds_.empty() && moving_.empty() && (!ray_.active() || ray_reach) && loadableXyz(xyz, layout.point_step))
      {
        // a box within the ray test's reach adds nothing to it: one test a point, in registers
        for (std::size_t k = 0; k < tests_.size(); ++k)
          if (!ray_reach || !ray_reach->contains(boundsInCloud(still_[k].min, still_[k].max, still_[k].box_from_cloud)))
            bounds_.push_back(tests_[k].bound);
        if (ray_reach)
          bounds_.push_back(prepareTest<float>(Eigen::Isometry3d::Identity(), ray_reach->min(), ray_reach->max()));
        bounds_decide_ = !ray_.active() && std::all_of(tests_.begin(), tests_.end(),
                                                       [](const BoxTests<Scalar>& t) { return t.parts.empty(); });
      }
    }
  }

  const RayTest& ray() const { return ray_; }

  // The indices of the points of the chunk at (row, first) to remove, ascending, into `index`; how
  // many. x, y, z are read from `tested` (the chunk or its copy), the rest from `chunk`.
  uint32_t removed(const uint8_t* chunk, const uint8_t* tested, uint32_t row, uint32_t first, uint32_t n,
                   uint32_t* index)
  {
    const std::size_t step = layout_.point_step;
    if (!bounds_.empty())
    {
      markInsideBits(tested, n, step, xyz_.x, bounds_, inside_bits_);
      if (bounds_decide_ || std::all_of(inside_bits_, inside_bits_ + (n + 63) / 64, [](uint64_t w) { return w == 0; }))
        return flaggedBitIndices(inside_bits_, n, options_.invert, index);
    }
    std::memset(inside_, 0, n);
    if (!tests_.empty() || ray_.active())
      readXyz<Scalar>(tested, n, step, xyz_, scratch_.x, scratch_.y, scratch_.z);
    for (std::size_t k = 0; k < tests_.size(); ++k)
    {
      const uint8_t* in_bound =
          in_bounds_.empty() ? nullptr : in_bounds_[k].data() + std::size_t(row) * layout_.width + first;
      if (!tests_[k].parts.empty())
        markInsideParts<Scalar>(n, tests_[k], scratch_, inside_, in_bound);
      else if (in_bound)
        for (uint32_t i = 0; i < n; ++i)
          inside_[i] |= in_bound[i];
      else
        markInside<Scalar>(scratch_.x, scratch_.y, scratch_.z, n, tests_[k].bound, inside_);
    }
    if (!moving_.empty())
    {
      posesDuring(chunk, n, step, motions_, *options_.clock, poses_);
      markInsideMoving<Scalar>(chunk, n, step, xyz_, moving_, poses_, inside_);
    }
    // the ray test's moving boxes are these, in this order, unless it has a body of its own
    const bool shared_poses = options_.ray_boxes.empty() && !moving_.empty();
    if (ray_.active())
      ray_.mark<Scalar>(chunk, n, step, xyz_, XyzColumns<Scalar>{scratch_.x, scratch_.y, scratch_.z}, inside_,
                        shared_poses ? poses_.data() : nullptr,
                        ray_options_.organized
                            ? std::optional<RowView>(RowView{first, layout_.width, row, layout_.height, layout_.row_step})
                            : std::nullopt);
    return flaggedIndices(inside_, n, options_.invert, index);
  }

private:
  static RayOptions rayOptionsFor(RayOptions ray, const CloudLayout& layout)
  {
    ray.organized |= layout.height > 1;  // a scan's one row is organized too
    return ray;
  }

  const CloudLayout& layout_;
  const XyzAccess xyz_;
  const CropOptions& options_;
  const RayOptions ray_options_;
  const RayTest ray_;
  std::vector<Box> still_;  // tests_ point into their parts
  std::vector<const Box*> moving_;
  std::vector<BoxMotion> motions_;
  std::vector<Eigen::Isometry3d> poses_;  // of the moving boxes, per point of a chunk
  std::vector<BoxTests<Scalar>> tests_;
  std::vector<std::vector<uint8_t>> in_bounds_;
  std::vector<BoxTest<float>> bounds_;  // of every box, when they test the bytes
  bool bounds_decide_ = false;          // every box is its bounds alone
  uint8_t inside_[kChunkPoints];
  uint64_t inside_bits_[kChunkPoints / 64];
  ChunkScratch<Scalar> scratch_;
};

template <typename Scalar>
CropResult cropTyped(const uint8_t* data, const CloudLayout& layout, const XyzAccess& xyz,
                     const std::vector<Box>& boxes, const CropOptions& options, uint8_t* out, uint8_t* removed_out)
{
  ChunkVerdicts<Scalar> verdicts(data, layout, xyz, boxes, options);
  const std::size_t step = layout.point_step;
  const bool organized = layout.height > 1 && options.keep_organized;
  const uint32_t chunk_points = organized ? kOrganizedChunkPoints : kChunkPoints;
  uint32_t removed_index[kChunkPoints];  // indices within the chunk, ascending

  uint8_t* out_cursor = out;
  uint8_t* removed_cursor = removed_out;
  std::size_t removed = 0;

  for (uint32_t row = 0; row < layout.height; ++row)
  {
    const uint8_t* row_in = data + std::size_t(row) * layout.row_step;
    for (uint32_t first = 0; first < layout.width; first += chunk_points)
    {
      const uint32_t n = std::min(chunk_points, layout.width - first);
      const uint8_t* chunk = row_in + std::size_t(first) * step;
      // An organized chunk is copied first and its x, y, z read from the copy, in L1 by then: one pass
      // over the cloud's memory, not a read and then a copy (a sixth off the one-box crop on an EPYC).
      uint8_t* const chunk_out =
          organized ? out + std::size_t(row) * layout.row_step + std::size_t(first) * step : nullptr;
      if (organized)
        copyBytes(chunk_out, chunk, n * step);
      const uint32_t m = verdicts.removed(chunk, organized ? chunk_out : chunk, row, first, n, removed_index);
      removed += m;

      if (organized)
      {
        for (uint32_t k = 0; k < m; ++k)
          setXyzNaN<Scalar>(chunk_out + removed_index[k] * step, xyz);
      }
      else
      {
        // Copy the runs of kept points between removed ones, one memcpy each.
        uint32_t run_start = 0;
        for (uint32_t k = 0; k <= m; ++k)
        {
          const uint32_t run_end = k < m ? removed_index[k] : n;
          const std::size_t run_bytes = std::size_t(run_end - run_start) * step;
          copyBytes(out_cursor, chunk + run_start * step, run_bytes);
          out_cursor += run_bytes;
          run_start = run_end + 1;
        }
      }

      if (removed_cursor)
        for (uint32_t k = 0; k < m; ++k, removed_cursor += step)
          std::memcpy(removed_cursor, chunk + removed_index[k] * step, step);
    }
    if (organized)  // bytes between width * point_step and row_step
    {
      const std::size_t used = std::size_t(layout.width) * step;
      std::memcpy(out + std::size_t(row) * layout.row_step + used, row_in + used, layout.row_step - used);
    }
  }

  CropResult result;
  result.ray_left_out = verdicts.ray().leftOut();
  result.removed_points = removed;
  result.removed_data_size = removed_cursor ? std::size_t(removed_cursor - removed_out) : 0;
  if (organized)
  {
    result.width = layout.width;
    result.height = layout.height;
    result.row_step = layout.row_step;
    result.is_dense = layout.is_dense && removed == 0;
    result.data_size = std::size_t(layout.row_step) * layout.height;
  }
  else
  {
    const std::size_t kept = layout.pointCount() - removed;
    result.width = uint32_t(kept);
    result.height = 1;
    result.row_step = uint32_t(kept * step);
    // With invert every kept point is finite; otherwise removing points adds no NaN.
    result.is_dense = layout.is_dense || options.invert;
    result.data_size = std::size_t(out_cursor - out);
  }
  return result;
}
}  // namespace

CropResult cropCloud(const uint8_t* data, std::size_t data_size, const CloudLayout& layout,
                     const std::vector<Box>& boxes, const CropOptions& options, uint8_t* out, uint8_t* removed_out)
{
  const XyzAccess xyz = validateLayout(layout, data_size);
  for (const std::vector<Box>* list : {&boxes, &options.ray_boxes})
    for (const Box& b : *list)
    {
      validateBox(b);
      if (b.box_from_cloud_end && !options.clock)
        throw std::invalid_argument("a box with a pose at the sweep's end needs the points' times");
    }
  if (options.clock && options.clock->time.offset + fieldTypeSize(uint8_t(options.clock->time.type)) > layout.point_step)
    throw std::invalid_argument("the points' time field does not fit in point_step");
  if (xyz.type == FieldType::Float64)
    return cropTyped<double>(data, layout, xyz, boxes, options, out, removed_out);
  return cropTyped<float>(data, layout, xyz, boxes, options, out, removed_out);
}

CloudLayout keptLayout(const CloudLayout& in, const CropResult& r)
{
  CloudLayout out = in;
  out.width = r.width;
  out.height = r.height;
  out.row_step = r.row_step;
  out.is_dense = r.is_dense;
  return out;
}

CloudLayout removedLayout(const CloudLayout& in, const CropResult& r)
{
  CloudLayout out = in;
  out.width = uint32_t(r.removed_points);
  out.height = 1;
  out.row_step = uint32_t(r.removed_points * in.point_step);
  out.is_dense = false;
  return out;
}

}  // namespace aabb_body_filter
