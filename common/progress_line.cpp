// progress_line.cpp: the progress line of progress_line.h.
#include "common/progress_line.h"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace vbrl {
namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string count(double value) {
  return value == std::floor(value) && std::fabs(value) < 1e15 ? fmt::format("{:.0f}", value) : fmt::format("{:.1f}", value);
}

// Columns of the terminal behind `out`; 0 when unknown.
int terminal_columns(std::FILE* out) {
  winsize size{};
  return ::ioctl(::fileno(out), TIOCGWINSZ, &size) == 0 ? size.ws_col : 0;
}

}  // namespace

bool is_terminal(std::FILE* out) {
  const char* term = std::getenv("TERM");
  return ::isatty(::fileno(out)) == 1 && !(term && std::strcmp(term, "dumb") == 0);
}

void write_terminal_line(std::FILE* out, std::string line, bool last) {
  // A line longer than the terminal wraps, and "\r" would go back to its last row only.
  const int columns = terminal_columns(out);
  if (columns > 1 && line.size() >= std::size_t(columns)) line.resize(std::size_t(columns) - 1);
  std::fprintf(out, "\r%s\033[K%s", line.c_str(), last ? "\n" : "");
  std::fflush(out);
}

std::string format_duration(double seconds) {
  const long s = std::lround(seconds);
  if (s < 60) return fmt::format("{}s", s);
  if (s < 3600) return fmt::format("{}m{:02}s", s / 60, s % 60);
  return fmt::format("{}h{:02}m", s / 3600, (s % 3600) / 60);
}

std::string format_progress(const std::string& what, double done, double total, std::optional<double> rate_per_s,
                            std::optional<double> left_s, const std::string& detail) {
  std::string line = what + " " + count(done);
  if (total > 0) line += fmt::format("/{} ({:.1f}%)", count(total), 100.0 * done / total);
  if (!rate_per_s) line += " | - /s";
  else if (*rate_per_s >= 1000) line += fmt::format(" | {:.0f} /s", *rate_per_s);
  else line += fmt::format(" | {:.3g} /s", *rate_per_s);
  if (total > 0) line += left_s ? " | " + format_duration(*left_s) + " left" : std::string(" | ? left");
  if (!detail.empty()) line += " | " + detail;
  return line;
}

ProgressLine::ProgressLine(ProgressOptions options) : o_(std::move(options)) {
  if (!o_.clock_s) o_.clock_s = steady_seconds;
  if (!o_.print_line) {
    o_.print_line = [out = o_.out](const std::string& line) {
      std::fprintf(out, "%s\n", line.c_str());
      std::fflush(out);
    };
  }
  terminal_ = o_.style == ProgressStyle::kTerminal || (o_.style == ProgressStyle::kAuto && is_terminal(o_.out));
}

ProgressLine::~ProgressLine() {
  if (shown_) {
    std::fputc('\n', o_.out);
    std::fflush(o_.out);
  }
}

// Over the time from the first update to the last change of done: an idle phase (a search on
// other cores, the end of the work) does not dilute it.
std::optional<double> ProgressLine::rate(double done) const {
  const double elapsed = changed_t_ - *first_t_;  // note() has seen done
  if (!(elapsed > 0) || done <= first_done_) return std::nullopt;
  return (done - first_done_) / elapsed;
}

void ProgressLine::note(double now, double done) {
  if (!first_t_) {
    first_t_ = now;
    first_done_ = changed_done_ = done;
    changed_t_ = now;
  }
  if (done != changed_done_) {
    changed_done_ = done;
    changed_t_ = now;
  }
}

void ProgressLine::update(double done, const std::string& detail, const std::string& aside) {
  if (finished_) return;
  const double now = o_.clock_s();
  note(now, done);
  if (printed_t_) {
    const double since = now - *printed_t_;
    if (terminal_ && since < o_.terminal_period_s) return;
    if (!terminal_ && (since < o_.period_s || (done == printed_done_ && detail == printed_detail_))) return;
  }
  print(now, done, detail, aside, false);
}

void ProgressLine::finish(double done, const std::string& detail, const std::string& aside) {
  if (finished_) return;
  const double now = o_.clock_s();
  note(now, done);
  print(now, done, detail, aside, true);
  finished_ = true;
}

void ProgressLine::print(double now, double done, const std::string& detail, const std::string& aside, bool last) {
  const std::optional<double> r = rate(done);
  std::optional<double> left;
  if (o_.total > 0 && done >= o_.total) left = 0.0;
  else if (o_.total > 0 && r) left = (o_.total - done) / *r;
  const std::string shown = aside.empty() ? detail : detail.empty() ? aside : detail + " | " + aside;
  const std::string line = format_progress(o_.what, done, o_.total, r, left, shown);
  if (terminal_) {
    write_terminal_line(o_.out, line, last);
    shown_ = !last;
  } else {
    o_.print_line(line);
  }
  printed_t_ = now;
  printed_done_ = done;
  printed_detail_ = detail;
}

}  // namespace vbrl
