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
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "common/vision/blob_detector.h"
#include "common/cli_checks.h"
#include "robot_agent/real/capture_source.h"
#include "robot_agent/referee/key_referee.h"
#include "robot_agent/referee/overhead_referee.h"
#include "robot_agent/referee/referee_writer.h"

namespace {

std::atomic<bool> g_stop{false};
void request_stop(int) { g_stop = true; }

// "X0,Y0,X1,Y1" in pixels -> the rectangle; throws std::invalid_argument naming the option.
cv::Rect2d parse_rect(const std::string& option, const std::string& text) {
  double v[4];
  char tail = 0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &tail) != 4 || !(v[2] > v[0]) || !(v[3] > v[1])) {
    throw std::invalid_argument("referee: " + option + " '" + text + "' must be X0,Y0,X1,Y1 in pixels with X1 > X0 and Y1 > Y0");
  }
  return {cv::Point2d(v[0], v[1]), cv::Point2d(v[2], v[3])};
}

// Watches the overhead camera until it ends or a signal; returns the calls made.
int run_camera_referee(vbrl::RefereeWriter& writer, const std::string& camera, const vbrl::OverheadRefereeConfig& config,
                       const vbrl::BlobDetectorConfig& colours, const std::string& trace_csv) {
  std::ofstream trace;
  if (!trace_csv.empty()) {
    trace.open(trace_csv);
    if (!trace) throw std::runtime_error("cannot write " + trace_csv);
    trace << "t_s,ball_seen,ball_x_px,ball_y_px,robot_seen,robot_x_px,robot_y_px,call\n";
  }
  vbrl::CaptureSource source(camera);
  vbrl::BlobDetector detector(colours);
  vbrl::OverheadReferee referee(config);
  const auto began = std::chrono::steady_clock::now();
  int calls = 0;
  for (cv::Mat frame; !g_stop && source.next(frame);) {
    const double t_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    const vbrl::ImageFeatures seen = detector.detect(frame);
    const std::optional<vbrl::RefereeSignal> call = referee.see(seen, t_s);
    if (trace.is_open()) {
      trace << t_s << ',' << seen.ball.visible << ',' << seen.ball.centroid_x_px << ',' << seen.ball.centroid_y_px << ',' << seen.goal.visible
            << ',' << seen.goal.centroid_x_px << ',' << seen.goal.centroid_y_px << ',' << (call ? vbrl::referee_signal_name(*call) : "") << '\n';
    }
    if (call) {
      writer.call(*call, t_s);
      ++calls;
    }
  }
  return calls;
}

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
  CLI::App* camera = app.add_subcommand("camera", "a fixed camera above the field: goal, ball out and robot out by the ball's (red) and the robot top's (blue) positions");
  std::string camera_source, field_text, goal_text;
  vbrl::OverheadRefereeConfig overhead;
  vbrl::BlobDetectorConfig colours;
  std::string trace_csv;
  camera->add_option("--trace", trace_csv, "write every frame's ball and robot positions and the call made to this CSV");
  camera->add_option("--camera", camera_source, "V4L2 device, video file or stream URL of the overhead camera")->required();
  camera->add_option("--field", field_text, "the field in the image: X0,Y0,X1,Y1, pixels")->required();
  camera->add_option("--goal", goal_text, "the goal mouth beyond the goal line: X0,Y0,X1,Y1, pixels")->required();
  camera->add_option("--confirm", overhead.confirm, "frames in a row an ending must be seen")->check(CLI::Range(1, 100));
  camera->add_option("--episode-time", overhead.episode_time_s, "time up after this long, seconds (0: never)")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 3600.0));
  camera->add_option("--ready-after", overhead.ready_s, "ball and robot placed and still this long: ready, seconds")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 60.0));
  camera->add_option("--edge-px", overhead.edge_px, "a centre this close to a line counts as across it, pixels")
      ->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 50.0));
  camera->add_option("--still-px", overhead.still_px, "still: moving at most this much, pixels")->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 100.0));
  camera->add_option("--min-level", colours.min_level, "colour rule: dominant channel at least this bright, 0..255")->check(CLI::Range(0, 255));
  camera->add_option("--min-margin", colours.min_margin, "colour rule: dominant channel above both others by this, 0..255")->check(CLI::Range(0, 255));
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  try {
    if (*keys) {
      vbrl::RefereeWriter writer(domain, robot, id.empty() ? vbrl::default_referee_id("keys") : id);
      const int calls = vbrl::run_key_referee(writer, g_stop);
      std::cout << "referee: " << calls << " calls" << std::endl;
    } else if (*camera) {
      overhead.field_px = parse_rect("--field", field_text);
      overhead.goal_px = parse_rect("--goal", goal_text);
      vbrl::RefereeWriter writer(domain, robot, id.empty() ? vbrl::default_referee_id("camera") : id);
      const int calls = run_camera_referee(writer, camera_source, overhead, colours, trace_csv);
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
