// store_curve: prints a qserver store's accumulated goals against learning episodes as CSV rows
// `x,series,seed,y` for report/plots.py series: x = learning episode number (arrival order at the server,
// over all agents, from 1), y = goals scored in learning episodes 1..x (the paper's Fig. 4).
// Evaluation episodes are left out. The store is opened read-only, so this can run beside a
// live qserver. Exit 1, with the reason on stderr, for a missing or foreign store or one with no
// learning episodes.
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "server/episode_record.h"
#include "server/store.h"

namespace {

struct CurveOptions {
  std::string store_path;
  std::string series;
  std::string seed;
  int every = 10;       // print every k-th episode (and always the last)
  bool header = false;  // print the CSV header line first
};

int run(const CurveOptions& options) {
  try {
    const vbrl::Store store(options.store_path, vbrl::Store::Mode::kReadOnly);
    const std::vector<vbrl::EpisodeRecord> learning = store.episodes(false);
    if (learning.empty()) {
      std::cerr << "store_curve: store " << options.store_path << " has no learning episodes\n";
      return 1;
    }
    if (options.header) std::cout << "x,series,seed,y\n";
    long goals = 0;
    for (std::size_t k = 0; k < learning.size(); ++k) {
      goals += learning[k].goal;
      const std::size_t episode = k + 1;
      if (episode % options.every == 0 || episode == learning.size()) {
        std::cout << episode << ',' << options.series << ',' << options.seed << ',' << goals << '\n';
      }
    }
  } catch (const vbrl::StoreError& e) {
    std::cerr << "store_curve: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CurveOptions options;
  CLI::App app{"Print a qserver store's accumulated goals against learning episodes as CSV "
               "(x,series,seed,y) for report/plots.py series."};
  app.add_option("--store", options.store_path, "SQLite store written by qserver")->required();
  app.add_option("--series", options.series, "series name written in every row")->required();
  app.add_option("--seed", options.seed, "seed label written in every row")->required();
  app.add_option("--every", options.every, "print every k-th learning episode (and the last)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--header", options.header, "print the header line x,series,seed,y first");
  CLI11_PARSE(app, argc, argv);
  if (options.series.find(',') != std::string::npos || options.seed.find(',') != std::string::npos) {
    std::cerr << "store_curve: --series and --seed must not contain commas\n";
    return 1;
  }
  return run(options);
}
