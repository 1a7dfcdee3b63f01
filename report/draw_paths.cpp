// draw_paths: top-down pictures of episodes from a `sim_agent --trace` CSV, one panel per
// episode side by side (the paper's Fig. 5): the field line and goal, the robot centre's path
// (dark blue while the ball is in view, orange while it is lost: finding), the robot's outline
// every --outline-every primitives (15 = 0.5 s), the ball's path in red, start and end marked.
// It writes the chosen episodes' rows to a CSV (--csv) and report/plots.py draws them with
// matplotlib, in field units on equal axes.
//
// `--list` prints one CSV row per episode instead (id, length, outcome, whether the first frame
// had lost the ball), so a script can choose episodes; `--pick N` chooses N itself: episodes
// that start with the ball lost and end in a goal first, then other goals, then the rest, each
// group in id order. The chosen ids are printed on stdout. Exit 1 with the reason on stderr
// for a bad trace, an unknown episode id or an unwritable PNG.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/field.h"
#include "report/plot_script.h"
#include "report/trace_csv.h"

namespace vbrl::report {
namespace {

struct PathOptions {
  std::string trace_path;
  std::string out_path;
  std::string csv_path;        // the drawn episodes' rows; empty: --out with the extension .csv
  std::string title;
  std::vector<long> episodes;  // run_episode ids to draw
  int pick = 0;                // choose this many when no ids are given
  int outline_every = 15;      // primitives between robot outlines (15 = 0.5 s)
  bool list = false;
};

bool ball_lost(const TraceRow& row) { return split_state_label(row.state).ball.rfind("lost", 0) == 0; }

std::string outcome(const TraceEpisode& episode) {
  // The trace has no outcome column: it is read from the last frame.
  if (episode.goal()) return "goal";
  const TraceRow& last = episode.rows.back();
  if (last.primitive >= field::kEpisodePrimitiveLimit) return "truncated (60 s)";
  const auto outside = [](double v) { return v < 0 || v > field::kSide; };
  if (outside(last.ball_x) || outside(last.ball_y)) return "ball out";
  return "robot out";
}

// A CSV field, double-quoted when it holds a comma or a quote (state labels hold commas).
std::string quoted(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + '"';
}

// The drawn episodes for plots.py's paths figure: one row per primitive, positions in field
// units, ball_lost 1 while the robot's vision has lost the ball, and each episode's caption
// (outcome, the state its first frame saw, its simulated length in s) on every row.
void write_paths_csv(const std::vector<const TraceEpisode*>& episodes, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw InputError("cannot write CSV file " + path);
  out << std::setprecision(10);
  out << "episode,primitive,robot_x,robot_y,robot_heading_deg,ball_x,ball_y,ball_lost,outcome,first_state,seconds\n";
  for (const TraceEpisode* e : episodes) {
    const std::string caption = quoted(outcome(*e)) + ',' + quoted(e->rows.front().state) + ',';
    for (const TraceRow& r : e->rows) {
      out << e->id << ',' << r.primitive << ',' << r.robot_x << ',' << r.robot_y << ',' << r.robot_heading_deg << ','
          << r.ball_x << ',' << r.ball_y << ',' << ball_lost(r) << ',' << caption << e->seconds() << '\n';
    }
  }
  if (!out.flush()) throw InputError("cannot write CSV file " + path);
}

// Draws the episodes with plots.py, the field's geometry from common/field.h; 0 or its exit status.
int plot_paths(const std::vector<const TraceEpisode*>& episodes, const PathOptions& options) {
  write_paths_csv(episodes, options.csv_path);
  auto text = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  return run_plot_script(
      "paths", {"--csv", options.csv_path, "--out", options.out_path, "--title=" + options.title, "--outline-every",
                std::to_string(options.outline_every), "--field-side", text(field::kSide), "--goal-left",
                text(field::kGoalLeftPostX), "--goal-right", text(field::kGoalRightPostX), "--goal-line",
                text(field::kGoalLineY), "--robot-length", text(field::kRobotLength), "--robot-width",
                text(field::kRobotWidth), "--ball-radius", text(field::kBallRadius)});
}

std::vector<long> pick(const std::map<long, TraceEpisode>& episodes, int count) {
  std::vector<long> chosen;
  auto take = [&](auto wanted) {
    for (const auto& [id, episode] : episodes) {
      if (static_cast<int>(chosen.size()) >= count) return;
      if (wanted(episode) && std::find(chosen.begin(), chosen.end(), id) == chosen.end()) chosen.push_back(id);
    }
  };
  take([](const TraceEpisode& e) { return e.goal() && e.starts_with_ball_lost(); });
  take([](const TraceEpisode& e) { return e.goal(); });
  take([](const TraceEpisode&) { return true; });
  return chosen;
}

void list(const std::map<long, TraceEpisode>& episodes) {
  std::cout << "run_episode,agent,primitives,seconds,goal,start_ball_lost,outcome,misdetected_frames\n";
  for (const auto& [id, e] : episodes) {
    std::cout << id << ',' << e.agent << ',' << e.rows.size() << ',' << e.seconds() << ',' << e.goal() << ','
              << e.starts_with_ball_lost() << ',' << outcome(e) << ',' << e.misdetected_frames() << '\n';
  }
}

int run(PathOptions options) {
  try {
    const std::map<long, TraceEpisode> episodes = read_trace(options.trace_path);
    if (options.list) {
      list(episodes);
      return 0;
    }
    if (options.out_path.empty()) {
      std::cerr << "draw_paths: --out is required unless --list is given\n";
      return 1;
    }
    if (options.episodes.empty()) options.episodes = pick(episodes, std::max(1, options.pick));
    std::vector<const TraceEpisode*> chosen;
    for (long id : options.episodes) {
      const auto found = episodes.find(id);
      if (found == episodes.end()) {
        std::cerr << "draw_paths: no episode " << id << " in " << options.trace_path << " (it has "
                  << episodes.begin()->first << " .. " << episodes.rbegin()->first << ")\n";
        return 1;
      }
      chosen.push_back(&found->second);
    }
    if (options.csv_path.empty()) options.csv_path = std::filesystem::path(options.out_path).replace_extension(".csv").string();
    if (const int status = plot_paths(chosen, options); status != 0) {
      std::cerr << "draw_paths: plots.py failed (exit " << status << "), no PNG " << options.out_path << "\n";
      return 1;
    }
  } catch (const InputError& e) {
    std::cerr << "draw_paths: " << e.what() << "\n";
    return 1;
  }
  std::cout << "episodes";
  for (long id : options.episodes) std::cout << ' ' << id;
  std::cout << "\n";
  return 0;
}

}  // namespace
}  // namespace vbrl::report

int main(int argc, char** argv) {
  vbrl::report::PathOptions options;
  CLI::App app{"Draw episodes of a sim_agent --trace CSV top-down: field, goal, robot and ball paths."};
  app.add_option("--trace", options.trace_path, "CSV written by sim_agent --trace")->required();
  app.add_option("--out", options.out_path, "PNG file to write");
  app.add_option("--csv", options.csv_path, "CSV of the drawn episodes' rows to write (default: --out with the extension .csv)");
  app.add_option("--title", options.title, "title above the panels");
  app.add_option("--episodes", options.episodes, "run_episode ids to draw, one panel each")->delimiter(',');
  app.add_option("--pick", options.pick, "without --episodes: choose this many (lost-ball starts ending in a goal first)")
      ->check(CLI::Range(1, 8));
  app.add_option("--outline-every", options.outline_every, "primitives between robot outlines (15 = 0.5 s)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--list", options.list, "print one CSV row per episode (id, length, outcome) and exit");
  CLI11_PARSE(app, argc, argv);
  if (options.episodes.size() > 8) {
    std::cerr << "draw_paths: at most 8 episodes per picture, got " << options.episodes.size() << "\n";
    return 1;
  }
  return vbrl::report::run(options);
}
