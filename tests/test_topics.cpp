// test_topics.cpp: the names of common/topics.h an outside client must get right: which topic
// each control kind goes on, and the reply partitions an agent process answers in, secured
// (its identity's, which deploy/security.sh's permissions grant) or not.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "common/topics.h"

namespace vbrl::topics {
namespace {

TEST(Topics, SavesAndLoadsGoOnTheChangeTopicReadsOnTheRequestTopic) {
  EXPECT_STREQ(control_topic_for(vbrl_msg_REQ_SAVE), kControlChange);
  EXPECT_STREQ(control_topic_for(vbrl_msg_REQ_LOAD), kControlChange);
  for (const std::uint8_t read : {vbrl_msg_REQ_STATUS, vbrl_msg_REQ_POLICY, vbrl_msg_REQ_TABLE}) {
    EXPECT_STREQ(control_topic_for(read), kControlRequest) << int(read);
  }
}

// A '-' (or a wildcard) in a name would let one identity's pattern vbrl-reply-NAME-* match
// another's partitions.
TEST(Topics, IdentityNamesAreWordCharactersOnly) {
  for (const char* good : {"agent", "robot7", "Robot_7", "a", "abcdefghij0123456789"}) EXPECT_TRUE(valid_identity_name(good)) << good;
  for (const char* bad : {"", "robot-7", "robot*", "robot7?", "a b", "abcdefghij0123456789x", "r\xc3\xa4"}) {
    EXPECT_FALSE(valid_identity_name(bad)) << bad;
  }
}

TEST(Topics, AnIdentitysReplyPartitionIsUnderItsPrefixAndFitsTheIdl) {
  const std::string longest(kMaxIdentityName, 'r');
  for (const std::string& name : {std::string("robot7"), longest}) {
    const std::string partition = identity_reply_partition(name);
    EXPECT_EQ(partition.rfind(identity_reply_prefix(name), 0), 0u) << partition;
    EXPECT_LE(partition.size(), sizeof(vbrl_msg_StateReport{}.reply_partition) - 1) << partition;
    EXPECT_TRUE(valid_reply_partition(partition)) << partition;
    EXPECT_NE(partition.find("-" + std::to_string(::getpid())), std::string::npos) << "one partition per process: " << partition;
  }
  EXPECT_NE(identity_reply_partition("robot7").rfind(identity_reply_prefix("robot70"), 0), 0u);
}

TEST(Topics, AnAgentAnswersInItsIdentitysPartitionWhenSecured) {
  ::unsetenv("VBRL_SECURITY");
  EXPECT_EQ(agent_reply_partition(), process_reply_partition());
  ::setenv("VBRL_SECURITY", "/etc/vbrl-security:robot7", 1);
  EXPECT_EQ(agent_reply_partition().rfind("vbrl-reply-robot7-", 0), 0u) << agent_reply_partition();
  ::setenv("VBRL_SECURITY", "/etc/vbrl-security:my-robot", 1);
  EXPECT_THROW(agent_reply_partition(), std::runtime_error);
  ::unsetenv("VBRL_SECURITY");
}

}  // namespace
}  // namespace vbrl::topics
