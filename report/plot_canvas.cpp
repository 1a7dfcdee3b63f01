#include "report/plot_canvas.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vbrl::report {

double nice_step(double range, int max_ticks) {
  const double raw = std::max(range, 1e-9) / max_ticks;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double multiple : {1.0, 2.0, 5.0}) {
    if (multiple * decade >= raw) return multiple * decade;
  }
  return 10.0 * decade;
}

std::string format_tick(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

void put_text(cv::Mat& image, const std::string& text, cv::Point anchor, double align_x,
              double scale, const cv::Scalar& colour, int thickness) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, scale, thickness, &baseline);
  const cv::Point origin(anchor.x - static_cast<int>(align_x * size.width),
                         anchor.y + size.height / 2);
  cv::putText(image, text, origin, kFont, scale, colour, thickness, cv::LINE_AA);
}

cv::Scalar series_colour(std::size_t i) {
  // Okabe-Ito: blue, vermillion, bluish green, orange, reddish purple, sky blue, yellow.
  static const cv::Scalar palette[] = {{178, 114, 0},  {0, 94, 213},   {115, 158, 0},
                                       {0, 159, 230},  {167, 121, 204}, {233, 180, 86},
                                       {66, 228, 240}};
  return palette[i % std::size(palette)];
}

}  // namespace vbrl::report
