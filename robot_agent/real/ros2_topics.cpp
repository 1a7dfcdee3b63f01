// ros2_topics.cpp: ROS 2 topic names to DDS topics, and the two QoS profiles.
#include "robot_agent/real/ros2_topics.h"

#include <cctype>
#include <chrono>
#include <cstdint>
#include <stdexcept>

namespace vbrl::ros2 {
namespace {

// Why `name` (without a leading '/') is not a ROS 2 topic name; empty when it is one.
std::string invalid_because(const std::string& name) {
  if (name.empty()) return "it is empty";
  if (name.find_first_of("~{}") != std::string::npos) return "substitutions (~, {}) need a ROS node to resolve them: give the full name";
  if (name.find("__") != std::string::npos) return "\"__\" is reserved";
  if (name.back() == '/') return "it ends in '/'";
  char previous = '/';
  for (const char c : name) {
    if (c != '/' && c != '_' && !std::isalnum(static_cast<unsigned char>(c))) return std::string("'") + c + "' is not a letter, digit, '_' or '/'";
    if (c == '/' && previous == '/') return "it has an empty token (\"//\")";
    if (previous == '/' && std::isdigit(static_cast<unsigned char>(c))) return "a token starts with a digit";
    previous = c;
  }
  return {};
}

}  // namespace

std::string dds_topic(const std::string& name) {
  const std::string relative = !name.empty() && name.front() == '/' ? name.substr(1) : name;
  if (const std::string why = invalid_because(relative); !why.empty()) {
    throw std::invalid_argument("ROS 2 topic name \"" + name + "\": " + why);
  }
  return "rt/" + relative;
}

dds::Qos sensor_data_qos() {
  dds::Qos q;
  q.best_effort().keep_last(1);
  return q;
}

dds::Qos command_qos() {
  dds::Qos q;
  q.reliable().keep_last(1);
  return q;
}

builtin_interfaces_msg_dds__Time_ stamp_now() {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
  builtin_interfaces_msg_dds__Time_ t{};
  t.sec = std::int32_t(ns / 1000000000LL);
  t.nanosec = std::uint32_t(ns % 1000000000LL);
  return t;
}

}  // namespace vbrl::ros2
