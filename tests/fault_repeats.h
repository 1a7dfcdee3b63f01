// fault_repeats.h: how many times a fault test repeats its fault, and the stop times it measured.
// The watchdog tests of both motor paths (tests/test_real_agent.cpp: motor lines;
// tests/test_ros2_path.cpp: Twist on cmd_vel) run each fault as often as VBRL_FAULT_REPEATS says
// (unset: the test's own default, so CI time does not grow) and print one line per fault,
//   fault <name>: stop p50 X ms, max Y ms over N (target T ms: K over it)
// so that one command measures each fault N times against the bounds (100 ms after a
// stalled or closed camera or a signal, 200 ms after a lost server).
#pragma once

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/percentile.h"

namespace vbrl::test {

// VBRL_FAULT_REPEATS when set (a positive whole number), else `default_repeats`. Throws
// std::invalid_argument naming the value when it is set to anything else.
inline int fault_repeats(int default_repeats) {
  const char* asked = std::getenv("VBRL_FAULT_REPEATS");
  if (!asked || !*asked) return default_repeats;
  char* end = nullptr;
  const long n = std::strtol(asked, &end, 10);
  if (*end != '\0' || n < 1 || n > 10000) {
    throw std::invalid_argument(std::string("VBRL_FAULT_REPEATS=") + asked + ": expected a whole number from 1 to 10000");
  }
  return int(n);
}

// The bounds, fault to stop, in milliseconds (the tests assert looser ones, for a loaded
// CI machine, and print how many stops missed these).
constexpr double kTargetStopMs = 100.0;        // a stalled or closed camera, a signal
constexpr double kTargetServerStopMs = 200.0;  // a lost server

// The fault-to-stop times of one fault, in milliseconds; prints the summary line when destroyed
// (so a repetition that fails an ASSERT still leaves the figures of the ones before it).
class StopTimes {
 public:
  StopTimes(std::string fault, double target_ms) : fault_(std::move(fault)), target_ms_(target_ms) {}
  ~StopTimes() { print(); }
  StopTimes(const StopTimes&) = delete;
  StopTimes& operator=(const StopTimes&) = delete;

  void add(double stop_ms) { ms_.push_back(stop_ms); }

 private:
  void print() const {
    if (ms_.empty()) {
      std::cout << "fault " << fault_ << ": no stop measured\n";
      return;
    }
    std::vector<double> sorted = ms_;
    std::sort(sorted.begin(), sorted.end());
    std::cout << "fault " << fault_ << ": stop p50 " << percentile(sorted, 50) << " ms, max " << sorted.back() << " ms over "
              << sorted.size() << " (target " << target_ms_ << " ms: "
              << std::count_if(sorted.begin(), sorted.end(), [&](double ms) { return ms > target_ms_; }) << " over it)\n";
  }

  std::string fault_;
  double target_ms_;
  std::vector<double> ms_;
};

}  // namespace vbrl::test
