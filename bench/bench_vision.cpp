// bench_vision: what one camera frame costs on one thread. CameraRenderer::render and
// BlobDetector::detect at 160x120, 320x240 and 640x480; beside them, at 320x240 and on the
// same frames, a straightforward OpenCV pipeline (HSV conversion, inRange, 32-bit
// connected components with stats, largest component); and geometric_features(), the
// analytic fast path. Frames come from a fixed, seeded mix of start poses (docs/EVALUATION.md) at
// d = 0, 0.3, 0.6 and 1, kept only when both the ball and the goal are in view.
// Run by deploy/bench.sh (rows: vision.*); Google Benchmark flags work as usual.
#include <CLI/CLI.hpp>
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <spdlog/fmt/fmt.h>
#include <vector>

#include "bench/bench_rows.h"
#include "common/vision/blob_detector.h"
#include "robot_agent/sim/camera_renderer.h"
#include "common/field_lines.h"
#include "robot_agent/sim/geometric_camera.h"
#include "common/start_sampler.h"

namespace vbrl::bench {
namespace {

struct Scene {
  RobotPose robot;
  double ball_x, ball_y;  // field units
};

constexpr int kSceneCount = 256;
constexpr std::uint64_t kSceneSeed = 2026;

// Start poses cycling through d = 0, 0.3, 0.6, 1, kept when the default camera sees both
// the ball and the goal: the frames a robot mostly works on, and the costlier ones (two blobs).
const std::vector<Scene>& scenes() {
  static const std::vector<Scene> all = [] {
    const double difficulties[] = {0.0, 0.3, 0.6, 1.0};
    const CameraConfig camera;
    std::mt19937_64 rng(kSceneSeed);
    std::vector<Scene> out;
    for (std::size_t draw = 0; out.size() < kSceneCount; ++draw) {
      const StartConfig s = sample_start(difficulties[draw % 4], rng);
      const ImageFeatures f = geometric_features(camera, s.robot, s.ball_x, s.ball_y);
      if (f.ball.visible && f.goal.visible) out.push_back({s.robot, s.ball_x, s.ball_y});
    }
    return out;
  }();
  return all;
}

CameraConfig camera_at(int width_px, int height_px) {
  CameraConfig c;
  c.image_width_px = width_px;
  c.image_height_px = height_px;
  return c;
}

// Every scene rendered once at one resolution (copies: the renderer reuses its buffer).
std::vector<cv::Mat> frames_at(int width_px, int height_px, bool field_lines = false) {
  CameraRenderer renderer(camera_at(width_px, height_px), field_lines);
  std::vector<cv::Mat> frames;
  for (const Scene& s : scenes()) frames.push_back(renderer.render(s.robot, s.ball_x, s.ball_y).clone());
  return frames;
}

// The pipeline a first version would write: HSV, one inRange per colour (two for red, whose
// hue wraps at 0 / 180), 8-connected components with stats in 32-bit labels, the largest
// component of each colour, its area and centroid. It gives no extent or end-strip heights,
// and takes the largest blue piece as the goal where vbrl takes the union of all pieces.
class StraightforwardDetector {
 public:
  struct Blob {
    int area_px2 = 0;
    double centroid_x_px = 0, centroid_y_px = 0;
  };
  struct Result {
    Blob ball, goal;
  };

  Result detect(const cv::Mat& bgr) {
    cv::cvtColor(bgr, hsv_, cv::COLOR_BGR2HSV);
    cv::inRange(hsv_, cv::Scalar(0, 100, 100), cv::Scalar(10, 255, 255), red_);
    cv::inRange(hsv_, cv::Scalar(170, 100, 100), cv::Scalar(180, 255, 255), red_wrapped_);
    cv::bitwise_or(red_, red_wrapped_, red_);
    cv::inRange(hsv_, cv::Scalar(100, 100, 100), cv::Scalar(130, 255, 255), blue_);
    return {largest(red_), largest(blue_)};
  }

 private:
  Blob largest(const cv::Mat& mask) {
    const int n = cv::connectedComponentsWithStats(mask, labels_, stats_, centroids_, 8, CV_32S);
    Blob best;
    for (int label = 1; label < n; ++label) {  // label 0 is the background
      const int area = stats_.at<int>(label, cv::CC_STAT_AREA);
      if (area <= best.area_px2) continue;
      best = {area, centroids_.at<double>(label, 0), centroids_.at<double>(label, 1)};
    }
    return best;
  }

