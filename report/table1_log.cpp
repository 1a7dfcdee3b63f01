// table1_log: one episode of a `sim_agent --trace` CSV as a markdown table laid out like
// Table 1 of the paper: time step, state step (counts changes of the seen state), ball and
// goal sub-states as the robot's vision saw them, the L and R motor commands, and the number of
// misdetected sub-fields. A sub-field (ball position, ball size, goal position, size,
// orientation) that differs from the noise-free state is marked with *; a lost/seen mix-up marks
// the whole sub-state.
//
// Row t is frame t (the camera frame after primitive t) and the motor command of primitive t + 1,
// the one that frame led to; the last row has no command (the episode is over). Without
// --episode, picks the goal episode of at most --max-rows frames with the most misdetected
// frames (ties: lowest id). Exit 1 with the reason on stderr when the trace is bad or holds no
// such episode.
#include <CLI/CLI.hpp>

#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "report/trace_csv.h"

namespace vbrl::report {
namespace {

struct LogOptions {
  std::optional<long> episode;
  std::string trace_path;
  int max_rows = 60;
};

std::vector<std::string> tokens(const std::string& sub_state) {
  std::vector<std::string> out;
  std::stringstream in(sub_state);
  for (std::string token; std::getline(in, token, ',');) out.push_back(token);
  return out;
}

// "(R*,F)": the seen sub-state with each token that differs from the true one starred;
// errors counts the starred tokens.
std::string mark(const std::string& seen, const std::string& truth, int& errors) {
  const std::vector<std::string> a = tokens(seen), b = tokens(truth);
  std::string out = "(";
  for (std::size_t i = 0; i < a.size(); ++i) {
    const bool wrong = a.size() != b.size() || a[i] != b[i];
    errors += wrong;
    out += (i ? "," : "") + a[i] + (wrong ? "*" : "");
  }
  return out + ")";
}

const TraceEpisode* choose(const std::map<long, TraceEpisode>& episodes, const LogOptions& options) {
  if (options.episode) {
    const auto found = episodes.find(*options.episode);
    return found == episodes.end() ? nullptr : &found->second;
  }
  const TraceEpisode* best = nullptr;
  for (const auto& [id, e] : episodes) {
    if (!e.goal() || static_cast<int>(e.rows.size()) > options.max_rows) continue;
    if (!best || e.misdetected_frames() > best->misdetected_frames()) best = &e;
  }
  return best;
}

void print_table(const TraceEpisode& e, int max_rows) {
  const int frames = static_cast<int>(e.rows.size());
  std::printf("Episode %ld (robot %s): %d frames = %.2f s simulated, %s; %d of %d frames (%.1f%%) "
              "misdetected.\n\n",
              e.id, e.agent.c_str(), frames, e.seconds(), e.goal() ? "goal" : "no goal",
              e.misdetected_frames(), frames, 100.0 * e.misdetected_frames() / frames);
  std::printf("| time step | state step | ball | goal | L | R | errors |\n");
  std::printf("|---:|---:|---|---|:-:|:-:|---:|\n");
  int state_step = 0;
  for (int t = 0; t < frames; ++t) {
    const TraceRow& row = e.rows[t];
    if (t == 0 || row.state != e.rows[t - 1].state) ++state_step;
    if (t >= max_rows) continue;  // still counted, so the closing line can say how far it went
    const StateParts seen = split_state_label(row.state), truth = split_state_label(row.true_state);
    int errors = 0;
    const std::string ball = mark(seen.ball, truth.ball, errors);
    const std::string goal = mark(seen.goal, truth.goal, errors);
    const bool changed = t == 0 || row.state != e.rows[t - 1].state;
    const std::string next = t + 1 < frames ? e.rows[t + 1].action : "";
    std::printf("| %d | %s | %s | %s | %s | %s | %s |\n", row.primitive,
                changed ? std::to_string(state_step).c_str() : "", ball.c_str(), goal.c_str(),
                next.empty() ? "-" : next.substr(0, 1).c_str(), next.empty() ? "-" : next.substr(1, 1).c_str(),
                errors ? std::to_string(errors).c_str() : "");
  }
  if (frames > max_rows) std::printf("\n(%d more frames not shown; %d state steps in all.)\n", frames - max_rows, state_step);
}

int run(const LogOptions& options) {
  try {
    const std::map<long, TraceEpisode> episodes = read_trace(options.trace_path);
    const TraceEpisode* episode = choose(episodes, options);
    if (!episode) {
      if (options.episode) {
        std::cerr << "table1_log: no episode " << *options.episode << " in " << options.trace_path << "\n";
      } else {
        std::cerr << "table1_log: no goal episode of at most " << options.max_rows << " frames in "
                  << options.trace_path << "\n";
      }
      return 1;
    }
    print_table(*episode, options.max_rows);
  } catch (const InputError& e) {
    std::cerr << "table1_log: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace vbrl::report

int main(int argc, char** argv) {
  vbrl::report::LogOptions options;
  long episode = -1;
  CLI::App app{"Print one episode of a sim_agent --trace CSV as a Table-1-like markdown table "
               "(misdetected sub-states marked with *)."};
  app.add_option("--trace", options.trace_path, "CSV written by sim_agent --trace")->required();
  app.add_option("--episode", episode, "run_episode id (default: the goal episode with the most misdetections)");
  app.add_option("--max-rows", options.max_rows, "most frames printed; also the longest episode picked")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  if (app.count("--episode")) options.episode = episode;
  return vbrl::report::run(options);
}
