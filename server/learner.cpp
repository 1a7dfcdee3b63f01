// learner.cpp: the per-agent step protocol in the paper's order, episode bookkeeping,
// missions, checkpoints and counters (learner.h).
#include "server/learner.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "common/random_draws.h"
#include "server/greedy.h"
#include "server/stored_json.h"

namespace vbrl {
namespace {

constexpr std::uint64_t kMissionStream = 0x9e3779b97f4a7c15ull;  // separates the two RNG streams

std::string rng_to_string(const std::mt19937_64& rng) {
  std::ostringstream out;
  out << rng;
  return out.str();
}
void rng_from_string(std::mt19937_64& rng, const std::string& s) {
  std::istringstream in(s);
  in >> rng;
  if (!in) throw std::runtime_error("bad RNG state in store");
}

// A report that ends its episode with a goal: terminated with a positive reward (terminated
// with reward 0 is the ball or the robot out).
bool scored(const StateMsg& m) { return m.terminated && m.reward > 0.0; }

}  // namespace

Learner::Learner(const LearnerConfig& config)
    : config_(config),
      table_(config.states.count()),
      td_(config, config.states.count()),
      selection_(config),
      curriculum_(config.curriculum),
      mission_rng_(config.seed ^ kMissionStream) {
  if (!(config.alpha > 0.0 && config.alpha <= 1.0)) throw std::invalid_argument("alpha must be in (0, 1]");
  if (!(config.gamma >= 0.0 && config.gamma < 1.0)) throw std::invalid_argument("gamma must be in [0, 1)");
  if (!(config.lambda >= 0.0 && config.lambda <= 1.0)) throw std::invalid_argument("lambda must be in [0, 1]");
  if (!(config.replay >= 0.0 && config.replay <= 1.0)) throw std::invalid_argument("replay must be in [0, 1]");
  if (!(config.initial_q >= 0.0 && config.initial_q <= q_bound(config.gamma)))
    throw std::invalid_argument("initial_q must be in [0, 1 / (1 - gamma)]");
  if (!(config.out_reward >= -1.0 && config.out_reward <= 0.0)) throw std::invalid_argument("out_reward must be in [-1, 0]");
  if (config.initial_q != 0.0) table_.replace(QValues::Constant(config.states.count(), kNumActions, config.initial_q));
}

double Learner::epsilon() const { return exploration_rate(config_.exploration, curriculum_.episodes_at_stage()); }

int Learner::greedy(int state, int excluded) const { return greedy_action(table_.row(state), state, excluded); }

void Learner::set_loop_decay(double decay) {
  config_.loop_decay = decay;
  selection_.set_loop_decay(decay);
}

Answer Learner::reject(RejectReason why) {
  ++rejected_[why];
  return {std::nullopt, why};
}

Answer Learner::on_state(const StateMsg& m) {
  if (const auto why = invalid_report(m, config_.states)) return reject(*why);
  auto [rec, created] = agents_.find_or_create(m.agent_id);
  if (m.seq == 0) return begin_episode(rec, m);
  if (created || m.episode != rec.episode || !rec.in_episode) return adopt_unknown(rec, m);
  if (m.seq == rec.seq) {  // a resend: the action was lost or late; answer it again
    ++duplicates_;
    return {rec.last_action, {}};
  }
  if (m.seq != rec.seq + 1 || !rec.last_action) return reject(RejectReason::kOutOfOrderSeq);
  if ((m.mode == Mode::kEval) != rec.eval) return reject(RejectReason::kModeChanged);
  return step(rec, m);
}

bool Learner::follows_protocol(const StateMsg& m) const {
  const AgentRecord* rec = agents_.find(m.agent_id);
  if (!rec || !rec->in_episode) return m.seq == 0;
  return m.episode == rec->episode && m.seq == rec->seq + 1 && rec->last_action.has_value();
}

// Steps 1-5 for report m: the step in flight (s, a) ends in s' = m.state with reward r.
Answer Learner::step(AgentRecord& rec, const StateMsg& m) {
  rec.seq = m.seq;
  rec.primitives += m.primitives;
  const int s = *rec.last_state, a = *rec.last_action;
  const bool ended = m.terminated || m.truncated;
  // Q-learning updates now; SARSA waits for a', the action answered below (at the end of an
  // episode there is none: a goal or a fall bootstraps 0, a truncation max Q(s', .)).
  if (!rec.eval && (!td_.on_policy() || ended)) learn(rec, s, a, m, -1);
  if (ended) {
    finish(rec, m);
    return {};
  }
  const Answer next = act(rec, int(m.state), selection_.excluded_after(rec, m));
  if (!rec.eval && td_.on_policy()) learn(rec, s, a, m, *next.action);
  return next;
}

Answer Learner::begin_episode(AgentRecord& rec, const StateMsg& m) {
  if (rec.in_episode && rec.episode == m.episode) {
    if (rec.seq > 0) return reject(RejectReason::kOutOfOrderSeq);  // seq 2 -> 0: no silent restart
    ++duplicates_;
    return {rec.last_action, {}};
  }
  if (rec.in_episode) ++abandoned_;
  open_episode(rec, m.episode, m.mode == Mode::kEval);
  rec.body = m.body;
  return act(rec, int(m.state));
}

// An agent mid-episode the server has no record of (the server restarted, or the report is
// from a finished episode): nothing to update, answered so the robot goes on, and counted.
Answer Learner::adopt_unknown(AgentRecord& rec, const StateMsg& m) {
  if (m.terminated || m.truncated) return reject(RejectReason::kUnknownAgentOrEpisode);
  ++rejected_[RejectReason::kUnknownAgentOrEpisode];
  adopt_episode(rec, m.episode, m.seq, m.mode == Mode::kEval);
  rec.body = m.body;
  Answer a = act(rec, int(m.state));
  a.rejected = RejectReason::kUnknownAgentOrEpisode;
  return a;
}

Answer Learner::act(AgentRecord& rec, int state, int excluded) {
  const ActionSelection::Choice c = selection_.choose(table_, rec, state, excluded, epsilon());
  td_.after_answer(rec.trace, c.explored);
  note_answer(rec, state, c.action);
  return {c.action, {}};
}

// A capped action (the state never changed within the repetition cap) is the transition
// s -> s with reward 0; a truncated episode bootstraps from Q(s', .) because the task did not
// end, only the clock did. A step that ended the episode without a goal (ball or robot out)
// is rewarded config.out_reward.
void Learner::learn(AgentRecord& rec, int state, int action, const StateMsg& m, int next_action) {
  const double reward = m.terminated && !scored(m) ? config_.out_reward : m.reward;
  if (!td_.learn(table_, rec.trace, {state, action, reward, int(m.state), m.terminated, next_action})) {
    ++rejected_[RejectReason::kUpdateOutOfBound];
    return;
  }
  ++updates_;
}

void Learner::finish(AgentRecord& rec, const StateMsg& m) {
  const bool goal = scored(m);
  EpisodeRecord r;
  r.agent_id = m.agent_id;
  r.episode = m.episode;
  r.eval = rec.eval;
  r.stage = rec.episode_stage;
  r.difficulty = rec.episode_difficulty;
  r.goal = goal;
  r.truncated = m.truncated;
  r.actions = rec.actions;
  r.primitives = rec.primitives;
  r.epsilon = rec.eval ? 0.0 : epsilon();
  r.wall_s = wall_s_;
  finished_.push_back(r);
  BodyTally& by_body = by_body_[int(rec.body)];
  if (rec.eval) {
    ++eval_episodes_;
    eval_goals_ += goal;
    ++by_body.eval_episodes;
    by_body.eval_goals += goal;
  } else {
    ++by_body.learn_episodes;
    by_body.learn_goals += goal;
    ++learn_episodes_;
    learn_goals_ += goal;
    if (rec.episode_stage >= 0) curriculum_.record(rec.episode_stage, goal, m.contributor, wall_s_);
  }
  agents_.release(m.agent_id, m.episode);
}

std::optional<MissionAnswer> Learner::on_mission_request(const std::string& agent_id, std::uint32_t episode, RejectReason* why) {
  if (const auto bad = invalid_agent(agent_id, episode)) {
    ++rejected_[*bad];
    if (why) *why = *bad;
    return std::nullopt;
  }
  AgentRecord& rec = agents_.find_or_create(agent_id).record;
  const int stage = mission_stage();
  MissionGrant grant{episode, stage, curriculum_.stage_difficulty(stage)};
  if (rec.mission && rec.mission->episode == episode) grant = *rec.mission;  // a resend
  rec.mission = grant;
  return MissionAnswer{grant.stage, grant.difficulty, sample_start(grant.difficulty, mission_rng_)};
}

// The current stage, or with probability `replay` a uniformly drawn earlier one.
int Learner::mission_stage() {
  const int current = curriculum_.stage();
  if (config_.replay <= 0.0 || current == 0) return current;
  if (unit_draw(mission_rng_) >= config_.replay) return current;
  return index_draw(mission_rng_, current);
}

void Learner::replace_table(const QValues& q) {
  if (q.rows() != table_.states()) {
    throw std::invalid_argument("table has " + std::to_string(q.rows()) + " states, the server's layout '" +
                                config_.states.name() + "' has " + std::to_string(table_.states()));
  }
  if (!q.allFinite()) throw std::invalid_argument("table has a non-finite value");
  if (!within_q_bound(q, config_.gamma)) {
    char text[160];
    std::snprintf(text, sizeof text, "table has a value of magnitude %.6g, beyond the bound 1 / (1 - gamma) = %.6g",
                  q.cwiseAbs().maxCoeff(), q_bound(config_.gamma));
    throw std::invalid_argument(text);
  }
  table_.replace(q);
}

Checkpoint Learner::checkpoint() const {
  Checkpoint c;
  c.q = table_.values();
  c.states = config_.states;
  c.curriculum = curriculum_.to_json();
  const VisitCounts& visits = td_.visits();
  c.counters = {{"learn_episodes", learn_episodes_},
                {"learn_goals", learn_goals_},
                {"updates", updates_},
                {"wall_s", wall_s_},
                {"explore_rng", rng_to_string(selection_.rng())},
                {"mission_rng", rng_to_string(mission_rng_)},
                {"visits", std::vector<std::uint32_t>(visits.data(), visits.data() + visits.size())}};
  c.config = to_json(config_);
  return c;
}

void Learner::require_layout(const StateLayout& stored) const {
  if (stored == config_.states) return;
  throw std::runtime_error("store holds a table in state layout '" + stored.name() + "' (" + std::to_string(stored.count()) +
                           " states), the server is configured for '" + config_.states.name() + "' (" +
                           std::to_string(config_.states.count()) + ")");
}

void Learner::replace_table(const Checkpoint& c) {
  require_layout(c.states);
  replace_table(c.q);
}

void Learner::restore(const Checkpoint& c) {
  replace_table(c);
  curriculum_.restore(c.curriculum);
  try {
    learn_episodes_ = stored_integer_at<std::uint64_t>(c.counters, "learn_episodes");
    learn_goals_ = stored_integer_at<std::uint64_t>(c.counters, "learn_goals");
    updates_ = stored_integer_at<std::uint64_t>(c.counters, "updates");
    wall_offset_s_ = wall_s_ = c.counters.at("wall_s").get<double>();
    rng_from_string(selection_.rng(), c.counters.at("explore_rng").get<std::string>());
    rng_from_string(mission_rng_, c.counters.at("mission_rng").get<std::string>());
    VisitCounts visits = VisitCounts::Zero(table_.states(), kNumActions);  // a store written before visit counts existed starts them at 0
    if (c.counters.contains("visits")) {
      const auto stored = stored_integers_at<std::uint32_t>(c.counters, "visits");
      if (stored.size() != std::size_t(visits.size())) throw std::runtime_error("bad visit counts in store");
      std::copy(stored.begin(), stored.end(), visits.data());
    }
    td_.restore_visits(visits);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("bad counters document in store: ") + e.what());
  }
}

std::vector<EpisodeRecord> Learner::drain_finished() {
  std::vector<EpisodeRecord> out;
  out.swap(finished_);
  return out;
}

std::uint64_t Learner::rejected_total() const {
  std::uint64_t n = 0;
  for (const auto& [why, count] : rejected_) n += count;
  return n;
}

}  // namespace vbrl