  cv::Mat hsv_, red_, red_wrapped_, blue_, labels_, stats_, centroids_;
};

void BM_Render(benchmark::State& state) {
  CameraRenderer renderer(camera_at(int(state.range(0)), int(state.range(1))));
  const auto& all = scenes();
  std::size_t i = 0;
  for (auto _ : state) {
    const Scene& s = all[i++ % all.size()];
    benchmark::DoNotOptimize(renderer.render(s.robot, s.ball_x, s.ball_y).data);
  }
}

void BM_Detect(benchmark::State& state) {
  const std::vector<cv::Mat> frames = frames_at(int(state.range(0)), int(state.range(1)));
  BlobDetector detector;
  std::size_t i = 0;
  for (auto _ : state) {
    ImageFeatures f = detector.detect(frames[i++ % frames.size()]);
    benchmark::DoNotOptimize(f);
  }
}

void BM_StraightforwardDetect(benchmark::State& state) {
  const std::vector<cv::Mat> frames = frames_at(int(state.range(0)), int(state.range(1)));
  StraightforwardDetector detector;
  std::size_t i = 0;
  for (auto _ : state) {
    StraightforwardDetector::Result r = detector.detect(frames[i++ % frames.size()]);
    benchmark::DoNotOptimize(r);
  }
}

void BM_GeometricFeatures(benchmark::State& state) {
  const CameraConfig camera;
  const auto& all = scenes();
  std::size_t i = 0;
  for (auto _ : state) {
    const Scene& s = all[i++ % all.size()];
    ImageFeatures f = geometric_features(camera, s.robot, s.ball_x, s.ball_y);
    benchmark::DoNotOptimize(f);
  }
}

// The lines key's share (common/field_lines.h): the band's area from the geometric camera, and
// the renderer and detector with the lines drawn and counted, at 320 x 240.
void BM_LineBandArea(benchmark::State& state) {
  const CameraConfig camera;
  const auto& all = scenes();
  std::size_t i = 0;
  for (auto _ : state) {
    const Scene& s = all[i++ % all.size()];
    benchmark::DoNotOptimize(line_band_area_px2(CameraView(camera, s.robot), s.ball_x, s.ball_y));
  }
}

void BM_RenderLines(benchmark::State& state) {
  CameraRenderer renderer(CameraConfig{}, true);
  const auto& all = scenes();
  std::size_t i = 0;
  for (auto _ : state) {
    const Scene& s = all[i++ % all.size()];
    benchmark::DoNotOptimize(renderer.render(s.robot, s.ball_x, s.ball_y).data);
  }
}

void BM_DetectLines(benchmark::State& state) {
  const std::vector<cv::Mat> frames = frames_at(320, 240, true);
  BlobDetector detector(BlobDetectorConfig{.count_lines = true});
  std::size_t i = 0;
  for (auto _ : state) {
    ImageFeatures f = detector.detect(frames[i++ % frames.size()]);
    benchmark::DoNotOptimize(f);
  }
}

const int kSizes[][2] = {{160, 120}, {320, 240}, {640, 480}};

void register_all() {
  for (const auto& wh : kSizes) {
    benchmark::RegisterBenchmark("render", BM_Render)->Args({wh[0], wh[1]})->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark("detect", BM_Detect)->Args({wh[0], wh[1]})->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("straightforward_detect", BM_StraightforwardDetect)->Args({320, 240})->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("geometric_features", BM_GeometricFeatures)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("line_band_area", BM_LineBandArea)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("render_lines", BM_RenderLines)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("detect_lines", BM_DetectLines)->Unit(benchmark::kMicrosecond);
}

// Fraction of the benchmark frames at 320x240 where the straightforward pipeline finds both
// blobs as the vbrl detector does: the comparison is only fair if both do the same job.
double straightforward_agreement() {
  const std::vector<cv::Mat> frames = frames_at(320, 240);
  BlobDetector ours;
  StraightforwardDetector plain;
  int agree = 0;
  for (const cv::Mat& frame : frames) {
    const ImageFeatures f = ours.detect(frame);
    const StraightforwardDetector::Result r = plain.detect(frame);
    agree += f.ball.visible == (r.ball.area_px2 >= kMinBlobAreaPx2) && f.goal.visible == (r.goal.area_px2 >= kMinBlobAreaPx2);
  }
  return double(agree) / double(frames.size());
}

void write_rows(const KeepingReporter& runs, const RowFile& rows) {
  const std::string mix = fmt::format("{} seeded evaluation starts with ball and goal in view, one thread", kSceneCount);
  for (const auto& wh : kSizes) {
    const std::string size = fmt::format("{}x{}", wh[0], wh[1]);
    const std::string args = fmt::format("/{}/{}", wh[0], wh[1]);
    rows.add("vision.render_us_" + size, runs.real_time("render" + args), "us/frame", "CameraRenderer::render, " + mix);
    rows.add("vision.detect_us_" + size, runs.real_time("detect" + args), "us/frame", "BlobDetector::detect, " + mix);
  }
  const double ours = runs.real_time("detect/320/240");
  const double plain = runs.real_time("straightforward_detect/320/240");
  rows.add("vision.straightforward_detect_us_320x240", plain, "us/frame",
           fmt::format("cvtColor HSV + inRange (2 for red) + connectedComponentsWithStats CV_32S x2 + largest; "
                       "same frames; agrees with vbrl on visibility in {:.0f}% of them",
                       100.0 * straightforward_agreement()));
  rows.add("vision.detect_ratio_ours_over_straightforward_320x240", ours / plain, "ratio", "below 1: vbrl's detector is faster");
  rows.add("vision.geometric_features_us", runs.real_time("geometric_features"), "us/call", "analytic projection at 320x240, " + mix);
  rows.add("vision.line_band_area_us", runs.real_time("line_band_area"), "us/call",
           "line_band_area_px2 (layouts with lines: the white lines in the image's bottom quarter), " + mix);
  rows.add("vision.render_lines_us_320x240", runs.real_time("render_lines"), "us/frame", "CameraRenderer::render with the field's lines, " + mix);
  rows.add("vision.detect_lines_us_320x240", runs.real_time("detect_lines"), "us/frame",
           "BlobDetector::detect counting the lines' band, on frames with the lines, " + mix);
}

}  // namespace
}  // namespace vbrl::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);  // takes the --benchmark_* flags, leaves the rest
  std::string rows_path;
  CLI::App app{"bench_vision: render / detect cost per frame, against a straightforward OpenCV pipeline"};
  app.add_option("--rows", rows_path, "append the figures as rows for deploy/bench.sh to this file");
  CLI11_PARSE(app, argc, argv);
  cv::setNumThreads(0);  // OpenCV runs every call on the calling thread: one thread per frame
  vbrl::bench::register_all();
  return vbrl::bench::run_and_write_rows("bench_vision", rows_path, vbrl::bench::write_rows);
}
