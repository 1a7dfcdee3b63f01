// cli_checks.h: CLI11 validators the command lines of every vbrl binary share. CLI11's Range
// compares with < and >, which a NaN passes, so a numeric option with a range also takes
// FiniteNumber: "nan" and "inf" are refused at start, naming the option and the value.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

namespace vbrl::cli {

inline const CLI::Validator FiniteNumber(
    [](std::string& text) -> std::string {
      try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v)) return {};
      } catch (const std::exception&) {
      }
      return "'" + text + "' is not a finite number";
    },
    "FINITE");

}  // namespace vbrl::cli
