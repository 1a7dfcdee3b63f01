// test_ros2_path.cpp: real_agent driving a ROS 2 robot over DDS, no ROS installed. First the
// closed loop: a table learned by sim_agent through qserver (domain 194), real_agent on
// robot_emulator --ros2's camera topic, as sensor_msgs Image (bgr8 and yuyv) and as
// CompressedImage, sending Twist on /cmd_vel, and the emulator counts goals; its camera topic
// closing at the end is the end of real_agent's stream. Then the test plays
// the ROS 2 robot itself (rendered frames on the camera topic, every Twist heard on /cmd_vel): a
// malformed image (wrong size, unknown encoding, corrupt JPEG) is refused, counted and stops the
// wheels (a zero Twist) until good frames come again (domains 195, 196), and a stalled camera
// gives a zero Twist at once and exit status 3 (domain 197), a closed camera topic a zero Twist at
// once and a normal end (domain 218), SIGTERM a zero Twist at once (domain 219), and a qserver
// killed mid-action one within a status lease, then exit status 4 (domain 223). Each of these
// four faults runs VBRL_FAULT_REPEATS times when set (tests/fault_repeats.h) and prints its stop
// times' p50 and max. And robot_emulator --ros2 seen from
// ROS 2: its odometry, and its wheels turned by Twist and stopped when Twists stop (domain 193).
// The bearing layouts' path with odometry on and off (domain 143), and odometry that is no pose
// refused (domain 144). TwistStamped on cmd_vel: the loop above drives the emulator so too, and
// in one process the stamp and frame are checked and a plain Twist is not taken for one (domain 120).
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <random>
#include <numbers>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <thread>

#include "robot_agent/emulator/ros2_image_encoder.h"
#include "robot_agent/real/ros2_camera.h"
#include "robot_agent/real/ros2_odometry.h"
#include "robot_agent/real/ros2_topics.h"
#include "robot_agent/emulator/ros2_robot.h"
#include "robot_agent/real/twist_drive.h"
#include "robot_agent/real/twist_sink.h"
#include "robot_agent/sim/camera_renderer.h"
#include "tests/fault_repeats.h"
#include "tests/process.h"
#include "tests/wait_until.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// The bound the issue sets is 100 ms; as test_real_agent.cpp's watchdog tests, these allow 400 ms
// for a CI machine running other tests beside them, and print what they saw.
constexpr double kStopBoundMs = 400.0;


TEST(Ros2Path, RealAgentScoresOnTheEmulatorThroughImageAndCompressedImage) {
  const fs::path dir = temp_dir("ros2-loop");
  const std::string domain = "194";
  Process server({bin("qserver"), "--domain", domain, "--store", (dir / "vbrl.sqlite").string()}, dir / "qserver.out");
  const fs::path learn = dir / "learn.out";
  ASSERT_EQ(run({bin("sim_agent"), "--domain", domain, "--count", "8", "--episodes", "3000", "--seed", "1", "--json"}, learn, 120s), 0)
      << read_file(learn);
  struct Camera {
    std::string name;
    std::vector<std::string> emulator;  // robot_emulator's camera (and cmd_vel) options
    bool stamped = false;               // TwistStamped on cmd_vel, both sides
  };
  const std::vector<Camera> cameras = {{"raw-bgr8", {"--ros2-image", "raw", "--ros2-encoding", "bgr8"}},
                                       {"raw-yuyv", {"--ros2-image", "raw", "--ros2-encoding", "yuyv"}},
                                       {"compressed", {"--ros2-image", "compressed"}},
                                       {"compressed-twist-stamped", {"--ros2-image", "compressed", "--ros2-twist-stamped"}, true}};
  for (const Camera& camera : cameras) {
    const std::string& name = camera.name;
    std::vector<std::string> emulator_argv = {bin("robot_emulator"), "--difficulty", "0", "--seed", "7", "--episodes", "3", "--wait-client",
                                              "--ros2", "--ros2-domain", domain, "--json"};
    emulator_argv.insert(emulator_argv.end(), camera.emulator.begin(), camera.emulator.end());
    Process emulator(emulator_argv, dir / ("emulator-" + name + ".out"));
    const std::string topic = camera.emulator[1] == "raw" ? "/camera/image_raw" : "/camera/image_raw/compressed";
    const fs::path agent_out = dir / ("real_agent-" + name + ".out");
    std::vector<std::string> agent_argv = {bin("real_agent"), "--domain", domain, "--ros2-domain", domain, "--ros2-camera", topic,
                                           "--ros2-cmd-vel", "/cmd_vel", "--duration", "30", "--reconnect-for", "1", "--json"};
    if (camera.stamped) agent_argv.push_back("--ros2-twist-stamped");
    Process agent(agent_argv, agent_out);
    EXPECT_EQ(agent.wait(60s), 0) << agent.output();
    EXPECT_EQ(emulator.stop(), 0) << emulator.output();  // done after 3 episodes, or stopped now
    const nlohmann::json e = last_json_line(dir / ("emulator-" + name + ".out")), a = last_json_line(agent_out);
    std::cout << name << ": real_agent " << a.dump() << "\n  emulator " << e.dump() << "\n";
    EXPECT_GE(e["goals"].get<int>(), 1) << name << ": real_agent scored no goal on the emulator";
    EXPECT_GT(e["twists_applied"].get<int>(), 10) << name;
    EXPECT_EQ(e["bad_twists"], 0) << name;
    EXPECT_EQ(a["refused_frames"], 0) << name;
    EXPECT_GT(a["frames"].get<int>(), 30) << name;
    EXPECT_EQ(a["end"], "end of stream") << name << ": the emulator's camera topic closed after its episodes";
  }
  EXPECT_EQ(server.stop(), 0);
}

