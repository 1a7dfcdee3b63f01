// state_layout.cpp: bins <-> index <-> label for any layout (encoding in state_layout.h).
#include "common/state_layout.h"

#include <cassert>
#include <stdexcept>

namespace vbrl {
namespace {

constexpr const char* kPos3[] = {"L", "C", "R"};
constexpr const char* kPos5[] = {"LL", "L", "C", "R", "RR"};
constexpr const char* kSize[] = {"N", "M", "F", "T"};
constexpr const char* kOrient[] = {"Fo", "Lo", "Ro", "Lo+", "Ro+"};
constexpr const char* kRel[] = {"L", "in", "R"};
constexpr const char* kKeeper[] = {"", "L", "on", "R"};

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

int parse_memory(std::string_view value) {
  if (value == "0" || value == "1" || value == "2") return value[0] - '0';
  throw std::invalid_argument("state layout: memory must be 0, 1 or 2, not '" + std::string(value) + "'");
}

int parse_goalie_places(std::string_view value) {
  if (value.size() == 1 && value[0] >= '1' && value[0] <= '0' + kKeeperMaxPlaces) return value[0] - '0';
  throw std::invalid_argument("state layout: goalie must be a place bin count 1.." + std::to_string(kKeeperMaxPlaces) + ", not '" +
                              std::string(value) + "'");
}

// A goalie layout (keeper_layout.h) cuts its own view: only positions applies beside goalie.
void require_goalie_keys_only(const StateLayout& l) {
  StateLayout keys_only;
  keys_only.positions = l.positions;
  keys_only.goalie = l.goalie;
  if (!(l == keys_only)) throw std::invalid_argument("state layout: a goalie layout takes no key but positions");
}

// positions | goalie << 24 and nothing else; nullopt otherwise.
std::optional<StateLayout> goalie_from_code(std::uint32_t code) {
  StateLayout l;
  l.positions = int(code & 0xf);
  l.goalie = int(code >> 24);
  if ((code & 0x00fffff0u) != 0 || (l.positions != 3 && l.positions != 5) || l.goalie > kKeeperMaxPlaces) return std::nullopt;
  return l;
}

int parse_gate(std::string_view value) {
  if (value == "0" || value == "1" || value == "2" || value == "3") return value[0] - '0';
  throw std::invalid_argument("state layout: gate must be 0, 1, 2 or 3, not '" + std::string(value) + "'");
}

int parse_bearing(std::string_view value) {
  if (value.size() == 1 && value[0] >= '0' && value[0] <= '7') return value[0] - '0';
  throw std::invalid_argument("state layout: bearing must be a sector count 0..7, not '" + std::string(value) + "'");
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
  else if (key == "memory") l.memory = parse_memory(value);
  else if (key == "bearing") l.bearing = parse_bearing(value);
  else if (key == "walls") l.walls = parse_bool(key, value);
  else if (key == "confirm") l.confirm = parse_bool(key, value);
  else if (key == "keeper") l.keeper = parse_bool(key, value);
  else if (key == "gate") l.gate = parse_gate(value);
  else if (key == "push") l.push = parse_bool(key, value);
  else if (key == "lines") l.lines = parse_bool(key, value);
  else if (key == "wary") l.wary = parse_bool(key, value);
  else if (key == "goalie") l.goalie = parse_goalie_places(value);
  else throw std::invalid_argument("state layout: unknown key '" + std::string(key) +
                                   "' (positions, orientations, touching, relative, memory, bearing, walls, confirm, keeper, gate, push, lines, wary, goalie)");
}

// With bearing, a lost object's index: 0 unseen, else 1 + side x sectors + sector; and back.
int bearing_lost_index(int side, int sector, int sectors) { return sector < 0 ? 0 : 1 + side * sectors + sector; }
void set_bearing_lost(int lost, int sectors, int& side, int& sector) {
  if (lost == 0) return;  // unseen: side 0, sector -1
  side = (lost - 1) / sectors;
  sector = (lost - 1) % sectors;
}

}  // namespace

StateLayout StateLayout::parse(std::string_view spec) {
  if (spec == "paper") return paper();
  if (spec == "rich") return rich();
  if (spec == "goalie") return {.positions = 5, .goalie = kKeeperDefaultPlaces};
  StateLayout l;
  while (!spec.empty()) {
    const std::size_t comma = spec.find(',');
    set_key(l, spec.substr(0, comma));
    spec = comma == std::string_view::npos ? std::string_view{} : spec.substr(comma + 1);
  }
  if (l.memory && l.bearing) throw std::invalid_argument("state layout: memory and bearing exclude each other");
  if (l.walls && !l.bearing) throw std::invalid_argument("state layout: walls needs bearing (the dead-reckoned memory)");
  if (l.confirm && !l.bearing) throw std::invalid_argument("state layout: confirm needs bearing (the dead-reckoned memory)");
  if (l.gate && !l.bearing) throw std::invalid_argument("state layout: gate needs bearing (the dead-reckoned memory)");
  if (l.push && !l.bearing) throw std::invalid_argument("state layout: push needs bearing (the dead-reckoned memory)");
  if (l.wary && l.gate != 3) throw std::invalid_argument("state layout: wary needs gate=3 (the memory that holds)");
  if (l.lines && l.keeper) throw std::invalid_argument("state layout: lines is for a field without other robots; not with keeper");
  if (l.gate && l.confirm) throw std::invalid_argument("state layout: gate replaces confirm; give one of them");
  if (l.goalie) require_goalie_keys_only(l);
  return l;
}

std::uint32_t StateLayout::code() const {
  if (goalie) return std::uint32_t(positions) | std::uint32_t(goalie) << 24;
  return std::uint32_t(positions) | std::uint32_t(orientations) << 4 | std::uint32_t(touching) << 8 |
         std::uint32_t(relative) << 9 | std::uint32_t(memory) << 10 | std::uint32_t(bearing) << 12 |
         std::uint32_t(walls) << 15 | std::uint32_t(confirm) << 16 | std::uint32_t(keeper) << 17 | std::uint32_t(gate) << 18 |
         std::uint32_t(push) << 20 | std::uint32_t(lines) << 21 |
         std::uint32_t(wary) << 22;
}

std::optional<StateLayout> StateLayout::from_code(std::uint32_t code) {
  if (code >> 24 != 0) return goalie_from_code(code);
  StateLayout l{int(code & 0xf), int(code >> 4 & 0xf), bool(code >> 8 & 1), bool(code >> 9 & 1), int(code >> 10 & 3),
                int(code >> 12 & 7), bool(code >> 15 & 1), bool(code >> 16 & 1), bool(code >> 17 & 1)};
  l.gate = int(code >> 18 & 3);
  l.push = bool(code >> 20 & 1);
  l.lines = bool(code >> 21 & 1);
  l.wary = bool(code >> 22 & 1);
  const bool bins_ok = (l.positions == 3 || l.positions == 5) && (l.orientations == 3 || l.orientations == 5);
  const bool needs_bearing = (l.walls || l.confirm || l.gate || l.push) && !l.bearing;
  if (!bins_ok || l.memory == 3 || (l.memory && l.bearing) || needs_bearing || (l.gate && l.confirm) || (l.lines && l.keeper) ||
      (l.wary && l.gate != 3) || (code >> 23) != 0)
    return std::nullopt;
  return l;
}

std::string StateLayout::name() const {
  if (*this == paper()) return "paper";
  if (*this == rich()) return "rich";
  if (goalie) return *this == parse("goalie") ? "goalie" : "goalie=" + std::to_string(goalie) + ",positions=" + std::to_string(positions);
  std::string spec = "positions=" + std::to_string(positions) + ",orientations=" + std::to_string(orientations) +
                     ",touching=" + std::to_string(int(touching)) + ",relative=" + std::to_string(int(relative));
  if (memory) spec += ",memory=" + std::to_string(memory);  // absent for the layouts before memory existed
  if (bearing) spec += ",bearing=" + std::to_string(bearing);
  if (walls) spec += ",walls=1";
  if (confirm) spec += ",confirm=1";
  if (keeper) spec += ",keeper=1";
  if (gate) spec += ",gate=" + std::to_string(gate);
  if (push) spec += ",push=1";
  if (lines) spec += ",lines=1";
  if (wary) spec += ",wary=1";
  return spec;
}

// Lost sub-states: side only (memory 0); else unseen first, then side x last size
// (x last orientation for the goal with memory 2), or side x bearing sector.
int StateLayout::ball_lost_index(const BinnedState& s) const {
  if (bearing) return bearing_lost_index(s.ball_lost, s.ball_sector, bearing);
  if (!memory) return s.ball_lost;
  return s.ball_last_size < 0 ? 0 : 1 + s.ball_lost * ball_sizes() + s.ball_last_size;
}

int StateLayout::goal_lost_index(const BinnedState& s) const {
  if (bearing) return bearing_lost_index(s.goal_lost, s.goal_sector, bearing);
  if (!memory) return s.goal_lost;
  if (s.goal_last_size < 0) return 0;
  const int orient = memory == 2 ? s.goal_last_orient : 0, orients = memory == 2 ? orientations : 1;
  return 1 + (s.goal_lost * 3 + s.goal_last_size) * orients + orient;
}

void StateLayout::set_ball_lost(BinnedState& s, int lost) const {
  if (bearing) return set_bearing_lost(lost, bearing, s.ball_lost, s.ball_sector);
  if (!memory) { s.ball_lost = lost; return; }
  if (lost == 0) return;  // unseen: lost-L, size -1
  s.ball_lost = (lost - 1) / ball_sizes();
  s.ball_last_size = (lost - 1) % ball_sizes();
}

void StateLayout::set_goal_lost(BinnedState& s, int lost) const {
  if (bearing) return set_bearing_lost(lost, bearing, s.goal_lost, s.goal_sector);
  if (!memory) { s.goal_lost = lost; return; }
  if (lost == 0) return;
  const int orients = memory == 2 ? orientations : 1;
  s.goal_last_orient = memory == 2 ? (lost - 1) % orients : 0;
  s.goal_last_size = (lost - 1) / orients % 3;
  s.goal_lost = (lost - 1) / orients / 3;
}

std::string StateLayout::lost_text(int side, int last_size, int last_orient, int sector) const {
  if (bearing) return sector < 0 ? "unseen" : std::string(side == 0 ? "lost-L" : "lost-R") + std::to_string(sector + 1);
  if (!memory) return side == 0 ? "lost-L" : "lost-R";
  if (last_size < 0) return "unseen";
  std::string t = std::string(side == 0 ? "lost-L," : "lost-R,") + kSize[last_size];
  if (last_orient >= 0) t += std::string(",") + kOrient[last_orient];
  return t;
}

int StateLayout::index(const BinnedState& s) const {
  assert(!goalie);
  const int sizes = ball_sizes();
  const int ball = s.ball_visible ? s.ball_pos * sizes + s.ball_size : positions * sizes + ball_lost_index(s);
  const int goal = s.goal_visible ? (s.goal_pos * 3 + s.goal_size) * orientations + s.goal_orient
                                  : positions * 3 * orientations + goal_lost_index(s);
  const int rel = relative && s.ball_visible && s.goal_visible ? s.rel : 0;
  const int seen_keeper = keeper && s.ball_visible && s.goal_visible ? s.keeper : 0;
  const int wall_line = (walls ? s.wall : 0) * line_states() + (lines ? s.line : 0);
  return (((ball * goal_states() + goal) * rel_states() + rel) * wall_states() * line_states() + wall_line) * keeper_states() +
         seen_keeper;
}

BinnedState StateLayout::state(int index) const {
  assert(!goalie && valid(index));
  BinnedState s;
  s.keeper = index % keeper_states();
  index /= keeper_states();
  s.line = index % line_states();
  index /= line_states();
  s.wall = index % wall_states();
  index /= wall_states();
  s.rel = index % rel_states();
  const int ball = index / rel_states() / goal_states();
  const int goal = index / rel_states() % goal_states();
  const int sizes = ball_sizes();
  s.ball_visible = ball < positions * sizes;
  if (s.ball_visible) {
    s.ball_pos = ball / sizes;
    s.ball_size = ball % sizes;
  } else {
    set_ball_lost(s, ball - positions * sizes);
  }
  s.goal_visible = goal < positions * 3 * orientations;
  if (s.goal_visible) {
    s.goal_pos = goal / (3 * orientations);
    s.goal_size = goal / orientations % 3;
    s.goal_orient = goal % orientations;
  } else {
    set_goal_lost(s, goal - positions * 3 * orientations);
  }
  return s;
}

// rel and keeper bins other than 0 need both objects seen; every wall and line bin of a valid view is valid.
bool StateLayout::valid(long long index) const {
  if (index < 0 || index >= count()) return false;
  if (goalie) return true;
  const long long keeper_bin = index % keeper_states();
  const long long view = index / keeper_states() / line_states() / wall_states();
  if (view % rel_states() == 0 && keeper_bin == 0) return true;
  const BinnedState s = state(int((view - view % rel_states()) * wall_states() * line_states() * keeper_states()));  // rel, keeper 0: valid
  return s.ball_visible && s.goal_visible;
}

std::string StateLayout::label(int index) const {
  if (goalie) return keeper_layout().label(index);
  const BinnedState s = state(index);
  std::string ball = s.ball_visible ? std::string("ball(") + pos_letter(*this, s.ball_pos) + "," + kSize[s.ball_size] + ")"
                                    : "ball(" + lost_text(s.ball_lost, s.ball_last_size, -1, s.ball_sector) + ")";
  std::string goal = s.goal_visible ? std::string("goal(") + pos_letter(*this, s.goal_pos) + "," + kSize[s.goal_size] +
                                          "," + kOrient[s.goal_orient] + ")"
                                    : "goal(" + lost_text(s.goal_lost, s.goal_last_size, memory == 2 ? s.goal_last_orient : -1,
                                                          s.goal_sector) + ")";
  std::string text = ball + " " + goal;
  if (relative && s.ball_visible && s.goal_visible) text += std::string(" rel(") + kRel[s.rel] + ")";
  if (s.wall) text += s.wall == 1 ? " wall(ahead)" : " wall(behind)";
  if (s.line) text += " line(near)";
  if (s.keeper) text += std::string(" keeper(") + kKeeper[s.keeper] + ")";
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
