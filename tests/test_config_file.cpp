// test_config_file: the one config file (common/config_file.h) and the settings a resumed store
// keeps (server/kept_settings.h). In process: a CLI11 App fed from real TOML files (values reach
// the options, flags win, bad keys, types and values are refused naming them). With the real
// binaries: the shipped deploy/vbrl.toml parses for every section, a sim_agent takes its section
// against a real qserver, and a real qserver refuses to resume its store with a differing
// setting unless that setting is marked as an override. DDS domains 125-126.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/cli_checks.h"
#include "common/config_file.h"
#include "process.h"
#include "server/store.h"

namespace vbrl::test {
namespace {

constexpr int kServerDomain = 125;
constexpr int kAgentDomain = 126;

std::filesystem::path write_toml(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

// A small program's options, as the vbrl binaries declare theirs.
struct Options {
  double gamma = 0.8;
  int count = 1;
  std::uint64_t seed = 1;
  bool eval = false;
  bool sarsa = false;
  std::string vision = "geometric";
  CLI::App app{"test"};
  Options() {
    app.add_option("--gamma", gamma, "discount")->check(cli::FiniteNumber)->check(CLI::Range(0.0, 0.9999999));
    app.add_option("--count", count, "robots")->check(CLI::Range(1, 4096));
    app.add_option("--seed", seed, "seed");
    app.add_flag("--eval", eval, "evaluate");
    app.add_option("--sarsa", sarsa, "SARSA (true|false)");
    app.add_option("--vision", vision, "vision")->check(CLI::IsMember({"render", "geometric"}));
    config::add_config_file(app, "sim_agent");
  }
  // Parses argv; "" when it parsed, else CLI11's error message.
  std::string parse(std::vector<std::string> args) {
    args.insert(args.begin(), "test");
    std::vector<const char*> argv;
    for (const auto& a : args) argv.push_back(a.c_str());
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
      return "";
    } catch (const CLI::ParseError& e) {
      return e.what();
    }
  }
};

TEST(ConfigFile, TheFilesValuesReachTheOptions) {
  const auto dir = temp_dir("config-values");
  const auto file = write_toml(dir, "a.toml",
                               "[qserver]\ngamma = 0.5\n[sim_agent]\ngamma = 0.9\ncount = 7\nseed = 12345678901\neval = true\n"
                               "sarsa = true\nvision = \"render\"\n");
  Options o;
  ASSERT_EQ(o.parse({"--config", file.string()}), "");
  EXPECT_DOUBLE_EQ(o.gamma, 0.9);  // its own section, not [qserver]'s
  EXPECT_EQ(o.count, 7);
  EXPECT_EQ(o.seed, 12345678901u);
  EXPECT_TRUE(o.eval);
  EXPECT_TRUE(o.sarsa);
  EXPECT_EQ(o.vision, "render");
  EXPECT_EQ(config::keys_from_file(o.app), (std::set<std::string>{"gamma", "count", "seed", "eval", "sarsa", "vision"}));
  const nlohmann::json effective = config::effective_options(o.app);
  EXPECT_EQ(effective["count"], 7);
  EXPECT_EQ(effective["vision"], "render");
  EXPECT_EQ(effective["eval"], true);
  EXPECT_EQ(config::source_of(o.app, "count"), "config " + file.string() + " [sim_agent]");
}

TEST(ConfigFile, AFlagOverridesTheFile) {
  const auto dir = temp_dir("config-flag");
  const auto file = write_toml(dir, "a.toml", "[sim_agent]\ngamma = 0.9\ncount = 7\neval = false\n");
  Options o;
  ASSERT_EQ(o.parse({"--config", file.string(), "--count", "3", "--eval"}), "");
  EXPECT_EQ(o.count, 3);
  EXPECT_TRUE(o.eval);
  EXPECT_DOUBLE_EQ(o.gamma, 0.9);
  EXPECT_EQ(config::source_of(o.app, "count"), "the command line");
  EXPECT_EQ(config::source_of(o.app, "seed"), "the default");
}

TEST(ConfigFile, VbrlConfigNamesTheDefaultFile) {
  const auto dir = temp_dir("config-env");
  const auto file = write_toml(dir, "a.toml", "[sim_agent]\ncount = 9\n");
  ::setenv("VBRL_CONFIG", file.c_str(), 1);
  Options o;
  ::setenv("VBRL_CONFIG", (dir / "missing.toml").c_str(), 1);
  Options missing;
  ::unsetenv("VBRL_CONFIG");
  ASSERT_EQ(o.parse({}), "");
  EXPECT_EQ(o.count, 9);
  EXPECT_NE(missing.parse({}).find("missing.toml"), std::string::npos);  // named, and not silently skipped
}

// Each bad file is refused; the message names the file, the section, the key and the value.
TEST(ConfigFile, BadKeysTypesAndValuesAreRefusedNamingThem) {
  const auto dir = temp_dir("config-bad");
  struct Case {
    std::string toml;
    std::vector<std::string> named;
  };
  const std::vector<Case> cases = {
      {"[sim_agent]\ngama = 0.5\n", {"[sim_agent]", "unknown key 'gama'", "allowed: gamma, count"}},
      {"[sim_agent]\ngamma = \"high\"\n", {"[sim_agent] gamma = 'high'", "wrong type", "a number"}},
      {"[sim_agent]\ncount = 2.5\n", {"count = 2.5", "wrong type", "an integer"}},
      {"[sim_agent]\nseed = -3\n", {"seed = -3", "a non-negative integer"}},
      {"[sim_agent]\neval = 1\n", {"eval = 1", "a boolean"}},
      {"[sim_agent]\ngamma = nan\n", {"gamma = nan", "'nan' is not a finite number"}},
      {"[sim_agent]\ngamma = -inf\n", {"gamma = -inf", "'-inf' is not a finite number"}},
      {"[sim_agent]\ngamma = 1.5\n", {"gamma = 1.5", "not in range", "allowed: FLOAT"}},
      {"[sim_agent]\ncount = 0\n", {"count = 0", "not in range"}},
      {"[sim_agent]\nvision = \"sonar\"\n", {"vision = 'sonar'", "{render,geometric}"}},
      {"[sim_agnet]\ncount = 2\n", {"unknown section [sim_agnet]", "known sections: qserver"}},
      {"count = 2\n", {"key 'count' outside a section"}},
      {"[sim_agent]\ncount = \n", {":2:", "not TOML"}},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto file = write_toml(dir, "bad" + std::to_string(i) + ".toml", cases[i].toml);
    Options o;
    const std::string error = o.parse({"--config", file.string()});
    EXPECT_NE(error.find(file.string()), std::string::npos) << cases[i].toml << " -> " << error;
    for (const std::string& part : cases[i].named) EXPECT_NE(error.find(part), std::string::npos) << cases[i].toml << " -> " << error;
  }
}

// The JSON document --print-config prints after any log lines.
nlohmann::json printed_config(const std::filesystem::path& out) {
  const std::string text = read_file(out);
  const auto start = text.rfind("\n{") == std::string::npos ? 0 : text.rfind("\n{") + 1;
  return nlohmann::json::parse(text.substr(start));
}

// The keys deploy/vbrl.toml names in [section], set or commented out ("# key = value").
std::set<std::string> shipped_keys(const std::string& text, const std::string& section) {
  std::set<std::string> keys;
  std::istringstream in(text);
  std::string line, current;
  const std::regex header(R"(^\[([a-z_]+)\].*)"), key(R"(^#? ?([a-z][a-z0-9-]*) += .*)");
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_match(line, m, header)) current = m[1];
    else if (current == section && std::regex_match(line, m, key)) keys.insert(m[1]);
  }
  return keys;
}

