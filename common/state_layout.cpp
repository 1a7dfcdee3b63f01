// state_layout.cpp: bins <-> index <-> label for any layout (encoding in state_layout.h).
#include "state_layout.h"

#include <cassert>
#include <stdexcept>

namespace vbrl {
namespace {

constexpr const char* kPos3[] = {"L", "C", "R"};
constexpr const char* kPos5[] = {"LL", "L", "C", "R", "RR"};
constexpr const char* kSize[] = {"N", "M", "F", "T"};
constexpr const char* kOrient[] = {"Fo", "Lo", "Ro", "Lo+", "Ro+"};
constexpr const char* kRel[] = {"L", "in", "R"};

const char* pos_letter(const StateLayout& l, int pos) { return l.positions == 5 ? kPos5[pos] : kPos3[pos]; }

int parse_bool(std::string_view key, std::string_view value) {
  if (value == "0") return 0;
  if (value == "1") return 1;
  throw std::invalid_argument("state layout: " + std::string(key) + " must be 0 or 1, not '" + std::string(value) + "'");
}

int parse_bins(std::string_view key, std::string_view value) {
  if (value == "3") return 3;
  if (value == "5") return 5;
  throw std::invalid_argument("state layout: " + std::string(key) + " must be 3 or 5, not '" + std::string(value) + "'");
}

void set_key(StateLayout& l, std::string_view item) {
  const std::size_t eq = item.find('=');
  if (eq == std::string_view::npos) {
    throw std::invalid_argument("state layout: '" + std::string(item) + "' is not key=value");
  }
  const std::string_view key = item.substr(0, eq), value = item.substr(eq + 1);
  if (key == "positions") l.positions = parse_bins(key, value);
  else if (key == "orientations") l.orientations = parse_bins(key, value);
  else if (key == "touching") l.touching = parse_bool(key, value);
  else if (key == "relative") l.relative = parse_bool(key, value);
  else throw std::invalid_argument("state layout: unknown key '" + std::string(key) +
                                   "' (positions, orientations, touching, relative)");
}

}  // namespace

StateLayout StateLayout::parse(std::string_view spec) {
  if (spec == "paper") return paper();
  if (spec == "rich") return rich();
  StateLayout l;
  while (!spec.empty()) {
    const std::size_t comma = spec.find(',');
    set_key(l, spec.substr(0, comma));
    spec = comma == std::string_view::npos ? std::string_view{} : spec.substr(comma + 1);
  }
  return l;
}

std::uint32_t StateLayout::code() const {
  return std::uint32_t(positions) | std::uint32_t(orientations) << 4 | std::uint32_t(touching) << 8 |
         std::uint32_t(relative) << 9;
}

std::optional<StateLayout> StateLayout::from_code(std::uint32_t code) {
  StateLayout l{int(code & 0xf), int(code >> 4 & 0xf), bool(code >> 8 & 1), bool(code >> 9 & 1)};
  const bool bins_ok = (l.positions == 3 || l.positions == 5) && (l.orientations == 3 || l.orientations == 5);
  if (!bins_ok || (code >> 10) != 0) return std::nullopt;
  return l;
}

std::string StateLayout::name() const {
  if (*this == paper()) return "paper";
  if (*this == rich()) return "rich";
  return "positions=" + std::to_string(positions) + ",orientations=" + std::to_string(orientations) +
         ",touching=" + std::to_string(int(touching)) + ",relative=" + std::to_string(int(relative));
}

int StateLayout::index(const BinnedState& s) const {
  const int sizes = 3 + int(touching);
  const int ball = s.ball_visible ? s.ball_pos * sizes + s.ball_size : positions * sizes + s.ball_lost;
  const int goal = s.goal_visible ? (s.goal_pos * 3 + s.goal_size) * orientations + s.goal_orient
                                  : positions * 3 * orientations + s.goal_lost;
  const int rel = relative && s.ball_visible && s.goal_visible ? s.rel : 0;
  return (ball * goal_states() + goal) * rel_states() + rel;
}

BinnedState StateLayout::state(int index) const {
  assert(valid(index));
  BinnedState s;
  s.rel = index % rel_states();
  const int ball = index / rel_states() / goal_states();
  const int goal = index / rel_states() % goal_states();
  const int sizes = 3 + int(touching);
  s.ball_visible = ball < positions * sizes;
  if (s.ball_visible) {
    s.ball_pos = ball / sizes;
    s.ball_size = ball % sizes;
  } else {
    s.ball_lost = ball - positions * sizes;
  }
  s.goal_visible = goal < positions * 3 * orientations;
  if (s.goal_visible) {
    s.goal_pos = goal / (3 * orientations);
    s.goal_size = goal / orientations % 3;
    s.goal_orient = goal % orientations;
  } else {
    s.goal_lost = goal - positions * 3 * orientations;
  }
  return s;
}

bool StateLayout::valid(long long index) const {
  if (index < 0 || index >= count()) return false;
  if (index % rel_states() == 0) return true;
  const BinnedState s = state(int(index - index % rel_states()));  // rel 0 is always valid
  return s.ball_visible && s.goal_visible;
}

std::string StateLayout::label(int index) const {
  const BinnedState s = state(index);
  std::string ball = s.ball_visible ? std::string("ball(") + pos_letter(*this, s.ball_pos) + "," + kSize[s.ball_size] + ")"
                                    : std::string(s.ball_lost == 0 ? "ball(lost-L)" : "ball(lost-R)");
  std::string goal = s.goal_visible ? std::string("goal(") + pos_letter(*this, s.goal_pos) + "," + kSize[s.goal_size] +
                                          "," + kOrient[s.goal_orient] + ")"
                                    : std::string(s.goal_lost == 0 ? "goal(lost-L)" : "goal(lost-R)");
  std::string text = ball + " " + goal;
  if (relative && s.ball_visible && s.goal_visible) text += std::string(" rel(") + kRel[s.rel] + ")";
  return text;
}

std::optional<int> StateLayout::parse_label(std::string_view text) const {
  // A few thousand labels at most: a linear scan, far from any hot path (qctl, logs).
  for (int i = 0; i < count(); ++i) {
    if (valid(i) && label(i) == text) return i;
  }
  return std::nullopt;
}

}  // namespace vbrl
