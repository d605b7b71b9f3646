// cropCloud (crop.hpp): every byte of a kept point copied, organized clouds kept organized, removed
// points handed out, the inclusive bounds, invert, and boxes the sensor moves against.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "aabb_body_filter/crop.hpp"

using namespace aabb_body_filter;

namespace
{
// Points of x, y, z (FLOAT32) and a 4-byte tag, point_step 16.
struct Cloud
{
  CloudLayout layout;
  std::vector<uint8_t> data;
};

Cloud cloudOf(const std::vector<Eigen::Vector3f>& points, uint32_t height = 1)
{
  Cloud c;
  const uint32_t width = uint32_t(points.size()) / height;
  c.layout = CloudLayout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"tag", 12, 6, 1}}, width, height, 16,
                         width * 16, false, true};
  c.data.resize(points.size() * 16);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    std::memcpy(c.data.data() + 16 * i, points[i].data(), 12);
    const uint32_t tag = 0xA5000000u + uint32_t(i);
    std::memcpy(c.data.data() + 16 * i + 12, &tag, 4);
  }
  return c;
}

Box unitBox() { return makeBox({0, 0, 0}, {1, 1, 1}, Eigen::Matrix4d::Identity()); }

uint32_t tagAt(const std::vector<uint8_t>& data, std::size_t i)
{
  uint32_t tag = 0;
  std::memcpy(&tag, data.data() + 16 * i + 12, 4);
  return tag;
}
}  // namespace

TEST(Crop, KeptPointsAreCopiedWholeAndRemovedOnesHandedOut)
{
  // inside, on the upper corner (inclusive), just outside, NaN, inside
  const float nan = std::nanf("");
  Cloud c = cloudOf({{0.5f, 0.5f, 0.5f}, {1, 1, 1}, {1.0001f, 0.5f, 0.5f}, {nan, 0.5f, 0.5f}, {0.1f, 0.9f, 0.2f}});
  c.layout.is_dense = false;
  std::vector<uint8_t> out(c.data.size()), removed(c.data.size());
  const CropResult r = cropCloud(c.data.data(), c.data.size(), c.layout, {unitBox()}, CropOptions{}, out.data(),
                                 removed.data());
  EXPECT_EQ(r.removed_points, 3u);
  EXPECT_EQ(r.width, 2u);
  EXPECT_EQ(r.height, 1u);
  EXPECT_EQ(r.data_size, 32u);
  EXPECT_EQ(0, std::memcmp(out.data(), c.data.data() + 32, 32)) << "the two kept points, byte for byte";
  EXPECT_EQ(r.removed_data_size, 48u);
  EXPECT_EQ(tagAt(removed, 0), 0xA5000000u);
  EXPECT_EQ(tagAt(removed, 1), 0xA5000001u);
  EXPECT_EQ(tagAt(removed, 2), 0xA5000004u);
}

TEST(Crop, InvertKeepsOnlyTheFinitePointsInside)
{
  const float nan = std::nanf("");
  Cloud c = cloudOf({{0.5f, 0.5f, 0.5f}, {2, 2, 2}, {nan, nan, nan}});
  std::vector<uint8_t> out(c.data.size());
  CropOptions options;
  options.invert = true;
  const CropResult r = cropCloud(c.data.data(), c.data.size(), c.layout, {unitBox()}, options, out.data());
  ASSERT_EQ(r.width, 1u);
  EXPECT_EQ(tagAt(out, 0), 0xA5000000u);
  EXPECT_TRUE(r.is_dense);
}

TEST(Crop, AnOrganizedCloudKeepsItsShapeWithNaNForWhatWasRemoved)
{
  Cloud c = cloudOf({{0.5f, 0.5f, 0.5f}, {2, 2, 2}, {3, 3, 3}, {0.2f, 0.2f, 0.2f}}, 2);
  std::vector<uint8_t> out(c.data.size());
  const CropResult r = cropCloud(c.data.data(), c.data.size(), c.layout, {unitBox()}, CropOptions{}, out.data());
  EXPECT_EQ(r.width, 2u);
  EXPECT_EQ(r.height, 2u);
  EXPECT_FALSE(r.is_dense);
  float x0, x1;
  std::memcpy(&x0, out.data(), 4);
  std::memcpy(&x1, out.data() + 16, 4);
  EXPECT_TRUE(std::isnan(x0));
  EXPECT_EQ(x1, 2.0f);
  EXPECT_EQ(tagAt(out, 0), 0xA5000000u) << "a removed point's other bytes stay";
  EXPECT_EQ(0, std::memcmp(out.data() + 16, c.data.data() + 16, 32));
}

