// learning_curve: draws a store's learning curve into a PNG. x is the learning episode number
// (arrival order at the server, over all agents); the left axis is the success rate (goals /
// episodes) over the last N learning episodes, 0..1; the right axis is the curriculum stage of
// each episode, as a step line. The store is opened read-only, so this can run beside a live
// qserver. Exit 1, with the reason on stderr, when the store is missing, damaged or has no
// learning episodes.
#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "server/curve_series.h"
#include "server/episode_record.h"
#include "report/plot_canvas.h"
#include "server/store.h"

namespace vbrl {
namespace {

using report::format_tick;
using report::kBlack;
using report::kFont;
using report::kGrid;
using report::nice_step;

struct CurveOptions {
  std::string store_path;
  std::string out_path;
  int window = 200;   // learning episodes in the moving success rate
  std::string title;  // empty: "learning curve: <store path>"
};

constexpr int kWidth_px = 1000;
constexpr int kHeight_px = 600;
const cv::Rect kPlotArea_px(90, 70, 820, 450);  // left, top, width, height of the axes box
const cv::Scalar kRateColour(180, 90, 20);    // BGR: blue
const cv::Scalar kStageColour(0, 140, 255);   // BGR: orange

// The canvas and the three data-to-pixel maps: episode number, success rate, stage.
struct Plot {
  cv::Mat image{kHeight_px, kWidth_px, CV_8UC3, cv::Scalar(255, 255, 255)};
  double episodes = 1;  // x range is 0 .. episodes
  int stage_min = 0;
  int stage_max = 1;

