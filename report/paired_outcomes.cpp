// paired_outcomes.cpp: reading the emulator's outcomes, pairing, McNemar's exact test (see the header).
#include "report/paired_outcomes.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include "report/trace_csv.h"

namespace vbrl::report {

std::map<long, bool> read_emulator_outcomes(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read " + path);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty, no header row");
  const std::vector<std::string> header = split_csv_line(line);
  const auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(path + ": no column '" + name + "' (a robot_emulator --log file?)");
    return std::size_t(it - header.begin());
  };
  const std::size_t episode_col = column("episode"), outcome_col = column("outcome");
  std::map<long, bool> ended;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> fields = split_csv_line(line);
    const std::string where = path + ":" + std::to_string(number);
    if (fields.size() != header.size()) throw InputError(where + ": " + std::to_string(fields.size()) + " fields, the header has " + std::to_string(header.size()));
    const std::string& outcome = fields[outcome_col];
    if (outcome == "running") continue;
    const double episode = parse_csv_number(fields[episode_col], where);
    if (episode < 1 || episode != std::floor(episode)) throw InputError(where + ": episode '" + fields[episode_col] + "' is no number from 1");
    ended[long(episode)] = outcome == "goal";
  }
  return ended;
}

PairedOutcomes pair_outcomes(const std::map<long, bool>& first, const std::map<long, bool>& second) {
  PairedOutcomes p;
  for (const auto& [start, a] : first) {
    const auto it = second.find(start);
    if (it == second.end()) continue;
    const bool b = it->second;
    (a && b ? p.both : a ? p.only_first : b ? p.only_second : p.neither) += 1;
  }
  return p;
}

double PairedOutcomes::mcnemar_p() const {
  const int n = only_first + only_second, k = std::min(only_first, only_second);
  if (n == 0) return 1.0;
  // P(X <= k) for X ~ binomial(n, 1/2), summed in logs (n may be hundreds), doubled.
  double tail = 0.0;
  for (int i = 0; i <= k; ++i) tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  return std::min(1.0, 2.0 * tail);
}

}  // namespace vbrl::report
