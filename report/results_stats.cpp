// results_stats.cpp: mean, min and max over runs, and RESULTS.md's number formats.
#include "report/results_stats.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace vbrl::report {

std::optional<Spread> spread_of(const std::vector<double>& values) {
  if (values.empty()) return std::nullopt;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double sum = std::accumulate(values.begin(), values.end(), 0.0);
  return Spread{sum / double(values.size()), *lo, *hi, values.size()};
}

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

namespace {

double scale(Figure figure) { return figure == Figure::Percent ? 100.0 : 1.0; }
int decimals(Figure figure) {
  if (figure == Figure::Count) return 0;
  return figure == Figure::Rate ? 2 : 1;
}

}  // namespace

std::string format_value(double value, Figure figure) {
  return fixed(scale(figure) * value, decimals(figure)) + (figure == Figure::Percent ? "%" : "");
}

std::string format_spread(const std::vector<double>& values, Figure figure) {
  const std::optional<Spread> s = spread_of(values);
  if (!s) return "n/a";
  std::string text = format_value(s->mean, figure);
  if (s->n == 1) return text;
  const double f = scale(figure);
  return text + " (" + fixed(f * s->min, decimals(figure)) + "-" + fixed(f * s->max, decimals(figure)) + ")";
}

std::string percent2(double ratio) { return fixed(100.0 * ratio, 2) + "%"; }

}  // namespace vbrl::report
