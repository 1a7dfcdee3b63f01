// vision_noise.cpp: image-level and feature-level disturbances (see the header).
#include "common/vision/vision_noise.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "common/random_draws.h"
#include "common/vision/scene_palette.h"

namespace vbrl {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) { return uniform_draw(rng, lo, hi); }

int pick(std::mt19937_64& rng, int n) { return index_draw(rng, n); }

void spurious_red_blob(cv::Mat& img, std::mt19937_64& rng) {
  const cv::Point centre(pick(rng, img.cols), pick(rng, img.rows));
  const int radius = int(uniform(rng, 3.0, std::max(4.0, img.cols / 10.0)));
  cv::circle(img, centre, radius, palette::kBall, cv::FILLED, cv::LINE_8);
}

void spurious_blue_blob(cv::Mat& img, std::mt19937_64& rng) {
  const int w = int(uniform(rng, 4.0, std::max(5.0, img.cols / 4.0)));
  const int h = int(uniform(rng, 4.0, std::max(5.0, img.rows / 6.0)));
  const cv::Rect r(pick(rng, img.cols) - w / 2, pick(rng, img.rows) - h / 2, w, h);
  cv::rectangle(img, r & cv::Rect(0, 0, img.cols, img.rows), palette::kGoal, cv::FILLED);
}

// A band of background in front of the scene: sky above the horizon, field below.
void occluder(cv::Mat& img, std::mt19937_64& rng) {
  const int w = int(uniform(rng, img.cols / 10.0, 2.0 * img.cols / 5.0));
  const int x = std::clamp(pick(rng, img.cols) - w / 2, 0, img.cols - w);
  const int horizon = img.rows / 2;
  img(cv::Rect(x, 0, w, horizon)).setTo(palette::kSky);
  img(cv::Rect(x, horizon, w, img.rows - horizon)).setTo(palette::kField);
}

void dropped_rows(cv::Mat& img, std::mt19937_64& rng) {
  const int h = int(uniform(rng, img.rows / 10.0, img.rows / 2.0));
  const int y = pick(rng, img.rows - h + 1);
  img.rowRange(y, y + h).setTo(cv::Scalar::all(0));
}

// Gaussian samples (sigma kPixelNoiseSigma, rounded to grey levels), drawn once from a fixed
// seed: drawing 3 W H fresh normals per frame would cost a millisecond.
const std::vector<int>& gaussian_table() {
  static const std::vector<int> table = [] {
    std::mt19937_64 g(0x5eed);
    std::vector<int> t(1 << 16);
    for (int& v : t) v = int(std::lround(normal_draw(g, 0.0, kPixelNoiseSigma)));
    return t;
  }();
  return table;
}

// Each row adds a window of the table starting at a random offset, so rows and frames get
// different noise while the caller's rng alone decides which.
void pixel_noise(cv::Mat& img, std::mt19937_64& rng) {
  const std::vector<int>& table = gaussian_table();
  const int row_bytes = img.cols * img.channels();
  assert(row_bytes < int(table.size()));
  for (int v = 0; v < img.rows; ++v) {
    const int* noise = table.data() + pick(rng, int(table.size()) - row_bytes);
    uchar* p = img.ptr<uchar>(v);
    for (int k = 0; k < row_bytes; ++k) p[k] = cv::saturate_cast<uchar>(p[k] + noise[k]);
  }
}

void shift_centroid(BlobFeatures& b, double width_px, std::mt19937_64& rng) {
  const double dx = uniform(rng, -width_px / 3.0, width_px / 3.0);
  b.centroid_x_px += dx;
  b.min_x_px += dx;
  b.max_x_px += dx;
}

// The ball's size is its equivalent diameter (area scales by s^2), the goal's its mean
// height (area and heights scale by s).
void scale_size(BlobFeatures& b, bool is_ball, std::mt19937_64& rng) {
  const double s = std::exp2(uniform(rng, -1.0, 1.0));  // log-uniform in [0.5, 2]
  b.area_px2 *= is_ball ? s * s : s;
  if (is_ball) return;
  b.left_height_px *= s;
  b.right_height_px *= s;
}

bool disturbed(double p, std::mt19937_64& rng) { return uniform(rng, 0.0, 1.0) < p; }

}  // namespace

void add_image_noise(cv::Mat& bgr, double p, std::mt19937_64& rng) {
  if (p <= 0.0) return;
  if (disturbed(p, rng)) {
    switch (pick(rng, 4)) {
      case 0: spurious_red_blob(bgr, rng); break;
      case 1: spurious_blue_blob(bgr, rng); break;
      case 2: occluder(bgr, rng); break;
      default: dropped_rows(bgr, rng); break;
    }
  }
  pixel_noise(bgr, rng);
}

void perturb_features(ImageFeatures& f, const CameraConfig& camera, double p,
                      std::mt19937_64& rng) {
  if (!disturbed(p, rng)) return;
  const bool on_ball = pick(rng, 2) == 0;
  BlobFeatures& target = on_ball ? f.ball : f.goal;
  switch (pick(rng, 4)) {
    case 0: target.visible = false; break;
    case 1: shift_centroid(target, camera.image_width_px, rng); break;
    case 2: scale_size(target, on_ball, rng); break;
    default: std::swap(f.goal.left_height_px, f.goal.right_height_px); break;
  }
}

}  // namespace vbrl
