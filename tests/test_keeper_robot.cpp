// test_keeper_robot.cpp: the goalkeeper as a camera robot (issue 29 item 7): the keeper's
// eye (common/keeper_eye.h) reading drawn frames gives the state the simulated keeper's
// geometric view gives (keeper_body.h), the discretiser of a goalie layout dead-reckons the
// keeper's place from its commands, the repeater pays the keeper's reward, and robot_emulator
// --keeper serves a second robot on the field that real_agent --role keeper learns with, beside
// a shooter's real_agent, on one qserver with the keeper role (DDS domain 59); and the
// dashboard's top-down view draws a watched sim_agent robot's keeper (domain 58, page on 4477).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "common/discretiser.h"
#include "common/field.h"
#include "common/random_draws.h"
#include "common/start_sampler.h"
#include "common/vision/blob_detector.h"
#include "robot_agent/emulator/keeper_station.h"
#include "robot_agent/link/action_repeater.h"
#include "robot_agent/sim/camera_renderer.h"
#include "robot_agent/sim/keeper_body.h"
#include "robot_agent/sim/keeper_script.h"
#include "tests/emulator_endpoints.h"
#include "tests/process.h"

#include <httplib.h>  // after Eigen (robot_agent/sim): included before it, Eigen's product kernels do not compile

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr int kDomain = 59;
constexpr int kDashboardDomain = 58;
constexpr int kDashboardPort = 4477;

DiscretiserConfig goalie_discretiser() {
  DiscretiserConfig c;
  c.layout = StateLayout::parse("goalie");
  return c;
}

// A shooter's start at d, the keeper somewhere along its mouth.
SimWorld keeper_match(double d, std::mt19937_64& rng) {
  SimWorld world;
  world.reset(sample_start(d, rng));
  FieldRobot keeper;
  keeper.pose = keeper_start_pose();
  keeper.pose.x = uniform_draw(rng, field::kGoalLeftPostX + 8, field::kGoalRightPostX - 8);
  keeper.slides = true;
  world.add_robot(keeper);
  return world;
}

TEST(KeeperEye, DrawnKeeperFramesGiveTheStateTheSimulatedKeeperSees) {
  const CameraConfig camera = keeper_camera();
  CameraRenderer renderer(camera);
  BlobDetector detector;
  std::mt19937_64 rng(29);
  int frames = 0, agree = 0, ball_seen = 0, shooter_seen = 0;
  for (const double d : {0.0, 0.3, 0.6, 1.0}) {
    for (int i = 0; i < 150; ++i) {
      const SimWorld world = keeper_match(d, rng);
      KeeperBody simulated{KeeperBodyConfig{}};
      const int geometric = simulated.look(world, 1);
      Discretiser drawn(goalie_discretiser(), camera);
      const ImageFeatures seen = detector.detect(renderer.render(world.pose_of(1), world.ball_x(), world.ball_y(), world.poses_seen_by(1)));
      agree += drawn.index(seen) == geometric;
      ball_seen += seen.ball.visible;
      shooter_seen += seen.robots.visible;
      ++frames;
    }
  }
  std::printf("keeper's drawn frames: %d of %d states as the geometric view's; ball seen in %d, shooter in %d\n", agree, frames, ball_seen,
              shooter_seen);
  EXPECT_GT(ball_seen, frames / 4);     // the frames show something to agree on
  EXPECT_GT(shooter_seen, frames / 4);
  EXPECT_GE(agree, int(0.93 * frames));  // 573 of 600 (95.5%) at this seed: the ball cutting the shooter's drawn blob moves its centroid
}

TEST(KeeperEye, AGoalieLayoutDeadReckonsThePlaceFromTheCommandsAndStopsAtThePosts) {
  Discretiser eye(goalie_discretiser(), keeper_camera());
  const KeeperLayout layout = StateLayout::parse("goalie").keeper_layout();
  const ImageFeatures nothing;
  eye.reset();
  EXPECT_EQ(layout.bins(eye.index(nothing)).place, 2);  // the centre of five
  eye.move(wheel_command(0), 0.5);                      // FF: slide +x at 30 field units/s for 0.5 s: x = 115
  EXPECT_EQ(layout.bins(eye.index(nothing)).place, 4);
  eye.move(wheel_command(0), 10.0);                     // cut at the right post
  eye.move(wheel_command(8), 25.0 / 30.0);              // BB back 25: x = 100
  EXPECT_EQ(layout.bins(eye.index(nothing)).place, 2);
  EXPECT_THROW(eye.bin(nothing, StateLayout::parse("goalie")), std::invalid_argument);  // a keeper's layout has no shooter bins
}

