// referee_writer.h: the sending side of a referee (topic vbrl/referee, referee_call.h): one
// DDS participant and writer calling one robot's episodes, numbering the calls from 1 and
// logging each. Used by robot_emulator and by the referee programs (referee.cpp).
#pragma once

#include <cstdint>
#include <string>

#include "common/dds.h"
#include "common/topics.h"
#include "robot_agent/referee/referee_call.h"

namespace vbrl {

class RefereeWriter {
 public:
  // Throws std::invalid_argument for a bad robot or referee id (referee_call.h), DdsError
  // when DDS cannot start.
  RefereeWriter(int domain, std::string robot, std::string referee_id);

  // Publishes the call at once; field_time_s: the referee's clock, seconds.
  void call(RefereeSignal s, double field_time_s);

  std::uint32_t calls() const { return seq_; }
  std::uint32_t listeners() const { return writer_.matched(); }  // agents reading the topic
  const std::string& robot() const { return robot_; }

 private:
  std::string robot_, referee_id_;
  dds::Participant participant_;
  dds::Writer<vbrl_msg_RefereeCall> writer_;
  std::uint32_t seq_ = 0;
};

// "<prefix>-<host>-<pid>": a referee id unique on the domain.
std::string default_referee_id(const std::string& prefix);

}  // namespace vbrl
