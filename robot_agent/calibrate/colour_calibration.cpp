// colour_calibration.cpp: the grid search of colour_calibration.h.
#include "robot_agent/calibrate/colour_calibration.h"

namespace vbrl {
namespace {

constexpr int kLevels[] = {40, 60, 80, 100, 120, 140, 160, 180};  // 0..255
constexpr int kMarginStep = 10, kMarginMax = 200;                 // 0..255

// Share of frames in which both the ball and the goal are found at (level, margin).
double found_share(const std::vector<cv::Mat>& frames, int level, int margin) {
  BlobDetector detector({level, margin});
  int found = 0;
  for (const cv::Mat& f : frames) {
    const ImageFeatures seen = detector.detect(f);
    found += seen.ball.visible && seen.goal.visible;
  }
  return frames.empty() ? 0.0 : double(found) / double(frames.size());
}

}  // namespace

Calibration calibrate_colours(const std::vector<cv::Mat>& frames) {
  // share[level][margin index]
  std::vector<std::vector<double>> share;
  double best = 0;
  for (int level : kLevels) {
    share.emplace_back();
    for (int m = kMarginStep; m <= kMarginMax; m += kMarginStep) {
      share.back().push_back(found_share(frames, level, m));
      best = std::max(best, share.back().back());
    }
  }
  Calibration c;
  c.frames = int(frames.size());
  c.found_share = best;
  if (best == 0) return c;
  int widest = -1;
  for (std::size_t l = 0; l < share.size(); ++l) {
    for (std::size_t lo = 0; lo < share[l].size();) {  // each run of passing margins
      if (share[l][lo] < best) {
        ++lo;
        continue;
      }
      std::size_t hi = lo;
      while (hi + 1 < share[l].size() && share[l][hi + 1] >= best) ++hi;
      if (int(hi - lo) > widest) {
        widest = int(hi - lo);
        c.margin_low = int(lo + 1) * kMarginStep;
        c.margin_high = int(hi + 1) * kMarginStep;
        c.detector.min_level = kLevels[l];
        c.detector.min_margin = (c.margin_low + c.margin_high) / 2;
      }
      lo = hi + 1;
    }
  }
  return c;
}

}  // namespace vbrl
