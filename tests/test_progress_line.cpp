// test_progress_line.cpp: the progress line of long work (common/progress_line.h) on a clock of
// the test's own: its text, rate and time left; plain lines never repeated unchanged and at most
// one a period; a terminal line rewritten in place and ended once; and a real qserver (DDS
// domain 129) whose agent has finished logs no unchanged line.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "common/progress_line.h"
#include "tests/process.h"

namespace vbrl {
namespace {

struct Lines {
  double now = 100.0;  // seconds on the test's clock
  std::vector<std::string> printed;
  ProgressOptions options(double total, ProgressStyle style = ProgressStyle::kLines) {
    ProgressOptions o;
    o.what = "learning episodes";
    o.total = total;
    o.period_s = 5.0;
    o.style = style;
    o.clock_s = [this] { return now; };
    o.print_line = [this](const std::string& line) { printed.push_back(line); };
    return o;
  }
};

TEST(ProgressLine, FormatsShareRateAndTimeLeft) {
  EXPECT_EQ(format_progress("policy search tries", 120, 600, 3.125, 154.0, "kept 14"),
            "policy search tries 120/600 (20.0%) | 3.12 /s | 2m34s left | kept 14");
  EXPECT_EQ(format_progress("episodes", 7, 0, std::nullopt, std::nullopt, ""), "episodes 7 | - /s");
  EXPECT_EQ(format_progress("episodes", 7, 10, std::nullopt, std::nullopt, ""), "episodes 7/10 (70.0%) | - /s | ? left");
  EXPECT_EQ(format_progress("primitives", 2e6, 0, 812345.6, std::nullopt, ""), "primitives 2000000 | 812346 /s");
  EXPECT_EQ(format_duration(59.4), "59s");
  EXPECT_EQ(format_duration(3600 + 7 * 60 + 20), "1h07m");
}

TEST(ProgressLine, RateIsMeasuredFromTheFirstUpdateAndGivesTheTimeLeft) {
  Lines t;
  ProgressLine p(t.options(1000));
  p.update(200, "stage 0");  // resumed at 200: not counted as speed
  t.now += 10;
  p.update(300, "stage 1");  // 100 in 10 s: 10 /s, 700 left: 70 s
  ASSERT_EQ(t.printed.size(), 2u);
  EXPECT_EQ(t.printed[0], "learning episodes 200/1000 (20.0%) | - /s | ? left | stage 0");
  EXPECT_EQ(t.printed[1], "learning episodes 300/1000 (30.0%) | 10 /s | 1m10s left | stage 1");
}

TEST(ProgressLine, PlainLinesAreNeverRepeatedUnchangedNorMoreThanOneAPeriod) {
  Lines t;
  ProgressLine p(t.options(0));
  p.update(5, "agents 2", "write 1.0 ms");
  for (int i = 0; i < 6; ++i) {  // idle (a search runs): same count and detail, only the aside changes
    t.now += 5;
    p.update(5, "agents 2", "write " + std::to_string(i) + " ms");
  }
  EXPECT_EQ(t.printed.size(), 1u);
  t.now += 1;
  p.update(6, "agents 2");  // changed, and 31 s after the last line
  EXPECT_EQ(t.printed.size(), 2u);
  t.now += 1;
  p.update(7, "agents 2");  // changed, but within the period of the last line
  EXPECT_EQ(t.printed.size(), 2u);
  t.now += 5;
  p.update(7, "agents 1");  // the detail alone changed
  ASSERT_EQ(t.printed.size(), 3u);
  // 2 episodes from the first update (t = 100) to the last change (t = 132), not to now (t = 137)
  EXPECT_NE(t.printed[2].find("learning episodes 7 | 0.0625 /s | agents 1"), std::string::npos) << t.printed[2];
  p.finish(7, "agents 1");  // the last line is always printed
  p.update(9, "agents 0");  // nothing after finish
  EXPECT_EQ(t.printed.size(), 4u);
}

TEST(ProgressLine, TerminalLineIsRewrittenInPlaceAndEndedOnce) {
  Lines t;
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  {
    ProgressOptions o = t.options(10, ProgressStyle::kTerminal);
    o.out = file;
    ProgressLine p(o);
    EXPECT_TRUE(p.terminal());
    p.update(1);
    t.now += 0.1;
    p.update(2);  // within terminal_period_s: not drawn
    t.now += 1;
    p.update(3);  // drawn again, though nothing but the count changed
    t.now += 1;
    p.update(3);  // unchanged count: still redrawn on a terminal (rate and time left move)
    p.finish(10);
  }
  std::rewind(file);
  std::string text;
  for (int c; (c = std::fgetc(file)) != EOF;) text += char(c);
  std::fclose(file);
  EXPECT_TRUE(t.printed.empty());  // nothing went the plain lines' way
  EXPECT_EQ(text.find('\n'), text.size() - 1) << text;  // one newline, at the very end
  EXPECT_EQ(text.rfind("\rlearning episodes 1/10 (10.0%)", 0), 0u) << text;
  EXPECT_EQ(text.find("episodes 2/"), std::string::npos) << text;
  EXPECT_NE(text.find("\rlearning episodes 10/10 (100.0%) | 4.29 /s | 0s left\033[K\n"), std::string::npos) << text;
  std::size_t rewrites = 0;
  for (char c : text) rewrites += c == '\r';
  EXPECT_EQ(rewrites, 4u);
}

TEST(ProgressLine, AutoStyleWritesPlainLinesWhenNotOnATerminal) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  ProgressOptions o;
  o.what = "tries";
  o.out = file;
  ProgressLine p(o);
  EXPECT_FALSE(p.terminal());
  std::fclose(file);
}

}  // namespace
}  // namespace vbrl

