// test_orbit_table.cpp: the hand-written orbit policy (research/orbit_policy.h) decides by the
// camera state as its rules say, and the orbit_table tool (research/orbit_table.cpp), run as a
// user would, plays it, searches it deterministically, writes a store qrefine reads, and
// refuses layouts without bearing sectors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "common/action_space.h"
#include "research/orbit_policy.h"
#include "tests/process.h"

namespace vbrl {
namespace {

namespace fs = std::filesystem;
using test::bin;
using test::last_json_line;
using test::run;

std::string action_in(const char* label) {
  const StateLayout layout = StateLayout::parse("bearing=6");
  const std::optional<int> s = layout.parse_label(label);
  if (!s) throw std::invalid_argument(std::string("not a bearing=6 label: ") + label);
  return action_label(orbit_action(layout, layout.state(*s), OrbitConfig{}));
}

// Sectors of 30 degrees: lost-L3 is 60-90 degrees to the left, the orbit's own bearing (75).
TEST(OrbitPolicy, CirclesTheBallUntilTheGoalComesRoundBehindIt) {
  EXPECT_EQ(action_in("ball(unseen) goal(unseen)"), "BF");          // look round for both
  EXPECT_EQ(action_in("ball(C,F) goal(lost-R5)"), "FF");            // a far ball: go to it
  EXPECT_EQ(action_in("ball(C,N) goal(lost-L5)"), "FB");            // near, goal 135 left: ball out to the left
  EXPECT_EQ(action_in("ball(C,N) goal(lost-R5)"), "BF");            // ... goal to the right: out to the right
  EXPECT_EQ(action_in("ball(lost-L2) goal(lost-L6)"), "FB");        // not yet at 75: keep turning
  EXPECT_EQ(action_in("ball(lost-L3) goal(lost-L6)"), "FF");        // at 75: drive on round it
  EXPECT_EQ(action_in("ball(lost-L4) goal(lost-L6)"), "BF");        // past 90: turn back to it
  EXPECT_EQ(action_in("ball(lost-L3) goal(lost-L3)"), "BF");        // the goal behind it: face it
  EXPECT_EQ(action_in("ball(C,N) goal(C,F,Fo)"), "FF");             // in line: push
  EXPECT_EQ(action_in("ball(L,M) goal(C,F,Fo)"), "SF");             // steer at the ball
}

TEST(OrbitPolicy, NeedsBearingSectors) {
  EXPECT_THROW(orbit_table(StateLayout::paper(), OrbitConfig{}), std::invalid_argument);
  const StateLayout layout = StateLayout::parse("relative=1,bearing=6");
  const QValues q = orbit_table(layout, OrbitConfig{});
  ASSERT_EQ(q.rows(), layout.count());
  for (int i = 0; i < q.rows(); ++i)  // one action per state: the table is the policy
    EXPECT_EQ(q.row(i).sum(), layout.valid(i) ? 1.0 : 0.0) << layout.label(i);
}

class OrbitTable : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  int orbit(std::vector<std::string> extra, const std::string& name) {
    std::vector<std::string> args = {bin("orbit_table"), "--eval-starts", "40", "--search-tries", "30", "--search-starts", "60"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run(args, dir_ / name);
  }
  fs::path dir_ = fs::temp_directory_path() / ("vbrl_test_orbit_table_" + std::to_string(::getpid()));
};

TEST_F(OrbitTable, PlaysSearchesAndWritesAStoreDeterministically) {
  ASSERT_EQ(orbit({"--out", (dir_ / "a.sqlite").string()}, "a.json"), 0);
  ASSERT_EQ(orbit({}, "b.json"), 0);
  nlohmann::json a = last_json_line(dir_ / "a.json"), b = last_json_line(dir_ / "b.json");
  EXPECT_EQ(a["state_count"], (9 + 13) * (27 + 13));  // ball x goal: in view, or unseen / 6 sectors a side
  // The hand-written table scores from the easy starts (40 of 40 when written).
  EXPECT_GE(a["hand_success"]["0"].get<double>(), 0.9);
  ASSERT_EQ(a["success"].size(), 4u);
  EXPECT_GE(a["search"]["goals_after"].get<int>(), a["search"]["goals_before"].get<int>());
  a["search"].erase("search_s");
  b["search"].erase("search_s");
  EXPECT_EQ(a, b);  // every count and every evaluation
  // The store is a checkpoint of the searched table with the evaluation rules: qrefine reads it.
  EXPECT_EQ(run({bin("qrefine"), "--store", (dir_ / "a.sqlite").string(), "--out", (dir_ / "r.sqlite").string(), "--tries", "0"},
                dir_ / "r.out"), 0);
  EXPECT_NE(orbit({"--out", (dir_ / "a.sqlite").string()}, "again.json"), 0);  // never overwrites
}

TEST_F(OrbitTable, LayoutsWithoutBearingAreRefused) {
  EXPECT_NE(orbit({"--states", "paper"}, "paper.out"), 0);
  EXPECT_NE(orbit({"--states", "bearing=9"}, "bad.out"), 0);
}

}  // namespace
}  // namespace vbrl