TEST(Crop, ABoxTheSensorMovesAgainstIsPosedAtEachPointsTime)
{
  // the box moves by +1 m in x over the sweep: a point at x 1.5 is inside at the end only
  Cloud c = cloudOf({{1.5f, 0.5f, 0.5f}, {1.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}});
  const float times[] = {0.0f, 1.0f, 1.0f};  // in the tag's place: FLOAT32 fractions of the sweep
  for (int i = 0; i < 3; ++i)
    std::memcpy(c.data.data() + 16 * i + 12, &times[i], 4);
  c.layout.fields[3].datatype = 7;
  Box box = unitBox();
  Eigen::Isometry3d end = Eigen::Isometry3d::Identity();
  end.translation().x() = -1;  // box <- cloud at the end: the box stands 1 m further along x
  box.box_from_cloud_end = end;
  std::vector<uint8_t> out(c.data.size());
  EXPECT_THROW(cropCloud(c.data.data(), c.data.size(), c.layout, {box}, CropOptions{}, out.data()),
               std::invalid_argument)
      << "a moving box needs the points' times";
  CropOptions options;
  options.clock = SweepClock{PointTime{12, FieldType::Float32, 1, 0}, 0, 1};
  std::vector<uint8_t> removed(c.data.size());
  const CropResult r = cropCloud(c.data.data(), c.data.size(), c.layout, {box}, options, out.data(), removed.data());
  ASSERT_EQ(r.removed_points, 1u);
  float t = 0;
  std::memcpy(&t, removed.data() + 12, 4);
  EXPECT_EQ(t, 1.0f) << "the point at x 1.5 at the sweep's end";
  ASSERT_EQ(r.width, 2u);
}

TEST(Crop, MalformedInputWritesNothing)
{
  Cloud c = cloudOf({{0.5f, 0.5f, 0.5f}});
  std::vector<uint8_t> out(c.data.size(), 0x77);
  EXPECT_THROW(cropCloud(c.data.data(), c.data.size() - 1, c.layout, {unitBox()}, CropOptions{}, out.data()),
               std::invalid_argument);
  Box inverted = unitBox();
  inverted.min.x() = 2;
  EXPECT_THROW(cropCloud(c.data.data(), c.data.size(), c.layout, {inverted}, CropOptions{}, out.data()),
               std::invalid_argument);
  EXPECT_EQ(out, std::vector<uint8_t>(c.data.size(), 0x77));
}

