// emulated_camera.h: robot_emulator's camera after the renderer: the field's white lines painted
// on the drawn frame (field_markings.h, when asked), the camera's look (camera_look.h) and the
// JPEG it serves. One definition for the emulator's stream and for an evaluation in the
// simulator through the same camera (EmulatedCameraLook, a FrameLook: learn_in_process
// --eval-look), which decodes each JPEG as real_agent does and can take the lens out again as
// real_agent --lens-k1 does. What the look costs is then measured on the simulator's own starts
// and evaluation rules, with neither a camera link nor a wall clock between frame and answer.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "common/camera.h"
#include "common/pose.h"
#include "common/vision/lens_undistort.h"
#include "robot_agent/emulator/camera_look.h"
#include "robot_agent/emulator/field_markings.h"
#include "robot_agent/sim/frame_look.h"

namespace vbrl {

struct EmulatedCameraConfig {
  LookConfig look;
  bool field_lines = false;  // paint the field's lines (robot_emulator --field-lines; --look hard)
};

// robot_emulator --look hard's camera: the hard look with the field's lines.
EmulatedCameraConfig hard_camera();

class EmulatedCamera {
 public:
  EmulatedCamera(const CameraConfig& camera, const EmulatedCameraConfig& config, std::uint64_t seed);

  // The frame `drawn` (the renderer's, seen from `robot`) as the camera serves it: one JPEG.
  std::vector<unsigned char> jpeg(const cv::Mat& drawn, const RobotPose& robot);

 private:
  EmulatedCameraConfig config_;
  FieldMarkings markings_;
  CameraLook look_;
};

// The emulated camera's frames as a robot's agent gets them: the JPEG decoded, then, with
// agent_lens_k1 != 0, the lens taken out (lens_undistort.h).
class EmulatedCameraLook final : public FrameLook {
 public:
  EmulatedCameraLook(const CameraConfig& camera, const EmulatedCameraConfig& config, std::uint64_t seed, double agent_lens_k1);
  const cv::Mat& apply(const cv::Mat& drawn, const RobotPose& robot) override;

 private:
  EmulatedCamera camera_;
  std::optional<LensUndistort> undistort_;
  cv::Mat decoded_;
};

// A maker of EmulatedCameraLook for SimRobotConfig::look.
FrameLookMaker emulated_camera_look(const CameraConfig& camera, const EmulatedCameraConfig& config, double agent_lens_k1);

}  // namespace vbrl
