// draw_paths: top-down pictures of episodes from a `sim_agent --trace` CSV, one panel per
// episode side by side (the paper's Fig. 5): the field line and goal, the robot centre's path
// (dark blue while the ball is in view, orange while it is lost: finding), the robot's outline
// every --outline-every primitives (15 = 0.5 s), the ball's path in red, start and end marked.
//
// `--list` prints one CSV row per episode instead (id, length, outcome, whether the first frame
// had lost the ball), so a script can choose episodes; `--pick N` chooses N itself: episodes
// that start with the ball lost and end in a goal first, then other goals, then the rest, each
// group in id order. The chosen ids are printed on stdout. Exit 1 with the reason on stderr
// for a bad trace, an unknown episode id or an unwritable PNG.
#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "common/field.h"
#include "report/plot_canvas.h"
#include "report/trace_csv.h"

namespace vbrl::report {
namespace {

struct PathOptions {
  std::string trace_path;
  std::string out_path;
  std::string title;
  std::vector<long> episodes;  // run_episode ids to draw
  int pick = 0;                // choose this many when no ids are given
  int outline_every = 15;      // primitives between robot outlines (15 = 0.5 s)
  bool list = false;
};

constexpr double kScale = 2.4;          // pixels per field unit
constexpr int kMargin_px = 30;          // around the field, room for the goal
constexpr int kCaption_px = 64;         // above the field
constexpr int kLegend_px = 70;          // below the field
constexpr double kGoalDepth = 8.0;      // drawn depth of the goal box behind the line, field units
const int kPanelWidth_px = 2 * kMargin_px + static_cast<int>(field::kSide * kScale);
const int kPanelHeight_px = kCaption_px + kPanelWidth_px + kLegend_px;

const cv::Scalar kGrass(205, 235, 205);
const cv::Scalar kGoalBlue(200, 80, 20);
const cv::Scalar kBallRed(40, 40, 220);
const cv::Scalar kSeenPath(110, 40, 10);     // robot path while the ball is in view
const cv::Scalar kLostPath(0, 140, 255);     // robot path while the ball is lost
const cv::Scalar kOutline(150, 150, 150);
const cv::Scalar kStart(60, 160, 0);
const cv::Scalar kEnd(140, 0, 160);

// Field frame (x across, y towards the goal) to panel pixels, goal at the top.
struct FieldMap {
  int left_px = 0;  // panel's left edge in the image
  cv::Point2f operator()(double x, double y) const {
    return {static_cast<float>(left_px + kMargin_px + x * kScale),
            static_cast<float>(kCaption_px + kMargin_px + (field::kSide - y) * kScale)};
  }
  cv::Point px(double x, double y) const {
    const cv::Point2f p = (*this)(x, y);
    return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
  }
};

void draw_field(cv::Mat& image, const FieldMap& map) {
  cv::rectangle(image, map.px(0, field::kSide), map.px(field::kSide, 0), kGrass, cv::FILLED);
  cv::rectangle(image, map.px(0, field::kSide) - cv::Point(2, 2), map.px(field::kSide, 0) + cv::Point(2, 2),
                cv::Scalar(120, 120, 120), 1);
  cv::rectangle(image, map.px(0, field::kSide), map.px(field::kSide, 0), kWhite, 2);  // the field line
  cv::rectangle(image, map.px(field::kGoalLeftPostX, field::kGoalLineY + kGoalDepth),
                map.px(field::kGoalRightPostX, field::kGoalLineY), cv::Scalar(245, 215, 190), cv::FILLED);
  cv::rectangle(image, map.px(field::kGoalLeftPostX, field::kGoalLineY + kGoalDepth),
                map.px(field::kGoalRightPostX, field::kGoalLineY), kGoalBlue, 2);
  for (double post : {field::kGoalLeftPostX, field::kGoalRightPostX}) {
    cv::circle(image, map.px(post, field::kGoalLineY), 4, kGoalBlue, cv::FILLED, cv::LINE_AA);
  }
}

// The robot body: a 20 x 16 rectangle around its centre, long side along the heading, with a
// tick from the centre to the front edge so the heading can be read.
void draw_robot(cv::Mat& image, const FieldMap& map, const TraceRow& row, const cv::Scalar& colour,
                int thickness) {
  const double h = row.robot_heading_deg * std::numbers::pi / 180.0;
  const double fx = std::cos(h), fy = std::sin(h);  // forward
  const double nx = -fy, ny = fx;                   // left
  const double half_l = field::kRobotLength / 2, half_w = field::kRobotWidth / 2;
  std::vector<cv::Point> corners;
  for (auto [a, b] : {std::pair{1, 1}, {1, -1}, {-1, -1}, {-1, 1}}) {
    corners.push_back(map.px(row.robot_x + a * half_l * fx + b * half_w * nx,
                             row.robot_y + a * half_l * fy + b * half_w * ny));
  }
  cv::polylines(image, corners, true, colour, thickness, cv::LINE_AA);
  cv::line(image, map.px(row.robot_x, row.robot_y),
           map.px(row.robot_x + half_l * fx, row.robot_y + half_l * fy), colour, thickness, cv::LINE_AA);
}

bool ball_lost(const TraceRow& row) { return split_state_label(row.state).ball.rfind("lost", 0) == 0; }

void draw_paths(cv::Mat& image, const FieldMap& map, const TraceEpisode& episode, int outline_every) {
  const std::vector<TraceRow>& rows = episode.rows;
  for (std::size_t k = 0; k < rows.size(); k += outline_every) draw_robot(image, map, rows[k], kOutline, 1);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    cv::line(image, map.px(rows[k - 1].robot_x, rows[k - 1].robot_y), map.px(rows[k].robot_x, rows[k].robot_y),
             ball_lost(rows[k]) ? kLostPath : kSeenPath, 2, cv::LINE_AA);
  }
  std::vector<cv::Point> ball;
  for (const TraceRow& row : rows) ball.push_back(map.px(row.ball_x, row.ball_y));
  cv::polylines(image, ball, false, kBallRed, 2, cv::LINE_AA);

