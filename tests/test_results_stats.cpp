// test_results_stats.cpp: report/results_stats.h: mean, min and max over runs and the number
// formats of RESULTS.md.
#include "report/results_stats.h"

#include <gtest/gtest.h>

using namespace vbrl::report;

TEST(ResultsStats, SpreadOfValuesIsMeanMinMax) {
  const auto s = spread_of({0.735, 1.0, 1.0});
  ASSERT_TRUE(s.has_value());
  EXPECT_NEAR(s->mean, 0.9116667, 1e-6);
  EXPECT_DOUBLE_EQ(s->min, 0.735);
  EXPECT_DOUBLE_EQ(s->max, 1.0);
  EXPECT_EQ(s->n, 3u);
}

TEST(ResultsStats, NoValuesHaveNoSpread) {
  EXPECT_FALSE(spread_of({}).has_value());
  EXPECT_EQ(format_spread({}, Figure::Percent), "n/a");
}

TEST(ResultsStats, PercentSpreadIsMeanThenRange) {
  EXPECT_EQ(format_spread({0.735, 1.0, 1.0}, Figure::Percent), "91.2% (73.5-100.0)");
}

TEST(ResultsStats, OneValueIsWrittenAlone) {
  EXPECT_EQ(format_spread({0.373}, Figure::Percent), "37.3%");
  EXPECT_EQ(format_spread({12.34}, Figure::Seconds), "12.3");
}

TEST(ResultsStats, CountsAndSecondsHaveTheirDecimals) {
  EXPECT_EQ(format_spread({1215, 1071, 1058}, Figure::Count), "1115 (1058-1215)");
  EXPECT_EQ(format_spread({0.6, 0.5, 0.55}, Figure::Seconds), "0.6 (0.5-0.6)");
}

TEST(ResultsStats, MisdetectionRatiosHaveTwoDecimals) {
  EXPECT_EQ(percent2(0.0078), "0.78%");
  EXPECT_EQ(format_value(0.1741, Figure::Percent), "17.4%");
}
