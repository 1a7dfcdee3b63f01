// learner.cpp: validation, the per-agent step protocol, equation (3), episode bookkeeping.
#include "server/learner.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>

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

}  // namespace

nlohmann::json to_json(const LearnerConfig& c) {
  return {{"alpha", c.alpha},
          {"gamma", c.gamma},
          {"lambda", c.lambda},
          {"sarsa", c.sarsa},
          {"alpha_visits", c.alpha_visits},
          {"alpha_floor", c.alpha_floor},
          {"replay", c.replay},
          {"chatter_rule", c.chatter_rule},
          {"loop_decay", c.loop_decay},
          {"seed", c.seed},
          {"states", c.states.name()},
          {"state_count", c.states.count()},
          {"state_layout_code", c.states.code()},
          {"epsilon_start", c.exploration.start},
          {"epsilon_floor", c.exploration.floor},
          {"epsilon_decay_episodes", c.exploration.decay_episodes},
          {"curriculum", curriculum_name(c.curriculum.kind)},
          {"stages", c.curriculum.stages},
          {"stage_window", c.curriculum.window},
          {"advance_success", c.curriculum.advance_success}};
}

Learner::Learner(const LearnerConfig& config)
    : config_(config),
      table_(config.states.count()),
      curriculum_(config.curriculum),
      explore_rng_(config.seed),
      mission_rng_(config.seed ^ kMissionStream) {
  visits_.setZero(config.states.count(), kNumActions);
  if (!(config.alpha > 0.0 && config.alpha <= 1.0)) throw std::invalid_argument("alpha must be in (0, 1]");
  if (!(config.gamma >= 0.0 && config.gamma < 1.0)) throw std::invalid_argument("gamma must be in [0, 1)");
  if (!(config.lambda >= 0.0 && config.lambda <= 1.0)) throw std::invalid_argument("lambda must be in [0, 1]");
  if (!(config.replay >= 0.0 && config.replay <= 1.0)) throw std::invalid_argument("replay must be in [0, 1]");
}

double Learner::epsilon() const { return exploration_rate(config_.exploration, curriculum_.episodes_at_stage()); }

std::string Learner::validate(const StateMsg& m) const {
  if (m.agent_id.empty()) return "empty agent_id";
  if (m.layout != config_.states.code()) return "state layout mismatch";
  if (!config_.states.valid(m.state)) return "state out of range";
  if (!std::isfinite(m.reward)) return "non-finite reward";
  if (m.reward < 0.0 || m.reward > 1.0) return "reward out of range";
  if (m.mode != 0 && m.mode != 1) return "unknown mode";
  if (m.terminated && m.truncated) return "both terminated and truncated";
  if (m.seq == 0 && (m.terminated || m.truncated || m.reward != 0.0)) return "episode start with an outcome";
  return {};
}

Answer Learner::reject(const std::string& why) {
  ++rejected_[why];
  return {std::nullopt, why};
}

Answer Learner::on_state(const StateMsg& m) {
  if (std::string why = validate(m); !why.empty()) return reject(why);
  auto [it, fresh] = agents_.try_emplace(m.agent_id);
  AgentRecord& rec = it->second;
  if (m.seq == 0) return begin_episode(rec, m);
  if (fresh || m.episode != rec.episode || !rec.in_episode) {
    // An agent mid-episode the server has no record of (the server restarted, or the
    // report is from a finished episode): nothing to update, answer so the robot goes on.
    if (m.terminated || m.truncated) return reject("unknown agent or episode");
    ++rejected_["unknown agent or episode"];
    rec.episode = m.episode;
    rec.seq = m.seq;
    rec.eval = m.mode == 1;
    rec.in_episode = true;
    rec.episode_stage = -1;
    rec.trace.clear();  // nothing of an earlier episode carries over
    rec.answered.clear();
    Answer a = act(rec, int(m.state));
    a.rejected = "unknown agent or episode";
    return a;
  }
  if (m.seq == rec.seq) {  // a resend: the action was lost or late; answer it again
    ++duplicates_;
    return {rec.last_action, {}};
  }
  if (m.seq != rec.seq + 1 || !rec.last_action) return reject("out-of-order seq");
  if ((m.mode == 1) != rec.eval) return reject("mode changed within an episode");
  rec.seq = m.seq;
  rec.primitives += m.primitives;
  const int s = *rec.last_state, a = *rec.last_action;  // the step this report ends
  const bool ended = m.terminated || m.truncated;
  // Q-learning updates now; SARSA waits for a', the action answered below (at the end of an
  // episode there is none: a goal or a fall bootstraps 0, a truncation max Q(s', .)).
  if (!rec.eval && (!config_.sarsa || ended)) learn(rec, s, a, m, -1);
  if (ended) {
    finish(rec, m);
    return {};
  }
  const Answer next = answer(rec, m);
  if (!rec.eval && config_.sarsa) learn(rec, s, a, m, *next.action);
  return next;
}