// What the test hears of the emulator's odometry: the latest message, and how many came.
class OdometryListener {
 public:
  struct Heard {
    double x_m = 0, y_m = 0, yaw_rad = 0, linear_m_s = 0, angular_rad_s = 0;
    std::string frame, child;
    long long count = 0;
  };
  explicit OdometryListener(const dds::Participant& p)
      : odom_(p, "rt/odom", ros2::command_qos(), [this](const ros2::Odometry& o) {
          std::lock_guard lock(mutex_);
          const auto& q = o.pose.pose.orientation;
          latest_ = {o.pose.pose.position.x, o.pose.pose.position.y, 2 * std::atan2(q.z, q.w), o.twist.twist.linear.x,
                     o.twist.twist.angular.z, o.header.frame_id, o.child_frame_id, latest_.count + 1};
        }) {}
  Heard latest() const {
    std::lock_guard lock(mutex_);
    return latest_;
  }

 private:
  mutable std::mutex mutex_;  // before the reader whose listener takes it
  Heard latest_;
  dds::Reader<ros2::Odometry> odom_;
};

// Sends `twist` 20 times a second for `how_long`.
void drive(const dds::Writer<ros2::Twist>& cmd_vel, const ros2::Twist& twist, std::chrono::milliseconds how_long) {
  for (auto end = Clock::now() + how_long; Clock::now() < end; std::this_thread::sleep_for(50ms)) cmd_vel.write(twist);
}

TEST(Ros2Emulator, PublishesOdometryAndTurnsByTwistUntilTheTwistsStop) {
  const fs::path dir = temp_dir("ros2-emulator");
  Process emulator({bin("robot_emulator"), "--ros2", "--ros2-domain", "193", "--difficulty", "0", "--seed", "5", "--json"}, dir / "emulator.out");
  dds::Participant participant(193, std::nullopt);
  OdometryListener odom(participant);
  dds::Writer<ros2::Twist> cmd_vel(participant, "rt/cmd_vel", ros2::command_qos());
  for (int i = 0; i < 200 && odom.latest().count < 10; ++i) std::this_thread::sleep_for(50ms);
  const OdometryListener::Heard still = odom.latest();
  ASSERT_GE(still.count, 10) << "no odometry on /odom\n" << emulator.output();
  EXPECT_EQ(still.frame, "odom");
  EXPECT_EQ(still.child, "base_footprint");
  EXPECT_EQ(still.angular_rad_s, 0.0);
  EXPECT_GT(still.y_m, 0.0);  // field units as centimetres: the robot's start, below the goal at y = 2 m
  EXPECT_LT(still.y_m, 2.0);

  const TwistConfig kinematics;
  drive(cmd_vel, twist_for(wheel_command(*parse_action_label("FB")), kinematics), 300ms);  // spin right on the spot
  const OdometryListener::Heard spinning = odom.latest();
  EXPECT_DOUBLE_EQ(spinning.angular_rad_s, -2.75);
  EXPECT_NEAR(spinning.x_m, still.x_m, 1e-9);
  EXPECT_NEAR(spinning.y_m, still.y_m, 1e-9);
  EXPECT_GT(std::abs(std::remainder(spinning.yaw_rad - still.yaw_rad, 2 * std::numbers::pi)), 0.1) << "the robot did not turn";

  std::this_thread::sleep_for(400ms);  // no Twist for 0.4 s: the emulator's own watchdog has stopped the wheels
  const OdometryListener::Heard stopped = odom.latest();
  EXPECT_EQ(stopped.angular_rad_s, 0.0);
  std::this_thread::sleep_for(300ms);
  EXPECT_NEAR(odom.latest().yaw_rad, stopped.yaw_rad, 1e-9);

  ros2::Twist nonsense{};
  nonsense.linear.x = std::nan("");
  drive(cmd_vel, nonsense, 200ms);
  EXPECT_EQ(emulator.stop(), 0) << emulator.output();
  const nlohmann::json summary = last_json_line(dir / "emulator.out");
  EXPECT_GE(summary["bad_twists"].get<int>(), 1) << summary.dump();
  EXPECT_GE(summary["twists_applied"].get<int>(), 4) << summary.dump();
}

