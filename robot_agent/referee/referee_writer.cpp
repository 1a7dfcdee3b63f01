// referee_writer.cpp: numbered calls on vbrl/referee.
#include "robot_agent/referee/referee_writer.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

namespace vbrl {

RefereeWriter::RefereeWriter(int domain, std::string robot, std::string referee_id)
    : robot_(std::move(robot)),
      referee_id_(std::move(referee_id)),
      participant_(domain),
      writer_(participant_, topics::kReferee, topics::referee_qos()) {
  make_referee_call(robot_, referee_id_, 1, RefereeSignal::kReady, 0.0);  // checks both names now
}

void RefereeWriter::call(RefereeSignal s, double field_time_s) {
  writer_.write(make_referee_call(robot_, referee_id_, ++seq_, s, field_time_s));
  spdlog::info("referee {}: {} for robot {} (call {}, {} listening)", referee_id_, referee_signal_name(s), robot_, seq_, listeners());
}

std::string default_referee_id(const std::string& prefix) {
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  std::string h(host);
  if (h.size() > 40) h.resize(40);
  return prefix + "-" + h + "-" + std::to_string(::getpid());
}

}  // namespace vbrl
