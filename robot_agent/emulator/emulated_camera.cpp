// emulated_camera.cpp: lines, look and JPEG of one drawn frame, and back (emulated_camera.h).
#include "robot_agent/emulator/emulated_camera.h"

#include <opencv2/imgcodecs.hpp>

#include <stdexcept>

namespace vbrl {

EmulatedCameraConfig hard_camera() { return {hard_look(), true}; }

EmulatedCamera::EmulatedCamera(const CameraConfig& camera, const EmulatedCameraConfig& config, std::uint64_t seed)
    : config_(config), markings_(camera), look_(config.look, seed) {}

std::vector<unsigned char> EmulatedCamera::jpeg(const cv::Mat& drawn, const RobotPose& robot) {
  look_.apply(config_.field_lines ? markings_.draw(drawn, robot) : drawn);
  return look_.encode();
}

EmulatedCameraLook::EmulatedCameraLook(const CameraConfig& camera, const EmulatedCameraConfig& config, std::uint64_t seed,
                                       double agent_lens_k1)
    : camera_(camera, config, seed) {
  if (agent_lens_k1 != 0.0) undistort_.emplace(agent_lens_k1);
}

const cv::Mat& EmulatedCameraLook::apply(const cv::Mat& drawn, const RobotPose& robot) {
  decoded_ = cv::imdecode(camera_.jpeg(drawn, robot), cv::IMREAD_COLOR);
  if (decoded_.empty()) throw std::runtime_error("emulated camera: cv::imdecode could not read back its own JPEG");
  return undistort_ ? undistort_->apply(decoded_) : decoded_;
}

FrameLookMaker emulated_camera_look(const CameraConfig& camera, const EmulatedCameraConfig& config, double agent_lens_k1) {
  return [camera, config, agent_lens_k1](std::uint64_t seed) {
    return std::make_unique<EmulatedCameraLook>(camera, config, seed, agent_lens_k1);
  };
}

}  // namespace vbrl
