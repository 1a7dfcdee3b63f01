// config_file.cpp: the TOML section as CLI11's config layer (config_file.h). TomlSection is
// the App's config formatter: CLI11 calls it after the command line is read and adds each item
// it returns to the option of that name only if the command line did not give the option.
#include "common/config_file.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>
#include <toml++/toml.h>

namespace vbrl::config {
namespace {

constexpr const char* kConfigOption = "--config";
constexpr const char* kPrintOption = "--print-config";

// The value kind an option takes, from CLI11's type name ("FLOAT:FINITE:..." -> "FLOAT");
// a flag (no argument) is "FLAG".
std::string kind_of(const CLI::Option& opt) {
  if (opt.get_expected_min() == 0) return "FLAG";
  const std::string type = opt.get_type_name();
  return type.substr(0, type.find(':'));
}

std::string key_of(const CLI::Option& opt) {
  const auto& names = opt.get_lnames();
  return names.empty() ? std::string() : names.front();
}

bool is_configurable(const CLI::Option& opt) {
  return opt.get_configurable() && !key_of(opt).empty() && key_of(opt) != "help";
}

std::string allowed_keys(const CLI::App& app) {
  std::string keys;
  for (const CLI::Option* opt : app.get_options()) {
    if (is_configurable(*opt)) keys += (keys.empty() ? "" : ", ") + key_of(*opt);
  }
  return keys;
}

std::string toml_text(const toml::node& value) {
  std::ostringstream out;
  value.visit([&out](const auto& v) { out << v; });
  return out.str();
}

std::string number_text(double v) {
  char buffer[64];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;  // shortest text that reads back as v
  return std::string(buffer, end);
}

// The value as CLI11 input text, or "" with *why set when its TOML type does not fit `kind`.
std::string input_text(const toml::node& value, const std::string& kind, std::string* why) {
  if (kind == "FLAG" || kind == "BOOLEAN") {
    if (const auto b = value.value_exact<bool>()) return *b ? "true" : "false";
    *why = "a boolean (true or false)";
  } else if (kind == "FLOAT") {
    if (value.is_integer()) return std::to_string(*value.value_exact<std::int64_t>());
    if (value.is_floating_point()) return number_text(*value.value_exact<double>());
    *why = "a number";
  } else if (kind == "INT" || kind == "UINT") {
    if (const auto i = value.value_exact<std::int64_t>(); i && (kind == "INT" || *i >= 0)) return std::to_string(*i);
    *why = kind == "INT" ? "an integer" : "a non-negative integer";
  } else {
    if (const auto s = value.value_exact<std::string>()) return *s;
    *why = "a string";
  }
  return {};
}

class TomlSection : public CLI::Config {
 public:
  TomlSection(CLI::App* app, std::string section) : app_(app), section_(std::move(section)) {}

  std::string to_config(const CLI::App* app, bool default_also, bool write_description, std::string prefix) const override {
    return CLI::ConfigTOML().to_config(app, default_also, write_description, std::move(prefix));
  }

  std::vector<CLI::ConfigItem> from_config(std::istream& input) const override {
    path_ = app_->get_config_ptr()->as<std::string>();
    const std::string text{std::istreambuf_iterator<char>(input), std::istreambuf_iterator<char>()};
    toml::table doc;
    try {
      doc = toml::parse(text, path_);
    } catch (const toml::parse_error& e) {
      throw CLI::ConfigError("config " + path_ + ":" + std::to_string(e.source().begin.line) + ":" +
                             std::to_string(e.source().begin.column) + ": not TOML: " + std::string(e.description()));
    }
    check_sections(doc);
    std::vector<CLI::ConfigItem> items;
    keys_.clear();
    if (const toml::table* table = doc[section_].as_table()) {
      for (const auto& [key, value] : *table) items.push_back(item(std::string(key.str()), value));
    }
    return items;
  }

  const std::set<std::string>& keys() const { return keys_; }
  const std::string& section() const { return section_; }
  const std::string& path() const { return path_; }

 private:
  std::string where(const std::string& key, const toml::node& value) const {
    return "config " + path_ + " [" + section_ + "] " + key + " = " + toml_text(value);
  }

  void check_sections(const toml::table& doc) const {
    for (const auto& [name, value] : doc) {
      const std::string section(name.str());
      if (!value.is_table()) {
        throw CLI::ConfigError("config " + path_ + ": key '" + section + "' outside a section; each key belongs in its program's section");
      }
      const auto& known = known_sections();
      if (std::find(known.begin(), known.end(), section) == known.end()) {
        std::string list;
        for (const auto& s : known) list += (list.empty() ? "" : ", ") + s;
        throw CLI::ConfigError("config " + path_ + ": unknown section [" + section + "]; known sections: " + list);
      }
    }
  }

