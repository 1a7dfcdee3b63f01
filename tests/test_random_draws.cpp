// test_random_draws.cpp: the project's own draws (common/random_draws.h): their ranges, their
// means and spread over many draws, and their first values for seed 1, pinned. The pinned
// values were computed outside C++ (an independent MT19937-64 and the same formulas in
// Python), so they hold for any standard library that implements std::mt19937_64 as the
// standard requires; the engine's own check value is tested first.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "common/random_draws.h"

namespace vbrl {
namespace {

constexpr int kManyDraws = 1'000'000;

// [rand.predef]: the 10000th output of a default-constructed mt19937_64.
TEST(RandomDraws, TheEngineIsTheOneTheStandardFixes) {
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042u);
}

TEST(RandomDraws, UnitDrawsArePinnedForSeedOne) {
  std::mt19937_64 rng(1);
  EXPECT_EQ(unit_draw(rng), 0x1.122deafddb434p-3);
  EXPECT_EQ(unit_draw(rng), 0x1.175c928118c7cp-3);
  EXPECT_EQ(unit_draw(rng), 0x1.ce0b479deb990p-2);
}

TEST(RandomDraws, UniformDrawsArePinnedForSeedOne) {
  std::mt19937_64 rng(1);
  EXPECT_DOUBLE_EQ(uniform_draw(rng, -2.0, 3.0), -1.330616779937337);
  EXPECT_DOUBLE_EQ(uniform_draw(rng, -2.0, 3.0), -1.3179648181690138);
  EXPECT_DOUBLE_EQ(uniform_draw(rng, -2.0, 3.0), 0.25607451922269053);
}

TEST(RandomDraws, IndexDrawsArePinnedForSeedOne) {
  std::mt19937_64 nine(1), thousand(1);
  const std::vector<int> expected_nine{1, 1, 4, 0, 3, 8, 4, 0}, expected_thousand{133, 136, 451, 21, 350};
  for (int want : expected_nine) EXPECT_EQ(index_draw(nine, 9), want);
  for (int want : expected_thousand) EXPECT_EQ(index_draw(thousand, 1000), want);
}

// Box-Muller calls std::log and std::cos, whose last bit may differ between C libraries: the
// pin allows a few units in the last place.
TEST(RandomDraws, NormalDrawsArePinnedForSeedOneToLibmPrecision) {
  std::mt19937_64 rng(1);
  EXPECT_NEAR(normal_draw(rng, 0.0, 1.0), 0.35099249780849107, 1e-14);
  EXPECT_NEAR(normal_draw(rng, 0.0, 1.0), 1.0859449105047105, 1e-14);
  EXPECT_NEAR(normal_draw(rng, 0.0, 1.0), 0.789188776110496, 1e-14);
}

// Mean 1/2 and variance 1/12; over 10^6 draws the mean's standard error is 2.9e-4.
TEST(RandomDraws, UnitDrawsStayInTheHalfOpenIntervalWithTheUniformMoments) {
  std::mt19937_64 rng(2);
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < kManyDraws; ++i) {
    const double u = unit_draw(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
  }
  const double mean = sum / kManyDraws;
  EXPECT_NEAR(mean, 0.5, 2e-3);
  EXPECT_NEAR(sum_sq / kManyDraws - mean * mean, 1.0 / 12.0, 1e-3);
}

TEST(RandomDraws, UniformDrawsCoverTheirIntervalAndNeverReachItsEnd) {
  std::mt19937_64 rng(3);
  double lowest = 100, highest = -100, sum = 0;
  for (int i = 0; i < kManyDraws; ++i) {
    const double x = uniform_draw(rng, -10.0, 30.0);
    lowest = std::min(lowest, x);
    highest = std::max(highest, x);
    sum += x;
  }
  EXPECT_GE(lowest, -10.0);
  EXPECT_LT(highest, 30.0);
  EXPECT_LT(lowest, -9.99);
  EXPECT_GT(highest, 29.99);
  EXPECT_NEAR(sum / kManyDraws, 10.0, 0.1);  // standard error 11.5 / 1000
}

// Doubles near 1e16 are 2 apart, so [1e16, 1e16 + 2) holds one double, but lo + 2 u rounds
// to hi for u >= 1/2: the draw must still stay below hi.
TEST(RandomDraws, AUniformDrawThatRoundsUpToItsEndIsKeptBelowIt) {
  std::mt19937_64 rng(4);
  const double lo = 1e16, hi = 1e16 + 2;
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(uniform_draw(rng, lo, hi), lo);
  EXPECT_EQ(uniform_draw(rng, 5.0, 5.0), 5.0);
}

// Each of 9 values is expected 10^5 times in 9 10^5 draws, standard deviation 298; chi-square
// with 8 degrees of freedom stays below 26.1 with probability 0.999.
TEST(RandomDraws, IndexDrawsAreUniformOverTheirRange) {
  constexpr int kValues = 9, kDraws = 900'000;
  std::mt19937_64 rng(5);
  std::vector<int> count(kValues, 0);
  for (int i = 0; i < kDraws; ++i) {
    const int k = index_draw(rng, kValues);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, kValues);
    ++count[k];
  }
  const double expected = double(kDraws) / kValues;
  double chi_square = 0;
  for (int c : count) chi_square += (c - expected) * (c - expected) / expected;
  EXPECT_LT(chi_square, 26.1);
}

TEST(RandomDraws, IndexDrawsHandleTheSmallestAndLargestRanges) {
  std::mt19937_64 rng(6);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(index_draw(rng, 1), 0);
  constexpr int kLargest = 2147483647;
  long long above_half = 0;
  for (int i = 0; i < 10000; ++i) {
    const int k = index_draw(rng, kLargest);
    ASSERT_GE(k, 0);
    ASSERT_LT(k, kLargest);
    above_half += k > kLargest / 2;
  }
  EXPECT_NEAR(double(above_half) / 10000, 0.5, 0.03);  // standard error 0.005
}

// A normal with mean 3 and sigma 2: mean, variance and the share within one sigma (0.6827).
TEST(RandomDraws, NormalDrawsHaveTheNormalMoments) {
  std::mt19937_64 rng(7);
  double sum = 0, sum_sq = 0;
  int within_sigma = 0;
  for (int i = 0; i < kManyDraws; ++i) {
    const double z = normal_draw(rng, 3.0, 2.0);
    ASSERT_TRUE(std::isfinite(z));
    sum += z;
    sum_sq += z * z;
    within_sigma += std::abs(z - 3.0) < 2.0;
  }
  const double mean = sum / kManyDraws;
  EXPECT_NEAR(mean, 3.0, 0.01);                                // standard error 0.002
  EXPECT_NEAR(sum_sq / kManyDraws - mean * mean, 4.0, 0.03);  // standard error 0.006
  EXPECT_NEAR(double(within_sigma) / kManyDraws, 0.6827, 0.003);
}

}  // namespace
}  // namespace vbrl
