// A filter's counters and its diagnostics, judged on a recent window.
#include <gtest/gtest.h>

#include <map>

#include "aabb_body_filter/filter_counters.hpp"

using namespace aabb_body_filter;

namespace
{
using Clock = FilterCounters::Clock;
const Clock::time_point T0{};

Clock::time_point at(double s)
{
  return T0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

std::map<std::string, std::string> values(const DiagnosticReport& r) { return {r.values.begin(), r.values.end()}; }
}  // namespace

TEST(FilterCounters, JudgeARecentWindow)
{
  FilterCounters c(5.0, T0);
  DiagnosticReport r = c.report(at(0));
  EXPECT_EQ(r.level, DiagnosticReport::OK);
  EXPECT_EQ(r.summary, "starting");
  for (int i = 0; i < 10; ++i)
  {
    c.messageIn();
    c.filtered(100, 90, 0.002);
  }
  c.messageIn();
  c.dropped(Reason::Tf);
  r = c.report(at(1));
  EXPECT_EQ(r.level, DiagnosticReport::WARN);
  EXPECT_EQ(r.summary, "1 of 11 messages dropped in the last 1.0 s (tf)");
  EXPECT_EQ(values(r)["input rate (Hz)"], "11.000");
  EXPECT_EQ(values(r)["points or beams out"], "900");
  for (int t = 2; t < 8; ++t)
  {
    c.messageIn();
    c.filtered(100, 90, 0.002);
    r = c.report(at(t));
  }
  EXPECT_EQ(r.level, DiagnosticReport::OK) << "the drop at start-up is forgotten after the window";
  EXPECT_EQ(r.summary, "filtering");
  for (int t = 8; t < 15; ++t)
  {
    c.messageIn();
    c.dropped(Reason::StaleAabb);
    r = c.report(at(t));
  }
  EXPECT_EQ(r.level, DiagnosticReport::ERROR);
  EXPECT_EQ(r.summary, "every message dropped in the last 5.0 s (stale_aabb)");
  r = c.report(at(30));
  EXPECT_EQ(r.level, DiagnosticReport::WARN);
  EXPECT_EQ(r.summary.rfind("no clouds or scans received", 0), 0u) << r.summary;
}

TEST(FilterCounters, WhatHappensBeforeTheFirstReportCounts)
{
  FilterCounters c(5.0, T0);
  c.messageIn();
  c.dropped(Reason::NoAabb);
  const DiagnosticReport r = c.report(at(1));
  EXPECT_EQ(r.level, DiagnosticReport::ERROR);
  EXPECT_EQ(r.summary, "every message dropped in the last 1.0 s (no_aabb)");
}

TEST(FilterCounters, EveryDropReasonIsListedAndBoxesAreCountedApart)
{
  FilterCounters c(5.0, T0);
  c.messageIn();
  c.filtered(10, 10, 0.001);
  c.dropped(Reason::InvalidAabb);
  c.dropped(Reason::FutureAabb);
  c.dropped(Reason::FutureAabb);
  c.lost(3);
  const DiagnosticReport r = c.report(at(1));
  auto v = values(r);
  for (Reason reason : kDropReasons)
    EXPECT_EQ(v.count(std::string("dropped: ") + nameOf(reason)), 1u) << nameOf(reason);
  EXPECT_EQ(v["dropped: future_aabb"], "2");
  EXPECT_EQ(v["dropped: queue"], "3");
  EXPECT_EQ(v["messages in"], "4");
  EXPECT_EQ(r.summary, "3 of 4 messages dropped in the last 1.0 s (queue)") << "boxes are not messages";
}
