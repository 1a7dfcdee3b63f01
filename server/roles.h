// roles.h: the roles one qserver learns (issue 29, "Roles on one server"): the shooter, first
// and always there, then any the config names (qserver --role keeper:LAYOUT). Each role is a
// Learner of its own, so its table, state layout, curriculum, agent records and counters are
// its own; the store keeps each in a section of its own (store.h), qctl and the status show
// each. An agent names its role in every report and mission request; the empty name is the
// first role's, so a client written before roles is the shooter. A report or request naming a
// role this server does not have is refused (admission.h kUnknownRole) and counted.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/role_name.h"
#include "server/learner.h"
#include "server/learner_config.h"

namespace vbrl {

struct RoleSpec {
  std::string name;
  LearnerConfig config;
};

// "NAME:LAYOUT" (qserver --role): a role learning in the state layout LAYOUT (a layout name
// or key=value spec as --states reads it, common/state_layout.h, else a preset's layout) with `base`'s other
// settings and its own seed stream (base seed + index). std::invalid_argument naming what is
// wrong for a bad name or layout.
RoleSpec parse_role_spec(std::string_view text, const LearnerConfig& base, std::size_t index);

class Roles {
 public:
  static constexpr std::size_t kMaxRoles = 16;  // IDL MAX_ROLES

  // The first spec is the first role. std::invalid_argument (check's) for no spec, more than
  // kMaxRoles, an invalid or repeated name.
  explicit Roles(const std::vector<RoleSpec>& specs);
  static void check(const std::vector<RoleSpec>& specs);

  std::size_t size() const { return learners_.size(); }
  const std::string& name(std::size_t i) const { return names_.at(i); }
  Learner& learner(std::size_t i) { return *learners_.at(i); }
  const Learner& learner(std::size_t i) const { return *learners_.at(i); }
  Learner& first() { return *learners_.front(); }
  const Learner& first() const { return *learners_.front(); }
  // The role a wire name names ("" = the first); nullptr when this server has none of that name.
  Learner* find(std::string_view wire_name);
  const Learner* find(std::string_view wire_name) const;
  // Its index, as find; -1 for none.
  int index_of(std::string_view wire_name) const;

  // Over every role: agents with a record, the Learners' refusals.
  std::size_t agent_count() const;
  std::uint64_t rejected_total() const;
  // An id's records go in every role (its writer left, or it fell idle).
  void forget_agent(const std::string& id);
  // A participant that reported episodes has no agent left: its curriculum windows go in every role.
  void forget_contributor(const std::string& contributor);

 private:
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<Learner>> learners_;
};

}  // namespace vbrl