// Every option the program would take from the file is listed in the shipped file's section.
void expect_every_key_shipped(const nlohmann::json& printed, const std::string& text, const std::string& section) {
  const std::set<std::string> listed = shipped_keys(text, section);
  for (const auto& [key, value] : printed.items()) EXPECT_TRUE(listed.contains(key)) << "[" << section << "] lacks " << key;
}

TEST(ConfigFile, TheShippedConfigParsesForEverySection) {
  const auto dir = temp_dir("config-shipped");
  const std::string shipped = std::string(VBRL_SOURCE_DIR) + "/deploy/vbrl.toml";
  ASSERT_EQ(run({bin("qserver"), "--config", shipped, "--store", (dir / "s.sqlite").string(), "--print-config"}, dir / "q.out"), 0)
      << read_file(dir / "q.out");
  const nlohmann::json q = printed_config(dir / "q.out");
  EXPECT_EQ(q["preset"], "beyond");
  EXPECT_EQ(q["episode-log-rows"], 2000000);
  EXPECT_EQ(q["lambda"], 0.8);  // commented out in the file: the preset's
  EXPECT_FALSE(std::filesystem::exists(dir / "s.sqlite"));  // printing creates no store
  const std::string text = read_file(shipped);
  expect_every_key_shipped(q, text, "qserver");
  ASSERT_EQ(run({bin("sim_agent"), "--config", shipped, "--print-config"}, dir / "s.out"), 0) << read_file(dir / "s.out");
  EXPECT_EQ(printed_config(dir / "s.out")["connect-timeout"], 20.0);
  expect_every_key_shipped(printed_config(dir / "s.out"), text, "sim_agent");
  ASSERT_EQ(run({bin("real_agent"), "--config", shipped, "--camera", "x", "--motors", "y", "--print-config"}, dir / "r.out"), 0)
      << read_file(dir / "r.out");
  EXPECT_EQ(printed_config(dir / "r.out")["frame-timeout"], 0.09);
  expect_every_key_shipped(printed_config(dir / "r.out"), text, "real_agent");
  for (const char* knob : {"domain", "seed", "procs", "robots", "episodes", "eval-episodes", "vision", "preset", "search-tries",
                           "search-starts", "search-primitives"}) {
    EXPECT_TRUE(shipped_keys(text, "train").contains(knob)) << "[train] lacks " << knob;
  }
  ASSERT_EQ(run({bin("train_knobs"), "--config", shipped}, dir / "t.out"), 0) << read_file(dir / "t.out");
  const std::string knobs = read_file(dir / "t.out");
  for (const char* line : {"VBRL_EVAL_EPISODES=500\n", "VBRL_PRESET=rich-far-wary\n", "VBRL_DOMAIN=42\n"}) {
    EXPECT_NE(knobs.find(line), std::string::npos) << knobs;
  }
  EXPECT_EQ(knobs.find("VBRL_EPISODES="), std::string::npos) << knobs;  // commented out: train.sh's per-preset default
  write_toml(dir, "bad-train.toml", "[train]\nrobots = 0\n");
  EXPECT_NE(run({bin("train_knobs"), "--config", (dir / "bad-train.toml").string()}, dir / "bt.out"), 0);
  EXPECT_NE(read_file(dir / "bt.out").find("robots = 0"), std::string::npos) << read_file(dir / "bt.out");
}

