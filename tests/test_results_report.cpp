// test_results_report.cpp: report/results_render.h and results_figures.h on a fixture run
// directory (tests/data/results/: the raw files of one `deploy/reproduce.sh --quick` run,
// stores, binaries and long traces left out): RESULTS.md has every section and the targets
// table, and its figures are the ones the raw files give.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <regex>
#include <sstream>

#include "report/results_figures.h"
#include "report/results_manifest.h"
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
                              "## 10. ", "## 11. ", "## 12. ", "## 13. ", "## 14. Several robots: a goalkeeper"})
    EXPECT_NE(md.find(heading), std::string::npos) << heading;
  EXPECT_NE(md.find("| `beyond` (319 states): 95% at d = 0 | "), std::string::npos);
  EXPECT_NE(md.find("| `rich` (richer states): 70% at d = 1 | "), std::string::npos);
}

// Section 14's rows come from exp14/'s JSON lines: the learned keeper's mean saves
// (goalie-s1.json's save_rate_mean, 0.775) and the keeper-aware shooter's success at d = 0.3
// without a keeper (aware-s1.json, 0.8).
TEST(ResultsReport, KeeperSectionReadsTheKeeperRuns) {
  const std::string md = rendered();
  EXPECT_NE(md.find("| **learned** | 60.0% | 75.0% | 75.0% | 100.0% | 77.5% |"), std::string::npos);
  EXPECT_NE(md.find("| `keeper=1`, keeper curriculum | 1800 | 0.8 | 100.0% / 80.0% / 10.0% |"), std::string::npos);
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

namespace {

namespace fs = std::filesystem;

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The message of the InputError that a run directory holding only manifest (the fixture's
// manifest.txt edited by edit) raises, or "" if it is accepted.
std::string manifest_refusal(const std::function<std::string(std::string)>& edit) {
  const fs::path dir = fs::temp_directory_path() / ("vbrl_test_manifest_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "manifest.txt") << edit(file_text(kFixture + "/manifest.txt"));
  std::string message;
  try {
    RunDirectory run(dir.string());
  } catch (const InputError& e) {
    message = e.what();
  }
  fs::remove_all(dir);
  return message;
}

}  // namespace

TEST(ResultsManifest, TheFixtureHoldsEveryKey) {
  EXPECT_EQ(manifest_refusal([](std::string text) { return text; }), "");
}

TEST(ResultsManifest, AMissingKeyIsNamedWithItsMeaning) {
  const std::string message =
      manifest_refusal([](std::string text) { return std::regex_replace(text, std::regex("\nSEEDS=[^\n]*"), ""); });
  EXPECT_NE(message.find("manifest.txt: no key SEEDS (learning seeds of sections 1 to 6)"), std::string::npos) << message;
}

TEST(ResultsManifest, AnUnknownKeyIsNamedWithItsLine) {
  const std::string message = manifest_refusal([](std::string text) { return "SEED=1\n" + text; });
  EXPECT_NE(message.find("manifest.txt:1: unknown key SEED"), std::string::npos) << message;
}

TEST(ResultsManifest, ANumberKeyMustHoldANumberAndAKeyComesOnce) {
  std::string message = manifest_refusal([](std::string text) { return std::regex_replace(text, std::regex("\nROBOTS=4"), "\nROBOTS=four"); });
  EXPECT_NE(message.find("ROBOTS"), std::string::npos) << message;
  EXPECT_NE(message.find("four"), std::string::npos) << message;
  message = manifest_refusal([](std::string text) { return text + "ROBOTS=4\n"; });
  EXPECT_NE(message.find("key ROBOTS given twice"), std::string::npos) << message;
}

// deploy/reproduce.sh writes the keys of its manifest_keys=(...) array and then cpu and cores:
// exactly the schema's keys, in its order.
TEST(ResultsManifest, ReproduceWritesTheSchemasKeys) {
  const std::string script = file_text(std::string(VBRL_SOURCE_DIR) + "/deploy/reproduce.sh");
  std::smatch array;
  ASSERT_TRUE(std::regex_search(script, array, std::regex("manifest_keys=\\(([^)]*)\\)")));
  std::istringstream words(array[1].str());
  std::vector<std::string> written;
  for (std::string word; words >> word;) written.push_back(word);
  written.insert(written.end(), {"cpu", "cores"});
  std::vector<std::string> schema;
  for (const ManifestKey& key : manifest_keys()) schema.push_back(key.name);
  EXPECT_EQ(written, schema);
}
