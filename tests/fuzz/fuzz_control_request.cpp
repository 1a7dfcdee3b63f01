// fuzz_control_request.cpp: libFuzzer target for the checks of a control request
// (server/control_request.h), the part of qserver's REQ_* handling that needs no DDS or store.
// Feeds: the bytes as every field of a vbrl_msg_ControlRequest (kind, state, state_label and
// path as any bytes, the strings maybe unterminated), decoded against every preset's layout.
// Must hold: decoding refuses with std::invalid_argument, or returns a command the server can
// act on: a policy state valid in the layout (its row, greedy action and label readable, the
// label naming that state again), a load with a path, and a path the JSON reply can echo
// (qserver replies {"saved": path} and {"loaded": path}); never a crash (AddressSanitizer,
// UBSan), never another exception.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <vector>

#include "server/control_request.h"
#include "server/learner.h"
#include "server/preset.h"

namespace vbrl {
namespace {

[[noreturn]] void violated(const char* what) {
  std::fprintf(stderr, "%s\n", what);
  std::abort();
}

template <std::size_t N>
void fill(FuzzedDataProvider& in, char (&field)[N]) {
  const std::string bytes = in.ConsumeBytesAsString(in.ConsumeIntegralInRange<std::size_t>(0, N));
  std::memcpy(field, bytes.data(), bytes.size());
}

vbrl_msg_ControlRequest any_request(FuzzedDataProvider& in) {
  vbrl_msg_ControlRequest m{};
  fill(in, m.client_id);
  m.request_id = in.ConsumeIntegral<std::uint64_t>();
  m.kind = in.ConsumeIntegral<std::uint8_t>();
  m.state = in.ConsumeIntegral<std::int32_t>();
  fill(in, m.state_label);
  fill(in, m.path);
  return m;
}

// What on_control does with a policy command, short of the reply.
void check_policy(const Learner& learner, int state) {
  const StateLayout& layout = learner.config().states;
  if (!layout.valid(state)) violated("a policy command names a state the layout does not have");
  const double* row = learner.table().row(state);
  if (!std::isfinite(row[learner.greedy(state)])) violated("a policy row is not finite");
  if (layout.parse_label(layout.label(state)) != state) violated("a state's label names another state");
}

void check_command(const Learner& learner, const vbrl_msg_ControlRequest& m, const ControlCommand& c) {
  if (c.kind == ControlKind::kPolicy) check_policy(learner, c.state);
  if (c.kind == ControlKind::kLoad && c.path.empty()) violated("a load command without a path");
  if (c.path.find('\0') != std::string::npos) violated("a path with a NUL byte");
  if (c.path.size() > sizeof m.path) violated("a path longer than the wire field");
  try {
    nlohmann::json{{"saved", c.path}, {"loaded", c.path}}.dump();
  } catch (const nlohmann::json::exception&) {
    violated("the reply cannot echo the path");
  }
}

// One Learner per preset, made once: decoding and the policy checks only read them.
const std::vector<Learner>& learners() {
  static const auto* const all = [] {
    auto* made = new std::vector<Learner>;
    for (const std::string& preset : preset_names()) made->emplace_back(preset_config(preset));
    return made;
  }();
  return *all;
}

}  // namespace
}  // namespace vbrl

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const vbrl_msg_ControlRequest m = vbrl::any_request(in);
  for (const vbrl::Learner& learner : vbrl::learners()) {
    try {
      vbrl::check_command(learner, m, vbrl::decode_control_request(m, learner.config().states));
    } catch (const std::invalid_argument&) {  // a refusal, replied as an error
    }
  }
  return 0;
}
