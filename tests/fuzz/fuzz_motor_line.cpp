// fuzz_motor_line.cpp: libFuzzer target for the motor protocol line (robot_agent/real/motor_line.h).
// Feeds: the bytes as one line to parse_motor_line, and their first byte as a wheel command
// to format with motor_line (the sink's formatting) and parse back.
// Must hold: a line parses only when it is exactly what motor_line formats for the command it
// parses to (so nothing outside the 6-byte grammar is taken), and every formatted command
// parses back to itself; never a crash (AddressSanitizer, UBSan).
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "robot_agent/real/motor_line.h"

namespace vbrl {
namespace {

[[noreturn]] void violated(const char* what) {
  std::fprintf(stderr, "%s\n", what);
  std::abort();
}

void check_parse(std::string_view line) {
  const std::optional<WheelCommand> parsed = parse_motor_line(line);
  if (parsed && motor_line(*parsed) != line) violated("a line outside the grammar parsed");
}

void check_round_trip(int action) {
  const std::optional<WheelCommand> back = parse_motor_line(motor_line(wheel_command(action)));
  if (!back || action_index(*back) != action) violated("a formatted command does not parse back to itself");
}

}  // namespace
}  // namespace vbrl

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vbrl::check_parse(std::string_view(reinterpret_cast<const char*>(data), size));
  if (size > 0) vbrl::check_round_trip(data[0] % vbrl::kNumActions);
  return 0;
}
