// status_snapshot.cpp: the snapshot taken from the Learner, and its three renderings
// (status_snapshot.h).
#include "server/status_snapshot.h"

#include <spdlog/fmt/fmt.h>

#include "common/dds.h"
#include "common/wire_string.h"

namespace vbrl {

namespace {

RoleSnapshot role_snapshot(const std::string& name, const Learner& learner, StatusDetail detail) {
  const Curriculum& c = learner.curriculum();
  RoleSnapshot r;
  r.name = name;
  r.state_layout = learner.config().states.code();
  r.state_count = static_cast<std::uint32_t>(learner.config().states.count());
  r.learn_episodes = learner.learn_episodes();
  r.learn_goals = learner.learn_goals();
  r.eval_episodes = learner.eval_episodes();
  r.eval_goals = learner.eval_goals();
  r.updates = learner.updates();
  r.stage = c.stage();
  r.stage_count = c.stage_count();
  r.stage_difficulty = c.difficulty();
  r.stage_success = c.window_success();
  r.epsilon = learner.epsilon();
  r.agents = learner.agent_count();
  if (detail == StatusDetail::kWithTable) r.table_hash = learner.table().hash();
  return r;
}

}  // namespace

StatusSnapshot learner_status(const Learner& learner, StatusDetail detail) {
  StatusSnapshot s;
  static_cast<RoleSnapshot&>(s) = role_snapshot("", learner, detail);
  s.episodes_at_stage = learner.curriculum().episodes_at_stage();
  s.duplicates = learner.duplicates();
  s.abandoned_episodes = learner.abandoned_episodes();
  for (int b = 0; b < kBodyKinds; ++b) s.bodies[b] = {learner.agent_count(BodyKind(b)), learner.tally(BodyKind(b))};
  s.wall_s = learner.wall_clock();
  for (const auto& [why, count] : learner.rejected()) s.rejected[reject_text(why)] += count;
  s.rejected_total = learner.rejected_total();
  if (detail == StatusDetail::kWithTable) s.config = to_json(learner.config());
  return s;
}

StatusSnapshot roles_status(const Roles& roles, StatusDetail detail) {
  StatusSnapshot s = learner_status(roles.first(), detail);
  for (std::size_t i = 0; i < roles.size(); ++i) {
    const Learner& learner = roles.learner(i);
    s.roles.push_back(role_snapshot(roles.name(i), learner, detail));
    if (i == 0) continue;
    s.agents += learner.agent_count();
    for (const auto& [why, count] : learner.rejected()) s.rejected[reject_text(why)] += count;
    s.rejected_total += learner.rejected_total();
  }
  return s;
}

void add_refusals(StatusSnapshot& snapshot, const AdmissionCounts& refused) {
  for (const auto& [why, count] : refused.by_reason()) snapshot.rejected[refusal_text(why)] += count;
  snapshot.rejected_total += refused.total();
}

namespace {

double success_rate(std::uint64_t goals, std::uint64_t episodes) { return episodes ? double(goals) / double(episodes) : 0.0; }

// Episodes of the bodies that came; "other" only once a body vbrl does not know has.
nlohmann::json bodies_json(const StatusSnapshot& s) {
  nlohmann::json bodies = nlohmann::json::object();
  for (int b = 0; b < kBodyKinds; ++b) {
    const StatusSnapshot::Body& body = s.bodies[b];
    const Learner::BodyTally& t = body.tally;
    if (BodyKind(b) == BodyKind::kOther && body.agents == 0 && t.learn_episodes + t.eval_episodes == 0) continue;
    bodies[body_name(BodyKind(b))] = {{"agents", body.agents},           {"learn_episodes", t.learn_episodes},
                                      {"learn_goals", t.learn_goals},    {"eval_episodes", t.eval_episodes},
                                      {"eval_goals", t.eval_goals}};
  }
  return bodies;
}

const StatusSnapshot::Body& real_robots(const StatusSnapshot& s) { return s.bodies[int(BodyKind::kReal)]; }

// One Learner's part as JSON: a role in qctl status "roles", and the top level's first-role fields.
nlohmann::json role_json(const RoleSnapshot& r) {
  return {{"state_layout", r.state_layout},
          {"state_count", r.state_count},
          {"learn_episodes", r.learn_episodes},
          {"learn_goals", r.learn_goals},
          {"learn_success_rate", success_rate(r.learn_goals, r.learn_episodes)},
          {"eval_episodes", r.eval_episodes},
          {"eval_goals", r.eval_goals},
          {"updates", r.updates},
          {"stage", r.stage},
          {"stage_count", r.stage_count},
          {"stage_difficulty", r.stage_difficulty},
          {"stage_success", r.stage_success},
          {"epsilon", r.epsilon},
          {"agents", r.agents},
          {"table_hash", r.table_hash.value_or(0)}};
}

// Every role by name (qctl status "roles").
nlohmann::json roles_json(const StatusSnapshot& s) {
  nlohmann::json roles = nlohmann::json::object();
  for (const RoleSnapshot& r : s.roles) roles[r.name] = role_json(r);
  return roles;
}

// One Learner's part on the wire: ServerStatus (the first role's) and RoleStatus carry the same
// fields under the same names (idl/vbrl.idl).
template <class Message>
void put_role_fields(Message& m, const RoleSnapshot& r) {
  m.state_layout = r.state_layout;
  m.state_count = r.state_count;
  m.learn_episodes = r.learn_episodes;
  m.learn_goals = r.learn_goals;
  m.stage = static_cast<std::uint16_t>(r.stage);
  m.stage_count = static_cast<std::uint16_t>(r.stage_count);
  m.stage_success = r.stage_success;
  m.epsilon = r.epsilon;
  m.agents = static_cast<std::uint32_t>(r.agents);
}

vbrl_msg_RoleStatus role_message(const RoleSnapshot& r) {
  vbrl_msg_RoleStatus m{};
  to_wire(m.name, r.name);
  put_role_fields(m, r);
  return m;
}

}  // namespace

nlohmann::json status_json(const StatusSnapshot& s) {
  nlohmann::json j = role_json(s);
  j.update({{"server_id", s.server_id},
            {"episodes_at_stage", s.episodes_at_stage},
            {"duplicates", s.duplicates},
            {"abandoned_episodes", s.abandoned_episodes},
            {"bodies", bodies_json(s)},
            {"wall_s", s.wall_s},
            {"config", s.config},
            {"participants", s.participants},
            {"owned_agent_ids", s.owned_agent_ids},
            {"agents_freed", s.agents_freed},
            {"reply_partitions", s.reply_partitions},
            {"rejected", s.rejected},
            {"rejected_total", s.rejected_total},
            {"control_refused", s.control_refused},
            {"control_rate_limited", s.control_rate_limited},
            {"control_wrong_topic", s.control_wrong_topic},
            {"roles", roles_json(s)}});
  return j;
}

StatusMessage::StatusMessage(const StatusSnapshot& s) {
  vbrl_msg_ServerStatus& st = sample;
  to_wire(st.server_id, s.server_id);
  st.uptime_s = s.uptime_s;
  put_role_fields(st, s);
  st.eval_episodes = s.eval_episodes;
  st.eval_goals = s.eval_goals;
  st.updates = s.updates;
  st.stage_difficulty = s.stage_difficulty;
  st.rejected = s.rejected_total + s.control_refused + s.control_rate_limited;
  const StatusSnapshot::Body& real = real_robots(s);
  st.real_agents = static_cast<std::uint32_t>(real.agents);
  st.real_episodes = real.tally.learn_episodes + real.tally.eval_episodes;
  st.real_goals = real.tally.learn_goals + real.tally.eval_goals;
  for (const RoleSnapshot& r : s.roles) {
    if (roles.size() == Roles::kMaxRoles) break;
    roles.push_back(role_message(r));
  }
  st.roles._buffer = roles.data();
  st.roles._length = st.roles._maximum = static_cast<std::uint32_t>(roles.size());
  st.roles._release = false;
}

std::string progress_detail(const StatusSnapshot& s) {
  std::string detail = fmt::format(
      "goals {} success {:.1f}% | stage {} of 0..{} d={:.2f} stage-success {:.0f}% | epsilon {:.3f} | "
      "eval episodes {} goals {} | agents {} reply partitions {} updates {} rejected {}",
      s.learn_goals, s.learn_episodes ? 100.0 * double(s.learn_goals) / double(s.learn_episodes) : 0.0, s.stage, s.stage_count - 1,
      s.stage_difficulty, 100.0 * s.stage_success, s.epsilon, s.eval_episodes, s.eval_goals, s.agents, s.reply_partitions,
      s.updates, s.rejected_total + s.control_refused);
  const StatusSnapshot::Body& real = real_robots(s);  // shown once a real robot has come
  const std::uint64_t real_episodes = real.tally.learn_episodes + real.tally.eval_episodes;
  if (real_episodes > 0 || real.agents > 0) {
    detail += fmt::format(" | real robots {} episodes {} goals {}", real.agents, real_episodes,
                          real.tally.learn_goals + real.tally.eval_goals);
  }
  return detail;
}

}  // namespace vbrl
