// lens_undistort.h: a lens's radial distortion taken out of a camera frame before the blob
// detector sees it, so that image positions, sizes and the goal's column heights are again
// the pinhole's (camera.h) that the discretiser's bins and the posts' depths assume. For a
// real robot's wide lens, and for robot_emulator's --look hard (its lens_k1 -0.12).
//
// The lens model is robot_emulator's (camera_look.h): the distorted frame's pixel at normalised
// radius r (1 = the image corner, from the image centre) shows what the pinhole puts at
//   s = r (1 - k1 r^2);
// negative k1 is barrel. Undistorting, the output pixel at radius s takes the frame's colour at
// the r solving that equation (Newton's method from r = s: f(r) = r - k1 r^3 - s, f' = 1 - 3 k1 r^2,
// monotonic for |k1| <= 1/3), bilinearly. The remap is built once per frame size.
#pragma once

#include <opencv2/core.hpp>

namespace vbrl {

inline constexpr double kMaxLensK1 = 0.3;  // |k1| above this folds the image (f' <= 0 before the corner)

class LensUndistort {
 public:
  explicit LensUndistort(double k1);  // |k1| <= kMaxLensK1; throws std::invalid_argument otherwise

  // The frame (CV_8UC3) without the lens; the reference stays valid until the next call.
  const cv::Mat& apply(const cv::Mat& bgr);

  // The distorted radius whose pixel shows the pinhole's radius s (both normalised).
  double distorted_radius(double s) const;

 private:
  double k1_;
  cv::Mat map_x_, map_y_, out_;
};

}  // namespace vbrl