namespace
{
// x, y, z (FLOAT32) at offset `at` of points `step` bytes long, the other bytes a pattern.
Cloud strideCloud(const std::vector<Eigen::Vector3f>& points, uint32_t step, uint32_t at, uint32_t height)
{
  Cloud c;
  const uint32_t width = uint32_t(points.size()) / height;
  c.layout = CloudLayout{{{"x", at, 7, 1}, {"y", at + 4, 7, 1}, {"z", at + 8, 7, 1}}, width, height, step,
                         width * step, false, false};
  c.data.resize(points.size() * step);
  for (std::size_t i = 0; i < c.data.size(); ++i)
    c.data[i] = uint8_t(i * 7 + 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    std::memcpy(c.data.data() + step * i + at, points[i].data(), 12);
  return c;
}

// Whether p lies in the box, in float, with the products and sums in the core's order.
bool insideInFloat(const Box& box, const Eigen::Vector3f& p)
{
  const Eigen::Matrix4d& m = box.box_from_cloud.matrix();
  for (int i = 0; i < 3; ++i)
  {
    volatile float sum = float(m(i, 0)) * p.x();  // volatile: no fused multiply-add either
    sum = sum + float(m(i, 1)) * p.y();
    sum = sum + float(m(i, 2)) * p.z();
    const float q = sum + float(m(i, 3));
    if (!(q >= float(box.min[i]) && q <= float(box.max[i])))
      return false;
  }
  return true;
}
}  // namespace

// Plain boxes test the points' bytes in place, eight at a time where they can: every layout, chunk
// remainder, count of boxes and invert gives the verdicts of the test written out in float, on the
// faces to the last bit too.
TEST(Crop, PlainBoxesGiveTheSameVerdictsInEveryLayout)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> around(-0.3, 1.3);
  std::vector<Box> boxes;
  for (int k = 0; k < 3; ++k)
  {
    Eigen::Isometry3d box_from_cloud = Eigen::Isometry3d::Identity();
    box_from_cloud.rotate(Eigen::AngleAxisd(0.3 + k, Eigen::Vector3d(1, 2, 3 - k).normalized()));
    box_from_cloud.pretranslate(Eigen::Vector3d(0.1 * k, -0.2, 0.05));
    boxes.push_back(makeBox({0.1 * k, 0, 0}, {0.6 + 0.1 * k, 0.5, 0.4}, box_from_cloud.matrix()));
  }
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 1000; ++i)
  {
    const Box& box = boxes[i % 3];
    Eigen::Vector3d q(around(rng), around(rng), around(rng));
    if (i % 2)  // on a face, or a float's step either side of it
    {
      const int axis = i / 2 % 3;
      q[axis] = (i / 6 % 2 ? box.max : box.min)[axis];
    }
    Eigen::Vector3f p = (box.box_from_cloud.inverse() * q).cast<float>();
    if (i % 4 == 3)
      p[i / 4 % 3] = std::nextafter(p[i / 4 % 3], i % 8 == 3 ? 1e9f : -1e9f);
    points.push_back(p);
  }
  points[5] = Eigen::Vector3f(std::nanf(""), 0.3f, 0.2f);
  points[6] = Eigen::Vector3f(0.3f, std::numeric_limits<float>::infinity(), 0.2f);
  struct Layout
  {
    uint32_t step, at, width, height;
  };
  // Ouster's 48 bytes, Velodyne's unaligned 22, 12 bytes (no room for a 16-byte load), x not first;
  // widths with a remainder of eight, organized and packed
  for (const Layout& l : {Layout{48, 0, 1000, 1}, Layout{48, 16, 500, 2}, Layout{22, 0, 131, 1}, Layout{22, 4, 125, 8},
                          Layout{12, 0, 1000, 1}, Layout{16, 0, 7, 1}, Layout{48, 0, 13, 1}})
    for (std::size_t count : {1u, 3u})
      for (bool invert : {false, true})
      {
        const std::vector<Eigen::Vector3f> cloud_points(points.begin(), points.begin() + l.width * l.height);
        const Cloud c = strideCloud(cloud_points, l.step, l.at, l.height);
        const std::vector<Box> used(boxes.begin(), boxes.begin() + count);
        CropOptions options;
        options.invert = invert;
        std::vector<uint8_t> out(c.data.size()), removed(c.data.size());
        const CropResult r = cropCloud(c.data.data(), c.data.size(), c.layout, used, options, out.data(), removed.data());
        std::vector<uint8_t> expected_removed;
        for (std::size_t i = 0; i < cloud_points.size(); ++i)
        {
          const Eigen::Vector3f& p = cloud_points[i];
          const bool in = std::any_of(used.begin(), used.end(), [&](const Box& b) { return insideInFloat(b, p); });
          if (in != invert)
            expected_removed.insert(expected_removed.end(), c.data.begin() + i * l.step,
                                    c.data.begin() + (i + 1) * l.step);
        }
        SCOPED_TRACE(testing::Message() << "step " << l.step << " x at " << l.at << " width " << l.width << " height "
                                        << l.height << ", " << count << " boxes, invert " << invert);
        EXPECT_EQ(r.removed_points * l.step, expected_removed.size());
        removed.resize(r.removed_data_size);
        EXPECT_TRUE(removed == expected_removed) << "the removed points, in order, byte for byte";
      }
}

