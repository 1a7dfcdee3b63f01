// vision_noise.h: the misdetections behind --noise P (docs/EVALUATION.md section 4, the paper's Table 1
// where about 15% of states were misread). Each frame, with probability P, one disturbance
// corrupts what the vision sees; the caller (sim_robot) compares the resulting state with the
// noise-free one and reports the error ratio. Randomness comes only from the caller's
// std::mt19937_64, so a seeded run is reproducible.
//
// Two forms, one per vision mode, with analogous disturbances:
//   add_image_noise (render mode) draws into the frame before the blob detector sees it:
//     a spurious red blob (a disc, radius 3 px .. W/10), a spurious blue blob (a rectangle,
//     4 px .. W/4 x 4 px .. H/6), an occluder (a vertical band, W/10 .. 2W/5 wide, painted
//     with the background so it hides whatever is behind), or a dropped region (a band of
//     rows, H/10 .. H/2, blacked out as by a lost video packet); plus, whenever P > 0, mild
//     Gaussian pixel noise (sigma kPixelNoiseSigma levels per channel) that the colour rule
//     absorbs (its margin of 60 is 15 sigma).
//   perturb_features (geometric mode) changes the features directly: drop the ball or the
//     goal, shift a centroid (and extent) by up to W/3, scale a size by 0.5 .. 2, or swap the
//     goal's left and right end heights.
// A disturbance that misses the objects (a blob far from them, an occluder beside them, a
// shifted centroid that stays in its third) leaves the state unchanged, so the measured error
// ratio is below P.
#pragma once

#include <random>

#include <opencv2/core.hpp>

#include "common/camera.h"
#include "common/image_features.h"

namespace vbrl {

inline constexpr double kPixelNoiseSigma = 4.0;  // grey levels, per channel

// bgr: CV_8UC3 frame, changed in place; p: per-frame disturbance probability in [0, 1].
void add_image_noise(cv::Mat& bgr, double p, std::mt19937_64& rng);

// features: of a frame from camera; p: per-frame disturbance probability in [0, 1].
void perturb_features(ImageFeatures& features, const CameraConfig& camera, double p,
                      std::mt19937_64& rng);

}  // namespace vbrl
