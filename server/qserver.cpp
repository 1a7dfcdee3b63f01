// qserver: the central Q-learning server. Owns the Q table and the curriculum, answers
// every agent's state with an action over DDS, and keeps everything in a SQLite store; it
// resumes from the store when restarted. Checkpoints every --checkpoint-period (1 s), so a
// SIGKILL loses at most that much learning; runs until SIGINT or SIGTERM, then checkpoints.
// Every --progress seconds a progress line (common/progress_line.h): rewritten in place on
// stderr when that is a terminal, else logged, and then only when something changed; with
// --progress-total (the learning episodes the run will see) it also shows the time left, and a
// terminal line ends once that many are counted.
// Reads the [qserver] section of a config file (--config, common/config_file.h); a store it
// resumes keeps the learning settings it was learned with (server/kept_settings.h).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>

#include "common/stop_signals.h"
#include "common/cli_checks.h"
#include "common/progress_line.h"
#include "common/config_file.h"
#include "server/config_overrides.h"
#include "server/roles.h"
#include "server/kept_settings.h"
#include "server/preset.h"
#include "server/server_node.h"

namespace {

// The settings the store at `path` keeps; nullopt for a new store.
std::optional<nlohmann::json> stored_settings(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  return vbrl::Store(path, vbrl::Store::Mode::kReadOnly).settings();
}

// The learning config the settings describe: the preset's, then every kept key set.
vbrl::LearnerConfig config_of(const nlohmann::json& settings, const vbrl::ConfigOverrides& given) {
  vbrl::LearnerConfig config = vbrl::preset_config(settings.at("preset").get<std::string>());
  given.set(config, settings);
  config.states = vbrl::StateLayout::parse(settings.at("states").get<std::string>());
  config.curriculum.kind = settings.at("curriculum").get<std::string>() == "lem" ? vbrl::CurriculumKind::kLem : vbrl::CurriculumKind::kUniform;
  return config;
}

}  // namespace

