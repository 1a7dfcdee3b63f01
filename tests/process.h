// process.h: starts and stops the real vbrl binaries for the end-to-end tests. Each child
// gets its own stdout/stderr file under the test's temporary directory, and is killed
// (SIGKILL) if a test forgets to stop it.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace vbrl::test {

inline std::string bin(const std::string& name) { return std::string(VBRL_BIN_DIR) + "/" + name; }

inline std::filesystem::path temp_dir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("vbrl-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The last non-empty line of a file (sim_agent --json prints its summary there).
inline std::string last_line(const std::filesystem::path& p) {
  std::istringstream in(read_file(p));
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

// The JSON object on a file's last non-empty line (a tool's one-line summary).
inline nlohmann::json last_json_line(const std::filesystem::path& p) { return nlohmann::json::parse(last_line(p)); }

class Process {
 public:
  Process(const std::vector<std::string>& argv, const std::filesystem::path& out) : out_(out) {
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Process() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  bool started() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  // Waits for exit; returns the exit code, or -1 on timeout/signal (the child is then killed).
  int wait(std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
    exited_ = true;
    return -1;
  }
  int stop(std::chrono::seconds timeout = std::chrono::seconds(20)) {  // SIGINT, then wait
    ::kill(pid_, SIGINT);
    return wait(timeout);
  }
  std::string output() const { return read_file(out_); }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  std::filesystem::path out_;
};

// Runs a command to completion and returns its exit code; output goes to `out`.
inline int run(const std::vector<std::string>& argv, const std::filesystem::path& out,
               std::chrono::seconds timeout = std::chrono::seconds(300)) {
  Process p(argv, out);
  if (!p.started()) return -1;
  return p.wait(timeout);
}

}  // namespace vbrl::test
