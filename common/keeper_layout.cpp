// keeper_layout.cpp: the keeper's bins <-> index <-> label (encoding in keeper_layout.h).
#include "common/keeper_layout.h"

#include <cassert>

namespace vbrl {
namespace {

constexpr const char* kPos3[] = {"L", "C", "R"};
constexpr const char* kPos5[] = {"LL", "L", "C", "R", "RR"};
constexpr const char* kSize[] = {"N", "M", "F"};

}  // namespace

int KeeperLayout::index(const KeeperBins& b) const {
  const int ball = b.ball_visible ? b.ball_pos * kKeeperBallSizes + b.ball_size : positions * kKeeperBallSizes + b.ball_lost;
  const int shooter = b.shooter_visible ? b.shooter_pos : positions;
  return (ball * shooter_states() + shooter) * places + b.place;
}

KeeperBins KeeperLayout::bins(int index) const {
  assert(index >= 0 && index < count());
  KeeperBins b;
  b.place = index % places;
  const int shooter = index / places % shooter_states();
  const int ball = index / places / shooter_states();
  b.shooter_visible = shooter < positions;
  if (b.shooter_visible) b.shooter_pos = shooter;
  b.ball_visible = ball < positions * kKeeperBallSizes;
  if (b.ball_visible) {
    b.ball_pos = ball / kKeeperBallSizes;
    b.ball_size = ball % kKeeperBallSizes;
  } else {
    b.ball_lost = ball - positions * kKeeperBallSizes;
  }
  return b;
}

std::string KeeperLayout::label(int index) const {
  const KeeperBins b = bins(index);
  const char* const* pos = positions == 5 ? kPos5 : kPos3;
  const std::string ball = b.ball_visible ? std::string("ball(") + pos[b.ball_pos] + "," + kSize[b.ball_size] + ")"
                                          : std::string(b.ball_lost == 0 ? "ball(lost-L)" : "ball(lost-R)");
  const std::string shooter = b.shooter_visible ? std::string("shooter(") + pos[b.shooter_pos] + ")" : "shooter(none)";
  return ball + " " + shooter + " place(" + std::to_string(b.place + 1) + "/" + std::to_string(places) + ")";
}

}  // namespace vbrl