// A ROS 2 robot played by the test: rendered frames of a robot facing the ball and the goal, 30
// a second, as Image bgr8 on /camera/image_raw or CompressedImage on /camera/image_raw/compressed,
// each spoiled as the mode says (stalled: no more frames; closed: the camera's writer deleted, the
// topic left without its publisher); every Twist on /cmd_vel is kept with the time it arrived.
class TestRobot {
 public:
  enum class Mode { kGood, kWrongSize, kUnknownEncoding, kCorruptJpeg, kStalled, kClosed };
  struct Heard {
    Clock::time_point at;
    bool zero;
  };

  TestRobot(int domain, ImageKind kind)
      : kind_(kind),
        participant_(domain, std::nullopt),
        cmd_vel_(participant_, "rt/cmd_vel", ros2::command_qos(), [this](const ros2::Twist& t) {
          std::lock_guard lock(mutex_);
          heard_.push_back({Clock::now(), is_zero(t)});
        }) {
    if (kind == ImageKind::kRaw) raw_.emplace(participant_, "rt/camera/image_raw", ros2::sensor_data_qos());
    else compressed_.emplace(participant_, "rt/camera/image_raw/compressed", ros2::sensor_data_qos());
    CameraConfig cam;
    CameraRenderer renderer(cam);
    for (int i = 0; i < 30; ++i) frames_.push_back(renderer.render(RobotPose{100.0, 120.0 + i, 90.0 + 4.0 * i}, 100.0, 165.0).clone());
    thread_ = std::thread([this] { publish(); });
  }
  ~TestRobot() {
    done_ = true;
    thread_.join();
  }

  // From the next frame on. Returns when the first frame of the mode was written, or, stalled or
  // closed, when the last frame was (after waiting for one in flight).
  Clock::time_point set(Mode mode) {
    mode_ = mode;
    std::this_thread::sleep_for(50ms);
    for (int i = 0; i < 100; ++i, std::this_thread::sleep_for(5ms)) {
      std::lock_guard lock(mutex_);
      if (mode == Mode::kStalled || mode == Mode::kClosed) return last_written_;
      if (written_mode_ == mode) return mode_since_;
    }
    ADD_FAILURE() << "the test robot wrote no frame in the new mode";
    return Clock::now();
  }
  long long spoiled_written() const { return spoiled_; }  // frames written in a spoiling mode
  std::vector<Heard> heard() const {
    std::lock_guard lock(mutex_);
    return heard_;
  }
  // Waits up to `timeout` for `n` non-zero Twists heard after `t`; true when they came.
  bool driving_after(Clock::time_point t, int n, std::chrono::milliseconds timeout) const {
    for (auto give_up = Clock::now() + timeout; Clock::now() < give_up; std::this_thread::sleep_for(20ms)) {
      int moving = 0;
      for (const Heard& h : heard()) moving += h.at > t && !h.zero;
      if (moving >= n) return true;
    }
    return false;
  }

