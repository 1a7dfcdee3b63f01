// bench_rows.h: how the benchmark programs hand their figures to deploy/bench.sh. Each figure
// is one row "name<TAB>value<TAB>unit<TAB>note" appended to the file given by --rows; the
// script gathers every program's rows into the printed table and build/bench.json. Also a
// Google Benchmark reporter that prints the usual console table and keeps every run, so a
// program can turn runs into rows (and ratios of runs) after RunSpecifiedBenchmarks().
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace vbrl::bench {

// Appends rows to one file (opened per row, so rows survive a later crash of the program).
class RowFile {
 public:
  explicit RowFile(std::string path) : path_(std::move(path)) {}

  // name: dotted figure id ("vision.detect_us_320x240"); unit: what value counts; note: how
  // it was measured. Tabs and newlines in the note would break the format and are replaced.
  void add(const std::string& name, double value, const std::string& unit, std::string note) const {
    for (char& c : note) {
      if (c == '\t' || c == '\n') c = ' ';
    }
    std::printf("row %-44s %14.6g %-14s %s\n", name.c_str(), value, unit.c_str(), note.c_str());
    if (path_.empty()) return;
    std::FILE* f = std::fopen(path_.c_str(), "a");
    if (!f) throw std::runtime_error("cannot append to rows file " + path_);
    std::fprintf(f, "%s\t%.6g\t%s\t%s\n", name.c_str(), value, unit.c_str(), note.c_str());
    if (std::fclose(f) != 0) throw std::runtime_error("cannot write rows file " + path_);
  }

 private:
  std::string path_;  // empty: print only
};

// Console output as usual, plus every non-aggregate run kept by benchmark name.
class KeepingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration && !r.error_occurred) runs_[r.benchmark_name()] = r;
    }
  }

  const Run& run(const std::string& name) const {
    const auto it = runs_.find(name);
    if (it == runs_.end()) throw std::runtime_error("benchmark " + name + " did not run (filtered out or failed)");
    return it->second;
  }
  // Real time per iteration, in the benchmark's time unit.
  double real_time(const std::string& name) const { return run(name).GetAdjustedRealTime(); }
  double counter(const std::string& name, const std::string& counter_name) const {
    const auto& counters = run(name).counters;
    const auto it = counters.find(counter_name);
    if (it == counters.end()) throw std::runtime_error("benchmark " + name + " has no counter " + counter_name);
    return it->second.value;
  }

 private:
  std::map<std::string, Run> runs_;
};

// Runs every registered Google Benchmark, then hands the kept runs to the program's
// write_rows for the rows file; returns main's exit status. With --benchmark_filter (a
// profile of one kernel, deploy/profile.sh) the rows, which need every run, are not written.
using WriteRows = void (*)(const KeepingReporter& runs, const RowFile& rows);
inline int run_and_write_rows(const char* program, const std::string& rows_path, WriteRows write_rows) {
  KeepingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  const std::string filter = benchmark::GetBenchmarkFilter();
  if (!filter.empty() && filter != "." && filter != "all") {
    if (!rows_path.empty()) std::fprintf(stderr, "%s: --benchmark_filter given: no rows written to %s\n", program, rows_path.c_str());
    return 0;
  }
  try {
    write_rows(reporter, RowFile(rows_path));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 1;
  }
  return 0;
}

}  // namespace vbrl::bench
