// results_stats.h: the statistics RESULTS.md reports over seeds (mean, min, max) and how its
// numbers are written: success rates as percentages with one decimal ("91.2%"), misdetection
// ratios with two, wall times in seconds with one, counts without decimals. Used by
// results_report (report/results_render.cpp); tested in tests/test_results_stats.cpp.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace vbrl::report {

// Mean and range of one figure over runs (seeds, layouts, ...).
struct Spread {
  double mean = 0;
  double min = 0;
  double max = 0;
  std::size_t n = 0;  // values summarised, at least 1
};

// The spread of values; none for no values.
std::optional<Spread> spread_of(const std::vector<double>& values);

// How a figure is written: Percent multiplies a ratio by 100 and appends "%".
enum class Figure { Percent, Seconds, Count, Rate };

// One value as RESULTS.md writes it: Percent "91.2%", Seconds "12.1", Count "1115", Rate "1.87".
std::string format_value(double value, Figure figure);

// "mean (min-max)" of values, e.g. "91.2% (73.5-100.0)"; one value alone "91.2%"; none "n/a".
std::string format_spread(const std::vector<double>& values, Figure figure);

// A misdetection ratio as a percentage with two decimals: 0.0078 -> "0.78%".
std::string percent2(double ratio);

// value with the given decimals ("%.*f").
std::string fixed(double value, int decimals);

}  // namespace vbrl::report