Answer Learner::answer(AgentRecord& rec, const StateMsg& m) {
  // Deadlock rule: an action that ran into the repetition cap without changing the state
  // is not answered again at once (stop-stop, or a spin that finds nothing, would repeat
  // forever under a greedy policy); the best other action is taken instead.
  const bool stalled = m.capped && int(m.state) == *rec.last_state;
  if (stalled) return act(rec, int(m.state), *rec.last_action);
  // Chatter rule (evaluation only): back in s1 after s1 -a-> s2 -b-> s1, a is not answered.
  const bool chatter = config_.chatter_rule && rec.eval && rec.prev_state && int(m.state) == *rec.prev_state &&
                       int(m.state) != *rec.last_state;
  return act(rec, int(m.state), chatter ? *rec.prev_action : -1);
}

Answer Learner::begin_episode(AgentRecord& rec, const StateMsg& m) {
  if (rec.in_episode && rec.episode == m.episode && rec.seq == 0) {
    ++duplicates_;
    return {rec.last_action, {}};
  }
  if (rec.in_episode) ++abandoned_;
  rec.episode = m.episode;
  rec.seq = 0;
  rec.eval = m.mode == 1;
  rec.in_episode = true;
  rec.actions = rec.primitives = 0;
  rec.trace.clear();  // credit never crosses from one episode into the next
  rec.answered.clear();
  rec.last_state.reset();
  rec.last_action.reset();
  const bool has_mission = !rec.eval && rec.mission && rec.mission->episode == m.episode;
  rec.episode_stage = has_mission ? rec.mission->stage : -1;
  rec.episode_difficulty = has_mission ? rec.mission->difficulty : -1.0;
  return act(rec, int(m.state));
}

Answer Learner::act(AgentRecord& rec, int state, int excluded) {
  const int a = choose_action(rec, state, excluded);
  if (rec.explored && !config_.sarsa) rec.trace.clear();  // Watkins: a non-greedy step ends the credit chain
  rec.prev_state = rec.last_state;
  rec.prev_action = rec.last_action;
  rec.last_state = state;
  rec.last_action = a;
  ++rec.actions;
  return {a, {}};
}

// One update of equation (3) for the step in flight. A capped action (the state never
// changed within the repetition cap) is the transition s -> s with reward 0; a truncated
// episode bootstraps from Q(s', .) because the task did not end, only the clock did.
void Learner::learn(AgentRecord& rec, int state, int action, const StateMsg& m, int next_action) {
  const Transition t{state, action, m.reward, int(m.state), m.terminated, next_action};
  const double alpha = learning_rate(t.state, t.action);
  const double td_error = table_.update(t, alpha, config_.gamma);
  ++visits_(t.state, t.action);
  ++updates_;
  if (config_.lambda > 0.0) credit_trace(rec, t.state, t.action, td_error);
}

double Learner::learning_rate(int state, int action) const {
  if (config_.alpha_visits <= 0.0) return config_.alpha;
  return std::max(config_.alpha_floor, config_.alpha / (1.0 + visits_(state, action) / config_.alpha_visits));
}

