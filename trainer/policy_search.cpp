// policy_search.cpp: rollouts of the greedy policy and the accept-if-more-goals search.
#include "trainer/policy_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <numeric>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/start_sampler.h"
#include "common/wire_string.h"
#include "server/wire_codec.h"
#include "trainer/spec_evaluation.h"
#include "trainer/worker_threads.h"

namespace vbrl {
namespace {

// Streams of the search's two generators, apart from each other and from plain seeds.
constexpr std::uint64_t kStartStream = 0x5eedf00dULL;
constexpr std::uint64_t kDrawStream = 0xc0ffee11ULL;
// The scoring episodes are replayed this many at a time, whatever the number of threads, so
// the replays made (and the work budget) are the same on any number of threads.
constexpr std::size_t kScoredChunk = 8;

// Where a replay can resume an episode: a report the learner had not yet answered, with the
// robot and the learner's record of the episode as they were then.
struct ResumePoint {
  InProcessAgent::Resume agent;  // the agent's link with the report in flight, and the robot
  AgentRecord record;
};

// A state an episode saw, at the first report of it; the first report of the episode has no
// point (a replay from there plays the episode again), nor has one the learner kept no record for.
struct Visit {
  int state;
  std::optional<ResumePoint> point;
};

struct Episode {
  bool goal = false;
  std::int64_t primitives = 0;               // simulated to play it
  std::vector<Visit> visits;                 // in the order first seen
  std::vector<std::pair<int, int>> by_state;  // (state, its index in visits), sorted

  void index() {
    by_state.clear();
    for (std::size_t k = 0; k < visits.size(); ++k) by_state.emplace_back(visits[k].state, int(k));
    std::sort(by_state.begin(), by_state.end());
  }
  // Index in visits of state s's first visit, -1 if never.
  int first_visit(int s) const {
    const auto it = std::lower_bound(by_state.begin(), by_state.end(), std::pair{s, -1});
    return it != by_state.end() && it->first == s ? it->second : -1;
  }
  bool visits_state(int s) const { return first_visit(s) >= 0; }
};

// A replayed episode: the old one's first `kept` visits (its play up to the changed state is
// the same), then `rest`.
struct Replay {
  bool goal = false;
  int kept = 0;
  std::vector<Visit> rest;
  std::int64_t primitives = 0;  // simulated to replay it
};

// The player's observer while it plays: notes, for each state not yet seen, a visit with its
// resume point (the report not yet answered).
class VisitRecorder {
 public:
  VisitRecorder(GreedyPlayer& player, std::vector<char> seen, std::vector<Visit>& out)
      : player_(player), seen_(std::move(seen)), out_(out) {
    player_.agent().observe(std::ref(*this));
  }
  ~VisitRecorder() { player_.agent().observe({}); }
  VisitRecorder(const VisitRecorder&) = delete;
  VisitRecorder& operator=(const VisitRecorder&) = delete;

  void operator()(const vbrl_msg_StateReport& m) {
    if (seen_[m.state]) return;
    seen_[m.state] = 1;
    std::optional<ResumePoint> point;  // none: a replay from here plays the episode again
    const AgentRecord* record = m.seq > 0 ? player_.learner().agent_record(from_wire(m.agent_id)) : nullptr;
    if (record) point = ResumePoint{player_.agent().resume_point(), *record};
    out_.push_back({int(m.state), std::move(point)});
  }