 private:
  void publish() {
    for (auto due = Clock::now(); !done_; due += 33ms) {
      std::this_thread::sleep_until(due);
      const Mode mode = mode_;
      if (mode == Mode::kStalled) continue;
      if (mode == Mode::kClosed) {
        raw_.reset();
        compressed_.reset();
        return;
      }
      write(frames_[std::size_t(written_ % 30)], mode);
      std::lock_guard lock(mutex_);
      if (mode != written_mode_) mode_since_ = Clock::now();
      written_mode_ = mode;
      last_written_ = Clock::now();
      ++written_;
      if (mode != Mode::kGood) ++spoiled_;
    }
  }
  void write(const cv::Mat& bgr, Mode mode) {
    EncodedImage e;
    if (kind_ == ImageKind::kRaw) {
      encode_raw(bgr, "bgr8", e);
      std::string unknown = "bayer_rggb8";
      if (mode == Mode::kWrongSize) e.image.height -= 1;  // 240 rows of data for 239
      if (mode == Mode::kUnknownEncoding) e.image.encoding = unknown.data();
      raw_->write(e.image);
      return;
    }
    std::vector<unsigned char> jpeg;
    cv::imencode(".jpg", bgr, jpeg);
    if (mode == Mode::kCorruptJpeg) jpeg.resize(jpeg.size() / 2);  // cut off mid-scan: no end marker
    encode_compressed(jpeg, e);
    compressed_->write(e.compressed);
  }

  ImageKind kind_;
  mutable std::mutex mutex_;  // before the reader whose listener takes it
  std::vector<Heard> heard_;
  dds::Participant participant_;
  std::optional<dds::Writer<ros2::Image>> raw_;
  std::optional<dds::Writer<ros2::CompressedImage>> compressed_;
  dds::Reader<ros2::Twist> cmd_vel_;
  std::vector<cv::Mat> frames_;
  std::atomic<Mode> mode_{Mode::kGood};
  std::atomic<bool> done_{false};
  std::atomic<long long> written_{0}, spoiled_{0};
  Mode written_mode_ = Mode::kGood;
  Clock::time_point mode_since_, last_written_;
  std::thread thread_;
};

