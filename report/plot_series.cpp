// plot_series: draws curves measured over several seeds into one PNG: for each series, the
// mean over its seeds as a line and the min-max over its seeds as a shaded band.
//
// Input: a CSV file with a header naming at least the columns x, series, seed and y (any
// order, other columns ignored), and optionally panel: each distinct panel value gets its own
// axes box (in order of first appearance, laid out --columns per row), sharing one legend.
// Seeds of one series need not share x values (e.g. wall time): each seed's curve is then
// interpolated linearly onto the union of the x values within the range all its seeds cover.
// Exit 1, with the reason on stderr, on a missing file, a missing column or a non-number.
#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "report/plot_canvas.h"
#include "report/trace_csv.h"

namespace vbrl::report {
namespace {

struct PlotOptions {
  std::string csv_path;
  std::string out_path;
  std::string title;
  std::string x_label = "x";
  std::string y_label = "y";
  std::string panel_prefix;           // drawn before each panel's value: "d = "
  std::optional<double> x_min, x_max, y_min, y_max;  // default: from the data (and 0)
  std::vector<double> reference_y;    // dashed horizontal lines, e.g. 0.5 and 0.8
  int width_px = 1000;
  int height_px = 600;
  int columns = 2;                    // panels per row
};

using Curve = std::vector<cv::Point2d>;  // (x, y), sorted by x

// What the CSV holds: per panel, per series, per seed, one curve.
struct SeriesData {
  std::vector<std::string> panels;  // first-appearance order
  std::vector<std::string> series;  // first-appearance order
  std::map<std::string, std::map<std::string, std::map<std::string, Curve>>> curves;
};

// The aggregate drawn for one series in one panel.
struct Band {
  std::vector<double> x, mean, low, high;
};

void remember(std::vector<std::string>& order, const std::string& name) {
  if (std::find(order.begin(), order.end(), name) == order.end()) order.push_back(name);
}

SeriesData read_series(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot read CSV file " + path);
  std::string line;
  if (!std::getline(in, line)) throw InputError(path + ": empty file");
  const std::vector<std::string> header = split_csv_line(line);
  auto column = [&](const std::string& name) -> std::optional<std::size_t> {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) return std::nullopt;
    return static_cast<std::size_t>(it - header.begin());
  };
  std::size_t index[4];
  const char* required[] = {"x", "series", "seed", "y"};
  for (int i = 0; i < 4; ++i) {
    const auto found = column(required[i]);
    if (!found) {
      throw InputError(path + ":1: no column '" + required[i] + "' in header '" + line +
                       "' (need x, series, seed, y; panel is optional)");
    }
    index[i] = *found;
  }
  const std::optional<std::size_t> panel_column = column("panel");

  SeriesData data;
  for (long number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const std::string where = path + ":" + std::to_string(number);
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != header.size()) {
      throw InputError(where + ": " + std::to_string(f.size()) + " fields, header has " +
                       std::to_string(header.size()));
    }
    const double x = parse_csv_number(f[index[0]], where);
    const double y = parse_csv_number(f[index[3]], where);
    if (!std::isfinite(x) || !std::isfinite(y)) throw InputError(where + ": x or y is not finite");
    const std::string panel = panel_column ? f[*panel_column] : "";
    remember(data.panels, panel);
    remember(data.series, f[index[1]]);
    data.curves[panel][f[index[1]]][f[index[2]]].emplace_back(x, y);
  }
  if (data.panels.empty()) throw InputError(path + ": no data rows after the header");
  for (auto& [panel, by_series] : data.curves) {
    for (auto& [series, by_seed] : by_series) {
      for (auto& [seed, curve] : by_seed) {
        std::stable_sort(curve.begin(), curve.end(),
                         [](const cv::Point2d& a, const cv::Point2d& b) { return a.x < b.x; });
      }
    }
  }
  return data;
}

