// vbrl_calibrate: colour thresholds for a new camera and lighting. Takes frames from the
// camera real_agent will use (device, file or stream URL) with the red ball and the blue goal
// in view, chooses the blob detector's thresholds (colour_calibration.h) and writes them as a
// config file real_agent reads (`real_agent --config FILE`, section [real_agent]: min-level,
// min-margin). Exit status 0 when ball and goal were found in at least --need of the frames,
// 1 when not (the file is not written) or the camera fails, 2 on a bad option.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

#include "common/cli_checks.h"
#include "robot_agent/calibrate/colour_calibration.h"
#include "robot_agent/real/capture_source.h"

int main(int argc, char** argv) {
  std::string camera, out = "calibration.toml";
  vbrl::CameraMode mode;
  int frames = 30, skip = 5;
  double need = 0.9;
  bool json = false;
  CLI::App app{"vbrl_calibrate: colour thresholds for real_agent from frames with the ball and the goal in view"};
  app.option_defaults()->always_capture_default();
  app.add_option("--camera", camera, "V4L2 device (/dev/video0 or 0), video file, or stream URL")->required();
  app.add_option("--width", mode.width_px, "frame width to ask for, pixels (0: the camera's)")->check(CLI::Range(0, 8192));
  app.add_option("--height", mode.height_px, "frame height to ask for, pixels (0: the camera's)")->check(CLI::Range(0, 8192));
  app.add_option("--camera-fps", mode.fps, "frame rate to ask a device for (0: its own)")->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.0, 240.0));
  app.add_option("--frames", frames, "frames to calibrate on")->check(CLI::Range(1, 1000));
  app.add_option("--skip", skip, "frames to drop first (exposure settling)")->check(CLI::Range(0, 1000));
  app.add_option("--need", need, "share of frames in which ball and goal must both be found")->check(vbrl::cli::FiniteNumber)->check(CLI::Range(0.1, 1.0));
  app.add_option("--out", out, "the config file to write ([real_agent] min-level, min-margin)");
  app.add_flag("--json", json, "print the result as JSON");
  CLI11_PARSE(app, argc, argv);
  try {
    vbrl::CaptureSource source(camera, mode);
    std::vector<cv::Mat> taken;
    cv::Mat f;
    for (int i = 0; int(taken.size()) < frames; ++i) {
      if (!source.next(f)) throw vbrl::CameraError("camera " + camera + " ended after " + std::to_string(i) + " frames");
      if (i >= skip) taken.push_back(f.clone());
    }
    const vbrl::Calibration c = vbrl::calibrate_colours(taken);
    const nlohmann::json result = {{"camera", camera}, {"frames", c.frames}, {"found_share", c.found_share},
                                   {"min_level", c.detector.min_level}, {"min_margin", c.detector.min_margin},
                                   {"margin_band", {c.margin_low, c.margin_high}}, {"written", c.found_share >= need ? out : ""}};
    if (c.found_share < need) {
      std::cerr << "vbrl_calibrate: ball and goal found together in only " << 100.0 * c.found_share << "% of " << c.frames
                << " frames at the best thresholds (need " << 100.0 * need << "%): put both in view, light them evenly; "
                << out << " not written\n";
      if (json) std::cout << result.dump() << std::endl;
      return 1;
    }
    std::ofstream file(out);
    file << "# vbrl_calibrate: colour thresholds from " << c.frames << " frames of " << camera << "\n"
         << "# ball and goal found in " << 100.0 * c.found_share << "% of them; margins " << c.margin_low << " .. " << c.margin_high
         << " pass at level " << c.detector.min_level << "\n"
         << "[real_agent]\n"
         << "min-level = " << c.detector.min_level << "    # dominant colour channel at least this bright, 0..255\n"
         << "min-margin = " << c.detector.min_margin << "   # and above both others by at least this, 0..255\n";
    if (!file) throw std::runtime_error("cannot write " + out);
    std::cout << (json ? result.dump()
                       : "vbrl_calibrate: min-level " + std::to_string(c.detector.min_level) + " min-margin " +
                             std::to_string(c.detector.min_margin) + " (ball and goal in " + std::to_string(int(100 * c.found_share)) +
                             "% of " + std::to_string(c.frames) + " frames), written to " + out)
              << std::endl;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "vbrl_calibrate: " << e.what() << "\n";
    return 1;
  }
}
