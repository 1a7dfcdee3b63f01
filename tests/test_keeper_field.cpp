// test_keeper_field.cpp: a shooter and a learning goalkeeper co-learning on one qserver through
// real processes over Cyclone DDS (loopback-only default configuration, domains 51 and 52):
// `sim_agent --field keeper` drives fields of both robots (robot_agent/sim/keeper_field.h), the
// server learns both roles, each in its own table; greedy episodes change neither; a keeper
// role the server lacks, or one in a shooter's layout, is refused with a clear error.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "tests/process.h"

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr int kDomain = 51;
constexpr int kShooterLayoutDomain = 52;

std::vector<std::string> server_args(int domain, const fs::path& store, const std::string& keeper_layout) {
  return {bin("qserver"), "--domain", std::to_string(domain), "--store", store.string(), "--seed", "1",
          "--states", "bearing=6,walls=1,keeper=1", "--role", "keeper:" + keeper_layout};
}

nlohmann::json field_agent(const fs::path& dir, const std::string& name, std::vector<std::string> extra) {
  std::vector<std::string> args = {bin("sim_agent"), "--domain", std::to_string(kDomain), "--field", "keeper", "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const fs::path out = dir / (name + ".out");
  EXPECT_EQ(run(args, out, 300s), 0) << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false);
}

nlohmann::json roles(const fs::path& dir) {
  const fs::path out = dir / "qctl.out";
  EXPECT_EQ(run({bin("qctl"), "--domain", std::to_string(kDomain), "--json", "status"}, out, 30s), 0) << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false)["roles"];
}

TEST(KeeperField, AShooterAndAKeeperLearnTheirOwnTablesOnOneServer) {
  const fs::path dir = temp_dir("keeper-field");
  Process server(server_args(kDomain, dir / "vbrl.sqlite", "goalie"), dir / "qserver.out");
  const nlohmann::json empty = roles(dir);
  const nlohmann::json learned = field_agent(dir, "learn", {"--count", "2", "--episodes", "60", "--seed", "1"});
  EXPECT_EQ(learned.value("episodes", 0), 60) << learned.dump();
  EXPECT_EQ(learned.value("keeper_states", ""), "goalie");
  EXPECT_EQ(learned.value("states", ""), "positions=3,orientations=3,touching=0,relative=0,bearing=6,walls=1,keeper=1");
  EXPECT_GT(learned.value("keeper_exchanges", 0), 60);  // the keeper decided within episodes, not only at their ends
  EXPECT_EQ(learned.value("bad_actions", -1), 0);
  EXPECT_EQ(learned.value("goals", 0) + learned.value("keeper_saves", 0), 60);

  const nlohmann::json after = roles(dir);
  for (const char* role : {"shooter", "keeper"}) {
    EXPECT_EQ(after[role]["learn_episodes"], 60) << role << " " << after.dump();
    EXPECT_NE(after[role]["table_hash"], empty[role]["table_hash"]) << role;  // both tables grew
  }

  // Greedy fields: episodes answered, nothing learned in either table.
  const nlohmann::json greedy = field_agent(dir, "eval", {"--eval", "--episodes", "20", "--difficulty", "0.3", "--seed", "7"});
  EXPECT_EQ(greedy.value("episodes", 0), 20) << greedy.dump();
  const nlohmann::json evaluated = roles(dir);
  for (const char* role : {"shooter", "keeper"}) {
    EXPECT_EQ(evaluated[role]["table_hash"], after[role]["table_hash"]) << role;
    EXPECT_EQ(evaluated[role]["learn_episodes"], 60) << role;
  }

  // A keeper role the server does not have.
  const fs::path goalie = dir / "goalie.out";
  EXPECT_NE(run({bin("sim_agent"), "--domain", std::to_string(kDomain), "--field", "keeper", "--keeper-role", "goalie", "--episodes", "1",
                 "--connect-timeout", "5"},
                goalie, 60s),
            0);
  EXPECT_NE(read_file(goalie).find("has no role 'goalie'"), std::string::npos) << read_file(goalie);
  EXPECT_EQ(roles(dir)["keeper"]["table_hash"], after["keeper"]["table_hash"]);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

TEST(KeeperField, AKeeperRoleInAShootersLayoutIsRefused) {
  const fs::path dir = temp_dir("keeper-field-layout");
  Process server(server_args(kShooterLayoutDomain, dir / "vbrl.sqlite", "rich"), dir / "qserver.out");
  const fs::path out = dir / "agent.out";
  EXPECT_NE(run({bin("sim_agent"), "--domain", std::to_string(kShooterLayoutDomain), "--field", "keeper", "--episodes", "1",
                 "--connect-timeout", "10"},
                out, 60s),
            0);
  EXPECT_NE(read_file(out).find("not a keeper's"), std::string::npos) << read_file(out);
  EXPECT_EQ(server.stop(), 0) << server.output();
}

}  // namespace
}  // namespace vbrl::test
