// camera_look.h: what makes robot_emulator's camera look like a camera and not like the
// simulator's flat-colour renderer (camera_renderer.h): uneven lighting of the floor, sensor
// noise, a soft lens, a colour cast, and JPEG compression. Applied to each rendered frame
// before it is served (mjpeg_server.h); the blob detector then has to see through it.
#pragma once

#include <opencv2/core.hpp>

#include <random>
#include <string>
#include <vector>

namespace vbrl {

struct LookConfig {
  // Floor lighting: the rows below the horizon (v > H/2) darken linearly to (1 - gradient)
  // of their brightness at the bottom row (the floor just ahead of the robot). 0 = even.
  double floor_gradient = 0.25;
  double noise_sigma = 4.0;  // Gaussian sensor noise per channel, grey levels (0..255)
  int blur_kernel = 3;       // Gaussian blur kernel size, pixels, odd; 1 or 0 = none
  cv::Scalar colour_shift{6, -4, 4};  // added to B, G, R, grey levels
  int jpeg_quality = 80;     // cv::imencode IMWRITE_JPEG_QUALITY, 1..100
};

// "B,G,R" -> the shift; throws std::invalid_argument naming the text when it is not three numbers.
cv::Scalar parse_colour_shift(const std::string& text);

class CameraLook {
 public:
  CameraLook(const LookConfig& config, std::uint64_t seed);

  // The frame as the camera would deliver it (CV_8UC3 BGR, same size), before compression.
  const cv::Mat& apply(const cv::Mat& rendered);
  // The last apply()'d frame as one JPEG image.
  std::vector<unsigned char> encode() const;

 private:
  void light_floor(cv::Mat& image) const;  // CV_32FC3 in place

  LookConfig config_;
  cv::RNG rng_;
  cv::Mat work_, noise_, out_;
};

}  // namespace vbrl
