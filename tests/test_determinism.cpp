// test_determinism.cpp: what vbrl learns, pinned. A fixed in-process learning run of each
// preset (trainer/in_process_learning.h: Learner and simulated robots on the agent link, in
// one thread) and a short policy search on one of the tables are hashed and compared with
// values committed here, so "the same seeds give the same results" is checked on every run.
// A change that alters what is learned must change these values on purpose, and say why.
//
// The values last changed when the random draws moved to the project's own code (issue 28,
// point 7): exploration, tie-breaks, mission replay, start poses and vision noise used
// std::uniform_real_distribution, std::uniform_int_distribution and std::normal_distribution,
// whose algorithms the C++ standard leaves to each library, so the pins held with libstdc++
// only. They now come from common/random_draws.h on std::mt19937_64, whose output the standard
// fixes, so the draws are the same with any standard library.
// They changed again, once, with issue 31 (point 3: the simulator at 5 M geometric primitives
// a second on one core): the simulator no longer takes the sine and cosine of the learner's
// heading every substep but carries the pair, turning it by each substep's rotation
// (sim_world.h, common/heading_trig.h), and the learner's camera is placed with that same pair.
// The pair differs from cos and sin of the heading in degrees by under 1e-12 over an episode,
// but in the last bits, and those move which bin an edge case falls in, hence the tables. The
// paper preset's greedy success at the same seeds stayed within noise (the commit message
// gives both sets of figures).
// What still depends on the platform is the floating-point maths. The C library's libm (glibc
// 2.36 when pinned) gives std::sin and std::cos (the simulator's wheel arcs and headings, the
// discretiser, the cameras, Box-Muller), std::tan (the focal length), std::atan2 (the start
// sampler, the last-seen tracker), std::hypot (ball-robot contact, the rendered camera's view
// planes), std::exp (friction per substep, the exploration schedule), std::exp2 and std::log
// (vision noise and its Box-Muller, when on) and std::pow (the loop rule's decay). IEEE 754
// does not require these to be correctly rounded, so another libm may move a last bit and with
// it a table. std::sqrt, std::lround, std::floor, std::ceil, std::fmod and std::remainder are
// exact or correctly rounded and do not depend on libm. The build must also keep plain IEEE
// double arithmetic (no -ffast-math, no fused multiply-adds: x86-64 without -march has none).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "server/learner.h"
#include "server/preset.h"
#include "server/q_table.h"
#include "trainer/in_process_learning.h"
#include "trainer/policy_search.h"

namespace vbrl {
namespace {

LearnerConfig preset(const std::string& name) { return preset_config(name); }

SimRobotConfig robot_for(const LearnerConfig& c) {
  SimRobotConfig rc;
  rc.discretiser.layout = c.states;
  return rc;
}

// The table after `episodes` learning episodes of 8 robots, seed 1, simulated on `threads` threads.
QValues learned(const LearnerConfig& c, long long episodes, int threads = 1) {
  Learner learner(c);
  learn_in_process(learner, robot_for(c), {episodes, 8, c.seed, threads});
  return learner.table().values();
}

TEST(Determinism, PaperPresetLearnsThePinnedTable) {
  EXPECT_EQ(QTable(learned(preset("paper"), 2000)).hash(), 3040944651376592925u);
}

TEST(Determinism, BeyondPresetLearnsThePinnedTable) {
  EXPECT_EQ(QTable(learned(preset("beyond"), 2000)).hash(), 10321839052067083047u);
}

TEST(Determinism, RichPresetLearnsThePinnedTable) {
  EXPECT_EQ(QTable(learned(preset("rich"), 1000)).hash(), 12868270269844183022u);
}

// The robots' actions of a turn simulated on two or three threads: the same pinned table.
TEST(Determinism, LearningOnSeveralThreadsLearnsThePinnedTable) {
  EXPECT_EQ(QTable(learned(preset("rich"), 1000, 2)).hash(), 12868270269844183022u);
  EXPECT_EQ(QTable(learned(preset("beyond"), 2000, 3)).hash(), 10321839052067083047u);
}

// On one thread, on two and on three: the same pinned table (its replays are spread over
// threads, worker_threads.h).
TEST(Determinism, ThePolicySearchGivesThePinnedTable) {
  const LearnerConfig c = preset("beyond");
  const QValues learned_table = learned(c, 2000);
  for (const int threads : {1, 2, 3}) {
    PolicySearchConfig search;
    search.tries = 40;
    search.starts = 60;
    search.seed = 1;
    search.threads = threads;
    const PolicySearchResult r = search_policy(c, robot_for(c), learned_table, search);
    EXPECT_EQ(QTable(r.q).hash(), 15493913336303417393u) << threads << " threads";
    EXPECT_EQ(r.accepted, 6) << threads << " threads";
    EXPECT_EQ(r.goals_after, 43) << threads << " threads";
  }
}

}  // namespace
}  // namespace vbrl
