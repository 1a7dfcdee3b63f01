// image_features.h: what the vision extracts from one camera frame, in pixels: one blob per
// colour (red ball, blue goal, yellow robots: issue 29's other robots, the keeper among them).
// Produced two ways that must agree: by the colour segmentation of a real or rendered image
// (blob_detector) and analytically from the camera model (geometric_camera); consumed by the
// discretiser and perturbed by vision_noise.
#pragma once

namespace vbrl {

// Smallest blob that counts as seen, pixels^2. Six pixels is a 2 x 3 patch: below that a
// blob is as likely a speckle of sensor noise as an object, and no object on the field is
// ever that small when fully in view (the ball seen across the whole field, 283 away, is
// 2 * 492 * 3 / 283 = 10 px wide, about 80 px^2); only slivers at an image edge are dropped.
inline constexpr double kMinBlobAreaPx2 = 6.0;

// One coloured object as seen in one frame, pixels (0 = left / top image edge).
struct BlobFeatures {
  bool visible = false;    // area_px2 >= kMinBlobAreaPx2
  double area_px2 = 0.0;   // visible (unoccluded, in-image) area
  double centroid_x_px = 0.0;  // area centroid
  double centroid_y_px = 0.0;
  double min_x_px = 0.0;   // horizontal extent of the visible part
  double max_x_px = 0.0;
  // Mean column height of the visible part in the leftmost / rightmost fifth of
  // [min_x_px, max_x_px] (area in that strip / strip width); the goal's orientation cue
  // (the geometric camera leaves the ball's 0).
  double left_height_px = 0.0;
  double right_height_px = 0.0;
};

struct ImageFeatures {
  BlobFeatures ball;
  BlobFeatures goal;
  // The other robots: the union of every yellow piece of at least kMinBlobAreaPx2 (the ball
  // in front of a robot, or one robot in front of another, can cut it in pieces). Its extent
  // is what a state reads (state_layout.h, keeper); no state reads its end heights (the
  // geometric camera leaves them 0).
  BlobFeatures robots;
  // The field's white lines in the image's bottom band (field_lines.h), pixels^2: counted by a
  // detector asked to (BlobDetectorConfig::count_lines), integrated by the geometric camera
  // for layouts with lines; 0 otherwise.
  double line_band_px2 = 0.0;
};

// The fraction of the extent [min_x, max_x] that each end strip of left/right_height covers.
inline constexpr double kEndStripFraction = 0.2;

}  // namespace vbrl
