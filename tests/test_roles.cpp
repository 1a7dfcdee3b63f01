// test_roles.cpp: issue 29's roles on one server, through real qserver, sim_agent and qctl
// processes over Cyclone DDS (loopback-only default configuration, a domain of its own): two
// roles learn apart on one server, each in its own layout, table and store section, shown by
// qctl per role and kept across a restart (also one without the role); a report or mission
// request for a role the server does not have, or in another role's layout, is refused and
// counted, and changes no table. The dashboard shows each role with a learning curve of its own.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "common/dds.h"
#include "common/state_layout.h"
#include "common/topics.h"
#include "common/wire_string.h"
#include "server/roles.h"
#include "tests/process.h"

#include <httplib.h>  // after Eigen (server/roles.h): included before it, Eigen's product kernels do not compile

namespace vbrl::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr int kDomain = 41;
constexpr int kDashboardPort = 4471;

// The dashboard's JSON at `path`, once `done` holds of it (null after 20 s).
template <typename F>
nlohmann::json dashboard_json(const std::string& path, F&& done) {
  httplib::Client page("127.0.0.1", kDashboardPort);
  for (int i = 0; i < 100; ++i) {
    const auto res = page.Get(path);
    if (res && res->status == 200) {
      nlohmann::json j = nlohmann::json::parse(res->body, nullptr, false);
      if (done(j)) return j;
    }
    std::this_thread::sleep_for(200ms);
  }
  return nullptr;
}

std::vector<std::string> server_args(const fs::path& store, bool with_keeper) {
  std::vector<std::string> args = {bin("qserver"), "--domain", std::to_string(kDomain), "--store", store.string(), "--seed", "1",
                                   "--progress", "1"};
  if (with_keeper) args.insert(args.end(), {"--role", "keeper:rich"});
  return args;
}

nlohmann::json agent(const fs::path& dir, const std::string& name, std::vector<std::string> extra) {
  std::vector<std::string> args = {bin("sim_agent"), "--domain", std::to_string(kDomain), "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const fs::path out = dir / (name + ".out");
  EXPECT_EQ(run(args, out, 300s), 0) << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false);
}

nlohmann::json qctl(const fs::path& dir, std::vector<std::string> args) {
  std::vector<std::string> argv = {bin("qctl"), "--domain", std::to_string(kDomain), "--json"};
  argv.insert(argv.end(), args.begin(), args.end());
  const fs::path out = dir / "qctl.out";
  EXPECT_EQ(run(argv, out, 30s), 0) << read_file(out);
  return nlohmann::json::parse(last_line(out), nullptr, false);
}

// One report from a participant of the test's own, in `role` and `layout`.
void send_report(const char* role, std::uint32_t layout) {
  dds::Participant p(kDomain);
  dds::Writer<vbrl_msg_StateReport> w(p, topics::kState, topics::control_loop_qos());
  ASSERT_TRUE(dds::wait_for_match(w, 1, 10s));
  vbrl_msg_StateReport m{};
  to_wire(m.agent_id, std::string("stray-") + role);
  m.episode = 1;
  m.state = 3;
  m.state_layout = layout;
  to_wire(m.role, role);
  w.write(m);
  vbrl_msg_MissionRequest r{};
  to_wire(r.agent_id, std::string("stray-") + role);
  r.episode = 2;
  to_wire(r.role, role);
  dds::Writer<vbrl_msg_MissionRequest> missions(p, topics::kMissionRequest, topics::control_loop_qos());
  ASSERT_TRUE(dds::wait_for_match(missions, 1, 10s));
  missions.write(r);
  std::this_thread::sleep_for(500ms);
}

TEST(Roles, NamesAreCheckedAndTheEmptyWireNameIsTheFirstRole) {
  const LearnerConfig base;
  const RoleSpec keeper = parse_role_spec("keeper:rich", base, 1);
  EXPECT_EQ(keeper.config.states.code(), StateLayout::rich().code());
  EXPECT_EQ(keeper.config.seed, base.seed + 1);
  EXPECT_EQ(parse_role_spec("far:rich-far", base, 2).config.states.name(), "positions=3,orientations=3,touching=0,relative=0,bearing=6,walls=1");
  for (const char* bad : {"keeper", "Keeper:paper", "1st:paper", "keeper:nonsense", ":paper", "a-b:paper"}) {
    EXPECT_THROW(parse_role_spec(bad, base, 1), std::invalid_argument) << bad;
  }
  EXPECT_THROW(Roles({}), std::invalid_argument);
  EXPECT_THROW(Roles({{"shooter", base}, {"shooter", base}}), std::invalid_argument);
  EXPECT_THROW(Roles(std::vector<RoleSpec>(Roles::kMaxRoles + 1, RoleSpec{"r", base})), std::invalid_argument);
  Roles roles({{"shooter", base}, keeper});
  EXPECT_EQ(roles.find(""), &roles.first());
  EXPECT_EQ(roles.find("keeper"), &roles.learner(1));
  EXPECT_EQ(roles.find("goalie"), nullptr);
  EXPECT_EQ(roles.index_of("goalie"), -1);
}

