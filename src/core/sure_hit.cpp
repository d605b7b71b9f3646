#include "aabb_body_filter/sure_hit.hpp"

#include <algorithm>
#include <cmath>
#include "slab_clip.hpp"

namespace aabb_body_filter
{
SureShape sureShapeOf(const BoxPart& part, const Eigen::Isometry3d& part_from_cloud, const Eigen::Vector3d& origin)
{
  SureShape s;
  s.shape = part.shape;
  s.usable = part.shape != PartShape::Cone;
  const Eigen::Matrix3d r = part_from_cloud.linear();
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
      s.r[i][j] = float(r(i, j));
    s.o[i] = float(origin[i]);
    s.lo[i] = float(part.min[i] + kSureRoom);
    s.hi[i] = float(part.max[i] - kSureRoom);
    s.usable &= s.lo[i] < s.hi[i];
  }
  s.radius = float(part.radius - kSureRoom);
  if (part.shape == PartShape::Cylinder || part.shape == PartShape::Sphere)
    s.usable &= s.radius > 0;
  for (const Eigen::Vector4d& plane : part.planes)
    for (int k = 0; k < 4; ++k)
      s.planes.push_back(float(k < 3 ? plane[k] : plane[3] - kSureRoom));
  return s;
}

namespace
{
constexpr uint32_t kMaxRays = 64;  // a group's (RayTest::kGroup) with room

// The least squared distance from the z axis (xy: false: from the origin) of o + s v over s in
// [near, far] (near <= far).
inline float nearest2(const float (&o)[3], const float (&v)[3], float near, float far, bool xy)
{
  const int dims = xy ? 2 : 3;
  float ov = 0, vv = 0;
  for (int i = 0; i < dims; ++i)
    ov += o[i] * v[i], vv += v[i] * v[i];
  const float s = std::clamp(vv > 0 ? -ov / vv : near, near, far);
  float d2 = 0;
  for (int i = 0; i < dims; ++i)
    d2 += (o[i] + s * v[i]) * (o[i] + s * v[i]);
  return d2;
}

// Branch-free per ray, so that the compiler vectorizes each loop (AVX2 where the CPU has it).
__attribute__((target_clones("avx2", "default"))) void markMet(const SureShape& t, const float* __restrict__ dx,
                                                               const float* __restrict__ dy,
                                                               const float* __restrict__ dz,
                                                               const float* __restrict__ length, uint32_t n,
                                                               float extend, uint8_t* __restrict__ met)
{
  float vx[kMaxRays], vy[kMaxRays], vz[kMaxRays], near[kMaxRays], far[kMaxRays], margin[kMaxRays];
  int outside[kMaxRays];
  for (uint32_t k = 0; k < n; ++k)
  {
    vx[k] = t.r[0][0] * dx[k] + t.r[0][1] * dy[k] + t.r[0][2] * dz[k];
    vy[k] = t.r[1][0] * dx[k] + t.r[1][1] * dy[k] + t.r[1][2] * dz[k];
    vz[k] = t.r[2][0] * dx[k] + t.r[2][1] * dy[k] + t.r[2][2] * dz[k];
    margin[k] = float(kSureSpread) * length[k];
    near[k] = 0;
    far[k] = 1 + (extend - float(kSureRoom)) / length[k];  // s: the share of d
    outside[k] = 0;
  }
  // the bounds (a box's own shape; a cylinder's ends), each face moved in by the margin
  const int slabs = t.shape == PartShape::Box ? 3 : t.shape == PartShape::Cylinder ? 1 : 0;
  for (int i = 3 - slabs; i < 3; ++i)
  {
    const float* v = i == 0 ? vx : i == 1 ? vy : vz;
    for (uint32_t k = 0; k < n; ++k)
    {
      clipSlab(v[k], t.hi[i] - margin[k] - t.o[i], near[k], far[k], outside[k]);
      clipSlab(-v[k], t.o[i] - t.lo[i] - margin[k], near[k], far[k], outside[k]);
    }
  }
  for (std::size_t p = 0; p + 3 < t.planes.size(); p += 4)
  {
    const float* plane = &t.planes[p];
    const float from = plane[3] - (plane[0] * t.o[0] + plane[1] * t.o[1] + plane[2] * t.o[2]);
    for (uint32_t k = 0; k < n; ++k)
      clipSlab(plane[0] * vx[k] + plane[1] * vy[k] + plane[2] * vz[k], from - margin[k], near[k], far[k], outside[k]);
  }
  const bool round = t.shape == PartShape::Cylinder || t.shape == PartShape::Sphere;
  for (uint32_t k = 0; k < n; ++k)
  {
    bool hit = (outside[k] == 0) & (near[k] <= far[k]);
    if (round)
    {
      const float v[3] = {vx[k], vy[k], vz[k]}, r = t.radius - margin[k];
      hit &= (r > 0) & (nearest2(t.o, v, near[k], far[k], t.shape == PartShape::Cylinder) <= r * r);
    }
    met[k] = hit;
  }
}
}  // namespace

void markSurelyMet(const SureShape& shape, const float* dx, const float* dy, const float* dz, const float* length,
                   uint32_t n, float extend, uint8_t* met)
{
  if (!shape.usable || n > kMaxRays)
  {
    std::fill(met, met + n, 0);
    return;
  }
  markMet(shape, dx, dy, dz, length, n, extend, met);
}
}  // namespace aabb_body_filter
