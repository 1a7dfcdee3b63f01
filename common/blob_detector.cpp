// blob_detector.cpp: colour rule, blob choice, pixel moments (see the header).
#include "blob_detector.h"

#include <algorithm>
#include <cassert>

#include <opencv2/imgproc.hpp>

namespace vbrl {
namespace {

// Length of [x, x + 1) n [a, b].
double overlap(double x, double a, double b) {
  return std::max(0.0, std::min(x + 1.0, b) - std::max(x, a));
}

// Area (pixels^2) of the blob in the strip [a, b] of image columns, each column counted with
// the fraction of its width inside the strip; x0 is the image column of sums[0].
double strip_area(const std::vector<double>& sums, int x0, double a, double b) {
  double area = 0.0;
  for (int i = std::max(0, int(a) - x0); i < int(sums.size()) && x0 + i < b; ++i) {
    area += sums[i] * overlap(x0 + i, a, b);
  }
  return area;
}

}  // namespace

BlobDetector::BlobDetector(const BlobDetectorConfig& config) : config_(config) {}

// The rule on whole planes with OpenCV's vectorised primitives (a per-pixel loop over the
// interleaved BGR bytes does not vectorise and costs four times as much). Subtraction
// saturates at 0, which is below any margin, so R - max(G, B) >= margin is exact.
void BlobDetector::dominant_mask(const cv::Mat& main, const cv::Mat& other1,
                                 const cv::Mat& other2, cv::Mat& mask) {
  cv::max(other1, other2, others_max_);
  cv::subtract(main, others_max_, margin_);
  cv::compare(margin_, config_.min_margin, mask, cv::CMP_GE);
  cv::compare(main, config_.min_level, bright_, cv::CMP_GE);
  cv::bitwise_and(mask, bright_, mask);
}

void BlobDetector::classify(const cv::Mat& bgr) {
  cv::split(bgr, planes_);
  dominant_mask(planes_[2], planes_[1], planes_[0], red_mask_);
  dominant_mask(planes_[0], planes_[1], planes_[2], blue_mask_);
}

// Pixels of one component: its outer contour filled, masked by the colour (holes stay out).
int BlobDetector::blob_pixel_count(const cv::Mat& mask, int contour, const cv::Rect& box) {
  blob_mask_(box).setTo(0);
  cv::drawContours(blob_mask_, contours_, contour, 255, cv::FILLED);
  cv::Mat blob = blob_mask_(box);
  cv::bitwise_and(blob, mask(box), blob);
  return cv::countNonZero(blob);
}

BlobFeatures BlobDetector::find_blob(const cv::Mat& mask, Selection selection) {
  cv::findContours(mask, contours_, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  blob_mask_.create(mask.size(), CV_8UC1);
  chosen_.clear();
  int best_count = 0;
  cv::Rect box;
  for (int k = 0; k < int(contours_.size()); ++k) {
    const cv::Rect r = cv::boundingRect(contours_[k]);
    if (r.area() < config_.min_blob_area_px2) continue;
    const int count = blob_pixel_count(mask, k, r);
    if (count < config_.min_blob_area_px2) continue;
    if (selection == Selection::kAllLargeEnough) {
      chosen_.push_back(k);
      box = chosen_.size() == 1 ? r : (box | r);
    } else if (count > best_count) {
      best_count = count;
      chosen_.assign(1, k);
      box = r;
    }
  }
  if (chosen_.empty()) return {};
  blob_mask_(box).setTo(0);
  for (int k : chosen_) cv::drawContours(blob_mask_, contours_, k, 255, cv::FILLED);
  cv::Mat blob = blob_mask_(box);
  cv::bitwise_and(blob, mask(box), blob);
  return measure(blob, box.tl());
}

// Column and row pixel counts of the blob give everything: area = sum of the column counts,
// centroid_x = sum (x + 0.5) count_x / area (likewise y from the rows), the extent from the
// first and last non-empty column, the end-strip areas from the columns they cover.
BlobFeatures BlobDetector::measure(const cv::Mat& blob, const cv::Point& origin) {
  cv::reduce(blob, column_reduce_, 0, cv::REDUCE_SUM, CV_32S);
  cv::reduce(blob, row_reduce_, 1, cv::REDUCE_SUM, CV_32S);
  column_counts_.assign(blob.cols, 0.0);
  double area = 0.0, first_x = 0.0, first_y = 0.0;
  int first_column = blob.cols, last_column = -1;
  for (int i = 0; i < blob.cols; ++i) {
    const double n = column_reduce_.at<int>(0, i) / 255.0;
    column_counts_[i] = n;
    area += n;
    first_x += (origin.x + i + 0.5) * n;
    if (n > 0.0) {
      first_column = std::min(first_column, i);
      last_column = i;
    }
  }
  for (int j = 0; j < blob.rows; ++j) {
    first_y += (origin.y + j + 0.5) * row_reduce_.at<int>(j, 0) / 255.0;
  }
  BlobFeatures f;
  if (area < config_.min_blob_area_px2) return f;
  f.visible = true;
  f.area_px2 = area;
  f.centroid_x_px = first_x / area;
  f.centroid_y_px = first_y / area;
  f.min_x_px = origin.x + first_column;
  f.max_x_px = origin.x + last_column + 1;
  const double strip = kEndStripFraction * (f.max_x_px - f.min_x_px);
  f.left_height_px = strip_area(column_counts_, origin.x, f.min_x_px, f.min_x_px + strip) / strip;
  f.right_height_px = strip_area(column_counts_, origin.x, f.max_x_px - strip, f.max_x_px) / strip;
  return f;
}

ImageFeatures BlobDetector::detect(const cv::Mat& bgr) {
  assert(bgr.type() == CV_8UC3);
  classify(bgr);
  ImageFeatures f;
  f.ball = find_blob(red_mask_, Selection::kLargest);
  f.goal = find_blob(blue_mask_, Selection::kAllLargeEnough);
  return f;
}

}  // namespace vbrl
