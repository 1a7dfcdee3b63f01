// policy_search.cpp: rollouts of the greedy policy and the accept-if-more-goals search.
#include "policy_search.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "spec_evaluation.h"
#include "start_sampler.h"

namespace vbrl {
namespace {

// Streams of the search's two generators, apart from each other and from plain seeds.
constexpr std::uint64_t kStartStream = 0x5eedf00dULL;
constexpr std::uint64_t kDrawStream = 0xc0ffee11ULL;

struct Episode {
  bool goal = false;
  std::vector<int> visited;  // states seen, sorted, each once
  bool visits(int s) const { return std::binary_search(visited.begin(), visited.end(), s); }
};

// One greedy episode from start number j, with the states it visited.
Episode play(Learner& learner, SimRobot& robot, const StartConfig& start, int j) {
  Episode e;
  e.goal = play_greedy(learner, robot, start, j, [&](int state) { e.visited.push_back(state); }) == Outcome::kGoal;
  std::sort(e.visited.begin(), e.visited.end());
  e.visited.erase(std::unique(e.visited.begin(), e.visited.end()), e.visited.end());
  return e;
}

// The training starts of step 1 (policy_search.h).
std::vector<StartConfig> training_starts(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed ^ kStartStream);
  std::vector<StartConfig> starts;
  for (const auto& [d, count] : {std::pair{0.0, n / 6}, {0.3, n / 3}, {0.6, n / 3}, {1.0, n}})
    for (int i = 0; i < count; ++i) starts.push_back(sample_start(d, rng));
  return starts;
}

// Plays the listed starts with table q on `workers` threads; out[k] is the episode of which[k].
class Replayer {
 public:
  Replayer(const LearnerConfig& rules, const SimRobotConfig& robot, int threads) {
    learners_.reserve(threads);
    robots_.reserve(threads);
    for (int t = 0; t < threads; ++t) {
      learners_.emplace_back(rules);
      robots_.emplace_back(robot);
    }
  }
  std::vector<Episode> play_all(const QValues& q, const std::vector<StartConfig>& starts, const std::vector<int>& which) {
    std::vector<Episode> out(which.size());
    const int n = int(learners_.size());
    auto work = [&](int t) {
      learners_[t].replace_table(q);
      for (std::size_t k = t; k < which.size(); k += n) out[k] = play(learners_[t], robots_[t], starts[which[k]], which[k]);
      learners_[t].drain_finished();  // the episode log of replays is not kept
    };
    std::vector<std::thread> threads;
    for (int t = 1; t < n; ++t) threads.emplace_back(work, t);
    work(0);
    for (std::thread& th : threads) th.join();
    return out;
  }

 private:
  std::vector<Learner> learners_;
  std::vector<SimRobot> robots_;
};

int count_goals(const std::vector<Episode>& episodes) {
  return int(std::count_if(episodes.begin(), episodes.end(), [](const Episode& e) { return e.goal; }));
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
  const int s = pick.visited[draw() % pick.visited.size()];
  const double best = q.row(s).maxCoeff();
  int others[kNumActions], n = 0;
  for (int b = 0; b < kNumActions; ++b)
    if (q(s, b) < best) others[n++] = b;
  return Candidate{s, n ? others[draw() % n] : -1};
}

// Makes c.action greedy in c.state, replays the episodes that visited the state, and keeps the
// change (and their new episodes) if the goals rose; otherwise restores the value.
bool keep_if_better(QValues& q, const Candidate& c, std::vector<Episode>& episodes, const std::vector<StartConfig>& starts,
                    Replayer& replayer) {
  const double old = q(c.state, c.action), best = q.row(c.state).maxCoeff();
  q(c.state, c.action) = best + 1e-3 * std::abs(best) + 1e-12;
  std::vector<int> affected;
  for (std::size_t j = 0; j < episodes.size(); ++j)
    if (episodes[j].visits(c.state)) affected.push_back(int(j));
  std::vector<Episode> replayed = replayer.play_all(q, starts, affected);
  int gained = 0;
  for (std::size_t k = 0; k < affected.size(); ++k) gained += int(replayed[k].goal) - int(episodes[affected[k]].goal);
  if (gained <= 0) {
    q(c.state, c.action) = old;
    return false;
  }
  for (std::size_t k = 0; k < affected.size(); ++k) episodes[affected[k]] = std::move(replayed[k]);
  return true;
}

}  // namespace

PolicySearchResult search_policy(const LearnerConfig& rules, const SimRobotConfig& robot, const QValues& learned,
                                 const PolicySearchConfig& config) {
  check(rules, learned, config);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<StartConfig> starts = training_starts(config.starts, config.seed);
  Replayer replayer(rules, robot, config.threads);
  std::vector<int> all(starts.size());
  for (std::size_t j = 0; j < all.size(); ++j) all[j] = int(j);
  std::vector<Episode> episodes = replayer.play_all(learned, starts, all);

  PolicySearchResult result{learned, 0, 0, int(starts.size()), count_goals(episodes), 0, 0};
  std::mt19937_64 draw(config.seed ^ kDrawStream);
  for (; result.tries < config.tries; ++result.tries) {
    const std::optional<Candidate> c = draw_candidate(result.q, episodes, draw);
    if (!c) break;  // every start scores
    if (c->action >= 0 && keep_if_better(result.q, *c, episodes, starts, replayer)) ++result.accepted;
  }
  result.goals_after = count_goals(episodes);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

nlohmann::json to_json(const PolicySearchResult& r, const PolicySearchConfig& c) {
  return {{"tries", r.tries},         {"accepted", r.accepted},       {"starts", r.starts},
          {"goals_before", r.goals_before}, {"goals_after", r.goals_after}, {"search_s", r.seconds},
          {"seed", c.seed},            {"threads", c.threads}};
}

}  // namespace vbrl
