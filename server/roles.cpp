// roles.cpp: the roles a qserver learns, each a Learner (roles.h).
#include "server/roles.h"

#include <stdexcept>

#include "server/preset.h"

namespace vbrl {
namespace {

// A layout name or spec (as --states reads it), else a preset's layout (rich-far's, say).
StateLayout role_layout(std::string_view text) {
  try {
    return StateLayout::parse(text);
  } catch (const std::invalid_argument&) {
    for (const std::string& preset : preset_names()) {
      if (preset == text) return preset_config(preset).states;
    }
    throw;
  }
}

}  // namespace

RoleSpec parse_role_spec(std::string_view text, const LearnerConfig& base, std::size_t index) {
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) {
    throw std::invalid_argument("role '" + std::string(text) + "': expected NAME:LAYOUT, e.g. keeper:paper");
  }
  RoleSpec spec{std::string(text.substr(0, colon)), base};
  if (!valid_role_name(spec.name)) {
    throw std::invalid_argument("role name '" + spec.name + "': 1 to 31 of a-z, 0-9, _, starting with a letter");
  }
  try {
    spec.config.states = role_layout(text.substr(colon + 1));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("role '" + spec.name + "': layout: " + e.what());
  }
  spec.config.seed = base.seed + index;  // its own exploration and mission streams
  return spec;
}

void Roles::check(const std::vector<RoleSpec>& specs) {
  if (specs.empty()) throw std::invalid_argument("roles: a server needs at least one role");
  if (specs.size() > kMaxRoles) {
    throw std::invalid_argument("roles: " + std::to_string(specs.size()) + " named, at most " + std::to_string(kMaxRoles));
  }
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (!valid_role_name(specs[i].name)) throw std::invalid_argument("roles: invalid role name '" + specs[i].name + "'");
    for (std::size_t j = 0; j < i; ++j) {
      if (specs[j].name == specs[i].name) throw std::invalid_argument("roles: role '" + specs[i].name + "' named twice");
    }
  }
}

Roles::Roles(const std::vector<RoleSpec>& specs) {
  check(specs);
  for (const RoleSpec& spec : specs) {
    names_.push_back(spec.name);
    learners_.push_back(std::make_unique<Learner>(spec.config));
  }
}

int Roles::index_of(std::string_view wire_name) const {
  if (wire_name.empty()) return 0;
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == wire_name) return static_cast<int>(i);
  }
  return -1;
}

Learner* Roles::find(std::string_view wire_name) {
  const int i = index_of(wire_name);
  return i < 0 ? nullptr : learners_[i].get();
}

const Learner* Roles::find(std::string_view wire_name) const {
  const int i = index_of(wire_name);
  return i < 0 ? nullptr : learners_[i].get();
}

std::size_t Roles::agent_count() const {
  std::size_t n = 0;
  for (const auto& l : learners_) n += l->agent_count();
  return n;
}

std::uint64_t Roles::rejected_total() const {
  std::uint64_t n = 0;
  for (const auto& l : learners_) n += l->rejected_total();
  return n;
}

void Roles::forget_contributor(const std::string& contributor) {
  for (const auto& l : learners_) l->forget_contributor(contributor);
}

void Roles::forget_agent(const std::string& id) {
  for (const auto& l : learners_) l->forget_agent(id);
}

}  // namespace vbrl
