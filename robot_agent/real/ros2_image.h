// ros2_image.h: a ROS 2 camera's image as the BGR frame the blob detector takes, or the reason
// it is refused. Used by the ROS 2 camera (ros2_camera.h) for every sample it takes.
//
// sensor_msgs/msg/Image, by its `encoding` (ROS 2's sensor_msgs/image_encodings.hpp names),
// 8 bits a channel:
//   bgr8, rgb8, bgra8, rgba8, mono8;
//   yuv422 and uyvy: 4:2:2 as U Y0 V Y1 (2 bytes a pixel, width even);
//   yuv422_yuy2 and yuyv: 4:2:2 as Y0 U Y1 V (2 bytes a pixel, width even).
// The image is refused when its width or height is 0 or above kMaxSidePx, when `step` (bytes a
// row) is less than width x bytes a pixel, when `data` does not hold exactly step x height
// bytes (the message's own rule), or when the encoding is none of the above.
// sensor_msgs/msg/CompressedImage, by its `format`: "jpeg" or "png", or image_transport's
// "<raw encoding>; jpeg compressed <encoding>" (and png alike). Refused when the format names
// neither, when a JPEG does not open with SOI and close with EOI (a truncated frame, which
// libjpeg would decode with grey fill) and when the decoder cannot read it.
#pragma once

#include <opencv2/core.hpp>
#include <stdexcept>

#include "robot_agent/real/ros2_topics.h"

namespace vbrl {

// A sample that is no usable image; what() says what is wrong with it.
struct ImageRefused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline constexpr unsigned kMaxSidePx = 8192;  // wider or taller: refused (no camera vbrl drives is near it)

cv::Mat bgr_from(const ros2::Image& image);            // throws ImageRefused
cv::Mat bgr_from(const ros2::CompressedImage& image);  // throws ImageRefused

}  // namespace vbrl
