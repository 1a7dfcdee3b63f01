// path_pairs: one table's greedy outcomes through robot_emulator (--emulator, its --log CSV)
// and through sim_agent (--trace, its --trace CSV of the same starts), compared start by start
// (paired_outcomes.h). Prints "paired over N starts: both K, only the emulator A, only the
// simulator B, neither C; McNemar p P" (--json: one JSON object). Exit 1 with the reason on
// stderr when a file is bad or no start is in both.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <iostream>

#include "report/paired_outcomes.h"
#include "report/trace_csv.h"

int main(int argc, char** argv) {
  CLI::App app{"path_pairs: one table's outcomes through robot_emulator and through sim_agent, start by start, with McNemar's exact test"};
  std::string emulator_csv, trace_csv;
  bool json = false;
  app.add_option("--emulator", emulator_csv, "robot_emulator --log CSV")->required();
  app.add_option("--trace", trace_csv, "sim_agent --trace CSV of the same starts")->required();
  app.add_flag("--json", json, "print one JSON object");
  CLI11_PARSE(app, argc, argv);
  try {
    std::map<long, bool> simulated;
    for (const auto& [id, episode] : vbrl::report::read_trace(trace_csv)) simulated[id + 1] = episode.goal();  // run_episode from 0
    const vbrl::report::PairedOutcomes p = vbrl::report::pair_outcomes(vbrl::report::read_emulator_outcomes(emulator_csv), simulated);
    if (p.starts() == 0) throw vbrl::report::InputError("no start is in both " + emulator_csv + " and " + trace_csv);
    if (json) {
      std::cout << nlohmann::json{{"starts", p.starts()}, {"both", p.both}, {"only_emulator", p.only_first},
                                  {"only_simulator", p.only_second}, {"neither", p.neither}, {"mcnemar_p", p.mcnemar_p()}}
                       .dump()
                << "\n";
    } else {
      std::cout << fmt::format("paired over {} starts: both {}, only the emulator {}, only the simulator {}, neither {}; McNemar p {:.3f}\n",
                               p.starts(), p.both, p.only_first, p.only_second, p.neither, p.mcnemar_p());
    }
  } catch (const vbrl::report::InputError& e) {
    std::cerr << "path_pairs: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
