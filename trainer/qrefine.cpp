// qrefine: the policy search (policy_search.h) on a qserver store's table, in the simulator,
// written to a new store. The main job runs it between learning and evaluation:
//   qctl save --path learned.sqlite; qrefine --store learned.sqlite --out refined.sqlite;
//   qctl load refined.sqlite
// The search plays episodes with the evaluation rules the store's server was configured with
// (its config document: chatter_rule, loop_decay) in the store's state layout, geometric
// vision. The new store holds the whole checkpoint of the old one (curriculum, counters,
// config) with the searched table, and the search's counts under config "policy_search".
// The input is only read, and an existing output is never overwritten: nothing learned is lost.
//
// Prints one line of counts; with --json one JSON object instead. While it searches, a progress
// line on stderr (common/progress_line.h): tries done of --tries, the rate, the time left (the
// work budget may end it sooner), changes kept and goals; rewritten in place on a terminal,
// else a plain line every --progress seconds when something changed.
// Exit status: 0 done, 1 the input store is unreadable or unfit or the output exists.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/progress_line.h"
#include "trainer/policy_search.h"
#include "server/store.h"

namespace {

// The evaluation rules the store's server ran with, from its config document.
vbrl::LearnerConfig rules_of(const vbrl::Checkpoint& c, const std::string& path) {
  vbrl::LearnerConfig rules;
  rules.states = c.states;
  try {
    rules.chatter_rule = c.config.at("chatter_rule").get<bool>();
    rules.loop_decay = c.config.at("loop_decay").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw vbrl::StoreError(path + ": the config document lacks the evaluation rules (" + e.what() + ")");
  }
  if (!(rules.loop_decay >= 0.0 && rules.loop_decay <= 1.0))
    throw vbrl::StoreError(path + ": loop_decay " + std::to_string(rules.loop_decay) + " is not in [0, 1]");
  return rules;
}

}  // namespace

int main(int argc, char** argv) {
  std::string in, out;
  vbrl::PolicySearchConfig search;
  bool json = false;
  double progress_period_s = 10.0;
  CLI::App app{"qrefine: search the greedy policy of a qserver store's table in the simulator; write a new store"};
  app.add_option("--store", in, "the learned store (qserver --store, or qctl save --path)")->required();
  app.add_option("--out", out, "the new store to write (must not exist)")->required();
  app.add_option("--tries", search.tries, "candidate changes")->check(CLI::NonNegativeNumber);
  app.add_option("--starts", search.starts, "training starts at d = 1 (N/6, N/3, N/3 at d = 0, 0.3, 0.6)")->check(CLI::Range(6, 100000));
  app.add_option("--seed", search.seed, "seed of the training starts and candidate draws");
  app.add_option("--threads", search.threads, "replay threads")->check(CLI::Range(1, 64));
  app.add_option("--max-primitives", search.max_primitives, "work budget: no new try after this many simulated primitives (0: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--json", json, "print the result as one JSON object");
  app.add_option("--progress", progress_period_s, "seconds between progress lines on stderr when it is not a terminal")
      ->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);

  try {
    if (std::filesystem::exists(out)) throw vbrl::StoreError(out + " exists; qrefine never overwrites a store");
    vbrl::Checkpoint c = vbrl::read_checkpoint_file(in);
    const vbrl::LearnerConfig rules = rules_of(c, in);
    vbrl::SimRobotConfig robot;
    robot.discretiser.layout = c.states;
    const std::uint64_t hash_before = vbrl::QTable(c.q).hash();
    vbrl::ProgressOptions progress_options;
    // Measured in tries, or in simulated primitives when a work budget ends the search first.
    const bool budget = search.max_primitives > 0;
    progress_options.what = budget ? "policy search primitives" : "policy search tries";
    progress_options.total = budget ? double(search.max_primitives) : double(search.tries);
    progress_options.period_s = progress_period_s;
    vbrl::ProgressLine progress(progress_options);
    const auto done_of = [budget](const vbrl::PolicySearchResult& p) { return budget ? double(p.primitives) : double(p.tries); };
    const auto counts_of = [&](const vbrl::PolicySearchResult& p) {
      return (budget ? "tries " + std::to_string(p.tries) + "/" + std::to_string(search.tries) + " | " : std::string()) +
             std::to_string(p.accepted) + " kept | goals on " + std::to_string(p.starts) + " starts " +
             std::to_string(p.goals_before) + " -> " + std::to_string(p.goals_after);
    };
    search.on_try = [&](const vbrl::PolicySearchResult& so_far) { progress.update(done_of(so_far), counts_of(so_far)); };
    const vbrl::PolicySearchResult r = vbrl::search_policy(rules, robot, c.q, search);
    progress.finish(done_of(r), counts_of(r));
    c.q = r.q;
    const nlohmann::json counts = vbrl::to_json(r, search);
    c.config["policy_search"] = counts;
    vbrl::Store(out).save_checkpoint(c);
    nlohmann::json report = counts;
    report.update({{"store", in}, {"out", out}, {"states", c.states.name()}, {"table_hash_before", hash_before},
                   {"table_hash_after", vbrl::QTable(r.q).hash()}});
    if (json) {
      std::cout << report.dump() << "\n";
    } else {
      std::cout << "qrefine: " << r.accepted << " of " << r.tries << " changes kept; goals on " << r.starts
                << " training starts " << r.goals_before << " -> " << r.goals_after << " in " << r.seconds << " s; wrote "
                << out << "\n";
    }
  } catch (const std::exception& e) {  // StoreError, or the search refusing the table
    std::cerr << "qrefine: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
