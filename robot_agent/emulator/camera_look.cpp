// camera_look.cpp: lighting, noise, blur, colour cast and JPEG of one frame (camera_look.h).
#include "robot_agent/emulator/camera_look.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <sstream>
#include <stdexcept>

namespace vbrl {

cv::Scalar parse_colour_shift(const std::string& text) {
  std::istringstream in(text);
  double c[3];
  char comma1 = 0, comma2 = 0;
  if (!(in >> c[0] >> comma1 >> c[1] >> comma2 >> c[2]) || comma1 != ',' || comma2 != ',' || !(in >> std::ws).eof()) {
    throw std::invalid_argument("colour shift '" + text + "': expected three numbers B,G,R such as 6,-4,4");
  }
  return {c[0], c[1], c[2]};
}

CameraLook::CameraLook(const LookConfig& config, std::uint64_t seed) : config_(config), rng_(seed) {}

void CameraLook::light_floor(cv::Mat& image) const {
  const int horizon = image.rows / 2;
  const int span = image.rows - 1 - horizon;
  if (config_.floor_gradient == 0 || span <= 0) return;
  for (int v = horizon + 1; v < image.rows; ++v) {
    const double gain = 1.0 - config_.floor_gradient * double(v - horizon) / span;
    image.row(v) *= gain;
  }
}

const cv::Mat& CameraLook::apply(const cv::Mat& rendered) {
  rendered.convertTo(work_, CV_32FC3);
  light_floor(work_);
  work_ += config_.colour_shift;
  if (config_.noise_sigma > 0) {
    noise_.create(work_.size(), CV_32FC3);
    rng_.fill(noise_, cv::RNG::NORMAL, 0.0, config_.noise_sigma);
    work_ += noise_;
  }
  if (config_.blur_kernel > 1) cv::GaussianBlur(work_, work_, cv::Size(config_.blur_kernel, config_.blur_kernel), 0);
  work_.convertTo(out_, CV_8UC3);  // saturating
  return out_;
}

std::vector<unsigned char> CameraLook::encode() const {
  std::vector<unsigned char> jpeg;
  if (!cv::imencode(".jpg", out_, jpeg, {cv::IMWRITE_JPEG_QUALITY, config_.jpeg_quality})) {
    throw std::runtime_error("camera look: cv::imencode could not make a JPEG of the frame");
  }
  return jpeg;
}

}  // namespace vbrl
