// test_control_budget.cpp: control requests are budgeted per participant and in total.
#include <gtest/gtest.h>

#include "server/control_budget.h"

namespace vbrl {
namespace {

using namespace std::chrono_literals;

dds::ParticipantKey key(std::uint8_t n) {
  dds::ParticipantKey k{};
  k[0] = n;
  return k;
}

TEST(ControlBudget, AFloodingParticipantIsRefusedAndAnotherStillAnswered) {
  ControlBudget budget({10.0, 20.0, 100.0, 200.0, 8});
  const auto t0 = ControlBudget::Clock::now();
  int admitted = 0;
  for (int i = 0; i < 1000; ++i) admitted += budget.admit(key(1), t0);
  EXPECT_EQ(admitted, 20);
  EXPECT_EQ(budget.refused(), 980u);
  EXPECT_TRUE(budget.admit(key(2), t0));
  EXPECT_TRUE(budget.admit(key(1), t0 + 150ms)) << "refilled at 10/s";
}

TEST(ControlBudget, TheTotalBoundsManyParticipants) {
  ControlBudget budget({10.0, 20.0, 100.0, 50.0, 1000});
  const auto t0 = ControlBudget::Clock::now();
  int admitted = 0;
  for (std::uint8_t p = 0; p < 100; ++p) {
    for (int i = 0; i < 5; ++i) admitted += budget.admit(key(p), t0);
  }
  EXPECT_EQ(admitted, 50);
}

TEST(ControlBudget, KeepsAtMostItsParticipantsBuckets) {
  ControlBudget budget({10.0, 2.0, 1000.0, 1000.0, 4});
  const auto t0 = ControlBudget::Clock::now();
  for (std::uint8_t p = 0; p < 4; ++p) EXPECT_TRUE(budget.admit(key(p), t0));
  EXPECT_FALSE(budget.admit(key(9), t0)) << "every kept bucket is in use";
  EXPECT_TRUE(budget.admit(key(9), t0 + 1s)) << "a full bucket makes room";
  EXPECT_LE(budget.participants(), 4u);
}

}  // namespace
}  // namespace vbrl
