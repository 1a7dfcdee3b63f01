// test_calibrate.cpp: colour calibration on a camera whose light the default thresholds do
// not suit. robot_emulator streams its camera with a green-tinted, red-dimmed look (B,G,R
// offsets 0,+90,-60: the ball's red margin falls from 180 to about 30, the goal's blue from 140
// to about 50); the default thresholds (level 100, margin 60) then miss ball and goal.
// vbrl_calibrate takes frames of the stream and writes thresholds that find both in every
// frame, and real_agent reads them from the file it wrote.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "common/vision/blob_detector.h"
#include "robot_agent/calibrate/colour_calibration.h"
#include "tests/emulator_endpoints.h"
#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

double both_found(const std::vector<cv::Mat>& frames, const BlobDetectorConfig& c) {
  BlobDetector d(c);
  int n = 0;
  for (const cv::Mat& f : frames) {
    const ImageFeatures s = d.detect(f);
    n += s.ball.visible && s.goal.visible;
  }
  return double(n) / double(frames.size());
}

TEST(Calibrate, ThresholdsForATintedCameraFindBallAndGoalWhereTheDefaultsDoNot) {
  const fs::path dir = temp_dir("calibrate");
  const int http = free_port(SOCK_STREAM, 3000 + (::getpid() + 850) % 1000, 4500);
  const int udp = free_port(SOCK_DGRAM, 5000 + (::getpid() + 1700) % 2000, 7400);
  ASSERT_NE(http * udp, 0);
  Process emulator({bin("robot_emulator"), "--difficulty", "0", "--seed", "2", "--colour-shift", "0,90,-60", "--http-port",
                    std::to_string(http), "--udp-port", std::to_string(udp)},
                   dir / "emulator.out");
  const std::optional<Endpoints> at = endpoints(dir / "emulator.out");
  ASSERT_TRUE(at) << read_file(dir / "emulator.out");

  std::vector<cv::Mat> frames;
  cv::VideoCapture stream(at->camera);
  ASSERT_TRUE(stream.isOpened());
  for (cv::Mat f; frames.size() < 20 && stream.read(f);) frames.push_back(f.clone());
  stream.release();
  ASSERT_EQ(frames.size(), 20u);
  EXPECT_LT(both_found(frames, {}), 0.5) << "the defaults already suit this look: the test shows nothing";

  const fs::path toml = dir / "calibration.toml", out = dir / "calibrate.out";
  ASSERT_EQ(run({bin("vbrl_calibrate"), "--camera", at->camera, "--frames", "20", "--out", toml.string(), "--json"}, out, 60s), 0)
      << read_file(out);
  const nlohmann::json r = last_json_line(out);
  std::cout << "calibration: " << r.dump() << "\n" << read_file(toml);
  EXPECT_EQ(r["found_share"], 1.0);
  const BlobDetectorConfig chosen{r["min_level"].get<int>(), r["min_margin"].get<int>()};
  EXPECT_EQ(both_found(frames, chosen), 1.0);
  EXPECT_LE(r["margin_band"][0].get<int>(), chosen.min_margin);
  EXPECT_GE(r["margin_band"][1].get<int>(), chosen.min_margin);

  // real_agent takes the thresholds from the file.
  const fs::path printed = dir / "print.out";
  ASSERT_EQ(run({bin("real_agent"), "--config", toml.string(), "--camera", at->camera, "--motors", "udp://127.0.0.1:9", "--print-config"},
                printed, 30s),
            0)
      << read_file(printed);
  const std::string effective = read_file(printed);
  EXPECT_NE(effective.find("\"min-margin\": " + std::to_string(chosen.min_margin) + ","), std::string::npos) << effective;
  EXPECT_NE(effective.find("\"min-level\": " + std::to_string(chosen.min_level) + ","), std::string::npos) << effective;
  EXPECT_EQ(emulator.stop(), 0);

  // A camera that shows neither object: nothing is written, and the message says why.
  const std::vector<cv::Mat> grey(5, cv::Mat(120, 160, CV_8UC3, cv::Scalar(128, 128, 128)));
  EXPECT_EQ(calibrate_colours(grey).found_share, 0.0);
}

}  // namespace
}  // namespace vbrl::test