 private:
  GreedyPlayer& player_;
  std::vector<char> seen_;  // per state
  std::vector<Visit>& out_;
};

std::size_t state_count(GreedyPlayer& player) { return std::size_t(player.learner().config().states.count()); }

// Episode j from its start, with the states it visited.
Episode play(GreedyPlayer& player, const StartConfig& start, int j) {
  Episode e;
  {
    VisitRecorder recorder(player, std::vector<char>(state_count(player), 0), e.visits);
    e.goal = player.play(start, j) == Outcome::kGoal;
  }
  e.primitives = player.agent().robot().world().primitives();
  e.index();
  return e;
}

// Episode j replayed with a table changed in state s only: the same as `old` up to s's first
// visit, resumed there (resume false: played again from the start).
Replay replay(GreedyPlayer& player, const StartConfig& start, int j, const Episode& old, int s, bool resume) {
  const int k = old.first_visit(s);
  const Visit& v = old.visits[std::size_t(k)];
  if (!v.point || !resume) {  // the first report: play it all again
    Episode e = play(player, start, j);
    return {e.goal, 0, std::move(e.visits), e.primitives};
  }
  const vbrl_msg_StateReport& report = v.point->agent.link.last_report();
  if (report.terminated || report.truncated)  // the last report: no answer to change
    return {old.goal, int(old.visits.size()), {}, 0};
  Replay r{false, k, {}, 0};
  std::vector<char> seen(state_count(player), 0);
  for (int i = 0; i < k; ++i) seen[old.visits[i].state] = 1;
  player.learner().restore_agent_record(from_wire(report.agent_id), v.point->record);
  {
    VisitRecorder recorder(player, std::move(seen), r.rest);
    r.goal = player.finish(v.point->agent) == Outcome::kGoal;
  }
  r.primitives = player.agent().robot().world().primitives() - v.point->agent.robot.body.world.primitives();
  return r;
}

// The episode a replay describes, made from the old one.
void apply(Episode& old, Replay&& r) {
  old.goal = r.goal;
  old.visits.resize(std::size_t(r.kept));
  for (Visit& v : r.rest) old.visits.push_back(std::move(v));
  old.index();
}

// The training starts of step 1 (policy_search.h).
std::vector<StartConfig> training_starts(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ kStartStream);
  std::vector<StartConfig> starts;
  for (const auto& [d, count] : {std::pair{0.0, n / 6}, {0.3, n / 3}, {0.6, n / 3}, {1.0, n}})
    for (int i = 0; i < count; ++i) starts.push_back(sample_start(d, rng));
  return starts;
}

// One thread's Learner and the greedy player it answers.
struct Seat {
  Seat(const LearnerConfig& rules, const SimRobotConfig& robot) : learner(rules), player(learner, robot) {}
  Learner learner;
  GreedyPlayer player;
};

// Plays or replays listed episodes with table q, on its threads (one seat each).
class Replayer {
 public:
  Replayer(const LearnerConfig& rules, const SimRobotConfig& robot, int threads, bool resume) : resume_(resume) {
    for (int t = 0; t < threads; ++t) seats_.push_back(std::make_unique<Seat>(rules, robot));
  }
  // The table every later play and replay answers with, copied once into each thread's learner.
  void load(const QValues& q) {
    for (auto& seat : seats_) seat->learner.replace_table(q);
  }

  // Episodes of all starts from the beginning; out[j] is start j's.
  std::vector<Episode> play_all(const std::vector<StartConfig>& starts) {
    std::vector<Episode> out(starts.size());
    std::vector<std::size_t> order(starts.size());
    std::iota(order.begin(), order.end(), 0);
    on_threads(order, [&](GreedyPlayer& p, std::size_t j) { out[j] = play(p, starts[j], int(j)); });
    return out;
  }
  // Replays of episodes `which` after a change of the loaded table in state s; out[k] is which[k]'s.
  std::vector<Replay> replay_all(const std::vector<StartConfig>& starts, const std::vector<Episode>& episodes,
                                 const std::vector<int>& which, int s) {
    std::vector<Replay> out(which.size());
    on_threads(longest_first(episodes, which), [&](GreedyPlayer& p, std::size_t k) {
      out[k] = replay(p, starts[which[k]], which[k], episodes[which[k]], s, resume_);
    });
    return out;
  }

 private:
  // Indices into `which`, the longest old episodes first: taken in this order by whichever
  // thread is free, the threads finish together.
  static std::vector<std::size_t> longest_first(const std::vector<Episode>& episodes, const std::vector<int>& which) {
    std::vector<std::size_t> order(which.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return episodes[which[a]].primitives > episodes[which[b]].primitives;
    });
    return order;
  }