// A body whose first primitive ends the episode as `end`.
struct EndingBody final : Body {
  Outcome end;
  explicit EndingBody(Outcome o) : end(o) {}
  Sight primitive(const WheelCommand&) override { return {ImageFeatures{}, std::nullopt, end, std::nullopt}; }
};

TEST(KeeperEye, TheRepeaterPaysAGoalieLayoutTheKeepersReward) {
  for (const Outcome end : {Outcome::kGoal, Outcome::kBallOut, Outcome::kRobotOut, Outcome::kTruncated}) {
    ActionRepeater keeper(goalie_discretiser(), keeper_camera(), 30), shooter(DiscretiserConfig{}, CameraConfig{}, 30);
    keeper.begin(ImageFeatures{});
    shooter.begin(ImageFeatures{});
    EndingBody body(end);
    const ActionResult k = keeper.execute(body, 4), s = shooter.execute(body, 4);
    EXPECT_EQ(k.reward, keeper_reward(end)) << outcome_name(end);
    EXPECT_TRUE(k.terminated) << outcome_name(end);  // the keeper's episode ends with the shooter's
    EXPECT_EQ(s.reward, end == Outcome::kGoal ? 1.0 : 0.0) << outcome_name(end);
    EXPECT_EQ(s.truncated, end == Outcome::kTruncated);
  }
}

