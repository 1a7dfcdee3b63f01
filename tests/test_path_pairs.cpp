// test_path_pairs.cpp: report/paired_outcomes.h and the path_pairs tool: the emulator's
// outcomes read from a log robot_emulator's own writer (ground_truth_log.h) wrote of a real
// emulated field, pairing by start, McNemar's exact p, and clear refusals of bad files.
#include "report/paired_outcomes.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "report/trace_csv.h"
#include "robot_agent/emulator/emulated_field.h"
#include "robot_agent/emulator/ground_truth_log.h"

namespace fs = std::filesystem;
using namespace vbrl;
using namespace vbrl::report;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("vbrl_test_path_pairs_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// A trace (trace_csv.h's columns) of episodes whose last row leaves the ball at (x, y).
std::string trace_with_balls(const std::vector<std::pair<double, double>>& balls) {
  std::string t = "run_episode,agent,primitive,action,state,true_state,misdetected,robot_x,robot_y,robot_heading_deg,ball_x,ball_y\n";
  for (std::size_t k = 0; k < balls.size(); ++k) {
    t += std::to_string(k) + ",a,1,FF,\"ball(C,F) goal(C,F,Fo)\",\"ball(C,F) goal(C,F,Fo)\",0,100,100,90,100,150\n";
    t += std::to_string(k) + ",a,2,FF,\"ball(C,F) goal(C,F,Fo)\",\"ball(C,F) goal(C,F,Fo)\",0,100,100,90," + std::to_string(balls[k].first) + "," +
         std::to_string(balls[k].second) + "\n";
  }
  return t;
}

int run(const std::string& command) { return WEXITSTATUS(std::system(command.c_str())); }

}  // namespace

TEST(PairedOutcomes, McNemarIsTheExactTwoSidedBinomialTail) {
  EXPECT_DOUBLE_EQ((PairedOutcomes{5, 0, 0, 5}.mcnemar_p()), 1.0);          // no discordant start
  EXPECT_NEAR((PairedOutcomes{0, 10, 0, 0}.mcnemar_p()), 2.0 / 1024, 1e-12);  // 10 to 0
  EXPECT_NEAR((PairedOutcomes{0, 3, 3, 0}.mcnemar_p()), 1.0, 1e-12);         // an even split
  // 27 to 14: 2 P(X <= 14), X ~ binomial(41, 1/2) = 0.0599 (a table of the ROS 2 path)
  EXPECT_NEAR((PairedOutcomes{132, 27, 14, 27}.mcnemar_p()), 0.0599, 5e-4);
  EXPECT_NEAR((PairedOutcomes{0, 14, 27, 0}.mcnemar_p()), (PairedOutcomes{0, 27, 14, 0}.mcnemar_p()), 1e-15);
  // 400 discordant starts do not overflow: 200 to 200 is 1, 230 to 170 small
  EXPECT_NEAR((PairedOutcomes{0, 200, 200, 0}.mcnemar_p()), 1.0, 1e-9);
  EXPECT_LT((PairedOutcomes{0, 230, 170, 0}.mcnemar_p()), 0.01);
}

TEST(PairedOutcomes, StartsArePairedByNumberAndOnlyThoseInBoth) {
  const PairedOutcomes p = pair_outcomes({{1, true}, {2, false}, {3, true}, {4, false}, {9, true}}, {{1, true}, {2, true}, {3, false}, {4, false}, {5, true}});
  EXPECT_EQ(p.both, 1);
  EXPECT_EQ(p.only_first, 1);
  EXPECT_EQ(p.only_second, 1);
  EXPECT_EQ(p.neither, 1);
  EXPECT_EQ(p.starts(), 4);
}