int main(int argc, char** argv) {
  vbrl::ServerOptions options;
  vbrl::ConfigOverrides given;
  std::string curriculum = "lem";
  std::string preset = "beyond";
  std::string states;
  double progress_total = 0;
  std::string progress_style = "auto";
  using C = vbrl::LearnerConfig;
  CLI::App app{"qserver: vbrl's central Q-learning server (Asada et al. shooting task) over Cyclone DDS"};
  app.add_option("--store", options.store_path, "SQLite store: table, curriculum, episode log (created if missing)");
  app.add_option("--domain", options.domain, "DDS domain id")->check(CLI::Range(0, 232));
  int ros2_domain = -1;
  app.add_option("--ros2-domain", ros2_domain, "DDS domain (the robots' ROS_DOMAIN_ID) of the ROS 2 status topic /vbrl/status (default: --domain)")
      ->check(CLI::Range(0, 232));
  vbrl::add_learning_options(app, given);
  app.add_option("--curriculum", curriculum, "lem (learning from easy missions) or uniform (all starts at d = 1)")
      ->check(CLI::IsMember({"lem", "uniform"}));
  given.add(app, "--seed", &C::seed, "seed of exploration and mission draws");
  app.add_option("--preset", preset,
                 "paper: the paper's one-step Q-learning with constant alpha and plain LEM; beyond: visit-count "
                 "alpha, easy missions replayed, Q(lambda 0.8), the chatter and loop rules (loop decay 0.9; the default); rich: beyond's rules with "
                 "SARSA(lambda 0.95, gamma 0.95) and loop decay 0.98 in states with the dead-reckoned bearing of lost objects and the field's edge "
                 "near ahead or behind (bearing=6,walls=1); rich-optimistic: rich with every Q value starting at 0.3; rich-far: "
                 "rich-optimistic with gamma 0.97; rich-319: rich's learning on the paper's 319 states; rich-far-gate: rich-far with the "
                 "gated memory and state (bearing=6,walls=1,gate=2); rich-far-hold: rich-far-gate whose memory moves a known object only "
                 "once four sightings running agree (bearing=6,walls=1,gate=3). "
                 "Explicit options override the preset.")
      ->check(CLI::IsMember(vbrl::preset_names()));
  app.add_option("--states", states,
                 "state layout (default: the preset's): paper (319), rich, or positions=3|5,orientations=3|5,touching=0|1,relative=0|1,memory=0|1|2,bearing=0..7,walls=0|1,confirm=0|1,gate=0|1|2|3,push=0|1,wary=0|1,keeper=0|1,lines=0|1, or goalie=K "
                 "(walls, confirm, gate and push need bearing; gate replaces confirm; wary needs gate=3; lines not with keeper)");
  app.add_option("--max-reply-partitions", options.max_reply_partitions,
                 "most reply partitions (agent processes) answered at once; one action writer each")
      ->check(CLI::Range(1, 4096));
  app.add_option("--max-agents-per-participant", options.owners.max_agents,
                 "most agent ids one DDS participant (agent process) may hold; more are refused")
      ->check(CLI::Range(1, 1 << 20));
  app.add_option("--max-agents", options.owners.max_total_agents,
                 "most agent ids all DDS participants together may hold; more are refused")
      ->check(CLI::Range(1, 1 << 22));
  app.add_option("--max-partitions-per-participant", options.owners.max_partitions,
                 "most reply partitions one DDS participant may name")
      ->check(CLI::Range(1, 4096));
  app.add_option("--off-protocol-rate", options.owners.off_protocol_per_s,
                 "off-protocol reports (restarts, resends, out of order) one agent id may send per second, sustained; "
                 "more are refused and counted")
      ->check(vbrl::cli::FiniteNumber)
      ->check(CLI::Range(0.001, 1e9));
  app.add_option("--off-protocol-burst", options.owners.off_protocol_burst,
                 "off-protocol reports one agent id may send at once before --off-protocol-rate applies")
      ->check(vbrl::cli::FiniteNumber)
      ->check(CLI::Range(1.0, 1e9));
  app.add_option("--off-protocol-participant-rate", options.owners.off_protocol_per_participant_per_s,
                 "off-protocol reports all agent ids of one DDS participant together may send per second, sustained")
      ->check(vbrl::cli::FiniteNumber)
      ->check(CLI::Range(0.001, 1e9));
  app.add_option("--off-protocol-participant-burst", options.owners.off_protocol_per_participant_burst,
                 "off-protocol reports one DDS participant may send at once before --off-protocol-participant-rate applies")
      ->check(vbrl::cli::FiniteNumber)
      ->check(CLI::Range(1.0, 1e9));
  app.add_option("--episode-log-rows", options.episode_log_rows,
                 "episodes the store's log keeps, the newest (about 100 bytes each); the counters count them all")
      ->check(CLI::Range(std::int64_t{1000}, std::int64_t{1} << 40));
  app.add_option("--agent-idle", options.owners.idle_s, "seconds after which a silent agent id and its record are freed")
      ->check(vbrl::cli::FiniteNumber)
      ->check(CLI::PositiveNumber);
  app.add_option("--checkpoint-period", options.checkpoint_period_s,
                 "seconds between checkpoints of table, curriculum and counters to the store: the most learning a crash "
                 "(SIGKILL, power cut of the process) loses")
      ->check(vbrl::cli::FiniteNumber)
      ->check(CLI::Range(0.01, 3600.0));
  app.add_option("--control-dir", options.control_dir,
                 "the only directory qctl save --path NAME and qctl load NAME may use, by plain file name "
                 "(default: the store's directory)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--progress", options.progress_period_s, "seconds between progress lines")->check(vbrl::cli::FiniteNumber)->check(CLI::PositiveNumber);
  app.add_option("--progress-total", progress_total,
                 "learning episodes this run will count, for the progress line's share and time left (0: unknown)")
      ->check(vbrl::cli::FiniteNumber)
      ->check(CLI::NonNegativeNumber);
  app.add_option("--progress-style", progress_style,
                 "terminal: one line rewritten on stderr; lines: logged lines, none repeated unchanged; auto: terminal "
                 "when stderr is one")
      ->check(CLI::IsMember({"auto", "terminal", "lines"}));
  std::vector<std::string> role_texts;
  app.add_option("--role", role_texts,
                 "another role this server learns beside the shooter, NAME:LAYOUT (a preset's or a state layout, e.g. "
                 "keeper:paper): its own table, curriculum and store section, the other settings the shooter's; repeatable. "
                 "Agents name their role (sim_agent/real_agent --role); a report for a role not named here is refused");
  std::vector<std::string> overrides;
  bool override_all = false;
  app.add_option("--override", overrides,
                 "a learning setting (option name without dashes) that may differ from the resumed store's; repeatable")
      ->configurable(false);
  app.add_flag("--override-all", override_all, "every learning setting may differ from the resumed store's")->configurable(false);
  vbrl::config::add_config_file(app, "qserver");
  CLI11_PARSE(app, argc, argv);
  if (ros2_domain >= 0) options.ros2_domain = ros2_domain;
  vbrl::LearnerConfig config = given.apply(vbrl::preset_config(preset));
  try {
    if (app.count("--states") > 0) config.states = vbrl::StateLayout::parse(states);
  } catch (const std::invalid_argument& e) {
    spdlog::error("qserver: --states: {}", e.what());
    return 2;
  }
  config.curriculum.kind = curriculum == "lem" ? vbrl::CurriculumKind::kLem : vbrl::CurriculumKind::kUniform;

  vbrl::SettingsRequest request;
  const nlohmann::json learning = given.values(config);
  request.fresh = vbrl::config::effective_options(app);
  request.fresh.update(learning);
  request.fresh["states"] = config.states.name();
  request.kept = {"preset", "states", "curriculum"};
  for (const auto& [key, value] : learning.items()) request.kept.insert(key);
  for (const auto& [key, value] : request.fresh.items()) {
    if (app.count("--" + key) > 0) request.given.insert(key);
  }
  for (const std::string& key : overrides) {
    if (!request.kept.contains(key)) {
      spdlog::error("qserver: --override {}: not a learning setting a store keeps; those are: {}", key, nlohmann::json(request.kept).dump());
      return 2;
    }
  }
  request.overrides = {overrides.begin(), overrides.end()};
  request.override_all = override_all;
  try {
    const vbrl::ResolvedSettings resolved = vbrl::resolve_settings(request, stored_settings(options.store_path), options.store_path,
                                                                   [&app](const std::string& key) { return vbrl::config::source_of(app, key); });
    for (const std::string& line : resolved.overridden) spdlog::warn("override of the store's setting {}", line);
    if (resolved.resumed) spdlog::info("resuming {} with the learning settings it keeps", options.store_path);
    config = config_of(resolved.settings, given);
    options.settings = resolved.settings;
  } catch (const vbrl::SettingRefused& e) {
    spdlog::error("qserver: {}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("qserver: store {}: cannot use its kept settings: {}", options.store_path, e.what());
    return 1;
  }
  if (vbrl::config::announce(app, "qserver", options.settings)) return 0;
  std::vector<vbrl::RoleSpec> roles{{std::string(vbrl::kShooterRole), config}};
  try {
    for (const std::string& text : role_texts) roles.push_back(vbrl::parse_role_spec(text, config, roles.size()));
    vbrl::Roles::check(roles);  // names valid and distinct, at most Roles::kMaxRoles
  } catch (const std::invalid_argument& e) {
    spdlog::error("qserver: --role: {}", e.what());
    return 2;
  }

  // Block the stop signals before DDS starts its threads, then wait for them here: no
  // handler runs, so nothing async-signal-unsafe can happen.
  const sigset_t stop_signals = vbrl::block_stop_signals();
  try {
    vbrl::ServerNode node(options, roles);
    // Ticks come every checkpoint period (or progress period, if shorter); progress lines every progress period.
    const double tick_s = std::min(options.progress_period_s, options.checkpoint_period_s);
    const timespec period{static_cast<time_t>(tick_s), static_cast<long>((tick_s - static_cast<time_t>(tick_s)) * 1e9)};
    auto last_progress = std::chrono::steady_clock::now();
    vbrl::ProgressOptions progress_options;
    progress_options.what = "learning episodes";
    progress_options.total = progress_total;
    progress_options.period_s = 0;  // the loop below keeps the period
    progress_options.terminal_period_s = 0;
    progress_options.style = progress_style == "terminal" ? vbrl::ProgressStyle::kTerminal
                             : progress_style == "lines"  ? vbrl::ProgressStyle::kLines
                                                          : vbrl::ProgressStyle::kAuto;
    progress_options.out = stderr;
    progress_options.print_line = [](const std::string& line) { spdlog::info("{}", line); };
    vbrl::ProgressLine progress(progress_options);
    {
      const vbrl::ServerNode::Progress p = node.progress();  // the rate counts from here
      progress.update(static_cast<double>(p.learn_episodes), p.detail, p.timings);
    }
    for (;;) {
      const int sig = sigtimedwait(&stop_signals, nullptr, &period);
      const bool stop = sig == SIGINT || sig == SIGTERM;
      if (stop) node.stop_listening();  // nothing answered after the final checkpoint
      node.tick(stop);
      const auto now = std::chrono::steady_clock::now();
      if (stop || std::chrono::duration<double>(now - last_progress).count() >= options.progress_period_s - 1e-3) {
        const vbrl::ServerNode::Progress p = node.progress();
        const double done = static_cast<double>(p.learn_episodes);
        // The last line on stop; on a terminal also once the run's learning is all counted, so
        // the line stands while what follows (a search, an evaluation) prints its own.
        if (stop || (progress.terminal() && progress_total > 0 && done >= progress_total)) {
          progress.finish(done, p.detail, p.timings);
        } else {
          progress.update(done, p.detail, p.timings);
        }
        last_progress = now;
      }
      if (stop) {
        spdlog::info("signal {}: checkpoint saved, stopping", sig);
        return 0;
      }
    }
  } catch (const std::exception& e) {
    spdlog::error("qserver: {}", e.what());
    return 1;
  }
}