TEST(KeeperRobot, TheEmulatorsKeeperLearnsThroughRealAgentInTheKeeperRole) {
  const fs::path dir = temp_dir("keeper-robot");
  const std::string domain = std::to_string(kDomain);
  const int http = free_port(SOCK_STREAM, 3000 + (::getpid() + 300) % 1000, 4500), keeper_http = free_port(SOCK_STREAM, http + 1, 4500);
  const int udp = free_port(SOCK_DGRAM, 5000 + (::getpid() + 700) % 2000, 7400), keeper_udp = free_port(SOCK_DGRAM, udp + 1, 7400);
  ASSERT_NE(http * keeper_http * udp * keeper_udp, 0);
  Process server({bin("qserver"), "--domain", domain, "--store", (dir / "store.sqlite").string(), "--seed", "1", "--role", "keeper:goalie"},
                 dir / "qserver.out");
  Process emulator({bin("robot_emulator"), "--keeper", "--referee", "--domain", domain, "--referee-robot", "shooter-1", "--keeper-robot",
                    "keeper-1", "--speed", "4", "--difficulty", "0.3", "--seed", "3", "--time-limit", "20", "--http-port", std::to_string(http),
                    "--udp-port", std::to_string(udp), "--keeper-http-port", std::to_string(keeper_http), "--keeper-udp-port",
                    std::to_string(keeper_udp), "--json"},
                   dir / "emulator.out");
  ASSERT_TRUE(endpoints(dir / "emulator.out")) << read_file(dir / "emulator.out");
  for (int i = 0; i < 100 && read_file(dir / "emulator.out").find("keeper camera") == std::string::npos; ++i) std::this_thread::sleep_for(50ms);
  const auto agent = [&](const std::string& id, int camera_port, int motor_port, std::vector<std::string> extra) {
    std::vector<std::string> argv = {bin("real_agent"), "--domain", domain, "--camera", "http://127.0.0.1:" + std::to_string(camera_port) + "/stream.mjpg",
                                     "--motors", "udp://127.0.0.1:" + std::to_string(motor_port), "--agent-id", id, "--time-scale", "4",
                                     "--learn", "--duration", "30", "--json"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return std::make_unique<Process>(argv, dir / (id + ".out"));
  };
  auto shooter = agent("shooter-1", http, udp, {});
  auto keeper = agent("keeper-1", keeper_http, keeper_udp, {"--role", "keeper", "--hfov", "90"});
  EXPECT_EQ(shooter->wait(90s), 0) << shooter->output();
  EXPECT_EQ(keeper->wait(90s), 0) << keeper->output();
  const nlohmann::json k = last_json_line(dir / "keeper-1.out"), s = last_json_line(dir / "shooter-1.out");
  std::cout << "keeper agent: " << k.dump() << "\nshooter agent: " << s.dump() << "\n";
  const fs::path status_out = dir / "status.out";
  ASSERT_EQ(run({bin("qctl"), "--domain", domain, "--json", "status"}, status_out, 30s), 0) << read_file(status_out);
  const nlohmann::json roles = nlohmann::json::parse(last_line(status_out))["roles"];
  std::cout << "roles: " << roles.dump() << "\n";
  EXPECT_GE(k["episodes"].get<int>(), 2);  // the keeper's episodes end on the referee's calls for its own name
  EXPECT_GE(roles["keeper"]["learn_episodes"].get<int>(), 2);
  EXPECT_GT(roles["keeper"]["updates"].get<int>(), 0);
  EXPECT_GE(roles["shooter"]["learn_episodes"].get<int>(), 2);
  EXPECT_NE(roles["keeper"]["state_layout"], roles["shooter"]["state_layout"]);
  // The keeper's successes are the ends it is paid for: time up or ball out, never a goal.
  const int keeper_paid = k["time_up"].get<int>() + k["ball_out"].get<int>();
  EXPECT_LE(roles["keeper"]["learn_goals"].get<int>(), roles["keeper"]["learn_episodes"].get<int>());
  if (keeper_paid > 0) {
    EXPECT_GE(roles["keeper"]["learn_goals"].get<int>(), 1);
  }
  EXPECT_EQ(emulator.stop(), 0) << emulator.output();
  const nlohmann::json e = last_json_line(dir / "emulator.out");
  EXPECT_GT(e["keeper_frames_sent"].get<int>(), 100);
  EXPECT_GT(e["keeper_lines_applied"].get<int>(), 100);  // the keeper's wheels took its own agent's lines
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(KeeperOnTheField, TheDashboardDrawsTheWatchedRobotsKeeperAndItsCameraSeesIt) {
  const fs::path dir = temp_dir("keeper-dashboard");
  const std::string domain = std::to_string(kDashboardDomain);
  Process server({bin("qserver"), "--domain", domain, "--store", (dir / "store.sqlite").string(), "--seed", "1"}, dir / "qserver.out");
  Process agents({bin("sim_agent"), "--domain", domain, "--count", "1", "--episodes", "100000000", "--keeper", "still"}, dir / "agents.out");
  Process dashboard({bin("vbrl_dashboard"), "--domain", domain, "--port", std::to_string(kDashboardPort)}, dir / "dashboard.out");
  httplib::Client page("127.0.0.1", kDashboardPort);
  nlohmann::json view;
  for (int i = 0; i < 150; ++i) {
    if (const auto res = page.Get("/api/snapshot"); res && res->status == 200) {
      view = nlohmann::json::parse(res->body, nullptr, false)["view"];
      if (view.is_object() && !view["others"].empty() && !view["frame"].is_null()) break;
    }
    std::this_thread::sleep_for(200ms);
  }
  ASSERT_TRUE(view.is_object() && !view["others"].empty()) << view.dump() << read_file(dir / "dashboard.out");
  const nlohmann::json keeper = view["others"][0];  // [x, y, heading]
  EXPECT_NEAR(keeper[0].get<double>(), keeper_start_pose().x, field::kGoalWidth / 2);  // in its mouth (a push may move a still keeper)
  EXPECT_NEAR(keeper[1].get<double>(), keeper_start_pose().y, field::kRobotLength);
  EXPECT_EQ(view["others"].size(), 1u);
  EXPECT_FALSE(view["frame"].is_null()) << view.dump();  // the watched robot's camera, drawn with the keeper in it
  EXPECT_EQ(dashboard.stop(), 0) << dashboard.output();
  EXPECT_EQ(agents.stop(), 0) << agents.output();
  EXPECT_EQ(server.stop(), 0) << server.output();
}

}  // namespace
}  // namespace vbrl::test
