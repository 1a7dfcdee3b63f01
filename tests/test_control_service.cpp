// test_control_service.cpp: server/control_service.h over real DDS (domain 182), with a real
// Learner, answer path, store and control directory: status, policy and table are answered,
// a checkpoint is saved to the store and to a control file and loaded back, a request that
// cannot be honoured, or comes on the other kind's topic, is answered with the reason and
// counted, and a repeated save is answered again, not done again.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <mutex>

#include "common/topics.h"
#include "common/wire_string.h"
#include "server/roles.h"
#include "server/control_service.h"
#include "server/status_snapshot.h"
#include "tests/process.h"
#include "tests/wait_until.h"

namespace vbrl {
namespace {

constexpr int kDomain = 182;
namespace fs = std::filesystem;

struct Reply {
  bool ok = false;
  std::string error;
  std::size_t q_values = 0;
  nlohmann::json json;
};

// qctl, in short: request writers on both topics and a reply reader, replies by request id.
struct Client {
  Client() : participant(kDomain) {}
  // On the topic the kind belongs on (common/topics.h), as qctl asks.
  Reply ask(std::uint8_t kind, const std::string& path = {}, int state = 0) {
    return ask_on(topics::control_topic_for(kind), kind, path, state);
  }
  Reply ask_on(const char* topic, std::uint8_t kind, const std::string& path = {}, int state = 0) {
    last = vbrl_msg_ControlRequest{};
    to_wire(last.client_id, std::string("test-client"));
    last.request_id = ++last_id;
    last.kind = kind;
    last.state = state;
    to_wire(last.path, path);
    last_topic = topic;
    return send_last();
  }
  // The last request again, with its request id: what a client does when no reply came.
  Reply repeat() {
    {
      std::lock_guard lock(mutex);
      replies.erase(last.request_id);
    }
    return send_last();
  }
  Reply send_last() {
    (std::string(last_topic) == topics::kControlChange ? changes : requests).write(last);
    const std::uint64_t id = last.request_id;
    EXPECT_TRUE(test::wait_until([&] {
      std::lock_guard lock(mutex);
      return replies.count(id) > 0;
    })) << "no reply to request " << id;
    std::lock_guard lock(mutex);
    return replies[id];
  }
  dds::Participant participant;
  dds::Writer<vbrl_msg_ControlRequest> requests{participant, topics::kControlRequest, topics::control_qos()};
  dds::Writer<vbrl_msg_ControlRequest> changes{participant, topics::kControlChange, topics::control_qos()};
  vbrl_msg_ControlRequest last{};
  const char* last_topic = topics::kControlRequest;
  std::uint64_t last_id = 0;
  std::mutex mutex;
  std::map<std::uint64_t, Reply> replies;
  dds::Reader<vbrl_msg_ControlReply> reply_reader{participant, topics::kControlReply, topics::control_qos(),
                                                  [this](const vbrl_msg_ControlReply& r) {
                                                    std::lock_guard lock(mutex);
                                                    replies[r.request_id] = {r.ok, r.error, r.q._length,
                                                                             nlohmann::json::parse(r.json, nullptr, false)};
                                                  }};
};

CheckpointerConfig store_in(const fs::path& dir) {
  CheckpointerConfig c;
  c.store_path = (dir / "vbrl.sqlite").string();
  return c;
}

struct ControlServiceOverDds : ::testing::Test {
  void SetUp() override {
    ASSERT_TRUE(test::wait_until(
        [&] { return client.requests.matched() > 0 && client.changes.matched() > 0 && client.reply_reader.matched() > 0; }));
  }
  std::uint64_t refused() {
    std::lock_guard lock(mutex);
    return control.refused();
  }
  std::uint64_t wrong_topic() {
    std::lock_guard lock(mutex);
    return control.wrong_topic();
  }
  fs::path dir = test::temp_dir("control_service");
  dds::Participant participant{kDomain};
  std::mutex mutex;
  Roles roles{{{"shooter", LearnerConfig{}}}};
  Learner& learner = roles.first();
  Checkpointer checkpointer{store_in(dir), roles, nullptr};
  ControlFiles files{dir, dir / "vbrl.sqlite"};
  AgentOwners owners;
  ReplyRoutes routes{participant, owners, 4};
  AgentRelease release{owners, roles};
  AnswerPath answers{participant, mutex, roles, owners, routes, release};
  ControlService control{participant, mutex, roles, answers, checkpointer, files,
                         [this] { return status_json(roles_status(roles, StatusDetail::kWithTable)); }};
  Client client;
};

TEST_F(ControlServiceOverDds, StatusIsTheSnapshotsDocument) {
  const Reply r = client.ask(vbrl_msg_REQ_STATUS);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.json["table_hash"], learner.table().hash());
  EXPECT_EQ(r.json["learn_episodes"], 0);
}

TEST_F(ControlServiceOverDds, PolicyAndTableAreTheLearnersValues) {
  const Reply policy = client.ask(vbrl_msg_REQ_POLICY, {}, 5);
  ASSERT_TRUE(policy.ok) << policy.error;
  EXPECT_EQ(policy.q_values, std::size_t(kNumActions));
  EXPECT_EQ(policy.json["state"], 5);
  EXPECT_EQ(policy.json["label"], StateLayout::paper().label(5));
  const Reply table = client.ask(vbrl_msg_REQ_TABLE);
  ASSERT_TRUE(table.ok) << table.error;
  EXPECT_EQ(table.q_values, std::size_t(319 * kNumActions));
  EXPECT_EQ(table.json["state_count"], 319);
  EXPECT_EQ(refused(), 0u);
}

TEST_F(ControlServiceOverDds, ARequestThatCannotBeHonouredIsAnsweredWithTheReasonAndCounted) {
  const Reply unknown_kind = client.ask(99);
  EXPECT_FALSE(unknown_kind.ok);
  EXPECT_FALSE(unknown_kind.error.empty());
  const Reply bad_state = client.ask(vbrl_msg_REQ_POLICY, {}, 319);
  EXPECT_FALSE(bad_state.ok);
  const Reply outside = client.ask(vbrl_msg_REQ_LOAD, "../elsewhere.sqlite");
  EXPECT_FALSE(outside.ok);
  EXPECT_EQ(refused(), 3u);
}

TEST_F(ControlServiceOverDds, ACheckpointIsSavedToTheStoreAndToAControlFileAndLoadedBack) {
  const Reply to_store = client.ask(vbrl_msg_REQ_SAVE);
  ASSERT_TRUE(to_store.ok) << to_store.error;
  EXPECT_EQ(to_store.json["saved"], checkpointer.store_path());
  EXPECT_TRUE(Store(checkpointer.store_path(), Store::Mode::kReadOnly).load_checkpoint());
  const Reply to_file = client.ask(vbrl_msg_REQ_SAVE, "copy.sqlite");
  ASSERT_TRUE(to_file.ok) << to_file.error;
  EXPECT_EQ(to_file.json["saved"], "copy.sqlite");
  EXPECT_TRUE(fs::exists(dir / "copy.sqlite"));
  const Reply again = client.ask(vbrl_msg_REQ_SAVE, "copy.sqlite");  // never over an existing file
  EXPECT_FALSE(again.ok);
  const Reply loaded = client.ask(vbrl_msg_REQ_LOAD, "copy.sqlite");
  ASSERT_TRUE(loaded.ok) << loaded.error;
  EXPECT_EQ(loaded.json["table_hash"], learner.table().hash());
  EXPECT_EQ(refused(), 1u);
}

// vbrl/control_request is read-only: a save or load there is refused before anything is
// written or read (on a secured domain a dashboard's certificate may publish there); a read on
// vbrl/control_change is refused too, so each topic carries its own kinds only.
TEST_F(ControlServiceOverDds, ARequestOnTheOtherKindsTopicIsRefusedCountedAndNotDone) {
  const std::uint64_t hash = learner.table().hash();
  const Reply save = client.ask_on(topics::kControlRequest, vbrl_msg_REQ_SAVE, "copy.sqlite");
  EXPECT_FALSE(save.ok);
  EXPECT_NE(save.error.find("vbrl/control_request is read-only"), std::string::npos) << save.error;
  EXPECT_FALSE(fs::exists(dir / "copy.sqlite"));
  const Reply to_store = client.ask_on(topics::kControlRequest, vbrl_msg_REQ_SAVE);
  EXPECT_FALSE(to_store.ok);
  EXPECT_FALSE(Store(checkpointer.store_path(), Store::Mode::kReadOnly).load_checkpoint()) << "nothing saved to the server's store";
  ASSERT_TRUE(client.ask(vbrl_msg_REQ_SAVE, "copy.sqlite").ok);  // a file a load could read
  const Reply load = client.ask_on(topics::kControlRequest, vbrl_msg_REQ_LOAD, "copy.sqlite");
  EXPECT_FALSE(load.ok);
  EXPECT_NE(load.error.find("REQ_LOAD changes the server's state"), std::string::npos) << load.error;
  const Reply status = client.ask_on(topics::kControlChange, vbrl_msg_REQ_STATUS);
  EXPECT_FALSE(status.ok);
  EXPECT_NE(status.error.find("ask it on vbrl/control_request"), std::string::npos) << status.error;
  EXPECT_EQ(learner.table().hash(), hash);
  EXPECT_EQ(wrong_topic(), 4u);
  EXPECT_EQ(refused(), 4u);
}

// qctl repeats a request until its reply comes; a save it repeats is answered with the first
// reply (the file is not written twice, nor refused as existing), under the same request id only.
TEST_F(ControlServiceOverDds, ARepeatedSaveIsAnsweredAgainNotDoneAgain) {
  const Reply first = client.ask(vbrl_msg_REQ_SAVE, "copy.sqlite");
  ASSERT_TRUE(first.ok) << first.error;
  const auto written = fs::last_write_time(dir / "copy.sqlite");
  const Reply repeated = client.repeat();
  EXPECT_TRUE(repeated.ok) << repeated.error;
  EXPECT_EQ(repeated.json, first.json);
  EXPECT_EQ(fs::last_write_time(dir / "copy.sqlite"), written);
  EXPECT_EQ(refused(), 0u);
  const Reply another = client.ask(vbrl_msg_REQ_SAVE, "copy.sqlite");  // a new request id: a new save
  EXPECT_FALSE(another.ok);
  EXPECT_EQ(refused(), 1u);
}

}  // namespace
}  // namespace vbrl
