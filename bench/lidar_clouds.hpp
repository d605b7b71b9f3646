// Synthetic clouds with real driver layouts for the benchmarks: a sector of returns from the
// robot body close to the sensor (about 5% of the points) and the rest far away.
#pragma once

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "aabb_body_filter/box.hpp"
#include "aabb_body_filter/cloud_layout.hpp"

namespace bench
{
using aabb_body_filter::CloudLayout;

struct LidarCloud
{
  CloudLayout layout;
  std::vector<uint8_t> data;
};

// Azimuth share of the body sector, centred on azimuth kBodyAzimuth.
constexpr double kBodyShare = 0.05;
constexpr double kBodyAzimuth = M_PI * 0.95;

inline void writeFloat(uint8_t* p, float v) { std::memcpy(p, &v, sizeof v); }

// Returns an Ouster OS1-style organized cloud (48-byte points, W columns x H beams) or a
// Velodyne VLP-16 packed unorganized cloud (22-byte points, firing order: column by column).
inline LidarCloud makeCloud(bool ouster, uint32_t columns, uint32_t beams)
{
  LidarCloud c;
  if (ouster)
  {
    c.layout.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"intensity", 16, 7, 1},
                       {"t", 20, 6, 1}, {"reflectivity", 24, 4, 1}, {"ring", 26, 4, 1},
                       {"ambient", 28, 4, 1}, {"range", 32, 6, 1}};
    c.layout.point_step = 48;
    c.layout.width = columns;
    c.layout.height = beams;
  }
  else
  {
    c.layout.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"intensity", 12, 7, 1},
                       {"ring", 16, 4, 1}, {"time", 18, 7, 1}};
    c.layout.point_step = 22;
    c.layout.width = columns * beams;
    c.layout.height = 1;
  }
  c.layout.row_step = c.layout.width * c.layout.point_step;
  c.layout.is_dense = true;
  c.data.resize(std::size_t(c.layout.row_step) * c.layout.height);

  std::mt19937 rng(42);
  std::uniform_real_distribution<float> far(5.0f, 30.0f);
  std::uniform_int_distribution<int> byte(0, 255);
  for (auto& b : c.data)
    b = uint8_t(byte(rng));
  for (uint32_t col = 0; col < columns; ++col)
  {
    const double azimuth = 2 * M_PI * (col + 0.5) / columns;
    const bool body = std::abs(azimuth - kBodyAzimuth) < M_PI * kBodyShare;
    for (uint32_t beam = 0; beam < beams; ++beam)
    {
      const double elevation = (-22.5 + 45.0 * beam / std::max(1u, beams - 1)) * M_PI / 180;
      const double range = body ? 0.5 : far(rng);
      const std::size_t index = ouster ? std::size_t(beam) * columns + col : std::size_t(col) * beams + beam;
      uint8_t* p = c.data.data() + index * c.layout.point_step;
      writeFloat(p + 0, float(range * std::cos(elevation) * std::cos(azimuth)));
      writeFloat(p + 4, float(range * std::cos(elevation) * std::sin(azimuth)));
      writeFloat(p + 8, float(range * std::sin(elevation)));
    }
  }
  return c;
}

// A box around the body sector, given in a frame rotated and shifted from the sensor's.
inline aabb_body_filter::Box bodyBox()
{
  aabb_body_filter::Box box;
  Eigen::Isometry3d sensor_in_box = Eigen::Isometry3d::Identity();
  sensor_in_box.rotate(Eigen::AngleAxisd(-kBodyAzimuth, Eigen::Vector3d::UnitZ()));
  sensor_in_box.pretranslate(Eigen::Vector3d(0.1, 0.0, 0.2));
  box.box_from_cloud = sensor_in_box;
  box.min = Eigen::Vector3d(0.35, -0.3, -0.1);
  box.max = Eigen::Vector3d(0.75, 0.3, 0.5);
  return box;
}

// The body box as 30 link boxes (a 5 x 3 x 2 grid of boxes, each turned a little about its own
// centre), with the bounds of all of them: what per-link boxes of a robot look like to the core.
inline aabb_body_filter::Box bodyLinkBoxes()
{
  aabb_body_filter::Box body = bodyBox();
  const Eigen::Vector3d cell = (body.max - body.min).cwiseQuotient(Eigen::Vector3d(5, 3, 2));
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 2; ++k)
      {
        Eigen::Isometry3d box_from_link = Eigen::Isometry3d::Identity();
        box_from_link.translate(body.min + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5)));
        box_from_link.rotate(Eigen::AngleAxisd(0.1 * (i + j + k), Eigen::Vector3d(1, 1, 0).normalized()));
        const Eigen::Vector3d half = 0.45 * cell;
        body.parts.push_back(aabb_body_filter::BoxPart{-half, half, box_from_link.inverse(), aabb_body_filter::PartShape::Box, 0, {}, "", 0});
      }
  std::tie(body.min, body.max) = aabb_body_filter::boundsOfParts(body.parts);
  return body;
}

// The body box as 30 exact shapes in the same grid as bodyLinkBoxes: cylinders, spheres, convex
// hulls (32 planes: a 30-sided prism) and boxes in turn, what ~boxes shapes gives the core.
inline aabb_body_filter::Box bodyShapes()
{
  using aabb_body_filter::BoxPart;
  using aabb_body_filter::PartShape;
  aabb_body_filter::Box body = bodyLinkBoxes();
  for (std::size_t n = 0; n < body.parts.size(); ++n)
  {
    BoxPart& part = body.parts[n];
    const Eigen::Vector3d half = part.max;
    const double r = std::min(half.x(), half.y());
    switch (n % 4)
    {
      case 0:
        part.shape = PartShape::Cylinder;
        part.radius = r;
        part.max = Eigen::Vector3d(r, r, half.z());
        break;
      case 1:
        part.shape = PartShape::Sphere;
        part.radius = half.minCoeff();
        part.max = Eigen::Vector3d::Constant(part.radius);
        break;
      case 2:
        part.shape = PartShape::Hull;
        for (int k = 0; k < 30; ++k)
        {
          const double a = 2 * M_PI * k / 30;
          part.planes.emplace_back(std::cos(a), std::sin(a), 0, r);
        }
        part.planes.emplace_back(0, 0, 1, half.z());
        part.planes.emplace_back(0, 0, -1, half.z());
        part.max = Eigen::Vector3d(r / std::cos(M_PI / 30), r / std::cos(M_PI / 30), half.z());
        break;
      default: break;  // a box
    }
    part.min = -part.max;
  }
  std::tie(body.min, body.max) = aabb_body_filter::boundsOfParts(body.parts);
  return body;
}

}  // namespace bench