double interpolate(const Curve& curve, double x) {
  if (x <= curve.front().x) return curve.front().y;
  if (x >= curve.back().x) return curve.back().y;
  const auto upper = std::lower_bound(curve.begin(), curve.end(), x,
                                      [](const cv::Point2d& p, double v) { return p.x < v; });
  const cv::Point2d& b = *upper;
  const cv::Point2d& a = *(upper - 1);
  if (b.x == a.x) return b.y;
  return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
}

// Mean and min-max over the seeds, on the union of their x values within the common range.
Band aggregate(const std::map<std::string, Curve>& by_seed) {
  double common_low = -std::numeric_limits<double>::infinity();
  double common_high = std::numeric_limits<double>::infinity();
  std::set<double> grid;
  for (const auto& [seed, curve] : by_seed) {
    common_low = std::max(common_low, curve.front().x);
    common_high = std::min(common_high, curve.back().x);
    for (const cv::Point2d& p : curve) grid.insert(p.x);
  }
  Band band;
  for (double x : grid) {
    if (x < common_low || x > common_high) continue;
    double sum = 0, low = std::numeric_limits<double>::infinity(), high = -low;
    for (const auto& [seed, curve] : by_seed) {
      const double y = interpolate(curve, x);
      sum += y;
      low = std::min(low, y);
      high = std::max(high, y);
    }
    band.x.push_back(x);
    band.mean.push_back(sum / static_cast<double>(by_seed.size()));
    band.low.push_back(low);
    band.high.push_back(high);
  }
  return band;
}

// One axes box and its data-to-pixel map.
struct Axes {
  cv::Rect box;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  cv::Point px(double x, double y) const {
    return {box.x + static_cast<int>(std::lround(box.width * (x - x_min) / (x_max - x_min))),
            box.br().y - static_cast<int>(std::lround(box.height * (y - y_min) / (y_max - y_min)))};
  }
};

int decimals_for(double step) { return step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step))); }

void draw_frame(cv::Mat& image, const Axes& axes, const PlotOptions& options,
                const std::string& panel_title) {
  const double x_step = nice_step(axes.x_max - axes.x_min, 8);
  for (double x = std::ceil(axes.x_min / x_step) * x_step; x <= axes.x_max + 1e-9 * x_step; x += x_step) {
    const cv::Point p = axes.px(x, axes.y_min);
    cv::line(image, {p.x, axes.box.y}, {p.x, axes.box.br().y}, kGrid);
    cv::line(image, p, {p.x, p.y + 5}, kBlack);
    put_text(image, format_tick(x, decimals_for(x_step)), {p.x, p.y + 15}, 0.5, 0.4);
  }
  const double y_step = nice_step(axes.y_max - axes.y_min, 6);
  for (double y = std::ceil(axes.y_min / y_step) * y_step; y <= axes.y_max + 1e-9 * y_step; y += y_step) {
    const cv::Point p = axes.px(axes.x_min, y);
    cv::line(image, p, {axes.box.br().x, p.y}, kGrid);
    cv::line(image, {p.x - 5, p.y}, p, kBlack);
    put_text(image, format_tick(y, decimals_for(y_step)), {p.x - 8, p.y}, 1.0, 0.4);
  }
  for (double y : options.reference_y) {
    if (y < axes.y_min || y > axes.y_max) continue;
    const int row = axes.px(axes.x_min, y).y;
    for (int x = axes.box.x; x < axes.box.br().x; x += 12) {
      cv::line(image, {x, row}, {std::min(x + 6, axes.box.br().x), row}, cv::Scalar(120, 120, 120));
    }
  }
  cv::rectangle(image, axes.box, kBlack);
  put_text(image, options.x_label, {axes.box.x + axes.box.width / 2, axes.box.br().y + 34}, 0.5, 0.45);
  put_text(image, options.y_label, {axes.box.x, axes.box.y - 12}, 0.5, 0.42);
  if (!panel_title.empty()) {
    put_text(image, panel_title, {axes.box.x + axes.box.width / 2, axes.box.y - 12}, 0.5, 0.5);
  }
}

