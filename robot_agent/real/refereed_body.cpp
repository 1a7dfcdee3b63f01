// refereed_body.cpp: one primitive of the real body, ended by the referee's call if one came.
#include "robot_agent/real/refereed_body.h"

namespace vbrl {

Sight RefereedBody::primitive(const WheelCommand& command) {
  Sight sight = body_.primitive(command);
  if (sight.outcome != Outcome::kRunning || !referee_) return sight;
  if (const std::optional<RefereeSignal> call = referee_->next()) {
    call_ = call;
    sight.outcome = outcome_of(*call).value_or(Outcome::kTruncated);  // "ready": the robot was placed again
  }
  return sight;
}

}  // namespace vbrl
