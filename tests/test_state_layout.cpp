// test_state_layout.cpp: layouts of the camera's view (state_layout.h): the paper layout is
// the paper's 319 states with the paper's labels, richer layouts round-trip, specs and codes are checked.
#include <gtest/gtest.h>

#include <set>

#include "common/state_layout.h"

namespace vbrl {
namespace {

// The spec's layout survives name() and code(); every valid index -> state -> index and
// label -> index round-trips, and no two states share a label.
void expect_round_trips(const char* spec) {
  const StateLayout l = StateLayout::parse(spec);
  EXPECT_EQ(StateLayout::parse(l.name()), l) << spec;
  EXPECT_EQ(StateLayout::from_code(l.code()), l) << spec;
  std::set<std::string> labels;
  int valid = 0;
  for (int i = 0; i < l.count(); ++i) {
    if (!l.valid(i)) continue;
    ++valid;
    labels.insert(l.label(i));
    ASSERT_EQ(l.index(l.state(i)), i) << spec << " " << l.label(i);
    ASSERT_EQ(l.parse_label(l.label(i)), i) << spec;
  }
  EXPECT_EQ(labels.size(), std::size_t(valid)) << spec;
}

}  // namespace

TEST(StateLayout, PaperLayoutIsThe319StatesWithTheSameIndicesAndLabels) {
  const StateLayout paper = StateLayout::paper();
  ASSERT_EQ(paper.count(), 319);  // 11 ball x 29 goal sub-states
  for (int i = 0; i < paper.count(); ++i) ASSERT_TRUE(paper.valid(i));
  EXPECT_FALSE(paper.valid(319));
  EXPECT_FALSE(paper.valid(-1));
  EXPECT_EQ(paper.name(), "paper");
}

TEST(StateLayout, PaperLabelsReadAsInTheSpec) {
  const StateLayout paper = StateLayout::paper();
  BinnedState s;
  s.ball_visible = s.goal_visible = true;
  s.ball_pos = s.goal_pos = 1;    // C
  s.ball_size = s.goal_size = 2;  // F
  EXPECT_EQ(paper.label(paper.index(s)), "ball(C,F) goal(C,F,Fo)");
  EXPECT_EQ(paper.index(s), 5 * 29 + 15);  // ball_index (3 pos + size) * 29 + goal_index (9 pos + 3 size + orient)
  s = {};
  s.goal_visible = true;
  s.goal_pos = 2, s.goal_size = 1, s.goal_orient = 2;
  EXPECT_EQ(paper.label(paper.index(s)), "ball(lost-L) goal(R,M,Ro)");
  s = {};
  s.ball_lost = s.goal_lost = 1;
  EXPECT_EQ(paper.label(paper.index(s)), "ball(lost-R) goal(lost-R)");
  EXPECT_FALSE(paper.parse_label("ball(X,F) goal(C,F,Fo)"));
  EXPECT_FALSE(paper.parse_label(""));
}

TEST(StateLayout, RichLayoutRoundTripsEveryStateAndLabel) {
  const StateLayout rich = StateLayout::rich();
  // ball 5 x 4 + 2 = 22, goal 5 x 3 x 5 + 2 = 77, rel 3
  EXPECT_EQ(rich.count(), 22 * 77 * 3);
  std::set<std::string> labels;
  int valid = 0;
  for (int i = 0; i < rich.count(); ++i) {
    if (!rich.valid(i)) continue;
    ++valid;
    const std::string label = rich.label(i);
    labels.insert(label);
    ASSERT_EQ(rich.index(rich.state(i)), i) << label;
  }
  EXPECT_EQ(valid, 20 * 75 * 3 + 20 * 2 + 2 * 75 + 2 * 2);  // rel only when both are seen
  EXPECT_EQ(labels.size(), std::size_t(valid));
  const std::optional<int> s = rich.parse_label("ball(RR,T) goal(LL,N,Ro+) rel(in)");
  ASSERT_TRUE(s);
  const BinnedState b = rich.state(*s);
  EXPECT_EQ(b.ball_pos, 4);
  EXPECT_EQ(b.ball_size, 3);
  EXPECT_EQ(b.goal_pos, 0);
  EXPECT_EQ(b.goal_orient, 4);
  EXPECT_EQ(b.rel, 1);
  EXPECT_TRUE(rich.parse_label("ball(lost-R) goal(C,M,Fo)"));
  EXPECT_FALSE(rich.parse_label("ball(lost-R) goal(C,M,Fo) rel(in)"));  // no rel without the ball
  EXPECT_EQ(rich.label(1), "ball(LL,N) goal(LL,N,Fo) rel(in)");
  EXPECT_FALSE(rich.valid((20 * 77 + 0) * 3 + 1));  // ball(lost-L) goal(LL,N,Fo) with a rel
  EXPECT_FALSE(rich.valid(rich.count()));
}

TEST(StateLayout, MemoryLayoutsRoundTripEveryStateAndLabel) {
  // memory 1: a lost ball is unseen or side x last size (2 x 3 + 1), a lost goal likewise;
  // memory 2: the goal also keeps its last orientation (2 x 3 x 3 + 1).
  EXPECT_EQ(StateLayout::parse("memory=1").count(), (9 + 7) * (27 + 7));
  EXPECT_EQ(StateLayout::parse("memory=2").count(), (9 + 7) * (27 + 19));
  for (const char* spec : {"memory=1", "memory=2", "positions=5,orientations=5,touching=1,relative=1,memory=2"}) {
    expect_round_trips(spec);
  }
  const StateLayout m2 = StateLayout::parse("memory=2");
  const std::optional<int> s = m2.parse_label("ball(lost-R,N) goal(lost-L,F,Ro)");
  ASSERT_TRUE(s);
  const BinnedState b = m2.state(*s);
  EXPECT_EQ(b.ball_lost, 1);
  EXPECT_EQ(b.ball_last_size, 0);
  EXPECT_EQ(b.goal_lost, 0);
  EXPECT_EQ(b.goal_last_size, 2);
  EXPECT_EQ(b.goal_last_orient, 2);
  EXPECT_TRUE(m2.parse_label("ball(unseen) goal(C,M,Fo)"));
  EXPECT_FALSE(m2.parse_label("ball(lost-L) goal(C,M,Fo)"));  // a memory layout always says the size
  EXPECT_FALSE(StateLayout::from_code(StateLayout::paper().code() | 3u << 10));
  EXPECT_THROW(StateLayout::parse("memory=3"), std::invalid_argument);
}

TEST(StateLayout, BearingLayoutsRoundTripEveryStateAndLabel) {
  // bearing K: a lost object is unseen or side x K sectors (2 K + 1 lost states).
  EXPECT_EQ(StateLayout::parse("bearing=3").count(), (9 + 7) * (27 + 7));
  EXPECT_EQ(StateLayout::parse("relative=1,bearing=1").count(), (9 + 3) * (27 + 3) * 3);
  for (const char* spec : {"bearing=1", "bearing=3", "positions=5,orientations=5,touching=1,relative=1,bearing=7"}) {
    expect_round_trips(spec);
  }
  const StateLayout b3 = StateLayout::parse("bearing=3");
  const std::optional<int> s = b3.parse_label("ball(lost-R2) goal(unseen)");
  ASSERT_TRUE(s);
  EXPECT_EQ(b3.state(*s).ball_lost, 1);
  EXPECT_EQ(b3.state(*s).ball_sector, 1);
  EXPECT_EQ(b3.state(*s).goal_sector, -1);
  EXPECT_FALSE(b3.parse_label("ball(lost-R4) goal(unseen)"));
  EXPECT_THROW(StateLayout::parse("bearing=8"), std::invalid_argument);
  EXPECT_THROW(StateLayout::parse("memory=1,bearing=3"), std::invalid_argument);
  EXPECT_FALSE(StateLayout::from_code(StateLayout::paper().code() | 1u << 10 | 3u << 12));  // both
  EXPECT_FALSE(StateLayout::from_code(StateLayout::paper().code() | 1u << 15));
}

TEST(StateLayout, WallsLayoutsRoundTripEveryStateAndLabel) {
  // walls: every view three times, with no edge near, near ahead or near behind.
  EXPECT_EQ(StateLayout::parse("bearing=6,walls=1").count(), 3 * StateLayout::parse("bearing=6").count());
  for (const char* spec : {"bearing=2,walls=1", "relative=1,bearing=1,walls=1"}) expect_round_trips(spec);
  const StateLayout w = StateLayout::parse("bearing=6,walls=1");
  const std::optional<int> s = w.parse_label("ball(C,F) goal(unseen) wall(behind)");
  ASSERT_TRUE(s);
  EXPECT_EQ(w.state(*s).wall, 2);
  EXPECT_EQ(w.parse_label("ball(C,F) goal(unseen)"), *s - 2);
  EXPECT_THROW(StateLayout::parse("walls=1"), std::invalid_argument);  // needs bearing
  EXPECT_THROW(StateLayout::parse("bearing=6,walls=2"), std::invalid_argument);
  EXPECT_FALSE(StateLayout::from_code(w.code() | 1u << 23));  // bit 17 is keeper's, 18-19 gate's, 20 push's, 21 lines', 22 wary's
  EXPECT_FALSE(StateLayout::from_code(StateLayout::parse("bearing=6,walls=1,keeper=1").code() | 1u << 21));  // lines, keeper: no
}

// confirm: the same states (it changes what the memory takes, not the bins), its own code and
// name, and only with bearing.
TEST(StateLayout, ConfirmLayoutsHaveTheSameStatesUnderTheirOwnCode) {
  const StateLayout plain = StateLayout::parse("bearing=6,walls=1");
  const StateLayout c = StateLayout::parse("bearing=6,walls=1,confirm=1");
  EXPECT_TRUE(c.confirm);
  EXPECT_EQ(c.count(), plain.count());
  EXPECT_NE(c.code(), plain.code());
  EXPECT_EQ(StateLayout::from_code(c.code()), c);
  EXPECT_EQ(c.name(), "positions=3,orientations=3,touching=0,relative=0,bearing=6,walls=1,confirm=1");
  EXPECT_EQ(StateLayout::parse(c.name()), c);
  EXPECT_EQ(plain.name().find("confirm"), std::string::npos);  // the older layouts' names stay
  EXPECT_THROW(StateLayout::parse("confirm=1"), std::invalid_argument);  // needs bearing
  EXPECT_FALSE(StateLayout::from_code(StateLayout::paper().code() | 1u << 16));
}

// gate: like confirm, the same states under their own code (bits 18-19: 1 or 2) and name; only
// with bearing, never with confirm (it replaces it); rich-far's layout keeps its code.
TEST(StateLayout, GateLayoutsHaveTheSameStatesUnderTheirOwnCode) {
  const StateLayout plain = StateLayout::parse("bearing=6,walls=1");
  const StateLayout g = StateLayout::parse("bearing=6,walls=1,gate=1");
  EXPECT_TRUE(g.gate);
  EXPECT_EQ(g.count(), plain.count());
  EXPECT_EQ(plain.code(), 57395u);
  EXPECT_EQ(g.code(), plain.code() | 1u << 18);
  EXPECT_EQ(StateLayout::from_code(g.code()), g);
  EXPECT_EQ(g.name(), "positions=3,orientations=3,touching=0,relative=0,bearing=6,walls=1,gate=1");
  EXPECT_EQ(StateLayout::parse(g.name()), g);
  EXPECT_EQ(plain.name().find("gate"), std::string::npos);
  for (int i = 0; i < g.count(); i += 97) EXPECT_EQ(g.label(i), plain.label(i));
  EXPECT_THROW(StateLayout::parse("gate=1"), std::invalid_argument);  // needs bearing
  EXPECT_THROW(StateLayout::parse("bearing=6,confirm=1,gate=1"), std::invalid_argument);
  const StateLayout g2 = StateLayout::parse("bearing=6,walls=1,gate=2");
  EXPECT_EQ(g2.code(), plain.code() | 2u << 18);
  EXPECT_EQ(StateLayout::from_code(g2.code()), g2);
  EXPECT_EQ(StateLayout::parse(g2.name()), g2);
  EXPECT_EQ(g2.count(), plain.count());
  const StateLayout g3 = StateLayout::parse("bearing=6,walls=1,gate=3");  // rich-far-hold's
  EXPECT_EQ(g3.code(), plain.code() | 3u << 18);
  EXPECT_EQ(StateLayout::from_code(g3.code()), g3);
  EXPECT_EQ(StateLayout::parse(g3.name()), g3);
  EXPECT_EQ(g3.count(), plain.count());
  EXPECT_THROW(StateLayout::parse("bearing=6,gate=4"), std::invalid_argument);
  EXPECT_THROW(StateLayout::parse("gate=3"), std::invalid_argument);  // needs bearing
  EXPECT_FALSE(StateLayout::from_code(StateLayout::paper().code() | 1u << 18));
  EXPECT_FALSE(StateLayout::from_code(StateLayout::parse("bearing=6,confirm=1").code() | 1u << 18));
}

// push: the same states under their own code (bit 20) and name, only with bearing; with gate
// too; the layouts without it (rich-far's, rich-far-gate's) keep their codes.
TEST(StateLayout, PushLayoutsHaveTheSameStatesUnderTheirOwnCode) {
  const StateLayout gated = StateLayout::parse("bearing=6,walls=1,gate=2");
  const StateLayout p = StateLayout::parse("bearing=6,walls=1,gate=2,push=1");
  EXPECT_TRUE(p.push);
  EXPECT_FALSE(gated.push);
  EXPECT_EQ(p.count(), gated.count());
  EXPECT_EQ(gated.code(), 57395u | 2u << 18);
  EXPECT_EQ(p.code(), gated.code() | 1u << 20);
  EXPECT_EQ(StateLayout::from_code(p.code()), p);
  EXPECT_EQ(p.name(), "positions=3,orientations=3,touching=0,relative=0,bearing=6,walls=1,gate=2,push=1");
  EXPECT_EQ(StateLayout::parse(p.name()), p);
  EXPECT_EQ(gated.name().find("push"), std::string::npos);
  for (int i = 0; i < p.count(); i += 97) EXPECT_EQ(p.label(i), gated.label(i));
  EXPECT_EQ(StateLayout::parse("bearing=6,push=1").code(), StateLayout::parse("bearing=6").code() | 1u << 20);
  EXPECT_THROW(StateLayout::parse("push=1"), std::invalid_argument);  // needs bearing
  EXPECT_THROW(StateLayout::parse("bearing=6,push=2"), std::invalid_argument);
  EXPECT_FALSE(StateLayout::from_code(StateLayout::paper().code() | 1u << 20));
  EXPECT_FALSE(StateLayout::from_code(p.code() | 1u << 23));
}

// wary: the same states under their own code (bit 22), only with gate=3.
TEST(StateLayout, WaryLayoutsHaveTheSameStatesUnderTheirOwnCode) {
  const StateLayout hold = StateLayout::parse("bearing=6,walls=1,gate=3");
  const StateLayout w = StateLayout::parse("bearing=6,walls=1,gate=3,wary=1");
  EXPECT_TRUE(w.wary);
  EXPECT_EQ(w.count(), hold.count());
  EXPECT_EQ(w.code(), hold.code() | 1u << 22);
  EXPECT_EQ(StateLayout::from_code(w.code()), w);
  EXPECT_EQ(w.name(), "positions=3,orientations=3,touching=0,relative=0,bearing=6,walls=1,gate=3,wary=1");
  EXPECT_EQ(StateLayout::parse(w.name()), w);
  EXPECT_EQ(hold.name().find("wary"), std::string::npos);
  for (int i = 0; i < w.count(); i += 97) EXPECT_EQ(w.label(i), hold.label(i));
  EXPECT_THROW(StateLayout::parse("bearing=6,gate=2,wary=1"), std::invalid_argument);  // needs gate=3
  EXPECT_THROW(StateLayout::parse("bearing=6,wary=1"), std::invalid_argument);
  EXPECT_FALSE(StateLayout::from_code(StateLayout::parse("bearing=6,gate=2").code() | 1u << 22));
  EXPECT_FALSE(StateLayout::from_code(w.code() | 1u << 23));
}

// lines: every view twice, with no line near and a line near ahead, the line bin after the wall
// bin and before the keeper's; its own code bit (21); not with keeper; the layouts without it
// keep their codes and indices.
TEST(StateLayout, LinesLayoutsAddALineNearAhead) {
  expect_round_trips("lines=1");
  expect_round_trips("bearing=2,walls=1,lines=1");
  const StateLayout plain = StateLayout::parse("bearing=6,walls=1,gate=3");
  const StateLayout l = StateLayout::parse("bearing=6,walls=1,gate=3,lines=1");
  EXPECT_TRUE(l.lines);
  EXPECT_EQ(l.count(), 2 * plain.count());
  EXPECT_EQ(l.code(), plain.code() | 1u << 21);
  EXPECT_EQ(StateLayout::from_code(l.code()), l);
  EXPECT_EQ(l.name(), "positions=3,orientations=3,touching=0,relative=0,bearing=6,walls=1,gate=3,lines=1");
  EXPECT_EQ(StateLayout::parse(l.name()), l);
  EXPECT_EQ(plain.name().find("lines"), std::string::npos);
  BinnedState s;
  s.ball_visible = true;
  s.ball_pos = 2;
  s.goal_visible = false;
  s.goal_lost = 1;
  s.goal_sector = 3;
  s.wall = 2;
  const int view = plain.index(s);
  for (int bin = 0; bin < 2; ++bin) {
    s.line = bin;
    EXPECT_EQ(l.index(s), 2 * view + bin);
    EXPECT_EQ(plain.index(s), view);  // a layout without the key ignores the bin
    EXPECT_EQ(l.state(l.index(s)), s);
    EXPECT_TRUE(l.valid(l.index(s)));
  }
  EXPECT_EQ(l.label(2 * view + 1), "ball(R,N) goal(lost-R4) wall(behind) line(near)");
  EXPECT_EQ(l.label(2 * view), plain.label(view));
  EXPECT_EQ(l.parse_label("ball(R,N) goal(lost-R4) wall(behind) line(near)"), 2 * view + 1);
  EXPECT_THROW(StateLayout::parse("bearing=6,lines=2"), std::invalid_argument);
  EXPECT_THROW(StateLayout::parse("bearing=6,keeper=1,lines=1"), std::invalid_argument);
}

// keeper: four keeper bins after everything else, only with ball and goal both seen; its own
// code bit; the layouts without it keep their codes, counts and indices.
TEST(StateLayout, KeeperLayoutsAddTheKeeperAgainstTheBallsLine) {
  expect_round_trips("keeper=1");
  expect_round_trips("relative=1,keeper=1");
  expect_round_trips("bearing=1,walls=1,keeper=1");
  const StateLayout plain = StateLayout::parse("bearing=6,walls=1");
  const StateLayout k = StateLayout::parse("bearing=6,walls=1,keeper=1");
  EXPECT_EQ(plain.code(), 57395u);  // rich-far's layout, as its stores and the pinned hashes know it
  EXPECT_EQ(k.code(), plain.code() | 1u << 17);
  EXPECT_EQ(StateLayout::from_code(k.code()), k);
  EXPECT_EQ(k.count(), 4 * plain.count());
  EXPECT_EQ(k.name(), "positions=3,orientations=3,touching=0,relative=0,bearing=6,walls=1,keeper=1");
  EXPECT_EQ(plain.name().find("keeper"), std::string::npos);
  EXPECT_THROW(StateLayout::parse("keeper=2"), std::invalid_argument);
  EXPECT_FALSE(StateLayout::from_code(k.code() | 1u << 21));  // lines: not with keeper
  // A view's keeper bins are its plain index times 4 plus the bin.
  BinnedState s;
  s.ball_visible = s.goal_visible = true;
  s.ball_pos = 1;
  s.goal_pos = 1;
  s.goal_size = 2;
  s.wall = 1;
  const int view = plain.index(s);
  for (int bin = 0; bin < 4; ++bin) {
    s.keeper = bin;
    EXPECT_EQ(k.index(s), 4 * view + bin);
    EXPECT_EQ(plain.index(s), view);  // a layout without the key ignores the bin
    EXPECT_EQ(k.state(k.index(s)), s);
  }
  EXPECT_EQ(k.label(4 * view + 2), "ball(C,N) goal(C,F,Fo) wall(ahead) keeper(on)");
  EXPECT_EQ(k.label(4 * view), "ball(C,N) goal(C,F,Fo) wall(ahead)");
  EXPECT_EQ(k.parse_label("ball(C,N) goal(C,F,Fo) wall(ahead) keeper(L)"), 4 * view + 1);
  // The ball lost: only bin 0 names a state, and index() drops a bin it cannot have.
  s.ball_visible = false;
  s.keeper = 3;
  const int lost = k.index(s);
  EXPECT_EQ(lost % 4, 0);
  EXPECT_TRUE(k.valid(lost));
  EXPECT_FALSE(k.valid(lost + 3));
}

TEST(StateLayout, SpecsParseAndCodesRoundTrip) {
  EXPECT_EQ(StateLayout::parse("rich"), StateLayout::rich());
  EXPECT_EQ(StateLayout::parse("paper"), StateLayout::paper());
  const StateLayout l = StateLayout::parse("positions=5,relative=1");
  EXPECT_EQ(l.positions, 5);
  EXPECT_EQ(l.orientations, 3);
  EXPECT_FALSE(l.touching);
  EXPECT_TRUE(l.relative);
  EXPECT_EQ(StateLayout::parse(l.name()), l);
  for (const StateLayout& x : {StateLayout::paper(), StateLayout::rich(), l}) {
    EXPECT_EQ(StateLayout::from_code(x.code()), x);
  }
  EXPECT_EQ(StateLayout::paper().code(), 51u);  // the wire value idl/vbrl.idl documents
  EXPECT_FALSE(StateLayout::from_code(0));
  EXPECT_FALSE(StateLayout::from_code(4 | 3 << 4));
  EXPECT_THROW(StateLayout::parse("positions=4"), std::invalid_argument);
  EXPECT_THROW(StateLayout::parse("colour=1"), std::invalid_argument);
  EXPECT_THROW(StateLayout::parse("touching"), std::invalid_argument);
}

}  // namespace vbrl
