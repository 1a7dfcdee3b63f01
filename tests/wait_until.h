// wait_until.h: for tests of qserver's DDS parts: polls a condition until it holds or a
// deadline passes (DDS delivery between two participants of one process takes milliseconds,
// discovery up to a second).
#pragma once

#include <chrono>
#include <thread>

namespace vbrl::test {

template <typename Condition>
bool wait_until(Condition&& holds, std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!holds()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace vbrl::test
