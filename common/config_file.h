// config_file.h: vbrl's one config file (TOML, read with toml++), fed into a program's CLI11
// App. Each program reads its own section ([qserver], [sim_agent], [real_agent], [train], ...);
// a key is the name of one of the program's long options without its dashes
// (`stage-window = 50` is --stage-window 50). The file is read as CLI11's config layer, so
// flags on the command line win over the file and the options' own validators check the file's
// values. Refused at start, naming the file, the section, the key, the value and what is
// allowed: an unknown section or key, a value of the wrong TOML type (a string for a number, a
// float for an integer), and a value the option's validators refuse (NaN and inf included).
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace vbrl::config {

// The sections a vbrl config file may hold, one per program that reads it.
const std::vector<std::string>& known_sections();

// Adds --config FILE (default: the environment's VBRL_CONFIG, then required to exist) and
// --print-config to `app`: the file's [section] feeds the app's options. Call before parsing.
void add_config_file(CLI::App& app, const std::string& section);

// The keys whose values came from the config file (after parsing; not those the command line
// gave too), e.g. {"domain", "seed"}.
std::set<std::string> keys_from_file(const CLI::App& app);

// Where an option's value came from, for messages: "the command line", "config FILE [section]"
// or "the default".
std::string source_of(const CLI::App& app, const std::string& key);

// The effective value of every configurable long option after parsing, keyed without dashes
// and typed by the option's type (numbers, booleans, strings). An option with no bound
// variable (CLI::App::add_option_function) appears only when given.
nlohmann::json effective_options(CLI::App& app);

// Logs "effective config {...}" (one JSON line; to stderr as "<program>: effective config
// {...}"); when --print-config was given,
// prints the JSON document to stdout instead and returns true: the caller then exits with 0. kLog logs
// with spdlog (the server's log), kStderr writes the line to stderr (an agent's stdout is its
// result, read by scripts).
enum class AnnounceTo { kLog, kStderr };
bool announce(const CLI::App& app, const std::string& program, const nlohmann::json& effective, AnnounceTo to = AnnounceTo::kLog);

}  // namespace vbrl::config