// A real_agent on the test robot's topics (the same domain for vbrl and ROS), started once its
// server listens; waits until the robot is driven.
struct RobotRun {
  RobotRun(int domain, ImageKind kind, const fs::path& dir, std::vector<std::string> extra)
      : robot(domain, kind),
        server({bin("qserver"), "--domain", std::to_string(domain), "--store", (dir / "vbrl.sqlite").string()}, dir / "qserver.out"),
        out(dir / "real_agent.out") {
    std::vector<std::string> argv = {bin("real_agent"), "--domain", std::to_string(domain), "--ros2-domain", std::to_string(domain),
                                     "--ros2-camera", kind == ImageKind::kRaw ? "/camera/image_raw" : "/camera/image_raw/compressed",
                                     "--ros2-cmd-vel", "/cmd_vel", "--json", "--duration", "60"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    agent = std::make_unique<Process>(argv, out);
  }
  TestRobot robot;
  Process server;
  fs::path out;
  std::unique_ptr<Process> agent;
};

// Milliseconds from `t` to the first zero Twist after it; 1e9 when none came within 2 s.
double ms_to_zero_twist(const TestRobot& robot, Clock::time_point t) {
  for (int i = 0; i < 200; ++i) {
    for (const TestRobot::Heard& h : robot.heard()) {
      if (h.at > t && h.zero) return std::chrono::duration<double, std::milli>(h.at - t).count();
    }
    std::this_thread::sleep_for(10ms);
  }
  return 1e9;
}

// Non-zero Twists heard between from and to: the wheels driven while they should stand.
int moving_between(const TestRobot& robot, Clock::time_point from, Clock::time_point to) {
  int moving = 0;
  for (const TestRobot::Heard& h : robot.heard()) moving += h.at > from && h.at < to && !h.zero;
  return moving;
}

// One spoiled phase: the wheels stop within the bound and stay stopped for 1 s of spoiled
// frames; then good frames drive them again.
void expect_refused_and_stopped(RobotRun& r, TestRobot::Mode mode, const char* what) {
  const Clock::time_point spoiled = r.robot.set(mode);
  const double ms = ms_to_zero_twist(r.robot, spoiled);
  std::cout << what << ": zero Twist " << ms << " ms after the first one\n";
  EXPECT_LE(ms, kStopBoundMs) << what;
  std::this_thread::sleep_for(1s);
  const auto stopped_from = spoiled + std::chrono::milliseconds(int(kStopBoundMs));
  EXPECT_EQ(moving_between(r.robot, stopped_from, Clock::now()), 0) << what << ": the wheels were driven on spoiled frames";
  const Clock::time_point good = r.robot.set(TestRobot::Mode::kGood);
  EXPECT_TRUE(r.robot.driving_after(good, 5, 5s)) << what << ": good frames did not drive the wheels again\n" << r.agent->output();
}

void expect_summary_counts_refusals(RobotRun& r, const std::vector<std::string>& reasons) {
  EXPECT_EQ(r.agent->stop(), 0) << r.agent->output();
  const nlohmann::json summary = last_json_line(r.out);
  std::cout << "real_agent: " << summary.dump() << "\n";
  EXPECT_GE(summary["refused_frames"].get<long long>(), r.robot.spoiled_written() / 2) << summary.dump();
  EXPECT_LE(summary["refused_frames"].get<long long>(), r.robot.spoiled_written()) << summary.dump();
  for (const std::string& why : reasons) EXPECT_NE(r.agent->output().find(why), std::string::npos) << why << "\n" << r.agent->output();
  EXPECT_EQ(r.server.stop(), 0);
}

TEST(Ros2Path, AnImageOfTheWrongSizeOrAnUnknownEncodingIsRefusedCountedAndStopsTheWheels) {
  RobotRun r(195, ImageKind::kRaw, temp_dir("ros2-malformed"), {});
  ASSERT_TRUE(r.robot.driving_after(Clock::time_point{}, 10, 30s)) << "real_agent never drove the robot\n" << r.agent->output();
  expect_refused_and_stopped(r, TestRobot::Mode::kWrongSize, "wrong size");
  expect_refused_and_stopped(r, TestRobot::Mode::kUnknownEncoding, "unknown encoding");
  expect_summary_counts_refusals(r, {"image refused: image 320x239 bgr8", "image encoding \"bayer_rggb8\" is not one vbrl reads"});
}

TEST(Ros2Path, ACorruptJpegIsRefusedCountedAndStopsTheWheels) {
  RobotRun r(196, ImageKind::kCompressed, temp_dir("ros2-corrupt"), {});
  ASSERT_TRUE(r.robot.driving_after(Clock::time_point{}, 10, 30s)) << "real_agent never drove the robot\n" << r.agent->output();
  expect_refused_and_stopped(r, TestRobot::Mode::kCorruptJpeg, "corrupt JPEG");
  expect_summary_counts_refusals(r, {"image refused: compressed image: a JPEG of", "truncated"});
}

// Milliseconds from `t` to the zero Twist that held (after `t` and after every Twist that
// drove); nullopt when the last Twist heard drove.
std::optional<double> ms_to_held_zero_twist(const TestRobot& robot, Clock::time_point t) {
  std::optional<Clock::time_point> held;
  for (const TestRobot::Heard& h : robot.heard()) {
    if (!h.zero) held.reset();
    else if (h.at >= t && !held) held = h.at;
  }
  if (!held) return std::nullopt;
  return std::chrono::duration<double, std::milli>(*held - t).count();
}

// A fresh qserver and real_agent on the test robot (raw images) for repetition `rep` of a fault.
std::unique_ptr<RobotRun> fault_run(int domain, const std::string& fault, int rep, std::vector<std::string> extra) {
  return std::make_unique<RobotRun>(domain, ImageKind::kRaw, temp_dir(fault + "-" + std::to_string(rep)), std::move(extra));
}

// True once real_agent has driven the robot (10 Twists that moved), within 30 s.
bool drove(const RobotRun& r) { return r.robot.driving_after(Clock::time_point{}, 10, 30s); }

TEST(Ros2Path, AStalledCameraGivesAZeroTwistAtOnceAndEndsWithStatus3) {
  StopTimes times("stalled camera (Twist)", kTargetStopMs);
  for (int rep = 0, repeats = fault_repeats(1); rep < repeats; ++rep) {
    const std::unique_ptr<RobotRun> r = fault_run(197, "ros2-stall", rep, {"--stall-timeout", "1.5"});
    ASSERT_TRUE(drove(*r)) << "real_agent never drove the robot\n" << r->agent->output();
    const Clock::time_point last = r->robot.set(TestRobot::Mode::kStalled);
    EXPECT_EQ(r->agent->wait(30s), 3) << r->agent->output();
    const std::optional<double> ms = ms_to_held_zero_twist(r->robot, last);
    ASSERT_TRUE(ms) << "no zero Twist that held after the stall";
    std::cout << "camera stalled: zero Twist held " << *ms << " ms after the last frame\n";
    times.add(*ms);
    EXPECT_LE(*ms, kStopBoundMs);
    EXPECT_NE(r->agent->output().find("stalled"), std::string::npos) << r->agent->output();
    EXPECT_EQ(r->server.stop(), 0);
  }
}

// The camera node leaves (its writer deleted): a zero Twist at once, timed from the last frame
// as on the motor lines, and with --reconnect-for 0 the run ends as for a closed stream there:
// status 0, "end of stream" (domain 218).
TEST(Ros2Path, AClosedCameraTopicGivesAZeroTwistAtOnceAndIsANormalEnd) {
  StopTimes times("closed camera topic (Twist)", kTargetStopMs);
  for (int rep = 0, repeats = fault_repeats(1); rep < repeats; ++rep) {
    const std::unique_ptr<RobotRun> r = fault_run(218, "ros2-closed", rep, {"--reconnect-for", "0"});
    ASSERT_TRUE(drove(*r)) << "real_agent never drove the robot\n" << r->agent->output();
    const Clock::time_point last = r->robot.set(TestRobot::Mode::kClosed);
    ASSERT_EQ(r->agent->wait(30s), 0) << r->agent->output();
    const std::optional<double> ms = ms_to_held_zero_twist(r->robot, last);
    ASSERT_TRUE(ms) << "no zero Twist that held after the close";
    std::cout << "camera topic closed: zero Twist held " << *ms << " ms after the last frame\n";
    times.add(*ms);
    EXPECT_LE(*ms, kStopBoundMs);
    const nlohmann::json summary = last_json_line(r->out);
    EXPECT_EQ(summary["end"], "end of stream") << summary.dump();
    EXPECT_GT(summary["frames"].get<int>(), 0) << summary.dump();
    EXPECT_EQ(r->server.stop(), 0);
  }
}

// The operator's SIGTERM to real_agent mid-run: a zero Twist at once, and status 0, "stopped by
// signal" (domain 219).
TEST(Ros2Path, SigtermGivesAZeroTwistAtOnce) {
  StopTimes times("SIGTERM (Twist)", kTargetStopMs);
  for (int rep = 0, repeats = fault_repeats(1); rep < repeats; ++rep) {
    const std::unique_ptr<RobotRun> r = fault_run(219, "ros2-sigterm", rep, {});
    ASSERT_TRUE(drove(*r)) << "real_agent never drove the robot\n" << r->agent->output();
    const Clock::time_point signalled = Clock::now();
    ::kill(r->agent->pid(), SIGTERM);
    ASSERT_EQ(r->agent->wait(30s), 0) << r->agent->output();
    const std::optional<double> ms = ms_to_held_zero_twist(r->robot, signalled);
    ASSERT_TRUE(ms) << "no zero Twist that held after the signal";
    std::cout << "SIGTERM: zero Twist held " << *ms << " ms after the signal\n";
    times.add(*ms);
    EXPECT_LE(*ms, kStopBoundMs);
    EXPECT_EQ(last_json_line(r->out)["end"], "stopped by signal");
    EXPECT_EQ(r->server.stop(), 0);
  }
}

// qserver SIGKILLed at a random moment of driving, three times (VBRL_FAULT_REPEATS times when
// set; a longer measurement: VBRL_FAULT_REPEATS=20): a zero Twist holds about one status lease
// later (its writer's DDS liveliness), long before the 5 s action timeout, and the agent goes on
// to its "server silent" exit. Prints p50 and max; the 1 s bound is ten leases.
TEST(Ros2Path, AServerKilledMidActionGivesAZeroTwistWithinALease) {
  std::mt19937 draws(8);
  std::uniform_int_distribution<int> delay_ms(0, 1000);
  StopTimes times("server killed mid-action (Twist)", kTargetServerStopMs);
  for (int kill = 0, kills = fault_repeats(3); kill < kills; ++kill) {
    const std::unique_ptr<RobotRun> r = fault_run(223, "ros2-server-killed", kill, {"--action-timeout", "5", "--server-wait", "2"});
    ASSERT_TRUE(drove(*r)) << "real_agent never drove the robot\n" << r->agent->output();
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms(draws)));
    const Clock::time_point killed = Clock::now();
    ::kill(r->server.pid(), SIGKILL);
    EXPECT_EQ(r->agent->wait(30s), 4) << r->agent->output();
    EXPECT_NE(r->agent->output().find("no answer from qserver"), std::string::npos) << r->agent->output();
    r->server.wait(5s);
    const std::optional<double> ms = ms_to_held_zero_twist(r->robot, killed);
    ASSERT_TRUE(ms) << "kill " << kill << ": no zero Twist that held after the kill";
    times.add(*ms);
    std::cout << "kill " << kill << ": zero Twist held " << *ms << " ms after the kill\n";
    EXPECT_LE(*ms, 1000.0) << "kill " << kill << ": the wheels ran on past ten leases";
  }
}