void draw_band(cv::Mat& image, const Axes& axes, const Band& band, const cv::Scalar& colour) {
  if (band.x.empty()) return;
  std::vector<cv::Point> outline;
  for (std::size_t i = 0; i < band.x.size(); ++i) outline.push_back(axes.px(band.x[i], band.high[i]));
  for (std::size_t i = band.x.size(); i-- > 0;) outline.push_back(axes.px(band.x[i], band.low[i]));
  cv::Mat overlay = image.clone();
  cv::fillPoly(overlay, std::vector<std::vector<cv::Point>>{outline}, colour, cv::LINE_AA);
  cv::addWeighted(overlay, 0.25, image, 0.75, 0, image);

  std::vector<cv::Point> mean;
  for (std::size_t i = 0; i < band.x.size(); ++i) mean.push_back(axes.px(band.x[i], band.mean[i]));
  cv::polylines(image, mean, false, colour, 2, cv::LINE_AA);
  if (band.x.size() <= 40) {
    for (const cv::Point& p : mean) cv::circle(image, p, 3, colour, cv::FILLED, cv::LINE_AA);
  }
}

void draw_legend(cv::Mat& image, const SeriesData& data, const std::map<std::string, int>& seeds,
                 int top) {
  int x = 20;
  for (std::size_t i = 0; i < data.series.size(); ++i) {
    const std::string label = data.series[i] + " (" + std::to_string(seeds.at(data.series[i])) +
                              (seeds.at(data.series[i]) == 1 ? " seed)" : " seeds)");
    const cv::Scalar colour = series_colour(i);
    cv::Mat patch = image(cv::Rect(x, top - 7, 30, 14));
    cv::Mat tint(patch.size(), patch.type(), colour);
    cv::addWeighted(tint, 0.25, patch, 0.75, 0, patch);
    cv::line(image, {x, top}, {x + 30, top}, colour, 2, cv::LINE_AA);
    put_text(image, label, {x + 38, top}, 0.0, 0.42);
    int baseline = 0;
    x += 38 + cv::getTextSize(label, kFont, 0.42, 1, &baseline).width + 24;
  }
  put_text(image, "line: mean over seeds; band: min-max over seeds",
           {image.cols - 12, top}, 1.0, 0.38, cv::Scalar(90, 90, 90));
}

// The data range of every panel together, widened to include 0 unless limits are given.
void fit_ranges(const SeriesData& data, const PlotOptions& options, Axes& axes) {
  double x_low = 0, x_high = 0, y_low = 0, y_high = 0;
  for (const auto& [panel, by_series] : data.curves) {
    for (const auto& [series, by_seed] : by_series) {
      for (const auto& [seed, curve] : by_seed) {
        for (const cv::Point2d& p : curve) {
          x_low = std::min(x_low, p.x);
          x_high = std::max(x_high, p.x);
          y_low = std::min(y_low, p.y);
          y_high = std::max(y_high, p.y);
        }
      }
    }
  }
  axes.x_min = options.x_min.value_or(x_low);
  axes.x_max = options.x_max.value_or(x_high);
  axes.y_min = options.y_min.value_or(y_low);
  axes.y_max = options.y_max.value_or(y_high + 0.05 * (y_high - y_low));
  if (axes.x_max <= axes.x_min) axes.x_max = axes.x_min + 1;
  if (axes.y_max <= axes.y_min) axes.y_max = axes.y_min + 1;
}

