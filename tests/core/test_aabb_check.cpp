// Which AABBs can be used, and the link boxes' parts.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "aabb_body_filter/aabb_check.hpp"
#include "aabb_body_filter/ray_test.hpp"

using namespace aabb_body_filter;

namespace
{
bool says(const std::string& problem, const std::string& what) { return problem.find(what) != std::string::npos; }
}  // namespace

TEST(AabbCheck, NamesWhatMakesABoxUnusable)
{
  const Eigen::Vector3d lo(-1, -1, -1), size(2, 2, 2);
  EXPECT_EQ(aabbProblem("base_link", lo, size), "");
  EXPECT_TRUE(says(aabbProblem("", lo, size), "frame_id"));
  EXPECT_TRUE(says(aabbProblem("base_link", {std::nan(""), 0, 0}, size), "non-finite"));
  EXPECT_TRUE(says(aabbProblem("base_link", lo, {1, -1, 1}), "negative"));
  EXPECT_TRUE(says(aabbProblem("base_link", {1e308, 0, 0}, {1.7e308, 1, 1}), "overflows"));
}

TEST(AabbCheck, LinkBoxesNameTheLink)
{
  LinkBox good{"arm", {-0.1, -0.1, -0.1}, {0.2, 0.2, 0.2}, {1, 0, 0}, {0, 0, 0, 1}};
  EXPECT_EQ(linkBoxesProblem("base_link", {good}), "");
  EXPECT_TRUE(says(linkBoxesProblem("base_link", {}), "no link boxes"));
  LinkBox bad = good;
  bad.link = "leg";
  bad.orientation_xyzw = {0, 0, 0, 2};
  EXPECT_TRUE(says(linkBoxesProblem("base_link", {good, bad}), "link 'leg': a non-finite position or a quaternion of norm 2"));
  LinkBox padded = good;
  padded.padding = 0.1;  // half the smallest size: the link is a point
  EXPECT_EQ(linkBoxesProblem("base_link", {padded}), "");
  for (double padding : {-0.01, 0.11, std::nan("")})
  {
    padded.padding = padding;
    EXPECT_TRUE(says(linkBoxesProblem("base_link", {padded}), "padding")) << padding;
  }
}

TEST(AabbCheck, TheRayTestTakesALinkBoxsPaddingOff)
{
  // a link box of 0.2 m holding 0.05 m of padding: the ray test meets the link's own 0.1 m
  LinkBox link{"arm", {-0.1, -0.1, -0.1}, {0.2, 0.2, 0.2}, {0, 0, 0}, {0, 0, 0, 1}, 0.05};
  Box box;
  box.parts = partsOf({link});
  const BoxPart part = rayParts(box, Eigen::Vector3d(5, 0, 0), RayOptions{})[0].part;
  EXPECT_NEAR(part.max.x(), 0.05, 1e-5);
  EXPECT_NEAR(part.min.y(), -0.05, 1e-5);
}

TEST(AabbCheck, PartsMapTheFrameIntoEachLink)
{
  // a quarter turn about z, 1 m along x: the frame's (1, 1, 0) is the link's (1, 0, 0)
  const double h = std::sqrt(0.5);
  const std::vector<BoxPart> parts = partsOf({LinkBox{"arm", {0, 0, 0}, {1, 1, 1}, {1, 0, 0}, {0, 0, h, h}}});
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_LT((parts[0].part_from_box * Eigen::Vector3d(1, 1, 0) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  const auto [lo, hi] = boundsOfParts(parts);
  EXPECT_LT((lo - Eigen::Vector3d(0, 0, 0)).norm(), 1e-12) << lo.transpose();
  EXPECT_LT((hi - Eigen::Vector3d(1, 1, 1)).norm(), 1e-12) << hi.transpose();
}