  const int ball_px = std::max(3, static_cast<int>(std::lround(field::kBallRadius * kScale)));
  draw_robot(image, map, rows.front(), kStart, 2);
  cv::circle(image, ball.front(), ball_px, kStart, 2, cv::LINE_AA);
  draw_robot(image, map, rows.back(), kEnd, 2);
  cv::circle(image, ball.back(), ball_px, kBallRed, cv::FILLED, cv::LINE_AA);
  cv::circle(image, ball.back(), ball_px, kEnd, 1, cv::LINE_AA);
}

std::string outcome(const TraceEpisode& episode) {
  // The trace has no outcome column: it is read from the last frame.
  if (episode.goal()) return "goal";
  const TraceRow& last = episode.rows.back();
  if (last.primitive >= field::kEpisodePrimitiveLimit) return "truncated (60 s)";
  const auto outside = [](double v) { return v < 0 || v > field::kSide; };
  if (outside(last.ball_x) || outside(last.ball_y)) return "ball out";
  return "robot out";
}

void draw_caption(cv::Mat& image, int left_px, const TraceEpisode& episode) {
  char line[160];
  std::snprintf(line, sizeof line, "episode %ld: %.1f s (%zu primitives), %s", episode.id,
                episode.seconds(), episode.rows.size(), outcome(episode).c_str());
  put_text(image, line, {left_px + kPanelWidth_px / 2, 14}, 0.5, 0.48);
  put_text(image, "first frame: " + episode.rows.front().state, {left_px + kPanelWidth_px / 2, 36}, 0.5, 0.42);
}

void draw_legend(cv::Mat& image, int left_px) {
  const int top = kCaption_px + kPanelWidth_px + 6;
  const int x0 = left_px + kMargin_px;
  struct Entry {
    cv::Scalar colour;
    std::string label;
  };
  const Entry entries[] = {{kSeenPath, "robot path, ball in view"}, {kLostPath, "robot path, ball lost"},
                           {kBallRed, "ball path"},                {kOutline, "robot every 0.5 s"},
                           {kStart, "start"},                      {kEnd, "end"}};
  for (std::size_t i = 0; i < std::size(entries); ++i) {
    const int x = x0 + static_cast<int>(i % 2) * 230;
    const int y = top + 10 + static_cast<int>(i / 2) * 20;
    cv::line(image, {x, y}, {x + 28, y}, entries[i].colour, 2, cv::LINE_AA);
    put_text(image, entries[i].label, {x + 36, y}, 0.0, 0.4);
  }
}

cv::Mat draw(const std::vector<const TraceEpisode*>& episodes, const PathOptions& options) {
  const int title_px = options.title.empty() ? 0 : 34;
  cv::Mat image(kPanelHeight_px + title_px, kPanelWidth_px * static_cast<int>(episodes.size()), CV_8UC3, kWhite);
  cv::Mat panels = image(cv::Rect(0, title_px, image.cols, kPanelHeight_px));
  if (!options.title.empty()) put_text(image, options.title, {image.cols / 2, 17}, 0.5, 0.6);
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    const FieldMap map{static_cast<int>(i) * kPanelWidth_px};
    draw_field(panels, map);
    draw_paths(panels, map, *episodes[i], options.outline_every);
    draw_caption(panels, map.left_px, *episodes[i]);
    draw_legend(panels, map.left_px);
  }
  return image;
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
    if (!cv::imwrite(options.out_path, draw(chosen, options))) {
      std::cerr << "draw_paths: cannot write PNG " << options.out_path << "\n";
      return 1;
    }
  } catch (const InputError& e) {
    std::cerr << "draw_paths: " << e.what() << "\n";
    return 1;
  } catch (const cv::Exception& e) {
    std::cerr << "draw_paths: cannot write PNG " << options.out_path << ": " << e.what() << "\n";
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
