// kept_settings.cpp: which value each kept setting takes on resume (kept_settings.h).
#include "server/kept_settings.h"

namespace vbrl {
namespace {

std::string refusal(const std::string& store, const std::string& key, const nlohmann::json& stored, const nlohmann::json& given,
                    const std::string& source) {
  return "store " + store + " was learned with " + key + " = " + stored.dump() + "; " + key + " = " + given.dump() + " from " +
         source + " differs: refused (a resumed store keeps its learning settings; to change it, add --override " + key +
         " or --override-all)";
}

}  // namespace

ResolvedSettings resolve_settings(const SettingsRequest& r, const std::optional<nlohmann::json>& stored, const std::string& store,
                                  const std::function<std::string(const std::string&)>& source_of) {
  ResolvedSettings out{r.fresh, {}, stored.has_value()};
  if (!stored) return out;
  const auto marked = [&r](const std::string& key) { return r.override_all || r.overrides.contains(key); };
  const bool new_preset = r.given.contains("preset") && marked("preset") && stored->contains("preset") && r.fresh.contains("preset") &&
                          stored->at("preset") != r.fresh.at("preset");
  for (const std::string& key : r.kept) {
    if (!stored->contains(key) || !r.fresh.contains(key)) continue;  // a key newer than the store keeps its default
    const nlohmann::json& was = stored->at(key);
    const nlohmann::json& now = r.fresh.at(key);
    const bool given = r.given.contains(key);
    if (given && was != now && !marked(key)) throw SettingRefused(refusal(store, key, was, now, source_of(key)));
    const bool take_new = given ? marked(key) : (r.override_all || new_preset);
    if (!take_new) {
      out.settings[key] = was;
    } else if (was != now) {
      out.overridden.push_back(key + ": stored " + was.dump() + ", now " + now.dump());
    }
  }
  return out;
}

}  // namespace vbrl
