// emulator_endpoints.h: what tests need to reach a robot_emulator they started: a free
// loopback port for its camera or motors, and the camera URL, motor port and pty it prints
// once it listens. Used by test_robot_emulator.cpp and test_referee.cpp.
#pragma once

#include <arpa/inet.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <regex>
#include <string>
#include <thread>

#include "tests/process.h"

namespace vbrl::test {

// A free loopback port of `type` at or above `from`, below `to`: not an ephemeral port, where
// Cyclone DDS peers may still send RTPS to a participant that exited (test_real_agent.cpp).
inline int free_port(int type, int from, int to) {
  for (int port = from; port < to; ++port) {
    const int fd = ::socket(AF_INET, type, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = htons(static_cast<uint16_t>(port));
    const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    ::close(fd);
    if (ok) return port;
  }
  return 0;
}

// The emulator's listening line: camera URL, motor UDP port and, with --pty, the pty path.
struct Endpoints {
  std::string camera;
  int udp_port = 0;
  std::string pty;
};

// Waits (up to 10 s) for the line robot_emulator prints once it listens.
inline std::optional<Endpoints> endpoints(const std::filesystem::path& out) {
  const std::regex line(R"(robot_emulator: camera (\S+) motors udp://127\.0\.0\.1:(\d+)(?: pty (\S+))?)");
  for (int i = 0; i < 200; ++i) {
    std::smatch m;
    const std::string text = read_file(out);
    if (std::regex_search(text, m, line)) return Endpoints{m[1], std::stoi(m[2]), m[3]};
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return std::nullopt;
}

}  // namespace vbrl::test
