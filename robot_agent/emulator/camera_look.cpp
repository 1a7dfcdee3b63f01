// camera_look.cpp: lighting, lens, noise, blur, colour cast and JPEG of one frame (camera_look.h).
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

LookConfig hard_look() {
  LookConfig look;
  look.floor_gradient = 0.5;
  look.noise_sigma = 10.0;
  look.blur_kernel = 5;
  look.colour_shift = {12, -10, 8};
  look.jpeg_quality = 50;
  look.light_gain = 0.7;
  look.vignette = 0.35;
  look.lens_k1 = -0.12;
  return look;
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

// Squared radius from the image centre, normalised so the corners are at 1.
static double radius2(double u, double v, double cu, double cv_) { return ((u - cu) * (u - cu) + (v - cv_) * (v - cv_)) / (cu * cu + cv_ * cv_); }

void CameraLook::light_room(cv::Mat& image) {
  if (config_.light_gain == 1.0 && config_.vignette == 0.0) return;
  if (gain_.size() != image.size()) {
    gain_.create(image.size(), CV_32FC3);
    const double cu = 0.5 * image.cols, cv_ = 0.5 * image.rows;
    for (int v = 0; v < image.rows; ++v) {
      for (int u = 0; u < image.cols; ++u) {
        const float g = float(config_.light_gain * (1.0 - config_.vignette * radius2(u + 0.5, v + 0.5, cu, cv_)));
        gain_.at<cv::Vec3f>(v, u) = {g, g, g};
      }
    }
  }
  cv::multiply(image, gain_, image);
}

void CameraLook::bend(cv::Mat& image) {
  if (config_.lens_k1 == 0.0) return;
  if (map_x_.size() != image.size()) {
    map_x_.create(image.size(), CV_32FC1);
    map_y_.create(image.size(), CV_32FC1);
    const double cu = 0.5 * image.cols, cv_ = 0.5 * image.rows;
    for (int v = 0; v < image.rows; ++v) {
      for (int u = 0; u < image.cols; ++u) {
        const double k = 1.0 - config_.lens_k1 * radius2(u + 0.5, v + 0.5, cu, cv_);
        map_x_.at<float>(v, u) = float(cu + (u + 0.5 - cu) * k - 0.5);
        map_y_.at<float>(v, u) = float(cv_ + (v + 0.5 - cv_) * k - 0.5);
      }
    }
  }
  cv::remap(image, bent_, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  std::swap(image, bent_);
}

const cv::Mat& CameraLook::apply(const cv::Mat& rendered) {
  rendered.convertTo(work_, CV_32FC3);
  bend(work_);
  light_floor(work_);
  light_room(work_);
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
