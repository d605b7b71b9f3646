// cropCloud (crop.hpp): every byte of a kept point copied, organized clouds kept organized, removed
// points handed out, the inclusive bounds, invert, and boxes the sensor moves against.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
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
