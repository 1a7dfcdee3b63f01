// plot_canvas.h: small OpenCV drawing helpers shared by the report tools (plot_series,
// draw_paths): tick spacing, tick labels, anchored text and a colour-blind-safe palette.
// Colours are BGR, as OpenCV wants them.
#pragma once

#include <opencv2/core.hpp>

#include <string>

namespace vbrl::report {

inline const cv::Scalar kBlack(0, 0, 0);
inline const cv::Scalar kWhite(255, 255, 255);
inline const cv::Scalar kGrid(225, 225, 225);
inline constexpr int kFont = 0;  // cv::FONT_HERSHEY_SIMPLEX

// A tick spacing of 1, 2 or 5 times a power of ten giving at most max_ticks intervals.
double nice_step(double range, int max_ticks);

// value with `decimals` digits after the point.
std::string format_tick(double value, int decimals);

// Draws text with its vertical centre at anchor.y; align_x = 0 puts its left end at anchor.x,
// 0.5 centres it, 1 puts its right end there.
void put_text(cv::Mat& image, const std::string& text, cv::Point anchor, double align_x,
              double scale = 0.45, const cv::Scalar& colour = kBlack, int thickness = 1);

// The i-th colour of the Okabe-Ito palette (cycles after 7).
cv::Scalar series_colour(std::size_t i);

}  // namespace vbrl::report
