// sim_agent: K simulated robots learning (or being evaluated) against a running qserver.
// Learning starts come from the server's curriculum; with --eval the server answers
// greedy actions, learns nothing, and starts are drawn from --seed at --difficulty.
// With --keeper LEVEL every robot plays against a scripted goalkeeper on its goal line.
// With --field keeper each field holds a shooter and a learning goalkeeper, each an agent of its
// own role, stepped primitive by primitive (keeper_field.h).
// With --json the last line of stdout is one JSON object (episodes, goals, success_rate,
// mean_primitives, misdetection_ratio, ...). With --progress, a progress line on stderr
// (common/progress_line.h: episodes done of --episodes, rate, time left, goals): rewritten in
// place on a terminal, else a plain line every --progress seconds when something changed.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <iostream>
#include <optional>

#include "common/cli_checks.h"
#include "common/role_name.h"
#include "common/progress_line.h"
#include "common/config_file.h"
#include "robot_agent/sim/keeper_field.h"
#include "robot_agent/sim/keeper_script.h"
#include "robot_agent/sim/sim_fleet.h"

namespace {
std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop = true; }

// --field keeper: the keeper fields' run and its summary.
int run_keeper_field(const vbrl::FleetOptions& f, const std::string& keeper_role, bool json) {
  if (f.robot.vision != vbrl::VisionMode::kGeometric || f.robot.noise > 0 || !f.trace_path.empty() || !f.role.empty() ||
      f.states != "auto" || f.robot.keeper) {
    spdlog::error("sim_agent: --field keeper takes neither --vision render, --noise, --trace, --role, --states nor --keeper "
                  "(the field's robots are geometric and noise-free, in their roles' layouts, and its keeper learns)");
    return 2;
  }
  vbrl::KeeperFieldOptions o;
  o.domain = f.domain;
  o.fields = f.count;
  o.episodes = f.episodes;
  o.seed = f.seed;
  o.eval = f.eval;
  o.difficulty = f.difficulty;
  o.connect_timeout_s = f.connect_timeout_s;
  o.id_prefix = f.id_prefix;
  o.server_id = f.server_id;
  o.keeper_role = keeper_role;
  o.robot = f.robot;
  try {
    const vbrl::KeeperFieldSummary s = vbrl::run_keeper_fields(o, g_stop);
    const nlohmann::json j = s.to_json(o);
    if (json) std::cout << j.dump() << std::endl;
    else std::cout << "episodes " << s.outcomes.episodes << " goals " << s.outcomes.goals << " keeper saves " << s.keeper_saves << " wall " << s.wall_s << " s" << std::endl;
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("sim_agent: {}", e.what());
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
  vbrl::FleetOptions o;
  std::string vision = "geometric";
  bool json = false;
  double progress_period_s = 0;  // 0: no progress line
  CLI::App app{"sim_agent: simulated vbrl robots (Asada et al. shooting task) driven by qserver over DDS"};
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--count", o.count, "robots in this process")->check(CLI::Range(1, 4096));
  app.add_option("--episodes", o.episodes, "episodes to run, in total over all robots")->check(CLI::PositiveNumber);
  app.add_option("--seed", o.seed, "seed of evaluation starts and vision noise");
  app.add_option("--vision", vision, "render (OpenCV image + colour segmentation) or geometric (analytic projection)")
      ->check(CLI::IsMember({"render", "geometric"}));
  app.add_option("--noise", o.robot.noise, "per-frame probability of a vision disturbance")->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_flag("--eval", o.eval, "evaluate the greedy policy: no learning, seeded starts at --difficulty");
  app.add_option("--difficulty", o.difficulty, "start difficulty d of evaluation starts (docs/EVALUATION.md)")->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  app.add_option("--repeat-cap", o.robot.repeat_cap, "most primitives one action may repeat")->check(CLI::Range(1, 1800));
  app.add_option("--trace", o.trace_path, "write every primitive (poses, actions, states) to this CSV file");
  app.add_option("--states", o.states, "state layout: auto (ask the server), paper, rich or a key=value spec");
  app.add_option("--role", o.role, "the server's role to learn in (qserver --role), e.g. keeper (default: its first, the shooter)")
      ->check([](const std::string& r) { return r.empty() || vbrl::valid_role_name(r) ? "" : "1 to 31 of a-z, 0-9, _, starting with a letter"; });
  app.add_option("--server", o.server_id, "the qserver to attach to, by the server_id of its status (default: the first heard)");
  app.add_option("--id-prefix", o.id_prefix, "agent id prefix: ids are <prefix>-<random>-<k> (default sim-<host>-<pid>)");
  app.add_option("--connect-timeout", o.connect_timeout_s, "seconds to wait for qserver")->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber);
  bool single = false;
  app.add_flag("--single", single, "send each report as its own sample on vbrl/state, not batched on vbrl/state_batch");
  app.add_option("--batch-split", o.batch_split,
                 "batches a round of the fleet is cut into: 2 sends the first half while the second is simulated")
      ->check(CLI::Range(1, 64));
  app.add_flag("--json", json, "print the summary as one JSON object on the last line");
  app.add_option("--progress", progress_period_s,
                 "show a progress line on stderr; seconds between its lines when stderr is not a terminal (default: none)")
      ->check(vbrl::cli::FiniteNumber)
      ->check(CLI::PositiveNumber);
  std::string scripted_keeper;  // empty: none
  app.add_option("--keeper", scripted_keeper,
                 "a scripted keeper on every robot's goal line (keeper_script.h): still, or following the ball at this fraction "
                 "of the top speed (0.25, 0.5, 1)")
      ->check([](const std::string& v) { return vbrl::parse_keeper_level(v) ? "" : "still or a fraction in (0, 1]"; });
  std::string field = "shooter", keeper_role = "keeper";
  app.add_option("--field", field, "shooter: robots alone on their fields; keeper: a shooter and a learning keeper per field")
      ->check(CLI::IsMember({"shooter", "keeper"}));
  app.add_option("--keeper-role", keeper_role, "with --field keeper: the server's role the keepers learn in")
      ->check([](const std::string& r) { return vbrl::valid_role_name(r) ? "" : "1 to 31 of a-z, 0-9, _, starting with a letter"; });
  vbrl::config::add_config_file(app, "sim_agent");
  CLI11_PARSE(app, argc, argv);
  if (vbrl::config::announce(app, "sim_agent", vbrl::config::effective_options(app), vbrl::config::AnnounceTo::kStderr)) return 0;
  o.robot.vision = vbrl::vision_mode(vision);
  o.batch = !single;
  if (!scripted_keeper.empty()) o.robot.keeper = vbrl::parse_keeper_level(scripted_keeper);

  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  if (field == "keeper") return run_keeper_field(o, keeper_role, json);
  try {
    std::optional<vbrl::ProgressLine> progress;
    const auto goals_of = [](const vbrl::FleetSummary& so_far) { return "goals " + std::to_string(so_far.outcomes.goals); };
    if (progress_period_s > 0) {
      vbrl::ProgressOptions p;
      p.what = o.eval ? "evaluation episodes" : "episodes";
      if (o.eval) p.what += " at d = " + fmt::format("{}", o.difficulty);
      p.total = double(o.episodes);
      p.period_s = progress_period_s;
      progress.emplace(p);
      o.on_progress = [&](const vbrl::FleetSummary& so_far) { progress->update(double(so_far.outcomes.episodes), goals_of(so_far)); };
    }
    const vbrl::FleetSummary s = vbrl::run_fleet(o, g_stop);
    if (progress) progress->finish(double(s.outcomes.episodes), goals_of(s));
    const nlohmann::json j = s.to_json(o);
    if (json) {
      std::cout << j.dump() << std::endl;
    } else {
      std::cout << "episodes " << s.outcomes.episodes << " goals " << s.outcomes.goals << " success " << j["success_rate"].get<double>() * 100.0
                << "% mean primitives " << j["mean_primitives"].get<double>() << " misdetection "
                << j["misdetection_ratio"].get<double>() * 100.0 << "% wall " << s.wall_s << " s ("
                << j["exchanges_per_s"].get<double>() << " exchanges/s)" << std::endl;
    }
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("sim_agent: {}", e.what());
    return 1;
  }
}
