// test_results_report.cpp: report/results_render.h and results_figures.h on a fixture run
// directory (tests/data/results/: the raw files of one `deploy/reproduce.sh --quick` run,
// stores, binaries and long traces left out): RESULTS.md has every section and the targets
// table, and its figures are the ones the raw files give.
#include <gtest/gtest.h>

#include "report/results_figures.h"
#include "report/results_render.h"
#include "report/trace_csv.h"

using namespace vbrl::report;

namespace {

const std::string kFixture = std::string(VBRL_SOURCE_DIR) + "/tests/data/results";

std::string rendered() { return render_results(RunDirectory(kFixture), 0); }

}  // namespace

TEST(ResultsReport, RendersEverySectionAndTheTargets) {
  const std::string md = rendered();
  for (const char* heading : {"## Summary", "## How it was measured", "## Where issue 3's targets for the two tracks stand",
                              "## 1. ", "## 2. ", "## 3. ", "## 4. ", "## 5. ", "## 6. ", "## 7. ", "## 8. ", "## 9. ",
                              "## 10. ", "## 11. ", "## 12. ", "## 13. "})
    EXPECT_NE(md.find(heading), std::string::npos) << heading;
  EXPECT_NE(md.find("| `beyond` (319 states): 95% at d = 0 | "), std::string::npos);
  EXPECT_NE(md.find("| `rich` (richer states): 70% at d = 1 | "), std::string::npos);
}

TEST(ResultsReport, RendersTheSameTextTwice) { EXPECT_EQ(rendered(), rendered()); }

TEST(ResultsReport, GoalsPerDiscountFactorComeFromTheStoreCurves) {
  const auto runs = exp2_runs(RunDirectory(kFixture));
  ASSERT_EQ(runs.size(), 3u);
  const auto rows = read_csv_file(kFixture + "/exp2/gamma0.6-s1/goals.csv");
  EXPECT_DOUBLE_EQ(runs.at("0.6").front().goals, std::stod(rows.back()[3]));
}

TEST(ResultsReport, TrainingTimeSumsTheLearningRuns) {
  const RunDirectory run(kFixture);
  const std::vector<Series> series = exp1_series(run);
  ASSERT_FALSE(series.empty());
  const std::string dir = "exp1/" + series.front().preset + "-lem-s1/train-";
  const auto& checkpoints = series.front().runs.at("1");
  EXPECT_NEAR(checkpoints.at(1).train_s, run.seconds(dir + "100") + run.seconds(dir + "200"), 1e-9);
}

TEST(ResultsReport, AMissingFileIsNamed) {
  try {
    RunDirectory run(kFixture);
    run.json("exp1/none.json");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("exp1/none.json"), std::string::npos);
  }
}
