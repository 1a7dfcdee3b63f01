// camera_look.h: what makes robot_emulator's camera look like a camera and not like the
// simulator's flat-colour renderer (camera_renderer.h): the room's light (its level, uneven
// lighting of the floor, a vignette), a lens that bends straight lines and softens, sensor
// noise, a colour cast, and JPEG compression. Applied to each rendered frame (after
// field_markings.h's lines) before it is served (mjpeg_server.h); the blob detector then
// has to see through it.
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
  double light_gain = 1.0;   // the room's light: every pixel's brightness times this
  // Vignette: brightness falls with the square of the distance from the image centre to
  // (1 - vignette) at the corners. 0 = none.
  double vignette = 0.0;
  // Radial lens distortion: the pixel at normalised radius r (1 = the image corner) shows
  // what the pinhole puts at r (1 - lens_k1 r^2); negative = barrel, as wide lenses (the
  // corners see farther out, straight lines bow away from the centre). 0 = none.
  double lens_k1 = 0.0;
};

// The harder look robot_emulator --look hard names: a dim, unevenly lit room, a barrel lens
// with a vignette, more noise and blur, a stronger cast and a lower JPEG quality.
LookConfig hard_look();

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
  void light_room(cv::Mat& image);          // gain and vignette, CV_32FC3 in place
  void bend(cv::Mat& image);                // lens distortion, CV_32FC3 in place

  LookConfig config_;
  cv::RNG rng_;
  cv::Mat work_, noise_, out_, bent_;
  cv::Mat gain_;            // light_gain x vignette per pixel, CV_32FC3, for the last size
  cv::Mat map_x_, map_y_;   // the lens's remap for the last size
};

}  // namespace vbrl
