// ros2_image_encoder.cpp: a frame into the message fields, and the 4:2:2 packing.
#include "robot_agent/emulator/ros2_image_encoder.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace vbrl {
namespace {

std::uint8_t clamp_byte(double v) { return std::uint8_t(std::clamp(std::lround(v), 0L, 255L)); }

// The header every frame gets: now (the system clock, as ROS 2's default time source) in the
// camera's frame.
std_msgs_msg_dds__Header_ header_now(EncodedImage& out) {
  out.frame_id = "camera_optical_frame";
  std_msgs_msg_dds__Header_ h{};
  h.stamp = ros2::stamp_now();
  h.frame_id = out.frame_id.data();
  return h;
}

dds_sequence_uint8 sequence_of(std::vector<std::uint8_t>& data) {
  dds_sequence_uint8 s{};
  s._length = s._maximum = std::uint32_t(data.size());
  s._buffer = data.data();
  s._release = false;
  return s;
}

}  // namespace

std::vector<std::uint8_t> pack_yuv422(const cv::Mat& bgr, bool yuyv) {
  std::vector<std::uint8_t> out(std::size_t(bgr.rows) * bgr.cols * 2);
  std::size_t at = 0;
  for (int y = 0; y < bgr.rows; ++y) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
    for (int x = 0; x + 1 < bgr.cols; x += 2) {
      double luma[2], cb = 0, cr = 0;
      for (int k = 0; k < 2; ++k) {
        const double b = row[x + k][0], g = row[x + k][1], r = row[x + k][2];
        luma[k] = 16 + (65.738 * r + 129.057 * g + 25.064 * b) / 256;
        cb += (128 + (-37.945 * r - 74.494 * g + 112.439 * b) / 256) / 2;
        cr += (128 + (112.439 * r - 94.154 * g - 18.285 * b) / 256) / 2;
      }
      const std::uint8_t y0 = clamp_byte(luma[0]), y1 = clamp_byte(luma[1]), u = clamp_byte(cb), v = clamp_byte(cr);
      const std::uint8_t quad_yuyv[4] = {y0, u, y1, v}, quad_uyvy[4] = {u, y0, v, y1};
      std::copy_n(yuyv ? quad_yuyv : quad_uyvy, 4, out.begin() + std::ptrdiff_t(at));
      at += 4;
    }
  }
  return out;
}

void encode_raw(const cv::Mat& bgr, const std::string& encoding, EncodedImage& out) {
  if (std::find(kEmulatorEncodings.begin(), kEmulatorEncodings.end(), encoding) == kEmulatorEncodings.end()) {
    throw std::invalid_argument("image encoding \"" + encoding + "\": robot_emulator writes bgr8, rgb8, yuv422_yuy2, yuyv, yuv422 or uyvy");
  }
  const bool yuv = encoding != "bgr8" && encoding != "rgb8";
  if (yuv && bgr.cols % 2 != 0) throw std::invalid_argument("image encoding " + encoding + ": a 4:2:2 image needs an even width, not " + std::to_string(bgr.cols));
  if (yuv) {
    out.data = pack_yuv422(bgr, encoding == "yuv422_yuy2" || encoding == "yuyv");
  } else {
    cv::Mat packed;
    if (encoding == "rgb8") cv::cvtColor(bgr, packed, cv::COLOR_BGR2RGB);
    else packed = bgr.isContinuous() ? bgr : bgr.clone();
    out.data.assign(packed.datastart, packed.dataend);
  }
  out.encoding = encoding;
  out.image = {};
  out.image.header = header_now(out);
  out.image.height = std::uint32_t(bgr.rows);
  out.image.width = std::uint32_t(bgr.cols);
  out.image.encoding = out.encoding.data();
  out.image.step = std::uint32_t(bgr.cols * (yuv ? 2 : 3));
  out.image.data = sequence_of(out.data);
}

void encode_compressed(const std::vector<unsigned char>& jpeg, EncodedImage& out) {
  out.data.assign(jpeg.begin(), jpeg.end());
  out.encoding = "jpeg";
  out.compressed = {};
  out.compressed.header = header_now(out);
  out.compressed.format = out.encoding.data();
  out.compressed.data = sequence_of(out.data);
}

}  // namespace vbrl
