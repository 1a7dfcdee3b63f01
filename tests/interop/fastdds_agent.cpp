// fastdds_agent: a Fast DDS 2.9 client playing vbrl's agent protocol against a running qserver
// (docs/PROTOCOL.md, "Clients of other DDS vendors"). It starts --agents fresh agents one after
// another, each in its own participant as a new robot process would be: wait for the server's
// vbrl/state reader, publish an evaluation StateReport{seq 0}, resend it every 1 s as vbrl's
// agents do until the ActionCommand comes in its reply partition, then end the episode with a
// truncated report. Its writers heartbeat every --heartbeat-ms (Fast DDS's default is 3000).
// Prints how many agents were answered and how long their first answers took.
// Built with -DVBRL_FASTDDS_CLIENT=ON; UDPv4 on 127.0.0.1 only, no shared memory.
#include <CLI/CLI.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/interop/fastdds_types.h"

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  int domain = 0;
  int agents = 15;
  int heartbeat_ms = 3000;          // the writers' heartbeat period
  std::uint32_t state_layout = 51;  // the server's StateLayout::code(); 51 = the paper's
  double timeout_s = 10;            // per agent: for the match, and for the answer
};

// Loopback only, like vbrl's compiled-in Cyclone configuration: UDPv4 on 127.0.0.1, the
// server found through that unicast peer, and the lease vbrl's hosts use (3 s).
fdds::DomainParticipantQos participant_qos() {
  fdds::DomainParticipantQos q;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  q.transport().use_builtin_transports = false;
  q.transport().user_transports.push_back(udp);
  eprosima::fastrtps::rtps::Locator_t peer;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  q.wire_protocol().builtin.initialPeersList.push_back(peer);
  q.wire_protocol().builtin.discovery_config.leaseDuration = {3, 0};
  q.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod = {1, 0};
  return q;
}

