// learning_curve: a store's learning curve as a PNG. It writes the store's curve.csv (the same
// columns as qexport's, server/store_export.h) and has report/plots.py draw it with matplotlib:
// x is the learning episode number (arrival order at the server, over all agents); the left
// axis is the success rate (goals / episodes) over the last N learning episodes, 0..1; the
// right axis is the curriculum stage of each episode, as a step line. The store is opened
// read-only, so this can run beside a live qserver. Exit 1, with the reason on stderr, when
// the store is missing, damaged or has no learning episodes, or the figure cannot be drawn.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "report/plot_script.h"
#include "report/trace_csv.h"
#include "server/episode_record.h"
#include "server/store.h"
#include "server/store_export.h"

namespace vbrl {
namespace {

struct CurveOptions {
  std::string store_path;
  std::string out_path;
  std::string csv_path;  // empty: the PNG's path with the extension .csv
  int window = 200;      // learning episodes in the moving success rate
  std::string title;     // empty: "learning curve: <store path>"
};

void write_curve(const std::vector<EpisodeRecord>& learning, const CurveOptions& options) {
  std::ofstream out(options.csv_path);
  if (!out) throw report::InputError("cannot write CSV file " + options.csv_path);
  write_curve_csv(learning, options.window, out);
  if (!out.flush()) throw report::InputError("cannot write CSV file " + options.csv_path);
}

// Returns the process exit code: 0 with the PNG written, 1 with the reason on stderr.
int run(CurveOptions options) {
  if (options.title.empty()) options.title = "learning curve: " + options.store_path;
  if (options.csv_path.empty()) options.csv_path = std::filesystem::path(options.out_path).replace_extension(".csv").string();
  try {
    const Store store(options.store_path, Store::Mode::kReadOnly);
    const std::vector<EpisodeRecord> learning = store.episodes(false);
    if (learning.empty()) {
      std::cerr << "learning_curve: store " << options.store_path << " has no learning episodes to plot\n";
      return 1;
    }
    write_curve(learning, options);
    const int status = report::run_plot_script(
        "learning-curve", {"--csv", options.csv_path, "--out", options.out_path, "--window", std::to_string(options.window),
                           "--eval-episodes", std::to_string(store.episode_count(true)), "--title=" + options.title});
    if (status != 0) {
      std::cerr << "learning_curve: plots.py failed (exit " << status << "), no PNG " << options.out_path << "\n";
      return 1;
    }
  } catch (const StoreError& e) {
    std::cerr << "learning_curve: " << e.what() << "\n";
    return 1;
  } catch (const report::InputError& e) {
    std::cerr << "learning_curve: " << e.what() << "\n";
    return 1;
  }
  std::cout << options.out_path << "\n";
  return 0;
}

}  // namespace
}  // namespace vbrl

int main(int argc, char** argv) {
  vbrl::CurveOptions options;
  CLI::App app{"Draw a vbrl store's learning curve (moving success rate and curriculum stage) "
               "into a PNG, from the curve.csv it writes beside it."};
  app.add_option("--store", options.store_path, "SQLite store written by qserver")->required();
  app.add_option("--out", options.out_path, "PNG file to write")->required();
  app.add_option("--csv", options.csv_path, "curve.csv to write and draw (default: --out with the extension .csv)");
  app.add_option("--window", options.window, "learning episodes in the moving success rate")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--title", options.title, "title drawn above the plot (default: the store path)");
  CLI11_PARSE(app, argc, argv);
  return vbrl::run(options);
}