  // job(player, k) for every k of `order`, each k taken by the next free thread
  // (worker_threads.h): each job writes only its own output, so the outputs do not depend on
  // which thread ran it.
  template <class Job>
  void on_threads(const std::vector<std::size_t>& order, Job job) {
    try {
      on_workers(int(seats_.size()), int(order.size()), [&](int w, int i) { job(seats_[std::size_t(w)]->player, order[std::size_t(i)]); });
    } catch (...) {
      drain_seats();
      throw;
    }
    drain_seats();
  }
  void drain_seats() {
    for (auto& seat : seats_) seat->learner.drain_finished();  // the episode log of replays is not kept
  }

  bool resume_;
  std::vector<std::unique_ptr<Seat>> seats_;
};

template <class Played>  // Episode or Replay
int count_goals(const std::vector<Played>& played) {
  return int(std::count_if(played.begin(), played.end(), [](const Played& e) { return e.goal; }));
}

template <class Played>
std::int64_t count_primitives(const std::vector<Played>& played) {
  std::int64_t n = 0;
  for (const Played& e : played) n += e.primitives;
  return n;
}

void check(const LearnerConfig& rules, const QValues& learned, const PolicySearchConfig& c) {
  if (learned.rows() != rules.states.count())
    throw std::invalid_argument("policy search: the table has " + std::to_string(learned.rows()) + " rows, layout '" +
                                rules.states.name() + "' has " + std::to_string(rules.states.count()));
  if (!learned.allFinite()) throw std::invalid_argument("policy search: the table holds a non-finite value");
  if (c.tries < 0 || c.starts < 6 || c.threads < 1 || c.threads > 64)
    throw std::invalid_argument("policy search: tries must be >= 0, starts >= 6, threads in 1..64");
}

// Step 3's candidate: state s, and the action to make greedy there (-1: every action of s
// ties, nothing to try).
struct Candidate {
  int state;
  int action;
};

// A state visited by a random failed episode and a random action of lower value than its best;
// nullopt when no episode failed.
std::optional<Candidate> draw_candidate(const QValues& q, const std::vector<Episode>& episodes, std::mt19937_64& draw) {
  std::vector<int> failed;
  for (std::size_t j = 0; j < episodes.size(); ++j)
    if (!episodes[j].goal) failed.push_back(int(j));
  if (failed.empty()) return std::nullopt;
  const Episode& pick = episodes[failed[draw() % failed.size()]];
  const int s = pick.by_state[draw() % pick.by_state.size()].first;
  const double best = q.row(s).maxCoeff();
  int others[kNumActions], n = 0;
  for (int b = 0; b < kNumActions; ++b)
    if (q(s, b) < best) others[n++] = b;
  return Candidate{s, n ? others[draw() % n] : -1};
}

// Replays episodes `which` after a change in state s, in order and `chunk` at a time, until
// stop(the replays so far) is true; returns those replays (out[k] is which[k]'s).
template <class Stop>
std::vector<Replay> replay_until(const std::vector<StartConfig>& starts, const std::vector<Episode>& episodes,
                                 const std::vector<int>& which, int s, Replayer& replayer, std::size_t chunk, Stop stop) {
  std::vector<Replay> out;
  for (std::size_t k = 0; k < which.size() && !stop(out); k += chunk) {
    const std::vector<int> part(which.begin() + k, which.begin() + std::min(which.size(), k + chunk));
    for (Replay& r : replayer.replay_all(starts, episodes, part, s)) out.push_back(std::move(r));
  }
  return out;
}