// Watkins' Q(lambda) with replacing traces: the pair just updated had eligibility 1 (that
// is equation 3 itself); every earlier pair of the episode gets alpha_n(s,a) * delta * e,
// at its own learning rate, and its e decays by gamma lambda per step. Entries below 1e-3
// are dropped. The trace starts empty each episode and a non-greedy step (exploration, or
// the deadlock rule's best other action) empties it: credit through such a step would
// bootstrap a pair from values it never reached, and that diverged. SARSA(lambda) keeps it:
// its targets are the values of the actions actually taken, exploratory ones included.
void Learner::credit_trace(AgentRecord& rec, int state, int action, double td_error) {
  std::erase_if(rec.trace, [&](const TraceEntry& e) { return e.state == state && e.action == action; });
  for (TraceEntry& e : rec.trace) table_.credit(e.state, e.action, learning_rate(e.state, e.action) * td_error * e.eligibility);
  const double decay = config_.gamma * config_.lambda;
  for (TraceEntry& e : rec.trace) e.eligibility *= decay;
  std::erase_if(rec.trace, [](const TraceEntry& e) { return e.eligibility < 1e-3; });
  rec.trace.push_back({state, action, decay});
}

void Learner::finish(AgentRecord& rec, const StateMsg& m) {
  const bool goal = m.terminated && m.reward > 0.0;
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
  if (rec.eval) {
    ++eval_episodes_;
    eval_goals_ += goal;
  } else {
    ++learn_episodes_;
    learn_goals_ += goal;
    if (rec.episode_stage >= 0) curriculum_.record(rec.episode_stage, goal);
  }
  // The record has served its episode; dropping it keeps the server's memory flat however
  // many agents come and go. A mission already granted for the agent's next episode (the
  // two topics are read independently, so it can arrive first) keeps the record alive.
  if (rec.mission && rec.mission->episode > m.episode) {
    const MissionGrant next = *rec.mission;
    rec = AgentRecord();
    rec.mission = next;
    return;
  }
  agents_.erase(m.agent_id);
}

// Sets rec.explored: the answer is not one of the table's best in the state (Watkins cut).
int Learner::choose_action(AgentRecord& rec, int state, int excluded) {
  rec.explored = false;
  if (rec.eval) return config_.loop_decay < 1.0 ? loop_ranked(rec, state, excluded) : greedy_deterministic(state, excluded);
  if (std::uniform_real_distribution<double>(0.0, 1.0)(explore_rng_) < epsilon()) {
    const int a = std::uniform_int_distribution<int>(0, kNumActions - 1)(explore_rng_);
    rec.explored = table_.value(state, a) != table_.max_value(state);
    return a;
  }
  const int a = table_.greedy(state, explore_rng_, excluded);
  // The deadlock rule's "best other action" is greedy only if it ties with the best.
  rec.explored = excluded >= 0 && table_.value(state, a) != table_.max_value(state);
  return a;
}

// The loop rule: score(a) = loop_decay^k(s, a) Q(s, a), k = times a was answered in s in this
// episode; the best score wins, ties broken by greedy_deterministic's fixed rotation.
int Learner::loop_ranked(AgentRecord& rec, int state, int excluded) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double score[kNumActions];
  double best = -kInf;
  int answered[kNumActions];
  rec.answered.counts(state, kNumActions, answered);
  for (int a = 0; a < kNumActions; ++a) {
    const int k = answered[a];
    const double q = table_.value(state, a);
    const double shrink = std::pow(config_.loop_decay, double(k));  // a negative value grows more negative
    score[a] = a == excluded || !std::isfinite(q) ? -kInf : q >= 0.0 ? q * shrink : q / shrink;
    best = std::max(best, score[a]);
  }
  int ties[kNumActions], n = 0;
  for (int a = 0; a < kNumActions; ++a)
    if (a != excluded && score[a] == best) ties[n++] = a;
  const int a = n ? ties[(state * 7) % n] : greedy_deterministic(state, excluded);
  rec.answered.add(state * kNumActions + a);
  return a;
}

