// kept_settings.h: a resumed store keeps the learning settings it was learned with. qserver
// stores its effective settings (option names without dashes -> values) in the store; on the
// next start with that store the kept keys (the learning ones: preset, states, curriculum,
// seed and the options of add_learning_options) take the stored values, and a kept key given
// on the command line or in the config file with another value is refused, unless it is
// marked as an override (--override KEY, --override-all). The other keys (domain, limits,
// periods) are the running process's own and simply take the new values.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace vbrl {

// A kept setting given with another value than the store's, not marked as an override.
class SettingRefused : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct SettingsRequest {
  nlohmann::json fresh;             // every setting from the flags, the config file and the preset
  std::set<std::string> given;      // keys given on the command line or in the config file
  std::set<std::string> kept;       // keys a store keeps
  std::set<std::string> overrides;  // --override KEY...
  bool override_all = false;        // --override-all
};

struct ResolvedSettings {
  nlohmann::json settings;             // what this run uses and stores
  std::vector<std::string> overridden;  // "key: stored S, now G", one per kept key changed
  bool resumed = false;                 // the store had settings
};

// `stored`: the store's settings (nullopt: a new store, or one written before settings were
// kept: the fresh settings are used). `store` and `source_of(key)` ("the command line",
// "config FILE [section]") only word the refusal. Overriding `preset` takes the new preset's
// whole bundle for every kept key not given (as --override-all would).
ResolvedSettings resolve_settings(const SettingsRequest& r, const std::optional<nlohmann::json>& stored, const std::string& store,
                                  const std::function<std::string(const std::string&)>& source_of);

}  // namespace vbrl
