// blob_detector.cpp: colour rule, runs and their blobs, blob choice, pixel moments (see the
// header).
#include "common/vision/blob_detector.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <tuple>

#include <opencv2/core/hal/intrin.hpp>

namespace vbrl {
namespace {

// The colour rule for one pixel: 255 when main >= level and main - max(other1, other2) >=
// margin, else 0. The subtraction saturates at 0, which no margin above 0 passes, as the
// vector form below does.
std::uint8_t dominant(std::uint8_t main, std::uint8_t other1, std::uint8_t other2,
                      std::uint8_t level, std::uint8_t margin) {
  const std::uint8_t others = std::max(other1, other2);
  const std::uint8_t excess = main > others ? std::uint8_t(main - others) : std::uint8_t(0);
  return main >= level && excess >= margin ? 255 : 0;
}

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

// Least squares h = a + b u over the columns with keep(i), by the normal equations
//   b = (n S_uh - S_u S_h) / (n S_uu - S_u^2),  a = (S_h - b S_u) / n;
// false when fewer than 4 columns are kept.
template <typename Keep>
bool fit_line(const std::vector<double>& counts, int x0, Keep keep, double& a, double& b) {
  double n = 0, su = 0, sh = 0, suu = 0, suh = 0;
  for (int i = 0; i < int(counts.size()); ++i) {
    if (!keep(i)) continue;
    const double u = x0 + i + 0.5, h = counts[i];
    n += 1;
    su += u;
    sh += h;
    suu += u * u;
    suh += u * h;
  }
  const double det = n * suu - su * su;
  if (n < 4 || det <= 0) return false;
  b = (n * suh - su * sh) / det;
  a = (sh - b * su) / n;
  return true;
}

}  // namespace

std::optional<std::pair<double, double>> fit_column_heights(const std::vector<double>& counts, int x0, double min_x,
                                                            double max_x) {
  double a = 0, b = 0;
  if (!fit_line(counts, x0, [&](int i) { return counts[i] > 0; }, a, b)) return std::nullopt;
  const auto unhidden = [&](int i) {
    const double line = a + b * (x0 + i + 0.5);
    return counts[i] > 0 && counts[i] >= line - std::max(1.5, 0.2 * line);
  };
  double a2 = 0, b2 = 0;
  if (fit_line(counts, x0, unhidden, a2, b2)) {
    a = a2;
    b = b2;
  }
  const double half_strip = 0.5 * kEndStripFraction * (max_x - min_x);
  return std::pair{a + b * (min_x + half_strip), a + b * (max_x - half_strip)};
}

BlobDetector::BlobDetector(const BlobDetectorConfig& config)
    : config_(config),
      rule_can_hold_(config.min_level <= 255 && config.min_margin <= 255),
      min_level_(std::uint8_t(std::clamp(config.min_level, 0, 255))),
      min_margin_(std::uint8_t(std::clamp(config.min_margin, 0, 255))) {}

// Sixteen pixels at a time with OpenCV's portable vector types: the compiler does not
// vectorise the plain loop over interleaved BGR bytes at the x86-64 baseline (SSE2 has no
// byte shuffle). On u8 lanes "-" saturates at 0, like dominant()'s excess; v_signmask packs
// the sixteen 0 / 255 results into sixteen bits.
void BlobDetector::classify_row(const std::uint8_t* bgr, int width) {
  std::fill(red_row_.begin(), red_row_.end(), 0);
  std::fill(blue_row_.begin(), blue_row_.end(), 0);
  std::fill(yellow_row_.begin(), yellow_row_.end(), 0);
  std::uint64_t* red = red_row_.data();
  std::uint64_t* blue = blue_row_.data();
  std::uint64_t* yellow = yellow_row_.data();
  int x = 0;
#if CV_SIMD128
  const cv::v_uint8x16 level = cv::v_setall_u8(min_level_);
  const cv::v_uint8x16 margin = cv::v_setall_u8(min_margin_);
  for (; x + 16 <= width; x += 16) {  // x % 16 == 0: the 16 bits stay in one word
    cv::v_uint8x16 b, g, r;
    cv::v_load_deinterleave(bgr + 3 * x, b, g, r);
    const cv::v_uint8x16 is_red = (r >= level) & ((r - cv::v_max(g, b)) >= margin);
    const cv::v_uint8x16 is_blue = (b >= level) & ((b - cv::v_max(g, r)) >= margin);
    const cv::v_uint8x16 red_green = cv::v_min(r, g);
    const cv::v_uint8x16 is_yellow = (red_green >= level) & ((red_green - b) >= margin);
    red[x / 64] |= std::uint64_t(cv::v_signmask(is_red)) << (x % 64);
    blue[x / 64] |= std::uint64_t(cv::v_signmask(is_blue)) << (x % 64);
    yellow[x / 64] |= std::uint64_t(cv::v_signmask(is_yellow)) << (x % 64);
  }
#endif
  for (; x < width; ++x) {
    const std::uint8_t b = bgr[3 * x], g = bgr[3 * x + 1], r = bgr[3 * x + 2];
    red[x / 64] |= std::uint64_t(dominant(r, g, b, min_level_, min_margin_) & 1) << (x % 64);
    blue[x / 64] |= std::uint64_t(dominant(b, g, r, min_level_, min_margin_) & 1) << (x % 64);
    // Yellow: the weaker of red and green dominates blue (max(b, b) = b).
    yellow[x / 64] |= std::uint64_t(dominant(std::min(r, g), b, b, min_level_, min_margin_) & 1) << (x % 64);
  }
}

void BlobDetector::ColourRuns::clear() {
  runs.clear();
  row_begin.clear();
}

// A word at a time: from the current bit, the lowest set bit of the word (or of its
// complement, inside a run) is where the next run starts (ends); a word all 0 outside a
// run or all 1 inside one takes one step.
void BlobDetector::ColourRuns::append_row(const std::uint64_t* mask, int width, int y) {
  row_begin.push_back(int(runs.size()));
  bool inside = false;
  int start = 0;
  for (int word = 0; word * 64 < width; ++word) {
    for (int bit = 0; bit < 64;) {
      const std::uint64_t rest = (inside ? ~mask[word] : mask[word]) >> bit;
      if (rest == 0) break;
      bit += std::countr_zero(rest);
      if (inside) {
        runs.push_back({y, start, 64 * word + bit});
      } else {
        start = 64 * word + bit;
      }
      inside = !inside;
    }
  }
  if (inside) runs.push_back({y, start, width});
}

// Union-find whose root is always the smallest run index of its set: the blob's first run.
int BlobDetector::ColourRuns::root(int run) {
  while (blob[run] != run) run = blob[run] = blob[blob[run]];
  return run;
}

void BlobDetector::ColourRuns::join(int a, int b) {
  a = root(a);
  b = root(b);
  if (a < b) {
    blob[b] = a;
  } else if (b < a) {
    blob[a] = b;
  }
}

// A run of row y touches a run of row y - 1 when their columns overlap or meet diagonally:
// previous.x_begin <= run.x_end and previous.x_end >= run.x_begin. Both rows are sorted, so
// one sweep over the previous row serves the whole row.
void BlobDetector::ColourRuns::label() {
  const int n = int(runs.size());
  const int rows = int(row_begin.size());
  row_begin.push_back(n);  // the end of the last row
  blob.resize(n);
  for (int k = 0; k < n; ++k) blob[k] = k;
  for (int y = 1; y < rows; ++y) {
    int first = row_begin[y - 1];
    const int previous_end = row_begin[y];
    for (int k = row_begin[y]; k < row_begin[y + 1]; ++k) {
      while (first < previous_end && runs[first].x_end < runs[k].x_begin) ++first;
      for (int j = first; j < previous_end && runs[j].x_begin <= runs[k].x_end; ++j) join(j, k);
    }
  }
  // Roots precede their members, so one forward pass points every run at its root.
  pixels.assign(n, 0);
  for (int k = 0; k < n; ++k) {
    blob[k] = blob[blob[k]];
    pixels[blob[k]] += runs[k].x_end - runs[k].x_begin;
  }
}

BlobFeatures BlobDetector::find_blob(const ColourRuns& colour, Selection selection,
                                     int image_width, int image_height) {
  chosen_.clear();
  int best_count = 0;
  for (int k = 0; k < int(colour.runs.size()); ++k) {
    if (colour.blob[k] != k) continue;  // not a blob's first run
    const int count = colour.pixels[k];
    if (count < config_.min_blob_area_px2) continue;
    if (selection == Selection::kAllLargeEnough) {
      chosen_.push_back(k);
    } else if (count >= best_count) {
      best_count = count;
      chosen_.assign(1, k);
    }
  }
  if (chosen_.empty()) return {};
  return measure(colour, image_width, image_height);
}

// Column and row pixel counts of the chosen runs give everything: area = sum of the column
// counts, centroid_x = sum (x + 0.5) count_x / area (likewise y from the rows), the extent
// from the first and last non-empty column, the end-strip areas from the columns they cover.
// Column counts are the running sum of +1 where a chosen run starts, -1 where one ends.
BlobFeatures BlobDetector::measure(const ColourRuns& colour, int image_width,
                                   int image_height) {
  is_chosen_.assign(colour.runs.size(), 0);
  for (int k : chosen_) is_chosen_[k] = 1;
  column_steps_.assign(image_width + 1, 0);
  row_counts_.assign(image_height, 0);
  int x0 = image_width, x1 = 0, y0 = image_height, y1 = 0;  // the box [x0, x1) x [y0, y1)
  for (int k = 0; k < int(colour.runs.size()); ++k) {
    if (!is_chosen_[colour.blob[k]]) continue;
    const Run& run = colour.runs[k];
    ++column_steps_[run.x_begin];
    --column_steps_[run.x_end];
    row_counts_[run.y] += run.x_end - run.x_begin;
    x0 = std::min(x0, run.x_begin);
    x1 = std::max(x1, run.x_end);
    y0 = std::min(y0, run.y);
    y1 = std::max(y1, run.y + 1);
  }
  column_counts_.assign(x1 - x0, 0.0);
  double area = 0.0, first_x = 0.0, first_y = 0.0;
  for (int i = 0, count = 0; i < x1 - x0; ++i) {
    count += column_steps_[x0 + i];
    const double n = count;
    column_counts_[i] = n;
    area += n;
    first_x += (x0 + i + 0.5) * n;
  }
  for (int y = y0; y < y1; ++y) first_y += (y + 0.5) * row_counts_[y];
  BlobFeatures f;
  if (area < config_.min_blob_area_px2) return f;
  f.visible = true;
  f.area_px2 = area;
  f.centroid_x_px = first_x / area;
  f.centroid_y_px = first_y / area;
  f.min_x_px = x0;
  f.max_x_px = x1;
  const double strip = kEndStripFraction * (f.max_x_px - f.min_x_px);
  f.left_height_px = strip_area(column_counts_, x0, f.min_x_px, f.min_x_px + strip) / strip;
  f.right_height_px = strip_area(column_counts_, x0, f.max_x_px - strip, f.max_x_px) / strip;
  if (config_.fit_heights) {
    if (const auto fitted = fit_column_heights(column_counts_, x0, f.min_x_px, f.max_x_px)) {
      std::tie(f.left_height_px, f.right_height_px) = *fitted;
    }
  }
  return f;
}

ImageFeatures BlobDetector::detect(const cv::Mat& bgr) {
  assert(bgr.type() == CV_8UC3);
  const std::size_t words = (std::size_t(bgr.cols) + 63) / 64;
  red_row_.assign(words, 0);  // all 0 unless classify_row runs
  blue_row_.assign(words, 0);
  yellow_row_.assign(words, 0);
  red_.clear();
  blue_.clear();
  yellow_.clear();
  for (int y = 0; y < bgr.rows; ++y) {
    if (rule_can_hold_) classify_row(bgr.ptr<std::uint8_t>(y), bgr.cols);
    red_.append_row(red_row_.data(), bgr.cols, y);
    blue_.append_row(blue_row_.data(), bgr.cols, y);
    yellow_.append_row(yellow_row_.data(), bgr.cols, y);
  }
  red_.label();
  blue_.label();
  yellow_.label();
  ImageFeatures f;
  f.ball = find_blob(red_, Selection::kLargest, bgr.cols, bgr.rows);
  f.goal = find_blob(blue_, Selection::kAllLargeEnough, bgr.cols, bgr.rows);
  f.robots = find_blob(yellow_, Selection::kAllLargeEnough, bgr.cols, bgr.rows);
  if (config_.count_lines) f.line_band_px2 = line_band_pixels(bgr);
  return f;
}

// The white rule (every channel at least line_min_level) over the rows of field_lines.h's band:
// row j is in it when its centre j + 0.5 lies below the band's top.
double BlobDetector::line_band_pixels(const cv::Mat& bgr) const {
  const double top = bgr.rows * (1.0 - kLineBandFraction);
  const int level = config_.line_min_level;
  long long white = 0;
  for (int j = std::max(0, int(std::ceil(top - 0.5))); j < bgr.rows; ++j) {
    const std::uint8_t* p = bgr.ptr<std::uint8_t>(j);
    for (int i = 0; i < bgr.cols; ++i, p += 3) white += std::min({p[0], p[1], p[2]}) >= level;
  }
  return double(white);
}

}  // namespace vbrl
