// test_control_request.cpp: a control request's checks before the server acts on it
// (server/control_request.h): kinds, the topic each kind comes on, policy states by label or
// index, save and load paths.
#include <gtest/gtest.h>

#include <cstring>

#include "server/control_request.h"

namespace vbrl {
namespace {

vbrl_msg_ControlRequest request(std::uint8_t kind, const char* path = "", const char* label = "", std::int32_t state = 0) {
  vbrl_msg_ControlRequest m{};
  m.kind = kind;
  m.state = state;
  std::strncpy(m.path, path, sizeof m.path - 1);
  std::strncpy(m.state_label, label, sizeof m.state_label - 1);
  return m;
}

const StateLayout kPaper = StateLayout::paper();

}  // namespace

TEST(ControlRequest, DecodesEveryKind) {
  EXPECT_EQ(decode_control_request(request(vbrl_msg_REQ_STATUS), kPaper).kind, ControlKind::kStatus);
  EXPECT_EQ(decode_control_request(request(vbrl_msg_REQ_TABLE), kPaper).kind, ControlKind::kTable);
  EXPECT_EQ(decode_control_request(request(vbrl_msg_REQ_SAVE), kPaper).kind, ControlKind::kSave);
  EXPECT_EQ(decode_control_request(request(vbrl_msg_REQ_LOAD, "other.sqlite"), kPaper).path, "other.sqlite");
  EXPECT_THROW(decode_control_request(request(5), kPaper), std::invalid_argument);
}

TEST(ControlRequest, PolicyStateByLabelOrIndex) {
  EXPECT_EQ(decode_control_request(request(vbrl_msg_REQ_POLICY, "", "", 42), kPaper).state, 42);
  const std::string label = kPaper.label(42);
  EXPECT_EQ(decode_control_request(request(vbrl_msg_REQ_POLICY, "", label.c_str(), 7), kPaper).state, 42);
  EXPECT_THROW(decode_control_request(request(vbrl_msg_REQ_POLICY, "", "", kPaper.count()), kPaper), std::invalid_argument);
  EXPECT_THROW(decode_control_request(request(vbrl_msg_REQ_POLICY, "", "", -1), kPaper), std::invalid_argument);
  EXPECT_THROW(decode_control_request(request(vbrl_msg_REQ_POLICY, "", "ball(Q,Q)"), kPaper), std::invalid_argument);
}

TEST(ControlRequest, LoadNeedsAPath) {
  EXPECT_THROW(decode_control_request(request(vbrl_msg_REQ_LOAD), kPaper), std::invalid_argument);
  EXPECT_TRUE(decode_control_request(request(vbrl_msg_REQ_SAVE), kPaper).path.empty());  // the server's own store
}

// The reply echoes the path as JSON, which must be UTF-8: such a path is refused before the
// save or load is done (fuzz_control_request found it done, then reported failed).
TEST(ControlRequest, RefusesAPathThatIsNotUtf8) {
  EXPECT_EQ(decode_control_request(request(vbrl_msg_REQ_SAVE, "t\xc3\xa4gl.sqlite"), kPaper).path, "t\xc3\xa4gl.sqlite");
  for (const char* bad : {"\xff.sqlite", "\xc3", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "\xe2\x82"}) {
    EXPECT_THROW(decode_control_request(request(vbrl_msg_REQ_SAVE, bad), kPaper), std::invalid_argument) << bad;
    EXPECT_THROW(decode_control_request(request(vbrl_msg_REQ_LOAD, bad), kPaper), std::invalid_argument) << bad;
  }
}

TEST(ControlRequest, UnterminatedFieldsStayInBounds) {
  vbrl_msg_ControlRequest m = request(vbrl_msg_REQ_SAVE);
  std::memset(m.path, 'a', sizeof m.path);  // no NUL: read up to the field's end only
  EXPECT_EQ(decode_control_request(m, kPaper).path, std::string(sizeof m.path, 'a'));
}

// Saves and loads only on vbrl/control_change, reads only on vbrl/control_request.
TEST(ControlRequest, EachKindHasItsTopic) {
  for (const std::uint8_t read : {vbrl_msg_REQ_STATUS, vbrl_msg_REQ_POLICY, vbrl_msg_REQ_TABLE}) {
    EXPECT_EQ(wrong_topic_reason(read, ControlTopic::kRead), "") << int(read);
    EXPECT_NE(wrong_topic_reason(read, ControlTopic::kChange).find("ask it on vbrl/control_request"), std::string::npos) << int(read);
  }
  EXPECT_NE(wrong_topic_reason(vbrl_msg_REQ_SAVE, ControlTopic::kRead).find("REQ_SAVE changes the server's state"), std::string::npos);
  EXPECT_NE(wrong_topic_reason(vbrl_msg_REQ_LOAD, ControlTopic::kRead).find("vbrl/control_request is read-only"), std::string::npos);
  EXPECT_EQ(wrong_topic_reason(vbrl_msg_REQ_SAVE, ControlTopic::kChange), "");
  EXPECT_EQ(wrong_topic_reason(vbrl_msg_REQ_LOAD, ControlTopic::kChange), "");
  EXPECT_EQ(wrong_topic_reason(99, ControlTopic::kRead), "") << "an unknown kind is decode_control_request's to refuse";
  EXPECT_FALSE(wrong_topic_reason(99, ControlTopic::kChange).empty());
}

}  // namespace vbrl
