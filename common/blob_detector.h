// blob_detector.h: colour segmentation of a BGR camera frame into the ball and goal blob
// features. The real vision pipeline: sim_agent --vision render runs it on rendered frames,
// real_agent on camera frames; the agreement test holds it against geometric_camera.
//
// Colour rule (integer, per pixel with channels B, G, R in 0..255):
//   red  when R >= min_level and R - max(G, B) >= min_margin,
//   blue when B >= min_level and B - max(G, R) >= min_margin.
// It asks for a bright, clearly dominant channel, so grey (no dominant channel), green,
// white, black and dim or washed-out colours are neither; the rendered palette
// (scene_palette.h) passes it with margins 180 and 140. For a real camera, raise min_margin
// under coloured light, lower min_level in a dim room.
//
// Blobs: the 8-connected components of each colour mask (outer contours from
// cv::findContours, filled back and masked so holes stay holes). The ball is the largest red
// blob. The goal is the union of all blue blobs of at least min_blob_area_px2: the ball in
// front of the goal can cut it in two, and both pieces are the goal; smaller blue specks
// are sensor noise. Features (image_features.h) are pixel moments of the chosen pixels,
// each pixel counted at its centre (i + 0.5, j + 0.5) and covering [i, i+1) x [j, j+1).
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "image_features.h"

namespace vbrl {

struct BlobDetectorConfig {
  int min_level = 100;   // dominant channel at least this bright, 0..255
  int min_margin = 60;   // dominant channel above both others by at least this, 0..255
  double min_blob_area_px2 = kMinBlobAreaPx2;  // smaller blobs are ignored, pixels^2
};

class BlobDetector {
 public:
  explicit BlobDetector(const BlobDetectorConfig& config = {});

  ImageFeatures detect(const cv::Mat& bgr);  // bgr: CV_8UC3, any size

 private:
  enum class Selection { kLargest, kAllLargeEnough };

  void classify(const cv::Mat& bgr);
  // mask = 255 where main >= min_level and main - max(other1, other2) >= min_margin.
  void dominant_mask(const cv::Mat& main, const cv::Mat& other1, const cv::Mat& other2,
                     cv::Mat& mask);
  BlobFeatures find_blob(const cv::Mat& mask, Selection selection);
  int blob_pixel_count(const cv::Mat& mask, int contour, const cv::Rect& box);
  // Features of the chosen pixels blob (255), a bounding-box view whose top-left corner is
  // the image pixel origin.
  BlobFeatures measure(const cv::Mat& blob, const cv::Point& origin);

  BlobDetectorConfig config_;
  cv::Mat planes_[3];     // B, G, R
  cv::Mat others_max_;    // scratch planes of the colour rule
  cv::Mat margin_;
  cv::Mat bright_;
  cv::Mat red_mask_;   // 255 where the colour rule says red
  cv::Mat blue_mask_;  // 255 where it says blue
  cv::Mat blob_mask_;  // the chosen blob(s), valid inside their bounding box
  cv::Mat column_reduce_;               // 1 x w, 255 x pixel count per column
  cv::Mat row_reduce_;                  // h x 1, 255 x pixel count per row
  std::vector<double> column_counts_;   // pixel count per column
  std::vector<std::vector<cv::Point>> contours_;
  std::vector<int> chosen_;
};

}  // namespace vbrl