// The bearing layouts' path with odometry on and off (qserver --preset rich, whose layout,
// bearing=6,walls=1, dead-reckons): a table learned by sim_agent drives robot_emulator --ros2 to
// goals either way; with --ros2-odom the motion of nearly every frame is odometry's, without it
// none is (domain 143).
TEST(Ros2Path, OdometryOnAndOffBothDriveTheBearingLayoutsPath) {
  const fs::path dir = temp_dir("ros2-odom");
  const std::string domain = "143";
  Process server({bin("qserver"), "--domain", domain, "--preset", "rich", "--store", (dir / "vbrl.sqlite").string()}, dir / "qserver.out");
  const fs::path learn = dir / "learn.out";
  ASSERT_EQ(run({bin("sim_agent"), "--domain", domain, "--count", "8", "--episodes", "3000", "--seed", "1", "--json"}, learn, 180s), 0)
      << read_file(learn);
  for (const bool odometry : {false, true}) {
    const std::string name = odometry ? "odom-on" : "odom-off";
    Process emulator({bin("robot_emulator"), "--difficulty", "0", "--seed", "7", "--episodes", "3", "--wait-client", "--ros2", "--ros2-domain",
                      domain, "--json"},
                     dir / ("emulator-" + name + ".out"));
    std::vector<std::string> argv = {bin("real_agent"), "--domain", domain, "--ros2-domain", domain, "--ros2-camera", "/camera/image_raw",
                                     "--ros2-cmd-vel", "/cmd_vel", "--duration", "40", "--reconnect-for", "1", "--json"};
    if (odometry) argv.insert(argv.end(), {"--ros2-odom", "/odom"});
    const fs::path agent_out = dir / ("real_agent-" + name + ".out");
    Process agent(argv, agent_out);
    EXPECT_EQ(agent.wait(80s), 0) << agent.output();
    EXPECT_EQ(emulator.stop(), 0) << emulator.output();
    const nlohmann::json e = last_json_line(dir / ("emulator-" + name + ".out")), a = last_json_line(agent_out);
    std::cout << name << ": real_agent " << a.dump() << "\n  emulator " << e.dump() << "\n";
    EXPECT_GE(e["goals"].get<int>(), 1) << name << ": real_agent scored no goal on the emulator";
    const long long measured = a["odometry_frames"], gaps = a["odometry_gaps"];
    if (odometry) {
      EXPECT_GT(measured, 30) << name;
      EXPECT_LE(gaps * 10, measured) << name << ": odometry measured fewer than 10 in 11 frames";
    } else {
      EXPECT_EQ(measured + gaps, 0) << name;
    }
    EXPECT_EQ(a["odometry_refused"], 0) << name;
  }
  EXPECT_EQ(server.stop(), 0);
}