TEST(ConfigFile, ASimAgentTakesItsSectionAgainstARealServer) {
  const auto dir = temp_dir("config-agent");
  const auto file = write_toml(dir, "a.toml",
                               "[qserver]\ndomain = " + std::to_string(kAgentDomain) + "\nprogress = 1.0\n[sim_agent]\ndomain = " +
                                   std::to_string(kAgentDomain) + "\ncount = 2\nepisodes = 6\njson = true\n");
  Process server({bin("qserver"), "--config", file.string(), "--store", (dir / "s.sqlite").string()}, dir / "qserver.out");
  ASSERT_EQ(run({bin("sim_agent"), "--config", file.string(), "--seed", "5"}, dir / "agent.out", std::chrono::seconds(120)), 0)
      << read_file(dir / "agent.out");
  const nlohmann::json summary = last_json_line(dir / "agent.out");
  EXPECT_EQ(summary["episodes"], 6);
  EXPECT_NE(read_file(dir / "agent.out").find("sim_agent: effective config {"), std::string::npos);
  EXPECT_EQ(server.stop(), 0);
  EXPECT_NE(server.output().find("\"domain\":" + std::to_string(kAgentDomain)), std::string::npos);
}

// A qserver on the store until it listens, then stopped; its output.
std::string serve_once(const std::filesystem::path& dir, const std::string& name, std::vector<std::string> args) {
  args.insert(args.begin(), {bin("qserver"), "--domain", std::to_string(kServerDomain), "--store", (dir / "s.sqlite").string()});
  Process server(args, dir / (name + ".out"));
  for (int i = 0; i < 500 && server.output().find("listening on DDS domain") == std::string::npos; ++i) {
    if (server.output().find("[error]") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const bool listening = server.output().find("listening on DDS domain") != std::string::npos;
  const int code = listening ? server.stop() : server.wait(std::chrono::seconds(20));
  return "exit " + std::to_string(code) + "\n" + server.output();
}

nlohmann::json stored_settings(const std::filesystem::path& dir) {
  return Store((dir / "s.sqlite").string(), Store::Mode::kReadOnly).settings().value_or(nlohmann::json());
}

TEST(KeptSettings, AResumedStoreRefusesADifferingSettingUnlessOverridden) {
  const auto dir = temp_dir("config-resume");
  ASSERT_NE(serve_once(dir, "first", {"--preset", "paper"}).find("exit 0"), std::string::npos);
  EXPECT_EQ(stored_settings(dir)["preset"], "paper");
  EXPECT_EQ(stored_settings(dir)["alpha-visits"], 0.0);

  // No flags: the store's settings, not the default preset (beyond).
  const std::string plain = serve_once(dir, "plain", {});
  EXPECT_NE(plain.find("exit 0"), std::string::npos) << plain;
  EXPECT_NE(plain.find("\"preset\":\"paper\""), std::string::npos) << plain;
  EXPECT_EQ(stored_settings(dir)["alpha-visits"], 0.0);

  // The same value given again is no difference.
  EXPECT_NE(serve_once(dir, "same", {"--alpha", "0.25", "--preset", "paper"}).find("exit 0"), std::string::npos);

  // A differing flag, and a differing config file value: refused, naming key, stored and given.
  const std::string refused = serve_once(dir, "refused", {"--alpha", "0.3"});
  EXPECT_NE(refused.find("exit 2"), std::string::npos) << refused;
  EXPECT_NE(refused.find("learned with alpha = 0.25; alpha = 0.3 from the command line differs"), std::string::npos) << refused;
  EXPECT_NE(refused.find("--override alpha"), std::string::npos) << refused;
  const auto file = write_toml(dir, "g.toml", "[qserver]\ngamma = 0.9\n");
  const std::string from_file = serve_once(dir, "refused-file", {"--config", file.string()});
  EXPECT_NE(from_file.find("exit 2"), std::string::npos) << from_file;
  EXPECT_NE(from_file.find("gamma = 0.8; gamma = 0.9 from config " + file.string() + " [qserver] differs"), std::string::npos)
      << from_file;
  EXPECT_EQ(stored_settings(dir)["alpha"], 0.25);  // a refused start changes nothing

  // Marked as an override: accepted, logged, and kept from then on.
  const std::string overridden = serve_once(dir, "overridden", {"--alpha", "0.3", "--override", "alpha"});
  EXPECT_NE(overridden.find("exit 0"), std::string::npos) << overridden;
  EXPECT_NE(overridden.find("override of the store's setting alpha: stored 0.25, now 0.3"), std::string::npos) << overridden;
  EXPECT_EQ(stored_settings(dir)["alpha"], 0.3);
  EXPECT_EQ(stored_settings(dir)["preset"], "paper");
  const std::string all = serve_once(dir, "all", {"--config", file.string(), "--override-all", "--preset", "paper"});
  EXPECT_NE(all.find("exit 0"), std::string::npos) << all;
  EXPECT_EQ(stored_settings(dir)["gamma"], 0.9);
  EXPECT_EQ(stored_settings(dir)["alpha"], 0.25);  // --override-all: the flags, the file and the preset say everything

  // An override of a setting that is not kept is refused.
  const std::string not_kept = serve_once(dir, "not-kept", {"--override", "domain"});
  EXPECT_NE(not_kept.find("--override domain: not a learning setting"), std::string::npos) << not_kept;
}

void exec_sql(const std::filesystem::path& store, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(store.c_str(), &db), SQLITE_OK);
  EXPECT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
  sqlite3_close(db);
}

TEST(KeptSettings, AStoreWrittenBeforeSettingsResumesWithTheGivenOnes) {
  const auto dir = temp_dir("config-old-store");
  {
    Store fresh((dir / "s.sqlite").string());
    EXPECT_FALSE(fresh.settings().has_value());
  }
  ASSERT_NE(serve_once(dir, "first", {"--preset", "paper"}).find("exit 0"), std::string::npos);
  exec_sql(dir / "s.sqlite", "DELETE FROM meta WHERE key = 'settings'");  // as a store of an older build
  const std::string resumed = serve_once(dir, "resumed", {"--alpha", "0.3"});
  EXPECT_NE(resumed.find("exit 0"), std::string::npos) << resumed;
  EXPECT_NE(resumed.find("resumed from"), std::string::npos) << resumed;
  EXPECT_EQ(stored_settings(dir)["alpha"], 0.3);  // kept from now on
  EXPECT_NE(serve_once(dir, "refused", {"--alpha", "0.25"}).find("exit 2"), std::string::npos);

  exec_sql(dir / "s.sqlite", "UPDATE meta SET value = '[1, 2' WHERE key = 'settings'");  // damaged
  const std::string damaged = serve_once(dir, "damaged", {});
  EXPECT_NE(damaged.find("exit 1"), std::string::npos) << damaged;
  EXPECT_NE(damaged.find("meta 'settings' is not JSON"), std::string::npos) << damaged;
}

}  // namespace
}  // namespace vbrl::test
