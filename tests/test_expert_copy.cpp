// test_expert_copy.cpp: the expert_copy tool (research/expert_copy.cpp), run as a user would:
// the true-geometry expert scores from anywhere, its copy into a table is deterministic and
// is a table of action frequencies that the state does not fully decide, and bad options are
// refused.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/process.h"

namespace vbrl {
namespace {

namespace fs = std::filesystem;
using test::bin;
using test::last_json_line;
using test::run;

class ExpertCopy : public ::testing::Test {
 protected:
  void SetUp() override { fs::create_directories(dir_); }
  void TearDown() override { fs::remove_all(dir_); }
  nlohmann::json copy(std::vector<std::string> view, const std::string& name) {
    std::vector<std::string> args = {bin("expert_copy"), "--episodes", "200", "--eval-starts", "60", "--seed", "3"};
    args.insert(args.end(), view.begin(), view.end());
    EXPECT_EQ(run(args, dir_ / name), 0);
    return last_json_line(dir_ / name);
  }
  fs::path dir_ = fs::temp_directory_path() / ("vbrl_test_expert_copy_" + std::to_string(::getpid()));
};

TEST_F(ExpertCopy, TheExpertScoresFromAnywhereAndTheCameraCopyIsDeterministic) {
  const nlohmann::json a = copy({"--states", "paper"}, "a.json"), b = copy({"--states", "paper"}, "b.json");
  // The yardstick sees the true geometry: 100% and 97% on these 60 starts when written
  // (docs/EVALUATION.md section 5's replica: about 92% from d = 1).
  EXPECT_EQ(a["expert_success"]["0"].get<double>(), 1.0);
  EXPECT_GE(a["expert_success"]["1"].get<double>(), 0.8);
  EXPECT_EQ(a["view"], "camera");
  EXPECT_EQ(a["state_count"], 319);
  EXPECT_GT(a["primitives"].get<double>(), 200.0);
  const int seen = a["states_seen"];
  EXPECT_GT(seen, 0);
  EXPECT_LE(seen, 319);
  // The image state does not fix the expert's action: the most frequent one per state covers
  // some 60% of the primitives (0.59 when written), not all.
  EXPECT_GT(a["majority_share"].get<double>(), 0.5);
  EXPECT_LT(a["majority_share"].get<double>(), 0.9);
  EXPECT_EQ(a, b);  // every count and every evaluation
  ASSERT_EQ(a["success"].size(), 4u);
  ASSERT_EQ(a["per_primitive_success"].size(), 4u);
  int ended = 0;
  for (const auto& [outcome, count] : a["outcomes_d1"].items()) ended += count.get<int>();
  EXPECT_EQ(ended, 60);
}

// Polar bins: (4 K + 1) (3 K + 1) states, K bearing sectors x 4 ball / 3 goal distances, or
// unknown. The true geometry always knows both objects; the robot's own memory starts unknown.
TEST_F(ExpertCopy, PolarViewsCountTheirBins) {
  const nlohmann::json g = copy({"--geometry-sectors", "12"}, "g.json");
  const nlohmann::json t = copy({"--tracker-sectors", "12"}, "t.json");
  for (const nlohmann::json& j : {g, t}) {
    EXPECT_EQ(j["state_count"], 49 * 37);
    EXPECT_FALSE(j.contains("success"));  // no camera states: one primitive at a time only
    ASSERT_EQ(j["per_primitive_success"].size(), 4u);
  }
  EXPECT_EQ(g["view"], "geometry");
  EXPECT_EQ(t["view"], "tracker");
  EXPECT_LE(g["states_seen"].get<int>(), 48 * 36);  // never unknown
}

TEST_F(ExpertCopy, BadOptionsAreRefused) {
  EXPECT_EQ(run({bin("expert_copy"), "--states", "positions=4"}, dir_ / "bad_layout.out"), 2);
  EXPECT_NE(run({bin("expert_copy"), "--states", "paper", "--geometry-sectors", "12"}, dir_ / "both.out"), 0);
  EXPECT_NE(run({bin("expert_copy"), "--geometry-sectors", "0"}, dir_ / "zero.out"), 0);
  EXPECT_NE(run({bin("expert_copy"), "--geometry-sectors", "12", "--tracker-sectors", "12"}, dir_ / "two.out"), 0);
}

}  // namespace
}  // namespace vbrl
