// The range of one per-point field (the sweep's span from per-point times).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "aabb_body_filter/field_range.hpp"

using namespace aabb_body_filter;

namespace
{
// An unorganized cloud of x, y, z and one more field `name` of `type` at offset 12.
template <typename T>
std::pair<CloudLayout, std::vector<uint8_t>> cloudOf(const std::string& name, FieldType type, const std::vector<T>& v)
{
  CloudLayout layout{{{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {name, 12, uint8_t(type), 1}},
                     uint32_t(v.size()), 1, 16, uint32_t(16 * v.size()), false, false};
  std::vector<uint8_t> data(layout.row_step);
  for (std::size_t i = 0; i < v.size(); ++i)
    std::memcpy(data.data() + 16 * i + 12, &v[i], sizeof(T));
  return {layout, data};
}
}  // namespace

TEST(FieldRange, ReadsUnsignedNanoseconds)
{
  std::vector<uint32_t> t;
  for (uint32_t i = 0; i < 256; ++i)
    t.push_back(i * 1000 + 5);
  const auto [layout, data] = cloudOf("t", FieldType::UInt32, t);
  const FieldRange r = fieldRange(data.data(), data.size(), layout, "t");
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.min, 5.0);
  EXPECT_EQ(r.max, 255005.0);
}

TEST(FieldRange, SkipsNonFiniteFloats)
{
  const auto [layout, data] = cloudOf<float>("time", FieldType::Float32, {-0.05f, std::nanf(""), -0.01f});
  const FieldRange r = fieldRange(data.data(), data.size(), layout, "time");
  ASSERT_TRUE(r.valid);
  EXPECT_FLOAT_EQ(r.min, -0.05f);
  EXPECT_FLOAT_EQ(r.max, -0.01f);
}

TEST(FieldRange, EmptyCloudHasNoRangeAndAMissingFieldIsNamed)
{
  const auto [layout, data] = cloudOf<uint32_t>("t", FieldType::UInt32, {});
  EXPECT_FALSE(fieldRange(data.data(), data.size(), layout, "t").valid);
  const auto [full, bytes] = cloudOf<uint32_t>("t", FieldType::UInt32, {1, 2});
  try
  {
    fieldRange(bytes.data(), bytes.size(), full, "stamp");
    FAIL() << "no error for a missing field";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("no 'stamp' field"), std::string::npos) << e.what();
  }
}