// Odometry that is no pose (not finite, a zero quaternion) is refused and counted, and never
// measures a frame; a good message gives its pose in field units (1 unit = 1 cm) and heading
// (domain 144).
TEST(Ros2Odometry, RefusesWhatIsNoPoseAndReadsTheRest) {
  Ros2Odometry odometry(Ros2OdometryConfig{"/odom", 144});
  dds::Participant participant(144, std::nullopt);
  dds::Writer<ros2::Odometry> writer(participant, "rt/odom", ros2::command_qos());
  ASSERT_TRUE(wait_until([&] { return writer.matched() > 0; }, 10s));
  ros2::Odometry not_finite{}, no_rotation{}, good{};
  not_finite.pose.pose.position.x = std::nan("");
  not_finite.pose.pose.orientation.w = 1;
  good.pose.pose.position.x = 1.5;
  good.pose.pose.position.y = 0.25;
  good.pose.pose.orientation.z = std::sin(std::numbers::pi / 4);  // 90 degrees about z
  good.pose.pose.orientation.w = std::cos(std::numbers::pi / 4);
  for (const ros2::Odometry* o : {&not_finite, &no_rotation, &good}) {
    writer.write(*o);
    std::this_thread::sleep_for(20ms);  // keep-last 1: one at a time
  }
  ASSERT_TRUE(wait_until([&] { return odometry.received() + odometry.refused() == 3; }, 5s));
  EXPECT_EQ(odometry.refused(), 2);
  const std::optional<RobotPose> pose = odometry.pose_at(Clock::now());
  ASSERT_TRUE(pose);
  EXPECT_NEAR(pose->x, 150.0, 1e-9);
  EXPECT_NEAR(pose->y, 25.0, 1e-9);
  EXPECT_NEAR(pose->heading_deg, 90.0, 1e-9);
  EXPECT_FALSE(odometry.pose_at(Clock::now() + 1s)) << "a pose 1 s from any odometry";
}