TEST(Roles, TwoRolesLearnApartOnOneServerAndKeepTheirTablesAcrossRestarts) {
  const fs::path dir = temp_dir("roles");
  const fs::path store = dir / "vbrl.sqlite";
  nlohmann::json before;
  {
    Process server(server_args(store, true), dir / "qserver1.out");
    const nlohmann::json shooter = agent(dir, "shooter", {"--count", "2", "--episodes", "60", "--seed", "1"});
    const nlohmann::json keeper = agent(dir, "keeper", {"--role", "keeper", "--count", "2", "--episodes", "40", "--seed", "2"});
    EXPECT_EQ(shooter.value("states", ""), "paper");
    EXPECT_EQ(keeper.value("states", ""), "rich");  // --states auto: the keeper role's layout

    before = qctl(dir, {"status"});
    const nlohmann::json& roles = before["roles"];
    ASSERT_TRUE(roles.contains("shooter") && roles.contains("keeper")) << before.dump();
    EXPECT_EQ(roles["shooter"]["learn_episodes"], 60);
    EXPECT_EQ(roles["keeper"]["learn_episodes"], 40);
    EXPECT_EQ(roles["keeper"]["state_layout"], StateLayout::rich().code());
    EXPECT_EQ(before["learn_episodes"], 60);  // the top-level fields are the first role's
    EXPECT_NE(roles["shooter"]["table_hash"], roles["keeper"]["table_hash"]);
    EXPECT_EQ(qctl(dir, {"--role", "keeper", "table"})["layout"], "rich");
    EXPECT_EQ(qctl(dir, {"table"})["layout"], "paper");

    // A role the server does not have, and a keeper report in the shooter's layout.
    send_report("goalie", StateLayout::paper().code());
    send_report("keeper", StateLayout::paper().code());
    const nlohmann::json after = qctl(dir, {"status"});
    EXPECT_EQ(after["rejected"].value("unknown role", 0), 2) << after.dump();  // the report and the mission request
    EXPECT_GE(after["rejected"].value("state layout mismatch", 0), 1) << after.dump();
    EXPECT_EQ(after["roles"]["keeper"]["table_hash"], roles["keeper"]["table_hash"]);
    EXPECT_EQ(after["roles"]["shooter"]["table_hash"], roles["shooter"]["table_hash"]);
    Process dashboard({bin("vbrl_dashboard"), "--domain", std::to_string(kDomain), "--port", std::to_string(kDashboardPort)},
                      dir / "dashboard.out");
    const nlohmann::json snapshot = dashboard_json("/api/snapshot", [](const nlohmann::json& j) { return j.contains("roles") && j["roles"].size() == 2; });
    ASSERT_FALSE(snapshot.is_null()) << read_file(dir / "dashboard.out");
    EXPECT_EQ(snapshot["roles"][1]["name"], "keeper");
    EXPECT_EQ(snapshot["roles"][1]["learn_episodes"], 40);
    EXPECT_EQ(snapshot["roles"][1]["states"], "rich");
    const nlohmann::json grown = dashboard_json("/api/snapshot", [](const nlohmann::json& j) {
      return j.contains("roles") && j["roles"].size() == 2 && !j["roles"][1]["curve"]["tail"].empty();
    });
    ASSERT_FALSE(grown.is_null());
    EXPECT_EQ(grown["roles"][1]["curve"]["tail"].back()[0], 40);  // each snapshot carries the role curve's newest points
    EXPECT_GE(grown["roles"][1]["curve"]["count"], grown["roles"][1]["curve"]["tail"].size());
    const nlohmann::json curve = dashboard_json("/api/curve?role=keeper", [](const nlohmann::json& j) { return !j["points"].empty(); });
    ASSERT_FALSE(curve.is_null());
    EXPECT_EQ(curve["points"].back()[0], 40);  // [episodes, successes, stage, stage success]
    EXPECT_EQ(dashboard_json("/api/curve?role=goalie", [](const nlohmann::json&) { return true; })["error"], "no such role");
    EXPECT_EQ(dashboard.stop(), 0) << dashboard.output();

    EXPECT_NE(run({bin("qctl"), "--domain", std::to_string(kDomain), "--role", "goalie", "table"}, dir / "goalie.out", 30s), 0);
    EXPECT_NE(read_file(dir / "goalie.out").find("no role 'goalie'"), std::string::npos) << read_file(dir / "goalie.out");
    EXPECT_NE(run({bin("sim_agent"), "--domain", std::to_string(kDomain), "--role", "goalie", "--episodes", "1"}, dir / "goalie_agent.out", 60s), 0);
    EXPECT_NE(read_file(dir / "goalie_agent.out").find("has no role 'goalie'"), std::string::npos);
    EXPECT_EQ(server.stop(), 0) << server.output();
  }
  {  // Without the keeper role its section stays in the store, untouched.
    Process server(server_args(store, false), dir / "qserver2.out");
    const nlohmann::json st = qctl(dir, {"status"});
    EXPECT_FALSE(st["roles"].contains("keeper")) << st.dump();
    EXPECT_EQ(st["roles"]["shooter"]["table_hash"], before["roles"]["shooter"]["table_hash"]);
    EXPECT_EQ(server.stop(), 0) << server.output();
  }
  Process server(server_args(store, true), dir / "qserver3.out");
  const nlohmann::json after = qctl(dir, {"status"});
  for (const char* role : {"shooter", "keeper"}) {
    EXPECT_EQ(after["roles"][role]["table_hash"], before["roles"][role]["table_hash"]) << role;
    EXPECT_EQ(after["roles"][role]["learn_episodes"], before["roles"][role]["learn_episodes"]) << role;
    EXPECT_EQ(after["roles"][role]["stage"], before["roles"][role]["stage"]) << role;
  }
  EXPECT_EQ(server.stop(), 0) << server.output();
}

}  // namespace
}  // namespace vbrl::test
