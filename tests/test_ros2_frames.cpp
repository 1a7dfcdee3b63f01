// test_ros2_frames.cpp: one emulator frame gives real_agent's blob detector the same picture
// through every camera path. Frames are the emulator's own (camera_renderer.h, then
// camera_look.h's light, noise and JPEG); robot_emulator's ROS 2 publisher (ros2_robot.h)
// writes them over a real DDS round trip (domain 118) as sensor_msgs/Image in each encoding
// it has and as CompressedImage, and real_agent's ROS 2 camera (ros2_camera.h) reads them;
// the MJPEG server (mjpeg_server.h) serves them to the capture source (capture_source.h,
// FFmpeg's decoder) over HTTP on loopback. The reference is the JPEG decoded by OpenCV, what
// the CompressedImage path decodes: bgr8, rgb8 and CompressedImage give it to the pixel, and
// the same ImageFeatures; 4:2:2 YUV and MJPEG may move a blob's edge pixels, by no more than
// JPEG compression itself moves them (the rendered frame against its JPEG), with a pixel of slack.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <thread>
#include <vector>

#include "common/vision/blob_detector.h"
#include "robot_agent/emulator/camera_look.h"
#include "robot_agent/emulator/mjpeg_server.h"
#include "robot_agent/emulator/ros2_image_encoder.h"
#include "robot_agent/emulator/ros2_robot.h"
#include "robot_agent/real/capture_source.h"
#include "robot_agent/real/ros2_camera.h"
#include "robot_agent/sim/camera_renderer.h"

namespace vbrl {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
constexpr int kDomain = 118;

// One emulator frame: as rendered (after the camera's look, before compression), as the JPEG
// every path starts from, and that JPEG decoded by OpenCV.
struct EmulatorFrame {
  cv::Mat looked;
  std::vector<unsigned char> jpeg;
  cv::Mat decoded;
};

// Frames of the shooting task seen from several poses: the ball near and far, the goal whole,
// cut by the image's edge and behind the ball.
std::vector<EmulatorFrame> emulator_frames() {
  const CameraConfig camera;
  CameraRenderer renderer(camera);
  CameraLook look(LookConfig{}, 11);
  const struct {
    RobotPose robot;
    double ball_x, ball_y;
  } scenes[] = {{{100, 100, 90}, 100, 140}, {{80, 60, 80}, 95, 120}, {{130, 110, 100}, 125, 140}, {{100, 150, 90}, 102, 170}};
  std::vector<EmulatorFrame> frames;
  for (const auto& s : scenes) {
    EmulatorFrame f;
    f.looked = look.apply(renderer.render(s.robot, s.ball_x, s.ball_y)).clone();
    f.jpeg = look.encode();
    f.decoded = cv::imdecode(f.jpeg, cv::IMREAD_COLOR);
    frames.push_back(f);
  }
  return frames;
}

double mean_difference(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return 1e9;
  cv::Mat d;
  cv::absdiff(a, b, d);
  const cv::Scalar m = cv::mean(d);
  return (m[0] + m[1] + m[2]) / 3;
}

// The frame of `frames` that `got` shows (the nearest in pixels): a best-effort sample of an
// earlier frame may still arrive after that frame was taken.
std::size_t which(const std::vector<EmulatorFrame>& frames, const cv::Mat& got) {
  std::size_t best = 0;
  for (std::size_t k = 1; k < frames.size(); ++k) {
    if (mean_difference(got, frames[k].decoded) < mean_difference(got, frames[best].decoded)) best = k;
  }
  return best;
}

// How far two detections of one blob are apart, pixels: the largest move of its centroid,
// of either end of its extent, and of its edge on average (the change in area over the
// perimeter of a square of that area).
double blob_distance(const BlobFeatures& a, const BlobFeatures& b) {
  if (a.visible != b.visible) return 1e9;
  if (!a.visible) return 0;
  const double edge_move = std::abs(a.area_px2 - b.area_px2) / (4 * std::sqrt(std::max(a.area_px2, b.area_px2)));
  return std::max({std::abs(a.centroid_x_px - b.centroid_x_px), std::abs(a.centroid_y_px - b.centroid_y_px),
                   std::abs(a.min_x_px - b.min_x_px), std::abs(a.max_x_px - b.max_x_px), edge_move});
}
double feature_distance(const ImageFeatures& a, const ImageFeatures& b) {
  return std::max(blob_distance(a.ball, b.ball), blob_distance(a.goal, b.goal));
}

std::string describe(const BlobFeatures& b) {
  return b.visible ? "area " + std::to_string(b.area_px2) + " at (" + std::to_string(b.centroid_x_px) + ", " + std::to_string(b.centroid_y_px) +
                         ") x " + std::to_string(b.min_x_px) + ".." + std::to_string(b.max_x_px)
                   : "not seen";
}

// What one path delivers: `send` offers frame k (again and again until it is read), `read`
// takes the next frame the path gives (false: none within its wait).
struct Path {
  std::function<void(const EmulatorFrame&)> send;
  std::function<bool(cv::Mat&)> read;
};

// Frame k through the path: offered every 20 ms until a frame that shows frame k comes out.
cv::Mat through(const Path& path, const std::vector<EmulatorFrame>& frames, std::size_t k) {
  cv::Mat got;
  for (auto give_up = Clock::now() + 10s; Clock::now() < give_up;) {
    path.send(frames[k]);
    if (path.read(got) && which(frames, got) == k) return got;
    std::this_thread::sleep_for(20ms);
  }
  ADD_FAILURE() << "frame " << k << " never came through";
  return got;
}

// Each frame through the path against the reference; `exact`: the same pixels, else the
// features within JPEG's own effect on them plus a pixel.
void expect_same_picture(const std::string& name, const Path& path, const std::vector<EmulatorFrame>& frames, bool exact) {
  BlobDetector detector;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const cv::Mat got = through(path, frames, k);
    ASSERT_EQ(got.size(), frames[k].decoded.size()) << name;
    const ImageFeatures want = detector.detect(frames[k].decoded), seen = detector.detect(got);
    const double jpeg_effect = feature_distance(detector.detect(frames[k].looked), want);
    const double off = feature_distance(seen, want);
    std::cout << name << " frame " << k << ": features off by " << off << " px (JPEG's own effect " << jpeg_effect << " px), pixels by "
              << mean_difference(got, frames[k].decoded) << " grey levels on average\n";
    EXPECT_TRUE(want.ball.visible && want.goal.visible) << "frame " << k << " should show the ball and the goal";
    if (exact) {
      EXPECT_EQ(mean_difference(got, frames[k].decoded), 0.0) << name << " frame " << k;
      EXPECT_EQ(off, 0.0) << name << " frame " << k;
    } else {
      EXPECT_LE(off, jpeg_effect + 1.0) << name << " frame " << k << ": ball " << describe(seen.ball) << " for " << describe(want.ball)
                                        << ", goal " << describe(seen.goal) << " for " << describe(want.goal);
    }
  }
}

