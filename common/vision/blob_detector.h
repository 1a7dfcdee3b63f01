// blob_detector.h: colour segmentation of a BGR camera frame into the ball and goal blob
// features. The real vision pipeline: sim_agent --vision render runs it on rendered frames,
// real_agent on camera frames; the agreement test holds it against geometric_camera.
//
// Colour rule (integer, per pixel with channels B, G, R in 0..255):
//   red  when R >= min_level and R - max(G, B) >= min_margin,
//   blue when B >= min_level and B - max(G, R) >= min_margin,
//   yellow when min(R, G) >= min_level and min(R, G) - B >= min_margin (the other robots).
// It asks for a bright, clearly dominant channel, so grey (no dominant channel), green,
// white, black and dim or washed-out colours are neither; the rendered palette
// (scene_palette.h) passes it with margins 180 and 140. For a real camera, raise min_margin
// under coloured light, lower min_level in a dim room.
//
// Lines (with count_lines): the pixels of the image's bottom band (field_lines.h) whose every
// channel is at least line_min_level, the field's white lines, counted one by one.
//
// Blobs: the 8-connected components of each colour mask; holes stay holes. The ball is the
// largest red blob (of equal ones, the one whose first pixel comes last in row-major order).
// The goal is the union of all blue blobs of at least min_blob_area_px2: the ball in
// front of the goal can cut it in two, and both pieces are the goal; smaller blue specks
// are sensor noise. The robots are likewise the union of all yellow blobs that large (the
// ball in front of the keeper cuts it in pieces too). Features (image_features.h) are pixel moments of the chosen pixels,
// each pixel counted at its centre (i + 0.5, j + 0.5) and covering [i, i+1) x [j, j+1).
//
// How, in one pass over the frame and one thread: each row is classified into two bit
// masks (16 pixels at a time), the masks become runs of consecutive set pixels (64 pixels
// per step), runs touching across adjacent rows (8-connectivity: columns overlap or meet
// diagonally) are joined by union-find, and the moments come from the runs of the chosen
// blobs. No full-size mask or label image is stored.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "common/field_lines.h"
#include "common/image_features.h"

namespace vbrl {

struct BlobDetectorConfig {
  int min_level = 100;   // dominant channel at least this bright, 0..255
  int min_margin = 60;   // dominant channel above both others by at least this, 0..255
  double min_blob_area_px2 = kMinBlobAreaPx2;  // smaller blobs are ignored, pixels^2
  // Count the field's white lines in the image's bottom band (ImageFeatures::line_band_px2;
  // field_lines.h): for layouts with lines. White: every channel at least line_min_level.
  bool count_lines = false;
  int line_min_level = kLineMinLevel;
  // The end heights (left/right_height_px) from a straight line fitted to every column's
  // height instead of each end strip's own mean (fit_column_heights, below): for a camera
  // whose blur and compression make a far goal's few-pixel columns flicker (real_agent
  // --fit-heights). Off, the detector is the geometric camera's twin (the agreement test).
  bool fit_heights = false;
};

// The mean heights of a blob's end strips (kEndStripFraction of the extent each) read off a
// straight line h(u) = a + b u fitted by least squares to the column heights `counts` (column
// x0 + i has counts[i] pixels, its centre at u = x0 + i + 0.5), evaluated at each strip's
// middle. A planar face's image height is affine in the column, so on a clean frame this is the
// strips' own mean; under noise every column speaks, not a fifth at each end. Columns the ball
// hides part of would pull the line down, so a second fit leaves out those more than
// max(1.5 px, 20%) below the first. Fewer than 4 columns: nullopt (the strips' means stand).
std::optional<std::pair<double, double>> fit_column_heights(const std::vector<double>& counts, int x0, double min_x,
                                                            double max_x);

class BlobDetector {
 public:
  explicit BlobDetector(const BlobDetectorConfig& config = {});

  ImageFeatures detect(const cv::Mat& bgr);  // bgr: CV_8UC3, any size

 private:
  enum class Selection { kLargest, kAllLargeEnough };

  struct Run {
    int y, x_begin, x_end;  // pixels [x_begin, x_end) of row y
  };

  // The runs of one colour mask in row-major order, and their blobs.
  struct ColourRuns {
    std::vector<Run> runs;
    std::vector<int> row_begin;  // runs of row y: [row_begin[y], row_begin[y + 1])
    std::vector<int> blob;       // per run: the index of its blob's first run
    std::vector<int> pixels;     // per run that starts a blob: the blob's pixel count

    void clear();
    // Appends the runs of row y's mask (bit x % 64 of mask[x / 64]: pixel x; 0 past width).
    void append_row(const std::uint64_t* mask, int width, int y);
    // Joins touching runs of adjacent rows into blobs: fills blob and pixels.
    void label();

   private:
    int root(int run);
    void join(int a, int b);
  };

  // The colour rule on one row of interleaved BGR pixels, into red_row_, blue_row_ and yellow_row_.
  void classify_row(const std::uint8_t* bgr, int width);
  double line_band_pixels(const cv::Mat& bgr) const;  // pixels passing the white rule in the band
  BlobFeatures find_blob(const ColourRuns& colour, Selection selection, int image_width,
                         int image_height);
  // Features of the pixels of the blobs chosen_.
  BlobFeatures measure(const ColourRuns& colour, int image_width, int image_height);

  BlobDetectorConfig config_;
  bool rule_can_hold_;        // min_level and min_margin both <= 255
  std::uint8_t min_level_;    // the config's, clamped to 0..255
  std::uint8_t min_margin_;
  std::vector<std::uint64_t> red_row_;   // bit x % 64 of word x / 64: pixel x is red
  std::vector<std::uint64_t> blue_row_;  // likewise blue; bits past the row width are 0
  std::vector<std::uint64_t> yellow_row_;  // likewise yellow
  ColourRuns red_, blue_, yellow_;
  std::vector<int> chosen_;             // first runs of the chosen blob(s)
  std::vector<char> is_chosen_;         // per run, for the first run of a chosen blob
  std::vector<int> column_steps_;       // per image column: chosen runs starting - ending
  std::vector<double> column_counts_;   // pixel count per column of the chosen pixels' box
  std::vector<int> row_counts_;         // pixel count per image row of the chosen pixels
};

}  // namespace vbrl
