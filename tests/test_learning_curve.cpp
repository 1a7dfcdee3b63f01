// test_learning_curve.cpp: the learning_curve executable (report/learning_curve.cpp), run as a
// user would: it writes the store's curve.csv beside the PNG and has report/plots.py draw a
// non-blank PNG of 1000 x 600 pixels from it, and fails with a nonzero exit, writing nothing,
// for a missing, damaged or learning-free store.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>

#include "common/random_draws.h"
#include "server/store.h"

namespace vbrl {
namespace {

namespace fs = std::filesystem;

class LearningCurveTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("vbrl_test_learning_curve_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  // Runs learning_curve with the given arguments; returns its exit status (0 on success).
  int run_learning_curve(const std::string& arguments) const {
    const std::string command = std::string(VBRL_BIN_DIR) + "/learning_curve " + arguments +
                                " > " + file("stdout.txt") + " 2> " + file("stderr.txt");
    return std::system(command.c_str());
  }

  fs::path dir_;
};

// Learning episodes whose goal probability rises with the episode number, over 4 curriculum
// stages, with a sprinkling of evaluation episodes.
std::vector<EpisodeRecord> synthetic_episodes(int count) {
  std::mt19937_64 rng(3);
  std::vector<EpisodeRecord> records;
  for (int i = 0; i < count; ++i) {
    EpisodeRecord r;
    r.agent_id = "sim-" + std::to_string(i % 4);
    r.episode = static_cast<std::uint32_t>(i / 4);
    r.eval = i % 10 == 9;
    r.stage = r.eval ? -1 : i * 4 / count;
    r.difficulty = r.eval ? 1.0 : 0.25 * r.stage;
    r.goal = unit_draw(rng) < 0.1 + 0.8 * i / count;
    r.primitives = 300;
    r.actions = 40;
    r.wall_s = i * 0.5;
    records.push_back(r);
  }
  return records;
}

TEST_F(LearningCurveTest, DrawsANonBlankPng) {
  const std::string store_path = file("curve.sqlite");
  Store(store_path).append_episodes(synthetic_episodes(400));
  const std::string png = file("curve.png");

  ASSERT_EQ(run_learning_curve("--store " + store_path + " --out " + png +
                               " --window 50 --title 'synthetic run'"),
            0);
  const cv::Mat image = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << "no readable PNG at " << png;
  EXPECT_EQ(image.cols, 1000);
  EXPECT_EQ(image.rows, 600);

  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 10.0) << "the image is (nearly) one colour";
  // Both series are drawn in colour, so the image is not grey-scale.
  cv::Mat channels[3];
  cv::split(image, channels);
  EXPECT_GT(cv::countNonZero(channels[0] != channels[2]), 500);

  // The figure's data, beside it: curve.csv's columns, one row per learning episode (360 of
  // the 400; every tenth is an evaluation), the moving rate over the last 50 of them.
  std::ifstream csv(file("curve.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line)) << "no curve.csv beside the PNG";
  EXPECT_EQ(line, "episode,stage,mission_stage,difficulty,goal,goals_total,success_rate,epsilon,wall_s");
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 360u);
  EXPECT_EQ(rows.front().substr(0, 4), "1,0,");
  EXPECT_EQ(rows.back().substr(0, 6), "360,3,");
}

TEST_F(LearningCurveTest, CsvGoesWhereAsked) {
  const std::string store_path = file("curve.sqlite");
  Store(store_path).append_episodes(synthetic_episodes(40));
  ASSERT_EQ(run_learning_curve("--store " + store_path + " --out " + file("a.png") + " --csv " + file("data.csv")), 0);
  EXPECT_TRUE(fs::exists(file("data.csv")));
  EXPECT_FALSE(fs::exists(file("a.csv")));
  EXPECT_FALSE(cv::imread(file("a.png")).empty());
}

TEST_F(LearningCurveTest, MissingStoreFailsAndCreatesNothing) {
  const std::string store_path = file("missing.sqlite");
  EXPECT_NE(run_learning_curve("--store " + store_path + " --out " + file("missing.png")), 0);
  EXPECT_FALSE(fs::exists(store_path));
  EXPECT_FALSE(fs::exists(file("missing.png")));
  EXPECT_FALSE(fs::exists(file("missing.csv")));
}

TEST_F(LearningCurveTest, CorruptStoreFails) {
  const std::string store_path = file("corrupt.sqlite");
  std::ofstream(store_path, std::ios::binary) << std::string(4096, '\x5a');
  EXPECT_NE(run_learning_curve("--store " + store_path + " --out " + file("corrupt.png")), 0);
  EXPECT_FALSE(fs::exists(file("corrupt.png")));
}

TEST_F(LearningCurveTest, StoreWithoutLearningEpisodesFails) {
  const std::string store_path = file("eval_only.sqlite");
  std::vector<EpisodeRecord> eval_only = synthetic_episodes(20);
  for (EpisodeRecord& r : eval_only) r.eval = true;
  Store(store_path).append_episodes(eval_only);
  EXPECT_NE(run_learning_curve("--store " + store_path + " --out " + file("eval.png")), 0);
  EXPECT_FALSE(fs::exists(file("eval.png")));
  EXPECT_FALSE(fs::exists(file("eval.csv")));
}

}  // namespace
}  // namespace vbrl
