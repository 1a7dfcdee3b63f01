// ros2_image_encoder.h: robot_emulator's camera frame as a ROS 2 camera driver publishes it: a
// sensor_msgs/msg/Image in one of the encodings ROS 2 cameras use (bgr8, rgb8, and 4:2:2 YUV as
// yuv422_yuy2 / yuyv or yuv422 / uyvy) or a sensor_msgs/msg/CompressedImage (format "jpeg", the
// bytes the MJPEG stream would carry). The raw image is the JPEG decoded, so both types show the
// same picture, compression included, as the MJPEG path's. Used by ros2_robot.h.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "robot_agent/real/ros2_topics.h"

namespace vbrl {

// The encodings robot_emulator can publish a raw image in.
inline const std::vector<std::string> kEmulatorEncodings = {"bgr8", "rgb8", "yuv422_yuy2", "yuyv", "yuv422", "uyvy"};

// One message and the storage its pointers point into (keep it alive while the message is written).
struct EncodedImage {
  std::string encoding, frame_id;
  std::vector<std::uint8_t> data;
  ros2::Image image{};
  ros2::CompressedImage compressed{};
};

// bgr (CV_8UC3) as an Image in `encoding` (one of kEmulatorEncodings; a 4:2:2 one needs an even
// width); throws std::invalid_argument naming an encoding it does not write.
void encode_raw(const cv::Mat& bgr, const std::string& encoding, EncodedImage& out);
void encode_compressed(const std::vector<unsigned char>& jpeg, EncodedImage& out);  // format "jpeg"

// BGR to 4:2:2 Y'CbCr, BT.601 studio range, as cameras put out and as OpenCV's
// COLOR_YUV2BGR_YUYV / _UYVY read back: Y = 16 + (65.738 R + 129.057 G + 25.064 B) / 256,
// Cb = 128 + (-37.945 R - 74.494 G + 112.439 B) / 256, Cr = 128 + (112.439 R - 94.154 G - 18.285 B) / 256,
// each pixel pair sharing the mean of its two Cb and its two Cr. yuyv: Y0 Cb Y1 Cr; else Cb Y0 Cr Y1.
std::vector<std::uint8_t> pack_yuv422(const cv::Mat& bgr, bool yuyv);

}  // namespace vbrl