// robot_emulator's ROS 2 camera in one image type and encoding, and real_agent's reader of it.
void expect_ros2_path(ImageKind kind, const std::string& encoding, bool exact) {
  Ros2CameraConfig c;
  c.kind = kind;
  c.topic = kind == ImageKind::kRaw ? "/camera/image_raw" : "/camera/image_raw/compressed";
  c.domain = kDomain;
  Ros2Camera camera(c);
  Ros2RobotConfig r;
  r.domain = kDomain;
  r.kind = kind;
  r.encoding = encoding;
  Ros2Robot robot(r);
  for (auto give_up = Clock::now() + 10s; !robot.has_reader() && Clock::now() < give_up;) std::this_thread::sleep_for(10ms);
  ASSERT_TRUE(robot.has_reader()) << "the camera reader never matched the emulator's writer";
  const Path path{[&](const EmulatorFrame& f) { robot.publish(f.jpeg, Clock::now()); }, [&](cv::Mat& bgr) { return camera.next(bgr, 0); }};
  expect_same_picture(kind == ImageKind::kRaw ? "Image " + encoding : "CompressedImage", path, emulator_frames(), exact);
  EXPECT_EQ(camera.refused(), 0);
}

TEST(Ros2Frames, ImageInBgr8AndRgb8AndCompressedImageGiveTheJpegsPixels) {
  expect_ros2_path(ImageKind::kRaw, "bgr8", true);
  expect_ros2_path(ImageKind::kRaw, "rgb8", true);
  expect_ros2_path(ImageKind::kCompressed, "bgr8", true);
}

TEST(Ros2Frames, ImageIn422YuvGivesTheJpegsFeaturesWithinJpegsTolerance) {
  for (const std::string encoding : {"yuyv", "yuv422_yuy2", "uyvy", "yuv422"}) expect_ros2_path(ImageKind::kRaw, encoding, false);
}

TEST(Ros2Frames, MjpegGivesTheJpegsFeaturesWithinJpegsTolerance) {
  MjpegServer server(0);
  const std::vector<EmulatorFrame> frames = emulator_frames();
  std::atomic<std::size_t> offered{0};
  std::atomic<bool> done{false};
  // A camera streams whether or not anyone reads: the capture source opens on a live stream.
  std::thread stream([&] {
    while (!done) {
      server.publish(frames[offered].jpeg, Clock::now());
      std::this_thread::sleep_for(20ms);
    }
  });
  {
    CaptureSource capture("http://127.0.0.1:" + std::to_string(server.port()) + "/stream.mjpg");
    const Path path{[&](const EmulatorFrame& f) { offered = std::size_t(&f - frames.data()); }, [&](cv::Mat& bgr) { return capture.next(bgr, 3); }};
    expect_same_picture("MJPEG", path, frames, false);
  }
  done = true;
  stream.join();
}

}  // namespace
}  // namespace vbrl
