// colour_calibration.h: the blob detector's colour thresholds (blob_detector.h: a pixel is red
// when R >= min_level and R - max(G, B) >= min_margin, blue likewise) chosen from a camera's
// own frames with the ball and the goal in view. Every candidate pair (level, margin) on a grid
// is tried on every frame; a pair passes when the ball and the goal are both found in every
// frame (or the largest share any pair reaches). The level with the widest band of passing
// margins is taken, and the margin at the band's middle: as far as the frames allow from
// losing the objects (margin too high) and from taking in the background (too low).
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "common/vision/blob_detector.h"

namespace vbrl {

struct Calibration {
  BlobDetectorConfig detector;    // the chosen thresholds
  double found_share = 0;         // share of frames with ball and goal at them, 0..1
  int margin_low = 0, margin_high = 0;  // the band of passing margins at the chosen level
  int frames = 0;
};

// nullopt-like: found_share 0 when no pair finds both objects in any frame.
Calibration calibrate_colours(const std::vector<cv::Mat>& frames_bgr);

}  // namespace vbrl