// Makes c.action greedy in c.state, replays the episodes that visited the state, and keeps the
// change (and their new episodes) if the goals rose; otherwise restores the value. Only the
// visiting episodes can change, and each only from its first visit of the state on (a replay
// resumes it there). The failed ones can only gain a goal, the scoring ones only lose one. So
// the failed ones are replayed first; no gain is a rejection without replaying the rest, and
// the scoring ones stop as soon as their losses reach the gains. The decision is the one a
// full replay would make.
bool keep_if_better(QValues& q, const Candidate& c, std::vector<Episode>& episodes, const std::vector<StartConfig>& starts,
                    Replayer& replayer, std::int64_t& primitives) {
  const double old = q(c.state, c.action), best = q.row(c.state).maxCoeff();
  q(c.state, c.action) = best + 1e-3 * std::abs(best) + 1e-12;
  std::vector<int> failed, scored;
  for (std::size_t j = 0; j < episodes.size(); ++j)
    if (episodes[j].visits_state(c.state)) (episodes[j].goal ? scored : failed).push_back(int(j));
  replayer.load(q);
  std::vector<Replay> now_failed = replayer.replay_all(starts, episodes, failed, c.state);
  const int gains = count_goals(now_failed);
  const auto losses_reach_gains = [&](const std::vector<Replay>& so_far) {
    return int(so_far.size()) - count_goals(so_far) >= gains;
  };
  std::vector<Replay> now_scored;
  if (gains > 0) now_scored = replay_until(starts, episodes, scored, c.state, replayer, kScoredChunk, losses_reach_gains);
  primitives += count_primitives(now_failed) + count_primitives(now_scored);
  if (gains == 0 || losses_reach_gains(now_scored)) {
    q(c.state, c.action) = old;
    return false;
  }
  for (std::size_t k = 0; k < failed.size(); ++k) apply(episodes[failed[k]], std::move(now_failed[k]));
  for (std::size_t k = 0; k < scored.size(); ++k) apply(episodes[scored[k]], std::move(now_scored[k]));
  return true;
}

// The counts after try result.tries (0-based, so tries + 1 are done), without the table.
void report_try(const PolicySearchResult& result, const std::vector<Episode>& episodes,
                const std::function<void(const PolicySearchResult&)>& on_try) {
  PolicySearchResult so_far;
  so_far.tries = result.tries + 1;
  so_far.accepted = result.accepted;
  so_far.starts = result.starts;
  so_far.goals_before = result.goals_before;
  so_far.goals_after = count_goals(episodes);
  so_far.primitives = result.primitives;
  on_try(so_far);
}

}  // namespace

PolicySearchResult search_policy(const LearnerConfig& rules, const SimRobotConfig& robot, const QValues& learned,
                                 const PolicySearchConfig& config) {
  check(rules, learned, config);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<StartConfig> starts = training_starts(config.starts, config.seed);
  Replayer replayer(rules, robot, config.threads, config.resume);
  replayer.load(learned);
  std::vector<Episode> episodes = replayer.play_all(starts);

  PolicySearchResult result{learned, 0, 0, int(starts.size()), count_goals(episodes), 0, count_primitives(episodes), 0};
  std::mt19937_64 draw(config.seed ^ kDrawStream);
  for (; result.tries < config.tries; ++result.tries) {
    if (config.max_primitives > 0 && result.primitives >= config.max_primitives) break;  // the work budget is spent
    const std::optional<Candidate> c = draw_candidate(result.q, episodes, draw);
    if (!c) break;  // every start scores
    if (c->action >= 0 && keep_if_better(result.q, *c, episodes, starts, replayer, result.primitives)) ++result.accepted;
    if (config.on_try) report_try(result, episodes, config.on_try);
  }
  result.goals_after = count_goals(episodes);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

nlohmann::json to_json(const PolicySearchResult& r, const PolicySearchConfig& c) {
  return {{"tries", r.tries},         {"accepted", r.accepted},       {"starts", r.starts},
          {"goals_before", r.goals_before}, {"goals_after", r.goals_after}, {"search_s", r.seconds},
          {"primitives", r.primitives}, {"max_primitives", c.max_primitives}, {"seed", c.seed}, {"threads", c.threads}};
}

}  // namespace vbrl
