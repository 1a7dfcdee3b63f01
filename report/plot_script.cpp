// plot_script.cpp: finds report/plots.py beside the binary and runs it under python3.
#include "report/plot_script.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "report/trace_csv.h"

extern char** environ;

namespace vbrl::report {

namespace fs = std::filesystem;

// Debian's interpreter, the one python3-matplotlib installs into (deploy/setup.sh); a python3
// found first on PATH (a pyenv or a virtual environment) need not have matplotlib.
constexpr const char* kPython = "/usr/bin/python3";

std::string plot_script_path() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot read /proc/self/exe to find plots.py: " + ec.message());
  const fs::path script = exe.parent_path().parent_path() / "share" / "vbrl" / "plots.py";
  if (!fs::exists(script)) {
    throw InputError("no plotting script " + script.string() +
                     " (report/plots.py, installed beside bin/ by the build and by cmake --install)");
  }
  return script.string();
}

int run_plot_script(const std::string& figure, const std::vector<std::string>& arguments) {
  std::vector<std::string> words{kPython, plot_script_path(), figure};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);  // it prints the PNG path
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, kPython, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw InputError(std::string(std::string("cannot start ") + kPython + " to draw the figure: ") + std::strerror(spawned));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw InputError(std::string("waiting for ") + kPython + ": " + std::strerror(errno));
  }
  if (WIFSIGNALED(status)) throw InputError(words[0] + " " + words[1] + " killed by signal " + std::to_string(WTERMSIG(status)));
  return WEXITSTATUS(status);
}

}  // namespace vbrl::report
