// The boxes chosen for a sweep (BoxHistory, shared by every adapter).
#include <gtest/gtest.h>

#include "aabb_body_filter/box_history.hpp"

using namespace aabb_body_filter;

namespace
{
constexpr int64_t MS = 1'000'000;

BoxHistory history(std::initializer_list<int64_t> stamps_ms, int64_t keep_ms = 10'000)
{
  BoxHistory h(keep_ms * MS);
  for (int64_t s : stamps_ms)
    h.add(StampedBox{s * MS, "base_link", Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(double(s)), {}});
  return h;
}

struct Chosen
{
  std::vector<int64_t> stamps_ms;
  SelectionProblem problem;
  bool operator==(const Chosen& o) const { return stamps_ms == o.stamps_ms && problem == o.problem; }
};

std::ostream& operator<<(std::ostream& os, const Chosen& c)
{
  os << "[";
  for (int64_t s : c.stamps_ms)
    os << s << " ";
  return os << "] problem " << int(c.problem);
}

Chosen select(const BoxHistory& h, int64_t start_ms, int64_t end_ms, int64_t max_age_ms = 500)
{
  const BoxSelection s = h.select(start_ms * MS, end_ms * MS, max_age_ms * MS);
  Chosen c{{}, s.problem};
  for (const StampedBox& b : s.boxes)
    c.stamps_ms.push_back(b.stamp_ns / MS);
  return c;
}

const SelectionProblem None = SelectionProblem::None, Stale = SelectionProblem::StaleBox;
}  // namespace

TEST(BoxHistory, LastBeforeAndAllInSpan)
{
  EXPECT_EQ(select(history({900, 950, 999, 1020, 1070, 1100, 1150}), 1000, 1100),
            (Chosen{{999, 1020, 1070, 1100}, None}));
}

TEST(BoxHistory, BoxExactlyAtStartReplacesTheOneBefore)
{
  EXPECT_EQ(select(history({950, 1000, 1050}), 1000, 1100), (Chosen{{1000, 1050}, None}));
}

TEST(BoxHistory, OnlyOlderBoxIsUsedWhenFreshEnough)
{
  const BoxHistory h = history({700, 800});
  EXPECT_EQ(select(h, 1000, 1100), (Chosen{{800}, None}));
  EXPECT_EQ(select(h, 1000, 1100, 100), (Chosen{{}, Stale}));
}

TEST(BoxHistory, OldBoxBeforeSpanIsDroppedButSpanBoxesKept)
{
  EXPECT_EQ(select(history({100, 1050}), 1000, 1100), (Chosen{{1050}, None}));
}

TEST(BoxHistory, FutureBoxOnlyWhenClose)
{
  const BoxHistory h = history({1200});
  EXPECT_EQ(select(h, 1000, 1100, 150), (Chosen{{1200}, None}));
  EXPECT_EQ(select(h, 1000, 1100, 50), (Chosen{{}, Stale}));
}

TEST(BoxHistory, Empty)
{
  EXPECT_EQ(select(history({}), 0, 100), (Chosen{{}, SelectionProblem::NoBox}));
}

TEST(BoxHistory, OutOfOrderAndRepeatedStampsKeepTheNewestCopy)
{
  BoxHistory h = history({1050, 990, 1020});
  h.add(StampedBox{1020 * MS, "other", Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), {}});
  const BoxSelection s = h.select(1000 * MS, 1100 * MS, 500 * MS);
  ASSERT_EQ(s.boxes.size(), 3u);
  EXPECT_EQ(s.boxes[0].stamp_ns, 990 * MS);
  EXPECT_EQ(s.boxes[1].stamp_ns, 1020 * MS);
  EXPECT_EQ(s.boxes[2].stamp_ns, 1050 * MS);
  EXPECT_EQ(s.boxes[1].frame_id, "other");
  EXPECT_EQ(s.boxes[1].max, Eigen::Vector3d::Ones());
}

TEST(BoxHistory, OldBoxesAreForgotten)
{
  BoxHistory h(1000 * MS);
  for (int64_t s = 0; s < 5000; s += 100)
    h.add(StampedBox{s * MS, "base_link", Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), {}});
  EXPECT_EQ(h.size(), 11u);  // 3900 .. 4900
  EXPECT_EQ(select(h, 3000, 3100, 10'000), (Chosen{{3900}, None}));  // forgotten: the nearest after
}
