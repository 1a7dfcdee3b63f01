// progress_step: one progress line (common/progress_line.h's text) for a shell script's long
// work, such as deploy/reproduce.sh's sections: done of total, the rate since --started (seconds
// since the epoch) and the time left at that rate, and what is being done now. On a terminal
// (stdout) the line rewrites the one before it in place ("\r", cleared to its end; the last,
// done = total, ends with a newline); elsewhere it is a plain line. The script calls it once per
// step, so no line repeats one before it.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <optional>
#include <string>

#include "common/progress_line.h"

int main(int argc, char** argv) {
  std::string what, detail, style = "auto";
  double done = 0, total = 0, started_s = 0;
  CLI::App app{"progress_step: print one progress line (done of total, rate, time left) for a shell script"};
  app.add_option("--what", what, "the work and its unit, e.g. \"reproduce sections\"")->required();
  app.add_option("--done", done, "units done")->required()->check(CLI::NonNegativeNumber);
  app.add_option("--total", total, "units of the whole work (0: unknown)")->check(CLI::NonNegativeNumber);
  app.add_option("--started", started_s, "when the work started, seconds since the epoch")->required()->check(CLI::PositiveNumber);
  app.add_option("--detail", detail, "what is being done now");
  app.add_option("--style", style, "terminal, lines, or auto (terminal when stdout is one)")->check(CLI::IsMember({"auto", "terminal", "lines"}));
  CLI11_PARSE(app, argc, argv);

  const double now_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  const double elapsed_s = now_s - started_s;
  std::optional<double> rate, left;
  if (done > 0 && elapsed_s > 0) rate = done / elapsed_s;
  if (total > 0 && done >= total) left = 0.0;
  else if (total > 0 && rate) left = (total - done) / *rate;
  const bool terminal = style == "terminal" || (style == "auto" && vbrl::is_terminal(stdout));
  const std::string line = vbrl::format_progress(what, done, total, rate, left, detail);
  if (terminal) {
    vbrl::write_terminal_line(stdout, line, total > 0 && done >= total);
  } else {
    std::printf("%s\n", line.c_str());
  }
  return 0;
}
