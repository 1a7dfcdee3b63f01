// control_request.cpp: the checks of a control request's fields (control_request.h).
#include "server/control_request.h"

#include <stdexcept>
#include <string_view>

#include "common/topics.h"
#include "common/wire_string.h"
#include "server/wire_codec.h"

namespace vbrl {
namespace {

ControlKind decode_kind(std::uint8_t kind) {
  switch (kind) {
    case vbrl_msg_REQ_STATUS: return ControlKind::kStatus;
    case vbrl_msg_REQ_POLICY: return ControlKind::kPolicy;
    case vbrl_msg_REQ_TABLE: return ControlKind::kTable;
    case vbrl_msg_REQ_SAVE: return ControlKind::kSave;
    case vbrl_msg_REQ_LOAD: return ControlKind::kLoad;
  }
  throw std::invalid_argument("unknown request kind " + std::to_string(kind));
}

// The length of the well-formed UTF-8 sequence `rest` starts with, 0 when it is ill-formed
// (Unicode's table 3-7: no overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t utf8_sequence(std::string_view rest) {
  const auto at = [&](std::size_t k) { return static_cast<unsigned char>(rest[k]); };
  const unsigned char b = at(0);
  if (b < 0x80) return 1;
  const std::size_t length = b >= 0xC2 && b <= 0xDF ? 2 : b >= 0xE0 && b <= 0xEF ? 3 : b >= 0xF0 && b <= 0xF4 ? 4 : 0;
  if (length == 0 || length > rest.size()) return 0;
  const unsigned char low = b == 0xE0 ? 0xA0 : b == 0xF0 ? 0x90 : 0x80;  // the second byte's range
  const unsigned char high = b == 0xED ? 0x9F : b == 0xF4 ? 0x8F : 0xBF;
  if (at(1) < low || at(1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (at(k) < 0x80 || at(k) > 0xBF) return 0;
  }
  return length;
}

// What the JSON reply's writer requires of every string it echoes.
bool is_utf8(std::string_view text) {
  for (std::size_t i = 0, n = 0; i < text.size(); i += n) {
    if ((n = utf8_sequence(text.substr(i))) == 0) return false;
  }
  return true;
}

// The state a policy request names: its label in the layout, else its index.
int policy_state(const vbrl_msg_ControlRequest& m, const StateLayout& layout) {
  const std::string label = from_wire(m.state_label);
  if (!label.empty()) {
    const std::optional<int> s = layout.parse_label(label);
    if (!s) throw std::invalid_argument("unknown state '" + label + "' in layout '" + layout.name() + "'");
    return *s;
  }
  if (!layout.valid(m.state)) {
    throw std::invalid_argument("unknown state " + std::to_string(m.state) + " in layout '" + layout.name() + "' (" +
                                std::to_string(layout.count()) + " indices)");
  }
  return m.state;
}

}  // namespace

std::string wrong_topic_reason(std::uint8_t kind, ControlTopic topic) {
  const bool change = topics::changes_state(kind);
  if (change && topic == ControlTopic::kRead) {
    return std::string(kind == vbrl_msg_REQ_SAVE ? "REQ_SAVE" : "REQ_LOAD") + " changes the server's state and is taken only on " +
           topics::kControlChange + " (the control role's); " + topics::kControlRequest + " is read-only";
  }
  if (!change && topic == ControlTopic::kChange) {
    return "request kind " + std::to_string(kind) + " is not a save or load: ask it on " + topics::kControlRequest + ", not " +
           topics::kControlChange;
  }
  return {};
}

ControlCommand decode_control_request(const vbrl_msg_ControlRequest& m, const StateLayout& layout) {
  ControlCommand command;
  command.kind = decode_kind(m.kind);
  if (command.kind == ControlKind::kPolicy) command.state = policy_state(m, layout);
  if (command.kind == ControlKind::kSave || command.kind == ControlKind::kLoad) command.path = from_wire(m.path);
  if (command.kind == ControlKind::kLoad && command.path.empty()) throw std::invalid_argument("load needs a store path");
  // The reply echoes the path: one the reply cannot carry is refused before the save or load is done.
  if (!is_utf8(command.path)) throw std::invalid_argument("the store path is not UTF-8");
  return command;
}

}  // namespace vbrl
