// results_report: the statistics and the text of deploy/reproduce.sh. `render RUN OUT` writes
// RESULTS.md from a run directory (results_render.h); the other subcommands answer the
// questions reproduce.sh must settle while it runs, from the raw files it has so far:
//   reached FILE KEY MIN         exit 0 if the JSON line's KEY is at least MIN, else 1
//   nearest KEY TARGET L=FILE..  prints the label L whose JSON line's KEY is nearest TARGET
//   common-goals A B COUNT       ids both draw_paths --list CSVs score from a lost-ball start
//   exp1-curve RUN AXIS          section 1's plot CSV, AXIS episodes or train_s
//   manifest-keys                the keys manifest.txt must hold (results_manifest.h), one a line
#include <CLI/CLI.hpp>
#include <cmath>
#include <ctime>
#include <fstream>
#include <iostream>
#include <limits>

#include "report/results_figures.h"
#include "report/results_manifest.h"
#include "report/results_render.h"
#include "report/trace_csv.h"

namespace {

using vbrl::report::InputError;
using vbrl::report::RunDirectory;

std::string nearest(const std::string& key, double target, const std::vector<std::string>& labelled) {
  std::string best;
  double best_error = std::numeric_limits<double>::infinity();
  for (const std::string& item : labelled) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw InputError("nearest: expected LABEL=FILE, got '" + item + "'");
    const std::string file = item.substr(eq + 1);
    const double error = std::abs(vbrl::report::number_at(vbrl::report::read_json_line(file), key, file) - target);
    if (error < best_error) {
      best_error = error;
      best = item.substr(0, eq);
    }
  }
  return best;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw InputError(path + ": cannot write");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"results_report: RESULTS.md and the statistics of a deploy/reproduce.sh run"};
  app.require_subcommand(1);
  std::string run_dir, out, file, key, axis, list_a, list_b;
  double bound = 0;
  std::size_t count = 3;
  std::vector<std::string> labelled;

  CLI::App* render = app.add_subcommand("render", "write RESULTS.md from a run directory");
  render->add_option("run", run_dir, "the run directory")->required();
  render->add_option("out", out, "the markdown file to write")->required();
  CLI::App* reached = app.add_subcommand("reached", "exit 0 if a JSON line's number is at least a bound");
  reached->add_option("file", file)->required();
  reached->add_option("key", key)->required();
  reached->add_option("min", bound)->required();
  CLI::App* near = app.add_subcommand("nearest", "the label whose JSON line's number is nearest a target");
  near->add_option("key", key)->required();
  near->add_option("target", bound)->required();
  near->add_option("files", labelled, "LABEL=FILE")->required();
  CLI::App* common = app.add_subcommand("common-goals", "episode ids two draw_paths --list CSVs both score from a lost ball");
  common->add_option("a", list_a)->required();
  common->add_option("b", list_b)->required();
  common->add_option("count", count)->required();
  CLI::App* curve = app.add_subcommand("exp1-curve", "section 1's plot CSV");
  curve->add_option("run", run_dir)->required();
  curve->add_option("axis", axis)->required()->check(CLI::IsMember({"episodes", "train_s"}));
  CLI::App* colearn = app.add_subcommand("exp14-colearn-curve", "section 14's co-learning plot CSV");
  colearn->add_option("run", run_dir)->required();
  CLI::App* keys = app.add_subcommand("manifest-keys", "the keys manifest.txt must hold, one a line, in order");
  CLI11_PARSE(app, argc, argv);

  try {
    if (*render) {
      write_file(out, vbrl::report::render_results(RunDirectory(run_dir), std::time(nullptr)));
    } else if (*reached) {
      return vbrl::report::number_at(vbrl::report::read_json_line(file), key, file) >= bound ? 0 : 1;
    } else if (*near) {
      std::cout << nearest(key, bound, labelled) << "\n";
    } else if (*common) {
      std::cout << vbrl::report::common_goal_episodes(list_a, list_b, count) << "\n";
    } else if (*curve) {
      std::cout << vbrl::report::exp1_curve_csv(RunDirectory(run_dir), axis == "train_s");
    } else if (*colearn) {
      std::cout << vbrl::report::colearn_curve_csv(RunDirectory(run_dir));
    } else if (*keys) {
      for (const vbrl::report::ManifestKey& k : vbrl::report::manifest_keys()) std::cout << k.name << "\n";
    }
  } catch (const std::exception& e) {  // InputError, or JSON of an unexpected shape
    std::cerr << "results_report: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
