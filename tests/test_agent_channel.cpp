// test_agent_channel.cpp: the agent process's DDS side (agent_channel.h) against real DDS
// participants on their own domains (209 to 212: one per test, as ctest may run them at once): it
// finds a server or says which domain had none, takes actions and missions only from the server it
// attached to (others are counted and dropped), and disposes its report when it leaves.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include "robot_agent/link/agent_channel.h"
#include "common/wire_string.h"
#include "robot_agent/link/agent_link.h"
#include "robot_agent/link/server_layout.h"
#include "tests/server_peer.h"
#include "tests/wait_until.h"

namespace vbrl {
namespace {

using namespace std::chrono_literals;
using test::ServerPeer;
using test::wait_until;

constexpr int kDomain = 209;
constexpr int kEmptyDomain = 210;  // no server ever runs here

struct Taken {
  std::vector<vbrl_msg_ActionCommand> actions;
  std::vector<vbrl_msg_Mission> missions;
};

// Takes from `channel` until `done` holds or 5 s pass.
template <typename Done>
bool take_until(AgentChannel& channel, Taken& taken, Done&& done) {
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    channel.wait(20ms);
    channel.take([&](const vbrl_msg_ActionCommand& a) { taken.actions.push_back(a); },
                 [&](const vbrl_msg_Mission& m) { taken.missions.push_back(m); });
  }
  return true;
}

TEST(AgentChannel, ConnectNamesTheDomainWithoutAServer) {
  AgentChannel channel(kEmptyDomain);
  try {
    channel.connect(300ms, false);
    FAIL() << "connect found a server on an empty domain";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("domain 210"), std::string::npos) << e.what();
  }
}

TEST(AgentChannel, TakesActionsAndMissionsOnlyFromTheAttachedServer) {
  AgentChannel channel(kDomain);
  ServerPeer server(kDomain, channel.reply_partition());
  ServerPeer impostor(kDomain, channel.reply_partition());  // writes actions and missions, publishes no status
  server.announce("qserver-test-1");
  const AttachedServer found = attach_to_server("auto", "", channel.participant(), 5s);
  EXPECT_EQ(found.server_id, "qserver-test-1");
  channel.attach(found.participant, found.server_id, found.layout.code(), false);
  channel.connect(5s, true);
  ASSERT_TRUE(wait_until([&] { return server.actions.matched() >= 1 && impostor.actions.matched() >= 1; }));
  ASSERT_TRUE(wait_until([&] { return server.missions.matched() >= 1 && impostor.missions.matched() >= 1; }));

  impostor.act("robot-1", 1, 0, 8);
  vbrl_msg_Mission fake{};  // a start inside the field, as a server draws them
  to_wire(fake.agent_id, "robot-1");
  fake.episode = 1;
  fake.robot_x = 100;
  fake.robot_y = 60;
  fake.robot_heading_deg = 90;
  fake.ball_x = 100;
  fake.ball_y = 100;
  impostor.missions.write(fake);
  ASSERT_TRUE(wait_until([&] {
    Taken ignored;
    channel.take([&](const vbrl_msg_ActionCommand& a) { ignored.actions.push_back(a); },
                 [&](const vbrl_msg_Mission& m) { ignored.missions.push_back(m); });
    EXPECT_TRUE(ignored.actions.empty() && ignored.missions.empty()) << "the impostor's sample was passed on";
    return channel.foreign() >= 2;
  })) << "the impostor's samples never arrived";

  server.act("robot-1", 1, 0, 3);
  vbrl_msg_Mission real = fake;
  real.ball_x = 110;
  server.missions.write(real);
  Taken taken;
  ASSERT_TRUE(take_until(channel, taken, [&] { return taken.actions.size() + taken.missions.size() >= 2; }));
  ASSERT_EQ(taken.actions.size(), 1u);
  EXPECT_EQ(taken.actions[0].action, 3);
  ASSERT_EQ(taken.missions.size(), 1u);
  EXPECT_EQ(taken.missions[0].ball_x, 110);
  EXPECT_EQ(channel.foreign(), 2u);
}

TEST(AgentChannel, TakesNothingBeforeItIsAttached) {
  AgentChannel channel(211);
  ServerPeer server(211, channel.reply_partition());
  ASSERT_TRUE(wait_until([&] { return server.actions.matched() >= 1; }));
  server.act("robot-1", 1, 0, 3);
  Taken taken;
  EXPECT_TRUE(take_until(channel, taken, [&] { return channel.foreign() >= 1; }));
  EXPECT_TRUE(taken.actions.empty());
}

TEST(AgentChannel, ReportsReachTheServerAndLeavingDisposesThem) {
  AgentChannel channel(212);
  ServerPeer server(212, channel.reply_partition());
  channel.connect(5s, false);
  AgentLink link(agent_link_config("robot-7", StateLayout::paper(), AgentMode::kEval, channel.reply_partition()));
  channel.send(link.open(1, 12));
  channel.flush();
  std::vector<vbrl_msg_StateReport> reports;
  ASSERT_TRUE(server.wait_reports(reports, 1));
  EXPECT_EQ(from_wire(reports[0].agent_id), "robot-7");
  EXPECT_EQ(from_wire(reports[0].reply_partition), channel.reply_partition());
  EXPECT_EQ(reports[0].state, 12);

  channel.leave(link.last_report(), link.last_request(), false);
  channel.flush();
  bool disposed = false;
  EXPECT_TRUE(wait_until([&] {
    server.states.take_each_with_info([&](const vbrl_msg_StateReport*, const vbrl_msg_StateReport& key, const dds_sample_info_t& info) {
      disposed = disposed || (info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED && from_wire(key.agent_id) == "robot-7");
    });
    return disposed;
  })) << "the server never saw robot-7's report disposed";
}

}  // namespace
}  // namespace vbrl
