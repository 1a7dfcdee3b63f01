// progress_line.h: the progress line of long work (qserver's learning, the policy search, the
// evaluation, the reproduction): how much of how much is done, the rate, and the time left.
//   policy search tries 120/600 (20.0%) | 3.12 /s | 2m34s left | kept 14, goals 512 -> 540
// On a terminal the line is rewritten in place ("\r", then cleared to its end) at most every
// terminal_period_s; elsewhere (a log file, a pipe, the journal) it is a plain line at most
// every period_s, and only when what is done or the detail changed since the last line: an
// idle phase prints nothing, never the same line again. The rate is measured from the first
// update (so a resumed count is not taken for speed) to the last change of what is done (so an
// idle phase does not dilute it); the time left is (total - done) / rate. A terminal line is cut
// to the terminal's width.
#pragma once

#include <cstdio>
#include <functional>
#include <optional>
#include <string>

namespace vbrl {

enum class ProgressStyle {
  kAuto,      // kTerminal when `out` is a terminal (and TERM is not "dumb"), else kLines
  kTerminal,  // one line rewritten in place
  kLines,     // plain lines, none repeated
};

struct ProgressOptions {
  std::string what;                 // the work and its unit, e.g. "learning episodes"
  double total = 0;                 // units of the whole work; 0: unknown (no share, no time left)
  double period_s = 5.0;            // kLines: at most one line per period, in seconds
  double terminal_period_s = 0.5;   // kTerminal: at most one rewrite per period, in seconds
  ProgressStyle style = ProgressStyle::kAuto;
  std::FILE* out = stderr;
  // kLines: prints one line (without its newline); default: to `out`. qserver logs it instead.
  std::function<void(const std::string&)> print_line;
  // Seconds on a monotonic clock; default: std::chrono::steady_clock. Tests pass their own.
  std::function<double()> clock_s;
};

// The line's text, without "\r" or newline. rate_per_s and left_s: nullopt when unknown.
std::string format_progress(const std::string& what, double done, double total, std::optional<double> rate_per_s,
                            std::optional<double> left_s, const std::string& detail);

// Draws `line` over the terminal's current line ("\r", the line cut to the terminal's width,
// cleared to its end); `last` ends it with a newline.
void write_terminal_line(std::FILE* out, std::string line, bool last);

// Whether `out` is a terminal (and TERM is not "dumb").
bool is_terminal(std::FILE* out);

// "45s", "2m34s", "3h07m"; seconds >= 0.
std::string format_duration(double seconds);

class ProgressLine {
 public:
  explicit ProgressLine(ProgressOptions options);
  ~ProgressLine();  // ends an unfinished terminal line with a newline
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool terminal() const { return terminal_; }

  // done: units finished so far; detail: more of the state, compared for change; aside: shown
  // after it but not compared (timings that change while nothing progresses). Prints when due.
  void update(double done, const std::string& detail = {}, const std::string& aside = {});
  // Prints the line now (a terminal line then ends with a newline); later updates print nothing.
  void finish(double done, const std::string& detail = {}, const std::string& aside = {});

 private:
  void print(double now, double done, const std::string& detail, const std::string& aside, bool last);
  void note(double now, double done);  // the first update, and when done last changed
  std::optional<double> rate(double done) const;

  ProgressOptions o_;
  bool terminal_ = false;
  bool finished_ = false;
  bool shown_ = false;             // kTerminal: a line is on the screen without its newline
  std::optional<double> first_t_;  // first update: time and done
  double first_done_ = 0;
  double changed_t_ = 0;  // when done last changed, and to what
  double changed_done_ = 0;
  std::optional<double> printed_t_;  // the last printed line: time, done and detail
  double printed_done_ = 0;
  std::string printed_detail_;
};

}  // namespace vbrl
