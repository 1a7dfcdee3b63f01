// lens_undistort.cpp: the inverse of camera_look.h's radial lens, as a remap (see the header).
#include "common/vision/lens_undistort.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace vbrl {

LensUndistort::LensUndistort(double k1) : k1_(k1) {
  if (!std::isfinite(k1) || std::abs(k1) > kMaxLensK1) {
    throw std::invalid_argument("lens k1 " + std::to_string(k1) + " is outside [-" + std::to_string(kMaxLensK1) + ", " +
                                std::to_string(kMaxLensK1) + "]");
  }
}

double LensUndistort::distorted_radius(double s) const {
  double r = s;
  for (int i = 0; i < 6; ++i) r -= (r - k1_ * r * r * r - s) / (1.0 - 3.0 * k1_ * r * r);
  return r;
}

const cv::Mat& LensUndistort::apply(const cv::Mat& bgr) {
  if (map_x_.size() != bgr.size()) {
    map_x_.create(bgr.size(), CV_32FC1);
    map_y_.create(bgr.size(), CV_32FC1);
    const double cu = 0.5 * bgr.cols, cv_ = 0.5 * bgr.rows, corner = std::hypot(cu, cv_);
    for (int v = 0; v < bgr.rows; ++v) {
      for (int u = 0; u < bgr.cols; ++u) {
        const double du = u + 0.5 - cu, dv = v + 0.5 - cv_, s = std::hypot(du, dv) / corner;
        const double scale = s > 0.0 ? distorted_radius(s) / s : 1.0;
        map_x_.at<float>(v, u) = float(cu + du * scale - 0.5);
        map_y_.at<float>(v, u) = float(cv_ + dv * scale - 0.5);
      }
    }
  }
  cv::remap(bgr, out_, map_x_, map_y_, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return out_;
}

}  // namespace vbrl