TEST(PairedOutcomes, TheEmulatorsOwnLogGivesEachEpisodesEnd) {
  const fs::path dir = temp_dir("log");
  FieldConfig config;
  config.seed = 2026;
  config.time_limit_s = 4.0;
  EmulatedField field(config);
  std::map<long, bool> ended;
  std::map<long, Outcome> outcome;
  {
    GroundTruthLog log((dir / "emulator.csv").string());
    const WheelCommand forward{MotorCommand::kForward, MotorCommand::kForward};
    for (int e = 0; e < 4; ++e) {
      field.begin_episode();
      double t = 0;
      do {
        field.step(forward);
        log.row(t += 1.0 / 30, field, forward, true);
      } while (field.outcome() == Outcome::kRunning);
      outcome[field.episode()] = field.outcome();
    }
    field.begin_episode();  // one more, still running when the file ends: left out
    field.step(forward);
    log.row(99, field, forward, true);
  }
  const std::map<long, bool> read = read_emulator_outcomes((dir / "emulator.csv").string());
  ASSERT_EQ(read.size(), 4u);
  int goals = 0;
  for (const auto& [episode, o] : outcome) {
    ASSERT_EQ(read.count(episode), 1u) << episode;
    EXPECT_EQ(read.at(episode), o == Outcome::kGoal) << episode;
    goals += o == Outcome::kGoal;
  }
  EXPECT_GE(goals, 1) << "driving straight from d = 0 starts scores at least once in four";
}

TEST(PathPairs, PrintsThePairsOfAnEmulatorLogAndATrace) {
  const fs::path dir = temp_dir("tool");
  write(dir / "emulator.csv",
        "t_s,episode,robot_x,robot_y,robot_heading_deg,ball_x,ball_y,true_state,motor,outcome,sent\n"
        "0.03,1,1,1,1,1,1,0,M F F,goal,1\n"
        "0.03,2,1,1,1,1,1,0,M F F,running,1\n0.06,2,1,1,1,1,1,0,M F F,ball_out,1\n"
        "0.03,3,1,1,1,1,1,0,M F F,goal,1\n");
  // starts 0, 1, 2 of the trace: a goal (past the line between the posts), a goal, a ball wide of the post
  write(dir / "trace.csv", trace_with_balls({{100, 201}, {90, 203}, {60, 201}}));
  const std::string bin = VBRL_BIN_DIR "/path_pairs --emulator " + (dir / "emulator.csv").string() + " --trace " + (dir / "trace.csv").string();
  ASSERT_EQ(run(bin + " >" + (dir / "out.txt").string()), 0);
  std::stringstream text;
  text << std::ifstream(dir / "out.txt").rdbuf();
  EXPECT_EQ(text.str(), "paired over 3 starts: both 1, only the emulator 1, only the simulator 1, neither 0; McNemar p 1.000\n");
  ASSERT_EQ(run(bin + " --json >" + (dir / "out.json").string()), 0);
  std::stringstream json;
  json << std::ifstream(dir / "out.json").rdbuf();
  EXPECT_NE(json.str().find("\"only_emulator\":1"), std::string::npos) << json.str();
}

TEST(PathPairs, RefusesAFileThatIsNoEmulatorLogAndStartsInNeither) {
  const fs::path dir = temp_dir("bad");
  write(dir / "trace.csv", trace_with_balls({{100, 201}}));
  write(dir / "no_outcome.csv", "t_s,episode\n0.03,1\n");
  write(dir / "later.csv", "t_s,episode,outcome\n0.03,7,goal\n");
  write(dir / "bad_episode.csv", "t_s,episode,outcome\n0.03,one,goal\n");
  const std::string trace = " --trace " + (dir / "trace.csv").string();
  const auto refused = [&](const std::string& log) {
    const std::string err = (dir / (log + ".err")).string();
    EXPECT_EQ(run(VBRL_BIN_DIR "/path_pairs --emulator " + (dir / log).string() + trace + " 2>" + err), 1) << log;
    std::stringstream text;
    text << std::ifstream(err).rdbuf();
    return text.str();
  };
  EXPECT_NE(refused("no_outcome.csv").find("no column 'outcome'"), std::string::npos);
  EXPECT_NE(refused("later.csv").find("no start is in both"), std::string::npos);
  EXPECT_NE(refused("bad_episode.csv").find("bad_episode.csv:2"), std::string::npos);
  EXPECT_NE(refused("missing.csv").find("cannot read"), std::string::npos);
}