// real_agent's TwistStamped (--ros2-twist-stamped) turns the emulator's wheels, stamped now in
// base_link; a plain Twist on the same topic is another type, so a robot that takes
// TwistStamped never hears it (what to check first when the wheels do not turn: domain 120).
TEST(Ros2TwistStamped, DrivesARobotThatTakesItStampedNowAndAPlainTwistDoesNot) {
  constexpr int kDomain = 120;
  Ros2RobotConfig r;
  r.domain = kDomain;
  r.kind = ImageKind::kCompressed;
  r.twist_stamped = true;
  Ros2Robot robot(r);
  dds::Participant participant(kDomain, std::nullopt);
  std::mutex mutex;
  std::vector<ros2::TwistStamped> heard;
  std::vector<std::string> frames;
  dds::Reader<ros2::TwistStamped> listener(participant, "rt/cmd_vel", ros2::command_qos(), [&](const ros2::TwistStamped& t) {
    std::lock_guard lock(mutex);
    heard.push_back(t);
    frames.emplace_back(t.header.frame_id ? t.header.frame_id : "");
  });
  {
    TwistSink plain(TwistSinkConfig{"/cmd_vel", kDomain, {}, false});
    for (int i = 0; i < 20; ++i, std::this_thread::sleep_for(50ms)) plain.send(wheel_command(*parse_action_label("FF")));
  }
  EXPECT_EQ(robot.twists(), 0) << "a plain Twist was taken by a robot that takes TwistStamped";
  TwistSink stamped(TwistSinkConfig{"/cmd_vel", kDomain, {}, true});
  EXPECT_NE(stamped.name().find("TwistStamped"), std::string::npos) << stamped.name();
  const auto sent_at = std::chrono::system_clock::now();
  ASSERT_TRUE(wait_until([&] {
    stamped.send(wheel_command(*parse_action_label("FB")));
    return robot.twists() > 0;
  }, 10s)) << "the robot heard no TwistStamped";
  EXPECT_EQ(action_label(action_index(robot.in_force().command)), "FB");
  std::lock_guard lock(mutex);
  ASSERT_FALSE(heard.empty());
  const ros2::TwistStamped& t = heard.back();
  EXPECT_DOUBLE_EQ(t.twist.angular.z, twist_for(wheel_command(*parse_action_label("FB")), TwistConfig{}).angular.z);
  EXPECT_EQ(frames.back(), kTwistFrame);
  const double stamp_s = t.header.stamp.sec + t.header.stamp.nanosec * 1e-9;
  const double sent_s = std::chrono::duration<double>(sent_at.time_since_epoch()).count();
  EXPECT_NEAR(stamp_s, sent_s, 5.0) << "the stamp is not the system clock's now";
}

}  // namespace
}  // namespace vbrl::test