namespace vbrl::test {
namespace {

// (count, detail) of each of qserver's logged progress lines: the text between "learning
// episodes " and the rate, and after the time left up to the checkpoint timings.
std::vector<std::string> progress_states(const std::string& log) {
  std::vector<std::string> states;
  std::istringstream in(log);
  for (std::string line; std::getline(in, line);) {
    const std::size_t at = line.find("learning episodes ");
    if (at == std::string::npos) continue;
    const std::string text = line.substr(at);
    const std::size_t left = text.find(" left | ");
    const std::size_t timings = text.find(" | checkpoint copy");
    if (left == std::string::npos || timings == std::string::npos) continue;
    states.push_back(text.substr(0, text.find(" (")) + text.substr(left + 8, timings - left - 8));
  }
  return states;
}

// The complaint: a server with nothing going on (here, after its only agent finished)
// printed the same progress line every period. Real qserver and sim_agent, DDS domain 129.
TEST(QserverProgress, AnIdleServerLogsNoUnchangedLine) {
  ::unsetenv("CYCLONEDDS_URI");
  const auto dir = temp_dir("progress");
  Process server({bin("qserver"), "--domain", "129", "--store", (dir / "vbrl.sqlite").string(), "--progress", "0.2",
                  "--progress-total", "100"},
                 dir / "qserver.out");
  ASSERT_EQ(run({bin("sim_agent"), "--domain", "129", "--count", "2", "--episodes", "100"}, dir / "agent.out"), 0)
      << read_file(dir / "agent.out");
  std::this_thread::sleep_for(std::chrono::seconds(3));  // 15 progress periods with nothing to report
  ASSERT_EQ(server.stop(), 0) << server.output();
  const std::vector<std::string> states = progress_states(server.output());
  ASSERT_GE(states.size(), 3u) << server.output();
  EXPECT_EQ(states.front().rfind("learning episodes 0/100", 0), 0u) << states.front();  // the first, at start
  EXPECT_EQ(states.back().rfind("learning episodes 100/100", 0), 0u) << states.back();
  for (std::size_t k = 1; k + 1 < states.size(); ++k) {  // all but the last, printed on stop whatever it says
    EXPECT_NE(states[k], states[k - 1]) << "line " << k << " repeats the one before:\n" << server.output();
  }
  long at_total = 0;
  for (const std::string& s : states) at_total += s.rfind("learning episodes 100/100", 0) == 0;
  EXPECT_LE(at_total, 3) << server.output();  // reached, agents gone (their records freed), on stop
}

}  // namespace
}  // namespace vbrl::test