// A box of twelve box-shaped parts, 40 m from the sensor, half of them square to the cloud's axes:
// each chunk tests only the parts whose reach meets its points', and the points on every face and a
// float's step either side get the verdicts of every part written out in float.
TEST(Crop, EachPartTakesThePointsOnItsFacesWhateverTheOtherPartsSkip)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d far(40, -25, 3);
  Eigen::Isometry3d box_from_cloud = Eigen::Isometry3d::Identity();
  box_from_cloud.translate(-far);
  Box box = makeBox({-0.1, -0.1, -0.1}, {1.3, 1.0, 0.4}, box_from_cloud.matrix());
  std::vector<Eigen::Isometry3d> cloud_from_part;
  for (int k = 0; k < 12; ++k)
  {
    Eigen::Isometry3d part_in_box = Eigen::Isometry3d::Identity();
    part_in_box.translate(Eigen::Vector3d(0.3 * (k % 4) + 0.1, 0.3 * (k / 4) + 0.1, 0.1));
    if (k % 2)
      part_in_box.rotate(Eigen::AngleAxisd(0.2 * k, Eigen::Vector3d(1, k, 2).normalized()));
    box.parts.push_back(BoxPart{{-0.1, -0.08, -0.05}, {0.1, 0.08, 0.05}, part_in_box.inverse(), PartShape::Box, 0,
                                {}, "p" + std::to_string(k), 0});
    cloud_from_part.push_back(box.box_from_cloud.inverse() * part_in_box);
  }
  // each row (a chunk) on one face of one part, on it or a float's step either side: the chunk's
  // points span no more than that face, which the part's reach in the cloud's frame only touches
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 4096; ++i)
  {
    const int row = i / 128, k = row % 12, axis = row / 12 % 3;
    const BoxPart& part = box.parts[k];
    Eigen::Vector3d q(part.min.x() + unit(rng) * 0.2, part.min.y() + unit(rng) * 0.16, part.min.z() + unit(rng) * 0.1);
    q[axis] = (row / 4 % 2 ? part.max : part.min)[axis];
    Eigen::Vector3f p = (cloud_from_part[k] * q).cast<float>();
    if (i % 3)
      p[axis] = std::nextafter(p[axis], i % 3 == 1 ? 1e9f : -1e9f);
    points.push_back(p);
  }
  const auto inside = [](const Eigen::Isometry3d& frame_from_cloud, const Eigen::Vector3d& min,
                         const Eigen::Vector3d& max, const Eigen::Vector3f& p) {
    Box b = makeBox(min, max, frame_from_cloud.matrix());
    return insideInFloat(b, p);
  };
  std::vector<uint8_t> expected;
  const Cloud c = strideCloud(points, 48, 0, 32);  // organized: chunks of a row
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    bool in = false;
    for (const BoxPart& part : box.parts)
      in = in || inside(part.part_from_box * box.box_from_cloud, part.min, part.max, points[i]);
    if (in && inside(box.box_from_cloud, box.min, box.max, points[i]))
      expected.insert(expected.end(), c.data.begin() + i * 48, c.data.begin() + (i + 1) * 48);
  }
  ASSERT_GT(expected.size() / 48, 1000u);
  std::vector<uint8_t> out(c.data.size()), removed(c.data.size());
  const CropResult r = cropCloud(c.data.data(), c.data.size(), c.layout, {box}, CropOptions{}, out.data(), removed.data());
  removed.resize(r.removed_data_size);
  EXPECT_EQ(r.removed_points, expected.size() / 48);
  EXPECT_TRUE(removed == expected) << "the removed points, in order, byte for byte";
}

// A box with parts: where no point of a chunk lies in its bounds the bytes decide, elsewhere the
// parts read the columns; the points it removes are the same in a layout whose x, y, z the bytes
// test cannot load (12-byte points).
TEST(Crop, ABoxWithPartsRemovesTheSamePointsWhereverItsBoundsAreTested)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::Isometry3d cylinder_in_box = Eigen::Isometry3d::Identity(), sphere_in_box = Eigen::Isometry3d::Identity();
  cylinder_in_box.translate(Eigen::Vector3d(0.4, 0.1, 0)).rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()));
  sphere_in_box.translate(Eigen::Vector3d(0.4, -0.2, 0.1));
  Box box = makeBox({0.1, -0.5, -0.3}, {0.7, 0.4, 0.4}, Eigen::Matrix4d::Identity());
  BoxPart cylinder{{-0.1, -0.1, -0.2}, {0.1, 0.1, 0.2}, cylinder_in_box.inverse(), PartShape::Cylinder, 0.1, {}, "c", 0};
  BoxPart sphere{{-0.15, -0.15, -0.15}, {0.15, 0.15, 0.15}, sphere_in_box.inverse(), PartShape::Sphere, 0.15, {}, "s", 0};
  box.parts = {cylinder, sphere};
  // 600 columns, 4 rows: chunks far from the box (x < 0) and chunks through it
  std::vector<Eigen::Vector3f> points;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 600; ++c)
      points.push_back(Eigen::Vector3d(c < 300 ? -1 + unit(rng) * 0.5 : 0.4 + unit(rng) * 0.4, unit(rng) * 0.5,
                                       unit(rng) * 0.4)
                           .cast<float>());
  std::vector<std::vector<bool>> removed;
  for (const auto& [step, height] : {std::pair<uint32_t, uint32_t>{48, 4}, {12, 4}, {48, 1}, {12, 1}})
  {
    const Cloud c = strideCloud(points, step, 0, height);
    std::vector<uint8_t> out(c.data.size()), handed(c.data.size());
    const CropResult r = cropCloud(c.data.data(), c.data.size(), c.layout, {box}, CropOptions{}, out.data(), handed.data());
    std::vector<bool> flags(points.size(), false);  // the points handed out as removed, by their x, y, z
    for (std::size_t k = 0; k < r.removed_data_size / step; ++k)
      for (std::size_t i = 0; i < points.size(); ++i)
        flags[i] = flags[i] || std::memcmp(handed.data() + k * step, points[i].data(), 12) == 0;
    removed.push_back(flags);
    ASSERT_GT(r.removed_points, 20u);
    ASSERT_LT(r.removed_points, points.size() / 2);
  }
  for (std::size_t k = 1; k < removed.size(); ++k)
    EXPECT_TRUE(removed[k] == removed[0]) << "layout " << k << " removes other points";
}
