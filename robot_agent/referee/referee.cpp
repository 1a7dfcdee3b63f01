// referee: says how a real robot's episodes end, on vbrl/referee, so real_agent --learn can
// learn on a real field (a robot has no goal sensor). Two referees: `referee keys`, a person
// at the terminal (key_referee.h), and `referee camera`, a fixed overhead camera that sees the
// ball enter the goal mouth or leave the field and the robot leave it (overhead_referee.h).
// robot_emulator --referee is the third, for the emulated field. Exit status 0 on q, end of
// input, SIGINT or SIGTERM; 1 when DDS or the camera fails; 2 on a bad option.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "robot_agent/referee/key_referee.h"
#include "robot_agent/referee/referee_writer.h"

namespace {

std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  int domain = 0;
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  std::string robot = std::string("real-") + host;  // real_agent's default agent id on this host
  std::string id;
  CLI::App app{"referee: call a real robot's episodes (goal, ball out, robot out, time up, ready) on vbrl/referee"};
  app.option_defaults()->always_capture_default();
  app.add_option("--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--robot", robot, "the robot the calls are for (real_agent's --agent-id or --referee-robot)");
  app.add_option("--id", id, "this referee's id on the wire (default: keys-<host>-<pid> or camera-<host>-<pid>)");
  app.require_subcommand(1);
  CLI::App* keys = app.add_subcommand("keys", "a person calls by keys: g goal, b ball out, o robot out, t time up, r ready, q quit");
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    if (*keys) {
      vbrl::RefereeWriter writer(domain, robot, id.empty() ? vbrl::default_referee_id("keys") : id);
      const int calls = vbrl::run_key_referee(writer, g_stop);
      std::cout << "referee: " << calls << " calls" << std::endl;
    }
    return 0;
  } catch (const std::invalid_argument& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    spdlog::error("referee: {}", e.what());
    return 1;
  }
}
