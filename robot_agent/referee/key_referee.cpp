// key_referee.cpp: raw terminal input, one call per key.
#include "robot_agent/referee/key_referee.h"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <iostream>

namespace vbrl {
namespace {

// Puts a terminal into non-canonical, no-echo mode for its lifetime; nothing for a pipe.
class RawTerminal {
 public:
  RawTerminal() {
    if (!::isatty(STDIN_FILENO) || ::tcgetattr(STDIN_FILENO, &saved_) != 0) return;
    termios raw = saved_;
    raw.c_lflag &= ~tcflag_t(ICANON | ECHO);
    raw.c_cc[VMIN] = 1;
    raw.c_cc[VTIME] = 0;
    active_ = ::tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
  }
  ~RawTerminal() {
    if (active_) ::tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
  }
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;

 private:
  termios saved_{};
  bool active_ = false;
};

}  // namespace

std::optional<RefereeSignal> key_call(char key) {
  switch (key) {
    case 'g': return RefereeSignal::kGoal;
    case 'b': return RefereeSignal::kBallOut;
    case 'o': return RefereeSignal::kRobotOut;
    case 't': return RefereeSignal::kTimeUp;
    case 'r': return RefereeSignal::kReady;
    default: return std::nullopt;
  }
}

int run_key_referee(RefereeWriter& writer, const std::atomic<bool>& stop) {
  RawTerminal raw;
  std::cout << "referee keys for robot " << writer.robot() << ": g goal, b ball out, o robot out, t time up, r ready, q quit"
            << std::endl;
  const auto began = std::chrono::steady_clock::now();
  int calls = 0;
  while (!stop) {
    pollfd in{STDIN_FILENO, POLLIN, 0};
    if (::poll(&in, 1, 100) <= 0) continue;  // wakes up to look at `stop`
    char key = 0;
    if (::read(STDIN_FILENO, &key, 1) != 1 || key == 'q') break;  // end of input or quit
    if (key == '\n' || key == '\r' || key == ' ') continue;
    const std::optional<RefereeSignal> call = key_call(key);
    if (!call) {
      std::cout << "referee: '" << (key >= ' ' && key <= '~' ? std::string(1, key) : "\\x" + std::to_string(int(key)))
                << "' is not a call (g b o t r, q quits)" << std::endl;
      continue;
    }
    writer.call(*call, std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
    ++calls;
  }
  return calls;
}

}  // namespace vbrl
