// config_overrides.h: command-line options that change a LearnerConfig after the preset is
// chosen. Each option given on the command line records its edit; apply() plays the edits onto
// a copy of the preset's config, so an option not given keeps the preset's value. Each option
// also reads and writes its field as JSON (values, set), by the option's name without dashes:
// qserver stores a run's learning settings that way and resumes from them. Used by qserver and
// learn_in_process, which share the learning options (add_learning_options).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/cli_checks.h"
#include "server/learner_config.h"

namespace vbrl {

class ConfigOverrides {
 public:
  // `name` sets config.*field.
  template <class T>
  CLI::Option* add(CLI::App& app, const std::string& name, T LearnerConfig::*field, const std::string& help) {
    fields_.push_back({name.substr(2), [field](const LearnerConfig& c) { return nlohmann::json(c.*field); },
                       [field](LearnerConfig& c, const nlohmann::json& v) { c.*field = v.get<T>(); }});
    return app.add_option_function<T>(
        name, [this, field](const T& v) { edits_.push_back([field, v](LearnerConfig& c) { c.*field = v; }); }, help);
  }
  // `name` sets (config.*part).*field, e.g. &LearnerConfig::exploration, &ExplorationConfig::start.
  template <class Part, class T>
  CLI::Option* add(CLI::App& app, const std::string& name, Part LearnerConfig::*part, T Part::*field, const std::string& help) {
    fields_.push_back({name.substr(2), [part, field](const LearnerConfig& c) { return nlohmann::json((c.*part).*field); },
                       [part, field](LearnerConfig& c, const nlohmann::json& v) { (c.*part).*field = v.get<T>(); }});
    return app.add_option_function<T>(
        name, [this, part, field](const T& v) { edits_.push_back([part, field, v](LearnerConfig& c) { (c.*part).*field = v; }); },
        help);
  }

  LearnerConfig apply(LearnerConfig config) const {
    for (const auto& edit : edits_) edit(config);
    return config;
  }

  // {name without dashes: config's value} for every option added, e.g. {"gamma": 0.8, ...}.
  nlohmann::json values(const LearnerConfig& config) const {
    nlohmann::json out = nlohmann::json::object();
    for (const Field& f : fields_) out[f.key] = f.get(config);
    return out;
  }
  // Sets every field `values` names (keys as values() writes them); other keys are left alone.
  // nlohmann::json::type_error when a value is of the wrong type.
  void set(LearnerConfig& config, const nlohmann::json& values) const {
    for (const Field& f : fields_) {
      if (values.contains(f.key)) f.set(config, values.at(f.key));
    }
  }

 private:
  struct Field {
    std::string key;
    std::function<nlohmann::json(const LearnerConfig&)> get;
    std::function<void(LearnerConfig&, const nlohmann::json&)> set;
  };
  std::vector<std::function<void(LearnerConfig&)>> edits_;
  std::vector<Field> fields_;
};

// The options that tune learning, the same in every program that learns: equation (3)'s
// alpha and gamma, the traces, SARSA, exploration, the curriculum's stage rule and replay,
// and the evaluation rules. (--seed, --preset and --states are each program's own.)
inline void add_learning_options(CLI::App& app, ConfigOverrides& given) {
  using C = LearnerConfig;
  given.add(app, "--gamma", &C::gamma, "discount factor of equation (3)")->check(cli::FiniteNumber)->check(CLI::Range(0.0, 0.9999999));
  given.add(app, "--alpha", &C::alpha, "learning rate of equation (3)")->check(cli::FiniteNumber)->check(CLI::Range(1e-6, 1.0));
  given.add(app, "--alpha-visits", &C::alpha_visits, "visit-count learning rate: alpha / (1 + n(s,a) / this); 0 = constant")
      ->check(cli::FiniteNumber)->check(CLI::NonNegativeNumber);
  given.add(app, "--alpha-floor", &C::alpha_floor, "lowest visit-count learning rate")->check(cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  given.add(app, "--lambda", &C::lambda,
            "trace decay of Watkins' Q(lambda) (of SARSA(lambda) with --sarsa); 0 = the paper's one-step Q-learning")
      ->check(cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  given.add(app, "--sarsa", &C::sarsa, "SARSA(lambda): bootstrap from the action answered, traces not cut by exploration (true|false)");
  given.add(app, "--replay", &C::replay, "probability a mission is drawn at an earlier LEM stage")->check(cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  given.add(app, "--chatter-rule", &C::chatter_rule,
            "in evaluation, after s1 -a-> s2 -b-> s1 answer the best action but a in s1 (true|false)");
  given.add(app, "--loop-decay", &C::loop_decay,
            "in evaluation, rank an action taken k times in a state this episode by decay^k Q; 1 = off")
      ->check(cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  given.add(app, "--epsilon", &C::exploration, &ExplorationConfig::start, "exploration rate at the start of each stage")
      ->check(cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  given.add(app, "--epsilon-floor", &C::exploration, &ExplorationConfig::floor, "lowest exploration rate")->check(cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
  given.add(app, "--epsilon-decay", &C::exploration, &ExplorationConfig::decay_episodes, "episodes over which epsilon decays by e")
      ->check(cli::FiniteNumber)->check(CLI::PositiveNumber);
  given.add(app, "--stage-window", &C::curriculum, &CurriculumConfig::window, "episodes judged before an LEM stage can advance")
      ->check(CLI::PositiveNumber);
  given.add(app, "--advance-success", &C::curriculum, &CurriculumConfig::advance_success, "success over the window that advances a stage")
      ->check(cli::FiniteNumber)->check(CLI::Range(0.0, 1.0));
}

}  // namespace vbrl
