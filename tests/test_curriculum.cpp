// test_curriculum.cpp: LEM advances on measured success, one stage at a time, and resumes; the
// window counts contributors, so one participant's invented goals cannot advance it.
#include <gtest/gtest.h>

#include "server/curriculum.h"

namespace vbrl {

CurriculumConfig small_lem() {
  CurriculumConfig c;
  c.stages = {0.0, 0.5, 1.0};
  c.window = 10;
  c.advance_success = 0.6;
  return c;
}

TEST(Curriculum, AdvancesOnlyWhenTheWindowSucceeds) {
  Curriculum c(small_lem());
  for (int i = 0; i < 20; ++i) EXPECT_FALSE(c.record(0, i % 2 == 0));  // 50% < 60%
  EXPECT_EQ(c.stage(), 0);
  bool advanced = false;
  for (int i = 0; i < 10 && !advanced; ++i) advanced = c.record(0, true);
  EXPECT_TRUE(advanced);
  EXPECT_EQ(c.stage(), 1);
  EXPECT_DOUBLE_EQ(c.difficulty(), 0.5);
}

TEST(Curriculum, NeverSkipsAStage) {
  Curriculum c(small_lem());
  int last = 0;
  for (int i = 0; i < 100; ++i) {
    c.record(c.stage(), true);
    EXPECT_LE(c.stage() - last, 1);
    last = c.stage();
  }
  EXPECT_EQ(c.stage(), 2);  // the last stage is kept
}

TEST(Curriculum, IgnoresResultsOfMissionsFromAnEarlierStage) {
  Curriculum c(small_lem());
  for (int i = 0; i < 10; ++i) c.record(0, true);
  ASSERT_EQ(c.stage(), 1);
  for (int i = 0; i < 30; ++i) EXPECT_FALSE(c.record(0, true));
  EXPECT_EQ(c.stage(), 1);
  EXPECT_EQ(c.episodes_at_stage(), 0);
}

TEST(Curriculum, UniformIsAlwaysAnywhere) {
  CurriculumConfig cfg = small_lem();
  cfg.kind = CurriculumKind::kUniform;
  Curriculum c(cfg);
  for (int i = 0; i < 50; ++i) c.record(0, true);
  EXPECT_EQ(c.stage(), 0);
  EXPECT_DOUBLE_EQ(c.difficulty(), 1.0);
}

TEST(Curriculum, RestoresItsStageAndWindow) {
  Curriculum a(small_lem());
  for (int i = 0; i < 10; ++i) a.record(0, true);
  for (int i = 0; i < 4; ++i) a.record(1, i < 3);
  Curriculum b(small_lem());
  b.restore(a.to_json());
  EXPECT_EQ(b.stage(), 1);
  EXPECT_EQ(b.episodes_at_stage(), 4);
  EXPECT_DOUBLE_EQ(b.window_success(), 0.75);
  nlohmann::json bad = a.to_json();
  bad["stage"] = 7;
  EXPECT_THROW(b.restore(bad), std::runtime_error);
  CurriculumConfig other = small_lem();
  other.kind = CurriculumKind::kUniform;
  Curriculum u(other);
  EXPECT_THROW(u.restore(a.to_json()), std::runtime_error);
}

// A float out of range where an integer is stored was undefined behaviour when read
// (tests/fuzz/fuzz_store_reader.cpp); it is refused like any other bad document.
TEST(Curriculum, RefusesStoredCountsThatAreNotIntegers) {
  const Curriculum a(small_lem());
  Curriculum b(small_lem());
  for (const char* key : {"stage", "episodes_at_stage"}) {
    for (const double bad : {1e300, -1e300, 0.5}) {
      nlohmann::json doc = a.to_json();
      doc[key] = bad;
      EXPECT_THROW(b.restore(doc), std::runtime_error) << key << " = " << bad;
    }
  }
}

// The attack of issue 30: a participant invents goal episodes while an honest one is still
// failing at the stage. The honest one's window holds the stage.
TEST(Curriculum, InventedGoalsOfOneContributorDoNotAdvanceWhileAnotherFails) {
  Curriculum c(small_lem());
  for (int i = 0; i < 10; ++i) c.record(0, i % 5 == 0, "honest", 1.0);  // 20% success
  for (int i = 0; i < 480; ++i) EXPECT_FALSE(c.record(0, true, "liar", 2.0));
  EXPECT_EQ(c.stage(), 0);
  EXPECT_DOUBLE_EQ(c.window_success(), 0.2);
  EXPECT_EQ(c.contributors(), 2u);
}

TEST(Curriculum, AdvancesWhenEveryLiveContributorSucceeds) {
  Curriculum c(small_lem());
  c.record(0, true, "b", 1.0);
  for (int i = 0; i < 10; ++i) c.record(0, true, "a", 1.0);
  EXPECT_EQ(c.stage(), 0) << "b has not filled its window yet";
  for (int i = 0; i < 8; ++i) c.record(0, true, "b", 1.0);
  EXPECT_EQ(c.stage(), 0);
  EXPECT_TRUE(c.record(0, true, "b", 1.0));
  EXPECT_EQ(c.stage(), 1);
}

TEST(Curriculum, AContributorSilentForItsIdleTimeNoLongerHoldsTheStage) {
  Curriculum c(small_lem());  // contributor_idle_s = 60
  for (int i = 0; i < 3; ++i) c.record(0, false, "gone", 0.0);
  for (int i = 0; i < 9; ++i) c.record(0, true, "live", 30.0);
  EXPECT_EQ(c.stage(), 0);
  EXPECT_TRUE(c.record(0, true, "live", 61.0));
  EXPECT_EQ(c.contributors(), 0u) << "windows start afresh at the new stage";
}

// An agent process that exits mid-stage (deploy/reproduce.sh's learning runs a new sim_agent per
// checkpoint): its part-filled window must not hold the next process back for the idle time.
TEST(Curriculum, AContributorThatLeftNoLongerHoldsTheStage) {
  Curriculum c(small_lem());
  for (int i = 0; i < 3; ++i) c.record(0, false, "exited", 1.0);
  for (int i = 0; i < 10; ++i) c.record(0, true, "next", 2.0);
  EXPECT_EQ(c.stage(), 0) << "the exited process's window holds it, as a live one's would";
  c.forget("exited");
  c.forget("never seen");  // nothing to forget: nothing changes
  EXPECT_EQ(c.contributors(), 1u);
  EXPECT_TRUE(c.record(0, true, "next", 3.0));
  EXPECT_EQ(c.stage(), 1);
}

TEST(Curriculum, ContributorWindowsSurviveARestoreAndOldDocumentsStillLoad) {
  Curriculum a(small_lem());
  for (int i = 0; i < 4; ++i) a.record(0, i < 1, "x", 5.0);
  for (int i = 0; i < 4; ++i) a.record(0, true, "y", 5.0);
  Curriculum b(small_lem());
  b.restore(a.to_json());
  EXPECT_EQ(b.contributors(), 2u);
  EXPECT_DOUBLE_EQ(b.window_success(), 0.25);
  Curriculum old(small_lem());
  old.restore({{"kind", "lem"}, {"stage", 1}, {"episodes_at_stage", 4}, {"recent", {true, true, false, true}}});
  EXPECT_DOUBLE_EQ(old.window_success(), 0.75);
}

}  // namespace vbrl
