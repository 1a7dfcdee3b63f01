# vbrl_agent_link: a robot's side of the protocol, for simulated and real robots alike: the link
# (numbering, matching), its DDS channel, the resend timer, the action repeater, the outcome tally.
add_library(vbrl_agent_link STATIC
  action_repeater.cpp
  agent_channel.cpp
  agent_id.cpp
  agent_link.cpp
  outcome_tally.cpp
  resend_timer.cpp
  server_layout.cpp
  status_liveliness.cpp)
target_link_libraries(vbrl_agent_link PUBLIC vbrl_common nlohmann_json::nlohmann_json)
