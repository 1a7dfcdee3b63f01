// loop_timing.cpp: the console line and the per-frame CSV.
#include "robot_agent/real/loop_timing.h"

#include <spdlog/fmt/fmt.h>

#include <stdexcept>

namespace vbrl {

std::string LoopTiming::line_if_due(Clock::time_point now) {
  const double window_s = std::chrono::duration<double>(now - window_start_).count();
  if (window_s < every_s_) return {};
  const std::string line = fmt::format(
      "frames/s {:.1f} | frame age mean {:.1f} max {:.1f} ms | vision mean {:.2f} max {:.2f} ms | server round trip mean {:.2f} max {:.2f} ms ({} answers)",
      double(age_.n) / window_s, age_.mean_ms(), age_.max_ms, vision_.mean_ms(), vision_.max_ms, rtt_.mean_ms(), rtt_.max_ms, rtt_.n);
  window_start_ = now;
  age_ = vision_ = rtt_ = MsStat{};
  return line;
}

FrameLog::FrameLog(const std::string& path, const StateLayout& layout) : out_(path), layout_(layout) {
  if (!out_) throw std::runtime_error("frames CSV " + path + ": cannot be written");
  out_ << "t_s,frame,ball_visible,ball_x_px,ball_y_px,ball_area_px2,goal_visible,goal_x_px,goal_y_px,goal_area_px2,"
          "state,state_label,action,frame_age_ms,vision_ms\n";
}

void FrameLog::row(double t_s, long long frame, const ImageFeatures& seen, int state, int action, double age_ms, double vision_ms) {
  const auto blob = [](const BlobFeatures& b) {
    return fmt::format("{},{:.1f},{:.1f},{:.0f}", int(b.visible), b.centroid_x_px, b.centroid_y_px, b.area_px2);
  };
  out_ << fmt::format("{:.3f},{},{},{},{},\"{}\",{},{:.2f},{:.2f}\n", t_s, frame, blob(seen.ball), blob(seen.goal), state,
                      layout_.label(state), action, age_ms, vision_ms);
}

}  // namespace vbrl