  // One key of the section, checked against its option: known, of the right type, and
  // accepted by the option's validators (run here too, so the message names the file).
  CLI::ConfigItem item(const std::string& key, const toml::node& value) const {
    CLI::Option* opt = app_->get_option_no_throw("--" + key);
    if (opt != nullptr && !key_of(*opt).empty() && !is_configurable(*opt)) {
      throw CLI::ConfigError("config " + path_ + " [" + section_ + "]: key '" + key + "' is for the command line only, not a config file");
    }
    if (opt == nullptr || !is_configurable(*opt)) {
      throw CLI::ConfigError("config " + path_ + " [" + section_ + "]: unknown key '" + key + "'; allowed: " + allowed_keys(*app_));
    }
    std::string why;
    const std::string input = input_text(value, kind_of(*opt), &why);
    if (!why.empty()) {
      throw CLI::ConfigError(where(key, value) + ": wrong type, " + key + " takes " + why + " (" + opt->get_type_name() + ")");
    }
    for (int i = 0;; ++i) {
      CLI::Validator* check = nullptr;
      try {
        check = opt->get_validator(i);
      } catch (const CLI::OptionNotFound&) {
        break;
      }
      std::string copy = input;
      if (const std::string error = (*check)(copy); !error.empty()) {
        throw CLI::ConfigError(where(key, value) + ": refused: " + error + " (allowed: " + opt->get_type_name() + ")");
      }
    }
    if (opt->count() == 0) keys_.insert(key);  // else the command line gave it, and wins
    CLI::ConfigItem item;
    item.name = key;
    item.inputs = {input};
    return item;
  }

  CLI::App* app_;
  std::string section_;
  mutable std::string path_;
  mutable std::set<std::string> keys_;
};

const TomlSection* section_of(const CLI::App& app) { return dynamic_cast<const TomlSection*>(app.get_config_formatter().get()); }

bool flag_text_true(const std::string& s) { return s == "true" || s == "1" || s == "on" || s == "yes"; }

// The option's text value (given, or its variable's current value) typed by its kind.
nlohmann::json typed(CLI::Option& opt, const std::string& kind) {
  if (opt.count() > 0) {
    if (kind == "FLAG" || kind == "BOOLEAN") return opt.as<bool>();
    if (kind == "FLOAT") return opt.as<double>();
    if (kind == "INT") return opt.as<std::int64_t>();
    if (kind == "UINT") return opt.as<std::uint64_t>();
    return opt.as<std::string>();
  }
  opt.capture_default_str();
  const std::string text = opt.get_default_str();
  if (kind == "FLAG") return flag_text_true(text);
  if (text.empty()) return kind == "FLOAT" || kind == "INT" || kind == "UINT" || kind == "BOOLEAN" ? nlohmann::json() : nlohmann::json("");
  try {
    if (kind == "BOOLEAN") return flag_text_true(text);
    if (kind == "FLOAT") return std::stod(text);
    if (kind == "INT") return std::stoll(text);
    if (kind == "UINT") return std::stoull(text);
  } catch (const std::exception&) {
  }
  return text;
}

}  // namespace

const std::vector<std::string>& known_sections() {
  static const std::vector<std::string> sections = {"qserver", "sim_agent", "real_agent", "train"};
  return sections;
}

void add_config_file(CLI::App& app, const std::string& section) {
  const char* env = std::getenv("VBRL_CONFIG");
  const std::string from_env = env ? env : "";
  app.set_config(kConfigOption, from_env,
                 "TOML config file; this program reads its [" + section + "] section, keys = long option names without "
                 "dashes; flags on the command line win (default: $VBRL_CONFIG)",
                 !from_env.empty())
      ->check(CLI::ExistingFile);
  app.config_formatter(std::make_shared<TomlSection>(&app, section));
  const std::string help = "print the effective config (the file's and the command line's values) as JSON and exit";
  app.add_flag(kPrintOption, help)
      ->configurable(false);
}

std::set<std::string> keys_from_file(const CLI::App& app) {
  const TomlSection* s = section_of(app);
  return s ? s->keys() : std::set<std::string>{};
}

std::string source_of(const CLI::App& app, const std::string& key) {
  const TomlSection* s = section_of(app);
  if (s && s->keys().contains(key)) return "config " + s->path() + " [" + s->section() + "]";
  const CLI::Option* opt = app.get_option_no_throw("--" + key);
  return opt && opt->count() > 0 ? "the command line" : "the default";
}

nlohmann::json effective_options(CLI::App& app) {
  nlohmann::json out = nlohmann::json::object();
  for (CLI::Option* opt : app.get_options()) {
    if (!is_configurable(*opt)) continue;
    nlohmann::json value = typed(*opt, kind_of(*opt));
    if (!value.is_null()) out[key_of(*opt)] = std::move(value);
  }
  return out;
}

bool announce(const CLI::App& app, const std::string& program, const nlohmann::json& effective, AnnounceTo to) {
  const CLI::Option* print = app.get_option_no_throw(kPrintOption);
  if (print != nullptr && print->count() > 0) {
    std::cout << effective.dump(2) << std::endl;
    return true;
  }
  if (to == AnnounceTo::kLog) {
    spdlog::info("effective config {}", effective.dump());  // the program's own log
  } else {
    std::cerr << program << ": effective config " << effective.dump() << std::endl;
  }
  return false;
}

}  // namespace vbrl::config
