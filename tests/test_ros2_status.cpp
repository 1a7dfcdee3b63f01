// test_ros2_status: qserver's status seen from ROS 2 (server/ros2_status.h). A reader plays
// `ros2 topic echo /vbrl/status` as rmw_cyclonedds would make it: DDS topic rt/vbrl/status,
// type vbrl_msgs::msg::dds_::Status_, ROS 2's default QoS profile (reliable, volatile, keep
// last 10). It reads what vbrl's own vbrl/status says, with the layouts' names, and follows the
// learning of real sim_agents (qserver and sim_agent, DDS domain 140); with --ros2-domain the
// topic is on that domain and vbrl/status stays on --domain (domains 141, 142).
#include <gtest/gtest.h>

#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/state_layout.h"
#include "common/topics.h"
#include "server/ros2_status.h"
#include "tests/process.h"
#include "tests/wait_until.h"

namespace vbrl {
namespace {

using namespace std::chrono_literals;
using test::bin;
using test::Process;
using test::temp_dir;
using test::wait_until;

// The fields of a Status sample, copied out of the listener.
struct Echoed {
  int samples = 0;
  std::string server_id, state_layout, frame_id;
  std::uint32_t state_layout_code = 0, state_count = 0, agents = 0;
  std::uint64_t learn_episodes = 0, updates = 0;
  std::int32_t stamp_sec = 0;
  double epsilon = -1;
  std::vector<std::string> role_names, role_layouts;
  std::uint64_t role_learn_episodes = 0;
};

dds::Qos ros2_default_profile() {  // rmw_qos_profile_default: what `ros2 topic echo` asks for unless told
  dds::Qos q;
  q.reliable().keep_last(10);
  return q;
}

class StatusEcho {
 public:
  explicit StatusEcho(const dds::Participant& p)
      : reader_(p, "rt/vbrl/status", ros2_default_profile(), [this](const vbrl_msgs_msg_dds__Status_& s) { heard(s); }) {}
  Echoed latest() const {
    std::lock_guard lock(mutex_);
    return latest_;
  }

 private:
  void heard(const vbrl_msgs_msg_dds__Status_& s) {
    std::lock_guard lock(mutex_);
    Echoed e;
    e.samples = latest_.samples + 1;
    e.server_id = s.server_id;
    e.state_layout = s.state_layout;
    e.frame_id = s.header.frame_id;
    e.stamp_sec = s.header.stamp.sec;
    e.state_layout_code = s.state_layout_code;
    e.state_count = s.state_count;
    e.agents = s.agents;
    e.learn_episodes = s.learn_episodes;
    e.updates = s.updates;
    e.epsilon = s.epsilon;
    for (std::uint32_t i = 0; i < s.roles._length; ++i) {
      e.role_names.emplace_back(s.roles._buffer[i].name);
      e.role_layouts.emplace_back(s.roles._buffer[i].state_layout);
    }
    if (s.roles._length > 0) e.role_learn_episodes = s.roles._buffer[0].learn_episodes;
    latest_ = std::move(e);
  }

  mutable std::mutex mutex_;  // before the reader whose listener takes it
  Echoed latest_;
  dds::Reader<vbrl_msgs_msg_dds__Status_> reader_;
};

// vbrl's own status on vbrl/status, for comparison.
class VbrlStatus {
 public:
  explicit VbrlStatus(const dds::Participant& p)
      : reader_(p, topics::kStatus, topics::status_qos(), [this](const vbrl_msg_ServerStatus& s) {
          std::lock_guard lock(mutex_);
          latest_ = s;
        }) {}
  std::optional<vbrl_msg_ServerStatus> latest() const {
    std::lock_guard lock(mutex_);
    return latest_;
  }

 private:
  mutable std::mutex mutex_;
  std::optional<vbrl_msg_ServerStatus> latest_;  // bounded strings only: a plain copy holds
  dds::Reader<vbrl_msg_ServerStatus> reader_;
};

TEST(Ros2Status, TheTypeHasRmwCycloneddsName) {
  EXPECT_STREQ(vbrl_msgs_msg_dds__Status__desc.m_typename, "vbrl_msgs::msg::dds_::Status_");
  EXPECT_STREQ(kRos2StatusTopic, "rt/vbrl/status");
}

TEST(Ros2Status, EchoedAsRos2ShowsWhatVbrlStatusSaysAndFollowsTheLearning) {
  const auto dir = temp_dir("ros2-status");
  Process server({bin("qserver"), "--domain", "140", "--store", (dir / "vbrl.sqlite").string(), "--progress", "0.2"}, dir / "qserver.out");
  dds::Participant participant(140, std::nullopt);
  StatusEcho echo(participant);
  VbrlStatus vbrl_status(participant);
  ASSERT_TRUE(wait_until([&] { return echo.latest().samples > 0 && vbrl_status.latest(); }, 20s))
      << "no status on rt/vbrl/status or vbrl/status\n" << server.output();
  const Echoed first = echo.latest();
  const vbrl_msg_ServerStatus own = *vbrl_status.latest();
  EXPECT_EQ(first.server_id, own.server_id);
  EXPECT_EQ(first.state_layout_code, own.state_layout);
  EXPECT_EQ(first.state_layout, StateLayout::from_code(own.state_layout)->name());
  EXPECT_EQ(first.state_count, own.state_count);
  EXPECT_GT(first.stamp_sec, 1700000000) << "the stamp is wall-clock time";
  EXPECT_EQ(first.frame_id, "");
  ASSERT_EQ(first.role_names, std::vector<std::string>{"shooter"});
  EXPECT_EQ(first.role_layouts, std::vector<std::string>{first.state_layout});
  EXPECT_GT(first.epsilon, 0.0);

  ASSERT_EQ(test::run({bin("sim_agent"), "--domain", "140", "--count", "2", "--episodes", "40", "--seed", "3"}, dir / "agent.out"), 0)
      << test::read_file(dir / "agent.out");
  EXPECT_TRUE(wait_until([&] { return echo.latest().learn_episodes >= 40; }, 20s))
      << "learn_episodes " << echo.latest().learn_episodes << "\n" << server.output();
  const Echoed learned = echo.latest();
  EXPECT_GT(learned.updates, 0u);
  EXPECT_EQ(learned.role_learn_episodes, learned.learn_episodes);
  EXPECT_GT(learned.samples, first.samples);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(Ros2Status, Ros2DomainPutsTheTopicOnTheRobotsDomain) {
  const auto dir = temp_dir("ros2-status-domain");
  Process server({bin("qserver"), "--domain", "142", "--ros2-domain", "141", "--store", (dir / "vbrl.sqlite").string()}, dir / "qserver.out");
  dds::Participant robots(141, std::nullopt), vbrl(142, std::nullopt);
  StatusEcho on_robots(robots), on_vbrl(vbrl);
  VbrlStatus vbrl_status(vbrl);
  ASSERT_TRUE(wait_until([&] { return on_robots.latest().samples > 0; }, 20s)) << "no /vbrl/status on domain 141\n" << server.output();
  ASSERT_TRUE(wait_until([&] { return vbrl_status.latest().has_value(); }, 20s)) << "no vbrl/status on domain 142";
  EXPECT_EQ(on_robots.latest().server_id, vbrl_status.latest()->server_id);
  std::this_thread::sleep_for(1500ms);  // a status every checkpoint period (1 s): one would have come by now
  EXPECT_EQ(on_vbrl.latest().samples, 0) << "/vbrl/status on qserver's --domain too";
  EXPECT_EQ(server.stop(), 0) << server.output();
}

}  // namespace
}  // namespace vbrl
