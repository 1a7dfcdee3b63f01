// frame_look.h: what a real camera does to a frame the simulator drew, before the detector sees
// it (render mode only). The simulator's renderer draws flat colours; a camera robot's frames
// come through light, a lens, noise and compression (robot_emulator's camera_look.h), and an
// evaluation in the simulator can put them through the same (learn_in_process --eval-look), so
// what a look costs is measured on the simulator's own starts and rules, without a camera link
// or a wall clock between them.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include <opencv2/core.hpp>

#include "common/pose.h"

namespace vbrl {

class FrameLook {
 public:
  virtual ~FrameLook() = default;
  // The frame as the detector gets it (CV_8UC3 BGR, the drawn frame's size) from the drawn one,
  // seen from `robot`; the reference stays valid until the next call.
  virtual const cv::Mat& apply(const cv::Mat& drawn, const RobotPose& robot) = 0;
};

// Makes a body's look at each episode's start, seeded with the episode's noise seed, so an
// episode's frames depend on its start alone (as its vision noise does).
using FrameLookMaker = std::function<std::unique_ptr<FrameLook>(std::uint64_t seed)>;

}  // namespace vbrl