const AgentRecord* Learner::agent_record(const std::string& id) const {
  const auto it = agents_.find(id);
  return it == agents_.end() ? nullptr : &it->second;
}

int Learner::greedy_deterministic(int state, int excluded) const {
  int ties[kNumActions];
  const int n = table_.best_actions(state, excluded, ties);
  // A fixed rotation per state: deterministic, and an untrained state does not always "FF".
  return ties[(state * 7) % n];
}

std::optional<MissionAnswer> Learner::on_mission_request(const std::string& agent_id, std::uint32_t episode, std::string* why) {
  if (agent_id.empty()) {
    ++rejected_["empty agent_id"];
    if (why) *why = "empty agent_id";
    return std::nullopt;
  }
  AgentRecord& rec = agents_[agent_id];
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
  if (std::uniform_real_distribution<double>(0.0, 1.0)(mission_rng_) >= config_.replay) return current;
  return std::uniform_int_distribution<int>(0, current - 1)(mission_rng_);
}

void Learner::replace_table(const QValues& q) {
  if (q.rows() != table_.states()) {
    throw std::invalid_argument("table has " + std::to_string(q.rows()) + " states, the server's layout '" +
                                config_.states.name() + "' has " + std::to_string(table_.states()));
  }
  if (!q.allFinite()) throw std::invalid_argument("table has a non-finite value");
  table_.replace(q);
}

Checkpoint Learner::checkpoint() const {
  Checkpoint c;
  c.q = table_.values();
  c.states = config_.states;
  c.curriculum = curriculum_.to_json();
  c.counters = {{"learn_episodes", learn_episodes_},
                {"learn_goals", learn_goals_},
                {"updates", updates_},
                {"wall_s", wall_s_},
                {"explore_rng", rng_to_string(explore_rng_)},
                {"mission_rng", rng_to_string(mission_rng_)},
                {"visits", std::vector<std::uint32_t>(visits_.data(), visits_.data() + visits_.size())}};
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
    learn_episodes_ = c.counters.at("learn_episodes").get<std::uint64_t>();
    learn_goals_ = c.counters.at("learn_goals").get<std::uint64_t>();
    updates_ = c.counters.at("updates").get<std::uint64_t>();
    wall_offset_s_ = wall_s_ = c.counters.at("wall_s").get<double>();
    rng_from_string(explore_rng_, c.counters.at("explore_rng").get<std::string>());
    rng_from_string(mission_rng_, c.counters.at("mission_rng").get<std::string>());
    visits_.setZero(table_.states(), kNumActions);  // a store written before visit counts existed starts them at 0
    if (c.counters.contains("visits")) {
      const auto visits = c.counters.at("visits").get<std::vector<std::uint32_t>>();
      if (visits.size() != std::size_t(visits_.size())) throw std::runtime_error("bad visit counts in store");
      std::copy(visits.begin(), visits.end(), visits_.data());
    }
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

nlohmann::json Learner::status() const {
  return {{"learn_episodes", learn_episodes_},
          {"learn_goals", learn_goals_},
          {"learn_success_rate", learn_episodes_ ? double(learn_goals_) / double(learn_episodes_) : 0.0},
          {"eval_episodes", eval_episodes_},
          {"eval_goals", eval_goals_},
          {"updates", updates_},
          {"stage", curriculum_.stage()},
          {"stage_count", curriculum_.stage_count()},
          {"stage_difficulty", curriculum_.difficulty()},
          {"stage_success", curriculum_.window_success()},
          {"episodes_at_stage", curriculum_.episodes_at_stage()},
          {"epsilon", epsilon()},
          {"agents", agents_.size()},
          {"duplicates", duplicates_},
          {"abandoned_episodes", abandoned_},
          {"rejected", rejected_},
          {"rejected_total", rejected_total()},
          {"table_hash", table_.hash()},
          {"wall_s", wall_s_},
          {"config", to_json(config_)}};
}

}  // namespace vbrl
