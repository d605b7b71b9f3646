// validateLayout and readScalar (cloud_layout.hpp): what makes a PointCloud2 buffer readable.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "aabb_body_filter/cloud_layout.hpp"

using namespace aabb_body_filter;

namespace
{
CloudLayout xyz(uint8_t datatype = 7)
{
  const uint32_t size = datatype == 8 ? 8 : 4;
  return CloudLayout{{{"x", 0, datatype, 1}, {"y", size, datatype, 1}, {"z", 2 * size, datatype, 1}},
                     4, 2, 3 * size, 4 * 3 * size, false, true};
}

std::string problemOf(const CloudLayout& layout, std::size_t size)
{
  try
  {
    validateLayout(layout, size);
    return "";
  }
  catch (const std::invalid_argument& e)
  {
    return e.what();
  }
}

bool says(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST(CloudLayout, AReadableLayoutGivesWhereXyzAre)
{
  const XyzAccess a = validateLayout(xyz(8), 8 * 24);
  EXPECT_EQ(a.y, 8u);
  EXPECT_EQ(a.z, 16u);
  EXPECT_EQ(a.type, FieldType::Float64);
}

TEST(CloudLayout, EachUnreadableLayoutIsNamed)
{
  EXPECT_TRUE(says(problemOf(xyz(), 95), "data length 95 != row_step * height"));
  CloudLayout big = xyz();
  big.is_bigendian = true;
  EXPECT_TRUE(says(problemOf(big, 96), "big-endian"));
  CloudLayout short_rows = xyz();
  short_rows.row_step = 40;
  EXPECT_TRUE(says(problemOf(short_rows, 80), "row_step 40 < width * point_step"));
  CloudLayout twice = xyz();
  twice.fields.push_back({"x", 0, 7, 1});
  EXPECT_TRUE(says(problemOf(twice, 96), "field 'x' appears twice"));
  CloudLayout overflowing = xyz();
  overflowing.fields[2].offset = 10;
  EXPECT_TRUE(says(problemOf(overflowing, 96), "does not fit in point_step"));
  CloudLayout integer = xyz();
  integer.fields[1].datatype = 6;
  EXPECT_TRUE(says(problemOf(integer, 96), "x, y, z must be FLOAT32 (7) or FLOAT64 (8)"));
  CloudLayout mixed = xyz();
  mixed.fields[2] = {"z", 8, 8, 1};
  mixed.point_step = mixed.row_step = 16;
  mixed.row_step = 64;
  EXPECT_TRUE(says(problemOf(mixed, 128), "share one datatype"));
  CloudLayout no_z = xyz();
  no_z.fields.pop_back();
  EXPECT_TRUE(says(problemOf(no_z, 96), "no 'z' field"));
  CloudLayout empty_rows = xyz();
  empty_rows.width = 0;
  empty_rows.row_step = 0;
  EXPECT_TRUE(says(problemOf(empty_rows, 0), "rows of row_step 0 bytes"));
  CloudLayout unknown = xyz();
  unknown.fields.push_back({"ring", 0, 9, 1});
  EXPECT_TRUE(says(problemOf(unknown, 96), "unknown datatype 9"));
}

TEST(CloudLayout, ScalarsAreReadLittleEndianFromAnyOffset)
{
  uint8_t bytes[9] = {0};
  const uint16_t ring = 513;
  std::memcpy(bytes + 1, &ring, 2);  // unaligned, as in the Velodyne layout
  EXPECT_EQ(readScalar(bytes + 1, FieldType::UInt16), 513.0);
  const double t = -1.25;
  std::memcpy(bytes + 1, &t, 8);
  EXPECT_EQ(readScalar(bytes + 1, FieldType::Float64), -1.25);
  EXPECT_EQ(fieldTypeSize(8), 8u);
  EXPECT_EQ(fieldTypeSize(0), 0u);
}
