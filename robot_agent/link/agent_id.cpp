// agent_id.cpp: the random part of agent ids.
#include "robot_agent/link/agent_id.h"

#include <spdlog/fmt/fmt.h>
#include <unistd.h>

#include <cstdint>
#include <random>

namespace vbrl {

std::string random_id_part() {
  std::random_device entropy;
  const std::uint64_t bits = (std::uint64_t(entropy()) << 32) ^ std::uint64_t(entropy());
  return fmt::format("{:016x}", bits);
}

std::string short_host_name(std::size_t max_chars) {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  return std::string(host).substr(0, max_chars);
}

std::string fresh_agent_id(const std::string& base, const std::string& suffix) {
  constexpr std::size_t kMaxId = 63, kRandomPart = 17;  // "-" and 16 hex digits
  const std::size_t room = kMaxId > kRandomPart + suffix.size() ? kMaxId - kRandomPart - suffix.size() : 0;
  return base.substr(0, room) + "-" + random_id_part() + suffix;
}

}  // namespace vbrl