  int x_px(double episode) const {
    return kPlotArea_px.x + static_cast<int>(std::lround(kPlotArea_px.width * episode / episodes));
  }
  int rate_px(double rate) const {
    return kPlotArea_px.br().y - static_cast<int>(std::lround(kPlotArea_px.height * rate));
  }
  int stage_px(double stage) const {
    const double fraction = (stage - stage_min) / (stage_max - stage_min);
    return kPlotArea_px.br().y - static_cast<int>(std::lround(kPlotArea_px.height * fraction));
  }
};

void put_text(Plot& plot, const std::string& text, cv::Point anchor_px, double align_x, double scale = 0.45) {
  report::put_text(plot.image, text, anchor_px, align_x, scale);
}

void draw_x_axis(Plot& plot) {
  const double step = std::max(1.0, nice_step(plot.episodes, 10));  // whole episodes
  const int bottom = kPlotArea_px.br().y;
  for (double episode = 0; episode <= plot.episodes + 1e-9; episode += step) {
    const int x = plot.x_px(episode);
    cv::line(plot.image, {x, kPlotArea_px.y}, {x, bottom}, kGrid);
    cv::line(plot.image, {x, bottom}, {x, bottom + 5}, kBlack);
    put_text(plot, format_tick(episode, 0), {x, bottom + 16}, 0.5);
  }
  put_text(plot, "learning episode", {kPlotArea_px.x + kPlotArea_px.width / 2, bottom + 42}, 0.5,
           0.55);
}

void draw_rate_axis(Plot& plot) {
  const int left = kPlotArea_px.x;
  for (int tenth = 0; tenth <= 10; tenth += 2) {
    const int y = plot.rate_px(tenth / 10.0);
    cv::line(plot.image, {left, y}, {kPlotArea_px.br().x, y}, kGrid);
    cv::line(plot.image, {left - 5, y}, {left, y}, kBlack);
    put_text(plot, format_tick(tenth / 10.0, 1), {left - 8, y}, 1.0);
  }
  put_text(plot, "success rate", {left, kPlotArea_px.y - 14}, 0.5, 0.5);
}

void draw_stage_axis(Plot& plot) {
  const int right = kPlotArea_px.br().x;
  const int step = std::max(1, static_cast<int>(nice_step(plot.stage_max - plot.stage_min, 8)));
  for (int stage = plot.stage_min; stage <= plot.stage_max; stage += step) {
    const int y = plot.stage_px(stage);
    cv::line(plot.image, {right, y}, {right + 5, y}, kStageColour, 2);
    put_text(plot, std::to_string(stage), {right + 9, y}, 0.0);
  }
  put_text(plot, "stage", {right, kPlotArea_px.y - 14}, 0.5, 0.5);
}

// Episode k (1-based) spans x in (k - 1, k]; its success rate is drawn at x = k.
void draw_rate(Plot& plot, const std::vector<double>& rate) {
  std::vector<cv::Point> points;
  points.reserve(rate.size());
  for (std::size_t k = 0; k < rate.size(); ++k) {
    points.emplace_back(plot.x_px(k + 1.0), plot.rate_px(rate[k]));
  }
  cv::polylines(plot.image, points, false, kRateColour, 2, cv::LINE_AA);
}

// The curriculum's stage is the highest mission stage seen so far: it never goes back, and
// missions replayed from earlier stages (qserver --replay) do not lower it.
void draw_stages(Plot& plot, const std::vector<EpisodeRecord>& episodes) {
  int stage = episodes.front().stage;
  std::vector<cv::Point> points{{plot.x_px(0), plot.stage_px(stage)}};
  for (std::size_t k = 1; k < episodes.size(); ++k) {
    if (episodes[k].stage <= stage) continue;
    points.emplace_back(plot.x_px(static_cast<double>(k)), plot.stage_px(stage));
    stage = episodes[k].stage;
    points.emplace_back(plot.x_px(static_cast<double>(k)), plot.stage_px(stage));
  }
  points.emplace_back(plot.x_px(plot.episodes), plot.stage_px(stage));
  cv::polylines(plot.image, points, false, kStageColour, 2, cv::LINE_8);
}

void draw_legend(Plot& plot, int window) {
  const cv::Point corner(kPlotArea_px.x + 12, kPlotArea_px.y + 12);
  cv::rectangle(plot.image, cv::Rect(corner, cv::Size(330, 50)), cv::Scalar(255, 255, 255),
                cv::FILLED);
  cv::rectangle(plot.image, cv::Rect(corner, cv::Size(330, 50)), kBlack);
  const std::string rate_label =
      "success rate, last " + std::to_string(window) + " learning episodes";
  const std::pair<cv::Scalar, std::string> entries[] = {
      {kRateColour, rate_label}, {kStageColour, "curriculum stage (right axis)"}};
  int y = corner.y + 15;
  for (const auto& [colour, label] : entries) {
    cv::line(plot.image, {corner.x + 8, y}, {corner.x + 38, y}, colour, 2, cv::LINE_AA);
    put_text(plot, label, {corner.x + 46, y}, 0.0, 0.42);
    y += 20;
  }
}

void draw_titles(Plot& plot, const std::string& title, const std::vector<EpisodeRecord>& learning,
                 std::int64_t eval_count) {
  const auto goals = std::count_if(learning.begin(), learning.end(),
                                   [](const EpisodeRecord& r) { return r.goal; });
  const std::string subtitle = std::to_string(learning.size()) + " learning episodes, " +
                               std::to_string(goals) + " goals; " + std::to_string(eval_count) +
                               " evaluation episodes in the store";
  put_text(plot, title, {kWidth_px / 2, 20}, 0.5, 0.65);
  put_text(plot, subtitle, {kWidth_px / 2, 44}, 0.5, 0.45);
}

cv::Mat draw_curve(const std::vector<EpisodeRecord>& learning, std::int64_t eval_count,
                   const CurveOptions& options) {
  Plot plot;
  plot.episodes = static_cast<double>(learning.size());
  const auto [lowest, highest] = std::minmax_element(
      learning.begin(), learning.end(),
      [](const EpisodeRecord& a, const EpisodeRecord& b) { return a.stage < b.stage; });
  plot.stage_min = std::min(0, lowest->stage);
  plot.stage_max = std::max(plot.stage_min + 1, highest->stage);

  draw_x_axis(plot);
  draw_rate_axis(plot);
  draw_stage_axis(plot);
  draw_stages(plot, learning);
  draw_rate(plot, moving_success_rate(learning, options.window));
  cv::rectangle(plot.image, kPlotArea_px, kBlack);
  draw_legend(plot, options.window);
  draw_titles(plot, options.title, learning, eval_count);
  return plot.image;
}

// Returns the process exit code: 0 with the PNG written, 1 with the reason on stderr.
int run(CurveOptions options) {
  if (options.title.empty()) options.title = "learning curve: " + options.store_path;
  try {
    const Store store(options.store_path, Store::Mode::kReadOnly);
    const std::vector<EpisodeRecord> learning = store.episodes(false);
    if (learning.empty()) {
      std::cerr << "learning_curve: store " << options.store_path
                << " has no learning episodes to plot\n";
      return 1;
    }
    const cv::Mat image = draw_curve(learning, store.episode_count(true), options);
    if (!cv::imwrite(options.out_path, image)) {
      std::cerr << "learning_curve: cannot write PNG " << options.out_path << "\n";
      return 1;
    }
  } catch (const StoreError& e) {
    std::cerr << "learning_curve: " << e.what() << "\n";
    return 1;
  } catch (const cv::Exception& e) {
    std::cerr << "learning_curve: cannot write PNG " << options.out_path << ": " << e.what()
              << "\n";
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
               "into a PNG."};
  app.add_option("--store", options.store_path, "SQLite store written by qserver")->required();
  app.add_option("--out", options.out_path, "PNG file to write")->required();
  app.add_option("--window", options.window,
                 "learning episodes in the moving success rate")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--title", options.title, "title drawn above the plot (default: the store path)");
  CLI11_PARSE(app, argc, argv);
  return vbrl::run(options);
}
