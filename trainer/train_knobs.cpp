// train_knobs: the [train] section of a vbrl config file (common/config_file.h) checked and
// written as VBRL_<KEY>=value lines (the main job's knobs, deploy/train.sh), one per key the
// file sets; train.sh takes each line whose variable the environment does not set already.
// The options here are the knobs' names, types and ranges: train.sh keeps their defaults.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <iostream>

#include "common/config_file.h"
#include "server/preset.h"

int main(int argc, char** argv) {
  const auto count = CLI::Range(std::int64_t{1}, std::int64_t{1} << 40);
  const auto budget = CLI::Range(std::int64_t{0}, std::int64_t{1} << 40);
  int domain = 42, procs = 1, robots = 32;
  std::uint64_t seed = 1;
  std::int64_t episodes = 45000, eval_episodes = 500, search_tries = 0, search_starts = 0, search_primitives = 0;
  std::string vision = "geometric", preset = "rich-far";
  CLI::App app{"train_knobs: deploy/train.sh's [train] section of a config file as VBRL_* lines"};
  app.add_option("--domain", domain, "DDS domain id of the job's processes")->check(CLI::Range(0, 232));
  app.add_option("--seed", seed, "seed of the server and (times 100, plus i) of agent process i");
  app.add_option("--procs", procs, "sim_agent processes")->check(CLI::Range(1, 1024));
  app.add_option("--robots", robots, "simulated robots in each sim_agent process")->check(CLI::Range(1, 4096));
  app.add_option("--episodes", episodes, "learning episodes in all, shared between the processes (default: rich-far's 45000, the other presets' 15000)")->check(count);
  app.add_option("--eval-episodes", eval_episodes, "evaluation starts at each difficulty")->check(count);
  app.add_option("--vision", vision, "geometric or render")->check(CLI::IsMember({"geometric", "render"}));
  app.add_option("--preset", preset, "qserver --preset")->check(CLI::IsMember(vbrl::preset_names()));
  app.add_option("--search-tries", search_tries, "the policy search's candidate changes (0 skips the search)")->check(budget);
  app.add_option("--search-starts", search_starts, "the policy search's training starts at d = 1")->check(count);
  app.add_option("--search-primitives", search_primitives, "the policy search's work budget, primitives (0: none)")->check(budget);
  vbrl::config::add_config_file(app, "train");
  CLI11_PARSE(app, argc, argv);
  const nlohmann::json effective = vbrl::config::effective_options(app);
  for (const std::string& key : vbrl::config::keys_from_file(app)) {
    std::string name = "VBRL_" + key;
    std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return c == '-' ? '_' : std::toupper(c); });
    const nlohmann::json& value = effective.at(key);
    std::cout << name << "=" << (value.is_string() ? value.get<std::string>() : value.dump()) << "\n";
  }
  return 0;
}
