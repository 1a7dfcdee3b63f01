// config_overrides.h: command-line options that change a LearnerConfig after the preset is
// chosen. Each option given on the command line records its edit; apply() plays the edits onto
// a copy of the preset's config, so an option not given keeps the preset's value. Used by
// qserver and learn_in_process.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "server/learner_config.h"

namespace vbrl {

class ConfigOverrides {
 public:
  // `name` sets config.*field.
  template <class T>
  CLI::Option* add(CLI::App& app, const std::string& name, T LearnerConfig::*field, const std::string& help) {
    return app.add_option_function<T>(
        name, [this, field](const T& v) { edits_.push_back([field, v](LearnerConfig& c) { c.*field = v; }); }, help);
  }
  // `name` sets (config.*part).*field, e.g. &LearnerConfig::exploration, &ExplorationConfig::start.
  template <class Part, class T>
  CLI::Option* add(CLI::App& app, const std::string& name, Part LearnerConfig::*part, T Part::*field, const std::string& help) {
    return app.add_option_function<T>(
        name, [this, part, field](const T& v) { edits_.push_back([part, field, v](LearnerConfig& c) { (c.*part).*field = v; }); },
        help);
  }

  LearnerConfig apply(LearnerConfig config) const {
    for (const auto& edit : edits_) edit(config);
    return config;
  }

 private:
  std::vector<std::function<void(LearnerConfig&)>> edits_;
};

}  // namespace vbrl
