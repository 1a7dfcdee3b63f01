// test_plots.cpp: report/plots.py, the matplotlib script that draws every figure, run as the
// tools and deploy/reproduce.sh run it: draw_paths on a real trace (learn_in_process --trace,
// sim_agent's format) writes the drawn episodes' CSV and a PNG of one 560-pixel panel per
// episode; `plots.py series` draws panels of seeded curves at the requested size; bad input
// (a missing column, an unknown episode, no script beside bin/) fails with a nonzero exit, a
// message naming what is wrong, and no PNG.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "report/results_run.h"
#include "report/trace_csv.h"

namespace vbrl {
namespace {

namespace fs = std::filesystem;

const std::string kBin = VBRL_BIN_DIR;
const std::string kScript = kBin + "/../share/vbrl/plots.py";

class PlotsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("vbrl_test_plots_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

  // Runs a shell command with stdout and stderr to files; returns its exit status.
  int run(const std::string& command) const {
    return std::system((command + " > " + file("stdout.txt") + " 2> " + file("stderr.txt")).c_str());
  }
  std::string read(const std::string& name) const {
    std::ifstream in(file(name));
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  // A real trace: learn_in_process's d = 1 evaluation of 6 starts after 200 learning episodes.
  std::string real_trace() const {
    const std::string trace = file("trace.csv");
    EXPECT_EQ(run(kBin + "/learn_in_process --episodes 200 --robots 2 --eval-starts 6 --seed 4 --trace " + trace), 0)
        << read("stderr.txt");
    return trace;
  }

  fs::path dir_;
};

// The PNG at path decodes, has the given size, is not one colour and is not grey-scale.
void expect_drawn(const std::string& path, int width_px, int height_px) {
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty()) << "no readable PNG at " << path;
  EXPECT_EQ(image.cols, width_px);
  EXPECT_EQ(image.rows, height_px);
  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 10.0) << "the image is (nearly) one colour";
  cv::Mat channels[3];
  cv::split(image, channels);
  EXPECT_GT(cv::countNonZero(channels[0] != channels[2]), 500) << "no coloured series drawn";
}

TEST_F(PlotsTest, DrawPathsWritesTheDrawnEpisodesAndOnePanelEach) {
  const std::string trace = real_trace();
  const auto episodes = report::read_trace(trace);
  ASSERT_EQ(run(kBin + "/draw_paths --trace " + trace + " --episodes 0,3 --out " + file("paths.png") +
                " --title 'two episodes'"),
            0)
      << read("stderr.txt");
  EXPECT_EQ(read("stdout.txt"), "episodes 0 3\n");
  expect_drawn(file("paths.png"), 2 * 560, 560 + 130 + 40);

  // paths.csv (the default: --out with .csv): one row per primitive of the drawn episodes.
  const auto rows = report::read_csv_file(file("paths.csv"));
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows[0][0], "episode");
  EXPECT_EQ(rows[0].size(), 11u);
  const std::size_t expected = episodes.at(0).rows.size() + episodes.at(3).rows.size();
  ASSERT_EQ(rows.size(), 1 + expected);
  const report::TraceRow& first = episodes.at(0).rows.front();
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_DOUBLE_EQ(std::stod(rows[1][2]), first.robot_x);
  EXPECT_DOUBLE_EQ(std::stod(rows[1][6]), first.ball_y);
  EXPECT_EQ(rows[1][9], first.state);  // the state label, quoted for its commas, read back whole
  EXPECT_EQ(rows.back()[0], "3");
}

TEST_F(PlotsTest, DrawPathsRefusesAnUnknownEpisode) {
  const std::string trace = real_trace();
  EXPECT_NE(run(kBin + "/draw_paths --trace " + trace + " --episodes 99 --out " + file("none.png")), 0);
  EXPECT_NE(read("stderr.txt").find("no episode 99"), std::string::npos) << read("stderr.txt");
  EXPECT_FALSE(fs::exists(file("none.png")));
}

TEST_F(PlotsTest, DrawPathsWithoutTheScriptBesideItsBinFails) {
  const std::string trace = real_trace();
  fs::create_directories(dir_ / "bin");
  fs::copy_file(kBin + "/draw_paths", dir_ / "bin" / "draw_paths");
  EXPECT_NE(run(file("bin/draw_paths") + " --trace " + trace + " --pick 1 --out " + file("lone.png")), 0);
  EXPECT_NE(read("stderr.txt").find("share/vbrl/plots.py"), std::string::npos) << read("stderr.txt");
  EXPECT_FALSE(fs::exists(file("lone.png")));
}

// Two panels, two series over two seeds with different x values (like wall time).
void write_series_csv(const std::string& path) {
  std::ofstream out(path);
  out << "x,series,seed,y,panel\n";
  for (const char* panel : {"0", "1"})
    for (const char* series : {"paper LEM", "beyond"})
      for (int seed = 1; seed <= 2; ++seed)
        for (int k = 0; k <= 10; ++k)
          out << 100 * k + 7 * seed << ',' << series << ',' << seed << ',' << 0.08 * k + 0.02 * seed << ',' << panel << '\n';
}

TEST_F(PlotsTest, SeriesDrawsEveryPanelAtTheRequestedSize) {
  write_series_csv(file("curve.csv"));
  ASSERT_EQ(run("/usr/bin/python3 " + kScript + " series --csv " + file("curve.csv") + " --out " + file("curve.png") +
                " --xlabel 'learning episodes' --ylabel 'greedy success' --panel-prefix 'd = ' --ymin 0 --ymax 1"
                " --hline 0.5,0.8 --width 1200 --height 700"),
            0)
      << read("stderr.txt");
  EXPECT_EQ(read("stdout.txt"), file("curve.png") + "\n");
  expect_drawn(file("curve.png"), 1200, 700);
}

TEST_F(PlotsTest, SeriesRefusesAMissingColumnAndANonNumber) {
  std::ofstream(file("no_y.csv")) << "x,series,seed\n1,a,1\n";
  EXPECT_EQ(run("/usr/bin/python3 " + kScript + " series --csv " + file("no_y.csv") + " --out " + file("no_y.png")), 256);
  EXPECT_NE(read("stderr.txt").find("no column y"), std::string::npos) << read("stderr.txt");
  EXPECT_FALSE(fs::exists(file("no_y.png")));

  std::ofstream(file("bad.csv")) << "x,series,seed,y\n1,a,1,0.5\n2,a,1,half\n";
  EXPECT_NE(run("/usr/bin/python3 " + kScript + " series --csv " + file("bad.csv") + " --out " + file("bad.png")), 0);
  EXPECT_NE(read("stderr.txt").find("bad.csv:3: y 'half' is not a number"), std::string::npos) << read("stderr.txt");
  EXPECT_FALSE(fs::exists(file("bad.png")));
}

}  // namespace
}  // namespace vbrl
