// orbit_table: the hand-written orbit policy (orbit_policy.h) as a table of camera states with
// dead-reckoned bearings, played by the evaluation of docs/EVALUATION.md, then refined by the policy search
// (policy_search.h) exactly as qrefine refines a learned table, and played again. It answers
// "can a table of camera states hold a shooter that scores from anywhere?" apart from "can
// learning find one?": learn_in_process --states LAYOUT --search-tries N is the same search
// started from Q-learning's table instead.
//
// Evaluation rules: the `beyond` preset's (chatter rule, loop decay 0.9), as learn_in_process
// and the main job use. With --out the searched table is written as a qserver store of that
// layout and those rules (qserver --store FILE --states LAYOUT serves it; qctl load reads it).
//
// Prints one JSON object: the layout and its state count, "hand_success" per d (the written
// table), "search" (the search's counts) and "success" per d (the searched table), with the
// d = 1 outcome counts of both.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "research/orbit_policy.h"
#include "trainer/policy_search.h"
#include "server/preset.h"
#include "trainer/spec_evaluation.h"
#include "server/store.h"

namespace {

struct Options {
  std::string states = "bearing=6";
  int eval_starts = 500;  // per d, as deploy/train.sh evaluates
  std::uint64_t eval_seed = 2026;
  std::string out;        // a store to write the searched table to ("" none)
  vbrl::PolicySearchConfig search;
};

// success (docs/EVALUATION.md) at every d; the d = 1 outcomes under "<key>_outcomes_d1".
nlohmann::json evaluate_all(vbrl::Learner& learner, const vbrl::SimRobotConfig& rc, const Options& o,
                            const std::string& key, nlohmann::json& out) {
  vbrl::EvalTally d1;
  nlohmann::json success = vbrl::evaluate_every_d(learner, rc, o.eval_starts, o.eval_seed, &d1);
  out[key + "_outcomes_d1"] = d1.outcomes;
  return success;
}

void refuse_existing(const std::string& path) {
  if (!path.empty() && std::filesystem::exists(path))
    throw vbrl::StoreError(path + " exists; orbit_table never overwrites a store");
}

void write_store(const std::string& path, const vbrl::Learner& learner, const nlohmann::json& search) {
  refuse_existing(path);  // again: it may have appeared while the search ran
  vbrl::Checkpoint c = learner.checkpoint();
  c.config["policy_search"] = search;
  c.config["start_table"] = "orbit_policy";
  vbrl::Store(path).save_checkpoint(c);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  vbrl::OrbitConfig orbit;
  CLI::App app{"orbit_table: a hand-written camera-state policy as a table, evaluated and policy-searched (no DDS)"};
  app.add_option("--states", o.states, "state layout with bearing sectors (as qserver --states)");
  app.add_option("--eval-starts", o.eval_starts, "evaluation starts per d")->check(CLI::PositiveNumber);
  app.add_option("--eval-seed", o.eval_seed, "seed of the evaluation starts");
  app.add_option("--search-tries", o.search.tries, "the search's candidate changes (0: no search)")->check(CLI::NonNegativeNumber);
  app.add_option("--search-starts", o.search.starts, "the search's training starts at d = 1")->check(CLI::Range(6, 100000));
  app.add_option("--seed", o.search.seed, "seed of the search's training starts and candidate draws");
  app.add_option("--search-threads", o.search.threads, "the search's replay threads")->check(CLI::Range(1, 64));
  app.add_option("--search-max-primitives", o.search.max_primitives, "the search's work budget in simulated primitives (0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--tol-deg", orbit.tol_deg, "policy: |goal - ball bearing| below which the robot goes at the ball")
      ->check(CLI::Range(0.0, 180.0));
  app.add_option("--orbit-deg", orbit.orbit_deg, "policy: the ball's bearing the orbit keeps")->check(CLI::Range(0.0, 180.0));
  app.add_option("--band-deg", orbit.band_deg, "policy: degrees either side of --orbit-deg that drive on")
      ->check(CLI::Range(0.0, 180.0));
  app.add_option("--out", o.out, "write the searched table as a qserver store (must not exist)");
  CLI11_PARSE(app, argc, argv);

  try {
    refuse_existing(o.out);  // before the search, not after it
    vbrl::LearnerConfig rules = vbrl::preset_config("beyond");
    rules.states = vbrl::StateLayout::parse(o.states);
    vbrl::SimRobotConfig rc;
    rc.discretiser.layout = rules.states;
    vbrl::Learner learner(rules);
    learner.replace_table(vbrl::orbit_table(rules.states, orbit));

    nlohmann::json out = {{"states", rules.states.name()}, {"state_count", rules.states.count()},
                          {"eval_starts", o.eval_starts}, {"eval_seed", o.eval_seed}};
    out["hand_success"] = evaluate_all(learner, rc, o, "hand", out);
    if (o.search.tries > 0) {
      const vbrl::PolicySearchResult r = vbrl::search_policy(rules, rc, learner.table().values(), o.search);
      out["search"] = vbrl::to_json(r, o.search);
      learner.replace_table(r.q);
      out["success"] = evaluate_all(learner, rc, o, "searched", out);
    }
    if (!o.out.empty()) write_store(o.out, learner, out.value("search", nlohmann::json::object()));
    std::cout << out.dump() << "\n";
  } catch (const std::exception& e) {  // a layout without bearing, a bad layout, an existing --out
    std::cerr << "orbit_table: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
