// ros2_image.cpp: encodings checked against the image's sizes, then converted by OpenCV.
#include "robot_agent/real/ros2_image.h"

#include <algorithm>
#include <cctype>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace vbrl {
namespace {

struct Encoding {
  const char* name;
  int bytes_per_pixel;
  int cv_type;     // of the wrapped data
  int conversion;  // cv::cvtColor code to BGR, -1: already BGR
  bool even_width;
};

constexpr Encoding kEncodings[] = {
    {"bgr8", 3, CV_8UC3, -1, false},
    {"rgb8", 3, CV_8UC3, cv::COLOR_RGB2BGR, false},
    {"bgra8", 4, CV_8UC4, cv::COLOR_BGRA2BGR, false},
    {"rgba8", 4, CV_8UC4, cv::COLOR_RGBA2BGR, false},
    {"mono8", 1, CV_8UC1, cv::COLOR_GRAY2BGR, false},
    {"yuv422", 2, CV_8UC2, cv::COLOR_YUV2BGR_UYVY, true},
    {"uyvy", 2, CV_8UC2, cv::COLOR_YUV2BGR_UYVY, true},
    {"yuv422_yuy2", 2, CV_8UC2, cv::COLOR_YUV2BGR_YUYV, true},
    {"yuyv", 2, CV_8UC2, cv::COLOR_YUV2BGR_YUYV, true},
};

std::string text(const char* s) { return s ? s : ""; }  // a string field; null when the sample left it unset

const Encoding& encoding_of(const std::string& name) {
  const auto* e = std::find_if(std::begin(kEncodings), std::end(kEncodings), [&](const Encoding& x) { return name == x.name; });
  if (e == std::end(kEncodings)) {
    throw ImageRefused("image encoding \"" + name + "\" is not one vbrl reads (bgr8, rgb8, bgra8, rgba8, mono8, yuv422/uyvy, yuv422_yuy2/yuyv)");
  }
  return *e;
}

void check_sizes(const ros2::Image& image, const Encoding& e) {
  const std::string size = std::to_string(image.width) + "x" + std::to_string(image.height) + " " + e.name;
  if (image.width == 0 || image.height == 0 || image.width > kMaxSidePx || image.height > kMaxSidePx) {
    throw ImageRefused("image " + size + ": each side must be 1.." + std::to_string(kMaxSidePx) + " pixels");
  }
  if (e.even_width && image.width % 2 != 0) throw ImageRefused("image " + size + ": a 4:2:2 image's width must be even");
  const unsigned long long row = 1ULL * image.width * e.bytes_per_pixel;
  if (image.step < row) throw ImageRefused("image " + size + ": step " + std::to_string(image.step) + " bytes is less than a row's " + std::to_string(row));
  const unsigned long long want = 1ULL * image.step * image.height;
  if (image.data._length != want) {
    throw ImageRefused("image " + size + ": " + std::to_string(image.data._length) + " bytes of data, step x height is " + std::to_string(want));
  }
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

// A JPEG opens with SOI (FF D8) and closes with EOI (FF D9); some encoders pad after it.
void check_jpeg_markers(const dds_sequence_uint8& d) {
  const bool opens = d._length >= 4 && d._buffer[0] == 0xFF && d._buffer[1] == 0xD8;
  std::uint32_t end = d._length;
  while (end > 2 && d._buffer[end - 1] == 0x00) --end;
  const bool closes = opens && d._buffer[end - 2] == 0xFF && d._buffer[end - 1] == 0xD9;
  if (!opens) throw ImageRefused("compressed image: " + std::to_string(d._length) + " bytes that do not start as a JPEG (FF D8)");
  if (!closes) throw ImageRefused("compressed image: a JPEG of " + std::to_string(d._length) + " bytes without its end marker (FF D9): truncated");
}

}  // namespace

cv::Mat bgr_from(const ros2::Image& image) {
  const Encoding& e = encoding_of(text(image.encoding));
  check_sizes(image, e);
  const cv::Mat wrapped(int(image.height), int(image.width), e.cv_type, image.data._buffer, image.step);
  cv::Mat bgr;
  if (e.conversion < 0) wrapped.copyTo(bgr);
  else cv::cvtColor(wrapped, bgr, e.conversion);
  return bgr;
}

cv::Mat bgr_from(const ros2::CompressedImage& image) {
  const std::string format = lower(text(image.format));
  const bool jpeg = format.find("jpeg") != std::string::npos || format.find("jpg") != std::string::npos;
  const bool png = format.find("png") != std::string::npos;
  if (!jpeg && !png) throw ImageRefused("compressed image format \"" + text(image.format) + "\" is neither jpeg nor png");
  if (jpeg) check_jpeg_markers(image.data);
  const cv::Mat bytes(1, int(image.data._length), CV_8UC1, image.data._buffer);
  cv::Mat bgr = image.data._length > 0 ? cv::imdecode(bytes, cv::IMREAD_COLOR) : cv::Mat();
  if (bgr.empty()) throw ImageRefused("compressed image: " + std::to_string(image.data._length) + " bytes of " + (jpeg ? "JPEG" : "PNG") + " that do not decode");
  return bgr;
}

}  // namespace vbrl