cv::Mat draw(const SeriesData& data, const PlotOptions& options) {
  cv::Mat image(options.height_px, options.width_px, CV_8UC3, kWhite);
  put_text(image, options.title, {options.width_px / 2, 18}, 0.5, 0.6);
  const int panels = static_cast<int>(data.panels.size());
  const int columns = std::min(options.columns, panels);
  const int rows = (panels + columns - 1) / columns;
  const int top = 40, legend = 36;
  const int cell_w = options.width_px / columns;
  const int cell_h = (options.height_px - top - legend) / rows;

  Axes shared;
  fit_ranges(data, options, shared);
  std::map<std::string, int> seeds;
  for (int k = 0; k < panels; ++k) {
    Axes axes = shared;
    axes.box = cv::Rect((k % columns) * cell_w + 70, top + (k / columns) * cell_h + 26,
                        cell_w - 70 - 20, cell_h - 26 - 48);
    const std::string& panel = data.panels[k];
    draw_frame(image, axes, options, panel.empty() ? "" : options.panel_prefix + panel);
    const auto& by_series = data.curves.at(panel);
    for (std::size_t i = 0; i < data.series.size(); ++i) {
      const auto found = by_series.find(data.series[i]);
      if (found == by_series.end()) continue;
      seeds[data.series[i]] = std::max(seeds[data.series[i]], static_cast<int>(found->second.size()));
      draw_band(image, axes, aggregate(found->second), series_colour(i));
    }
    cv::rectangle(image, axes.box, kBlack);
  }
  draw_legend(image, data, seeds, options.height_px - legend / 2);
  return image;
}

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> values;
  for (const std::string& field : split_csv_line(text)) {
    if (!field.empty()) values.push_back(parse_csv_number(field, "--hline"));
  }
  return values;
}

int run(const PlotOptions& options) {
  try {
    const SeriesData data = read_series(options.csv_path);
    const cv::Mat image = draw(data, options);
    if (!cv::imwrite(options.out_path, image)) {
      std::cerr << "plot_series: cannot write PNG " << options.out_path << "\n";
      return 1;
    }
  } catch (const InputError& e) {
    std::cerr << "plot_series: " << e.what() << "\n";
    return 1;
  } catch (const cv::Exception& e) {
    std::cerr << "plot_series: cannot write PNG " << options.out_path << ": " << e.what() << "\n";
    return 1;
  }
  std::cout << options.out_path << "\n";
  return 0;
}

}  // namespace
}  // namespace vbrl::report

int main(int argc, char** argv) {
  vbrl::report::PlotOptions options;
  std::string hlines;
  double x_min = NAN, x_max = NAN, y_min = NAN, y_max = NAN;
  CLI::App app{"Plot curves measured over several seeds: mean line and min-max band per series "
               "(CSV columns x, series, seed, y, optional panel)."};
  app.add_option("--csv", options.csv_path, "input CSV with header x,series,seed,y[,panel]")->required();
  app.add_option("--out", options.out_path, "PNG file to write")->required();
  app.add_option("--title", options.title, "title above the plot");
  app.add_option("--xlabel", options.x_label, "x axis label")->capture_default_str();
  app.add_option("--ylabel", options.y_label, "y axis label")->capture_default_str();
  app.add_option("--panel-prefix", options.panel_prefix, "text before each panel value, e.g. 'd = '");
  app.add_option("--xmin", x_min, "x axis lower limit (default: min(0, data))");
  app.add_option("--xmax", x_max, "x axis upper limit (default: data)");
  app.add_option("--ymin", y_min, "y axis lower limit (default: min(0, data))");
  app.add_option("--ymax", y_max, "y axis upper limit (default: data + 5%)");
  app.add_option("--hline", hlines, "comma-separated y values drawn as dashed reference lines");
  app.add_option("--width", options.width_px, "image width, pixels")->check(CLI::Range(300, 4000))->capture_default_str();
  app.add_option("--height", options.height_px, "image height, pixels")->check(CLI::Range(200, 4000))->capture_default_str();
  app.add_option("--columns", options.columns, "panels per row")->check(CLI::Range(1, 8))->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  auto set = [](std::optional<double>& target, double value) { if (!std::isnan(value)) target = value; };
  set(options.x_min, x_min);
  set(options.x_max, x_max);
  set(options.y_min, y_min);
  set(options.y_max, y_max);
  try {
    options.reference_y = vbrl::report::parse_list(hlines);
  } catch (const vbrl::report::InputError& e) {
    std::cerr << "plot_series: " << e.what() << "\n";
    return 1;
  }
  return vbrl::report::run(options);
}