// One agent's participant and endpoints, deleted with it.
class Agent {
 public:
  Agent(const Options& o, const std::string& id) : id_(id), partition_("fastdds-" + id) {
    auto* factory = fdds::DomainParticipantFactory::get_instance();
    participant_ = factory->create_participant(o.domain, participant_qos());
    if (!participant_) throw std::runtime_error("create_participant failed");
    fdds::TypeSupport state_type(new vbrl::fastdds::CdrType<vbrl::fastdds::StateReport>());
    fdds::TypeSupport action_type(new vbrl::fastdds::CdrType<vbrl::fastdds::ActionCommand>());
    if (state_type.register_type(participant_) != ReturnCode_t::RETCODE_OK ||
        action_type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("register_type failed");
    }
    auto* state_topic = participant_->create_topic("vbrl/state", state_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    auto* action_topic = participant_->create_topic("vbrl/action", action_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    if (!state_topic || !action_topic) throw std::runtime_error("create_topic failed");
    writer_ = make_writer(o, state_topic);
    reader_ = make_reader(action_topic);
  }
  ~Agent() {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  Agent(const Agent&) = delete;
  Agent& operator=(const Agent&) = delete;

  // Waits for the server's vbrl/state reader, as vbrl's agents do before their first report.
  bool wait_for_server(double timeout_s) {
    const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
    fdds::PublicationMatchedStatus status;
    while (Clock::now() < until) {
      writer_->get_publication_matched_status(status);
      if (status.current_count > 0) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  // Plays seq 0 of an evaluation episode; returns the time to its answer, resending every 1 s.
  std::optional<double> first_answer(const Options& o) {
    vbrl::fastdds::StateReport report = opening(o);
    const auto began = Clock::now();
    auto sent = began;
    writer_->write(&report);
    while (Clock::now() - began < std::chrono::duration<double>(o.timeout_s)) {
      if (Clock::now() - sent >= std::chrono::seconds(1)) {
        writer_->write(&report);
        sent = Clock::now();
      }
      if (answered()) return std::chrono::duration<double>(Clock::now() - began).count();
      reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 50'000'000));
    }
    return std::nullopt;
  }

  // Ends the episode: a truncated report after one primitive, which no action answers.
  void finish(const Options& o) {
    vbrl::fastdds::StateReport report = opening(o);
    report.seq = 1;
    report.truncated = true;
    report.primitives = 1;
    writer_->write(&report);
    writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  }

 private:
  fdds::DataWriter* make_writer(const Options& o, fdds::Topic* topic) {
    auto* publisher = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    if (!publisher) throw std::runtime_error("create_publisher failed");
    // common/topics.h control_loop_qos: reliable, volatile, keep-last 8.
    fdds::DataWriterQos q = publisher->get_default_datawriter_qos();
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = 8;
    q.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(o.heartbeat_ms / 1000, (o.heartbeat_ms % 1000) * 1'000'000u);
    auto* writer = publisher->create_datawriter(topic, q);
    if (!writer) throw std::runtime_error("create_datawriter on vbrl/state failed");
    return writer;
  }

  fdds::DataReader* make_reader(fdds::Topic* topic) {
    // The answers come in this agent's reply partition only (docs/PROTOCOL.md).
    fdds::SubscriberQos sq = participant_->get_default_subscriber_qos();
    sq.partition().push_back(partition_.c_str());
    auto* subscriber = participant_->create_subscriber(sq);
    if (!subscriber) throw std::runtime_error("create_subscriber failed");
    fdds::DataReaderQos q = subscriber->get_default_datareader_qos();
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = 8;
    auto* reader = subscriber->create_datareader(topic, q);
    if (!reader) throw std::runtime_error("create_datareader on vbrl/action failed");
    return reader;
  }

  vbrl::fastdds::StateReport opening(const Options& o) const {
    vbrl::fastdds::StateReport r;
    r.agent_id = id_;
    r.episode = 1;
    r.mode = 1;  // MODE_EVAL: no mission, nothing learned
    r.state_layout = o.state_layout;
    r.reply_partition = partition_;
    return r;
  }

  bool answered() {
    vbrl::fastdds::ActionCommand a;
    fdds::SampleInfo info;
    while (reader_->take_next_sample(&a, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && a.agent_id == id_ && a.episode == 1 && a.seq == 0) return true;
    }
    return false;
  }

  std::string id_, partition_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::DataWriter* writer_ = nullptr;
  fdds::DataReader* reader_ = nullptr;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"fastdds_agent: fresh Fast DDS agents asking a running qserver for their first action"};
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--agents", o.agents, "fresh agents, one participant each")->check(CLI::Range(1, 1000));
  app.add_option("--heartbeat-ms", o.heartbeat_ms, "writer heartbeat period, ms")->check(CLI::Range(1, 60000));
  app.add_option("--state-layout", o.state_layout, "the server's StateLayout::code()");
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<double> waits;
    int held = 0;  // first answers that took longer than the 1 s resend
    for (int i = 0; i < o.agents; ++i) {
      Agent agent(o, "fastdds-" + std::to_string(::getpid()) + "-" + std::to_string(i));
      if (!agent.wait_for_server(o.timeout_s)) throw std::runtime_error("no qserver reader on vbrl/state within 10 s");
      const std::optional<double> wait_s = agent.first_answer(o);
      if (!wait_s) continue;
      waits.push_back(*wait_s);
      held += *wait_s > 1.0;
      agent.finish(o);
    }
    std::sort(waits.begin(), waits.end());
    std::cout << "{\"agents\":" << o.agents << ",\"heartbeat_ms\":" << o.heartbeat_ms << ",\"answered\":" << waits.size()
              << ",\"held_over_1s\":" << held << ",\"median_first_answer_s\":" << (waits.empty() ? 0 : waits[waits.size() / 2])
              << ",\"max_first_answer_s\":" << (waits.empty() ? 0 : waits.back()) << "}" << std::endl;
    return waits.size() == std::size_t(o.agents) ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "fastdds_agent: " << e.what() << '\n';
    return 1;
  }
}
