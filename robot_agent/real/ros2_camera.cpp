// ros2_camera.cpp: the image reader, its waitset and the hand-over of decoded frames.
#include "robot_agent/real/ros2_camera.h"

#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>

#include <optional>

#include "robot_agent/real/ros2_image.h"

namespace vbrl {

ImageKind image_kind(const std::string& choice, const std::string& topic) {
  if (choice == "raw") return ImageKind::kRaw;
  if (choice == "compressed") return ImageKind::kCompressed;
  if (choice != "auto") throw std::invalid_argument("image type \"" + choice + "\": expected raw, compressed or auto");
  const auto slash = topic.rfind('/');
  return topic.substr(slash == std::string::npos ? 0 : slash + 1) == "compressed" ? ImageKind::kCompressed : ImageKind::kRaw;
}

// The domain, one reader of the image type and the waitset that wakes on its samples.
struct Ros2Camera::Readers {
  Readers(const Ros2CameraConfig& c, const std::string& topic)
      : participant(c.domain, std::nullopt), waitset(participant) {
    if (c.kind == ImageKind::kRaw) raw.emplace(participant, topic.c_str(), ros2::sensor_data_qos());
    else compressed.emplace(participant, topic.c_str(), ros2::sensor_data_qos());
    waitset.attach_reader(raw ? raw->get() : compressed->get());
  }
  dds::Participant participant;  // unsecured: a ROS 2 robot's domain is not vbrl's secured one
  std::optional<dds::Reader<ros2::Image>> raw;
  std::optional<dds::Reader<ros2::CompressedImage>> compressed;
  dds::WaitSet waitset;
};

Ros2Camera::Ros2Camera(const Ros2CameraConfig& config) : config_(config) {
  const char* type = config.kind == ImageKind::kRaw ? "sensor_msgs/msg/Image" : "sensor_msgs/msg/CompressedImage";
  name_ = "ros2:" + config.topic + " (" + type + ", domain " + std::to_string(config.domain) + ")";
  try {
    readers_ = std::make_unique<Readers>(config, ros2::dds_topic(config.topic));
  } catch (const std::exception& e) {  // a bad name (std::invalid_argument) or a DDS call (DdsError)
    throw CameraError("camera " + name_ + ": " + e.what());
  }
}

Ros2Camera::~Ros2Camera() = default;

void Ros2Camera::interrupt() {
  interrupted_ = true;
  readers_->waitset.wake();
}

bool Ros2Camera::has_publisher() const {
  return (readers_->raw ? readers_->raw->matched() : readers_->compressed->matched()) > 0;
}

void Ros2Camera::refuse(const std::string& why) {
  const long long n = ++refused_;
  const bool new_reason = why != last_refusal_ && reason_logs_ < kMaxReasonLogs;
  if (new_reason) ++reason_logs_;
  if ((n & (n - 1)) == 0 || new_reason) spdlog::error("camera {}: image refused: {} ({} refused so far; the wheels stop)", name_, why, n);
  last_refusal_ = why;
  if (config_.on_refused) config_.on_refused(why);
}

int Ros2Camera::take(cv::Mat& bgr) {
  int taken = 0;
  const auto decode = [&](const auto& sample) {
    try {
      bgr = bgr_from(sample);
      ++taken;
    } catch (const ImageRefused& e) {
      refuse(e.what());
    }
  };
  if (readers_->raw) readers_->raw->take_each(decode);
  else readers_->compressed->take_each(decode);
  return taken;
}

bool Ros2Camera::next(cv::Mat& bgr, int retries) {
  while (!interrupted_) {
    readers_->waitset.wait(std::chrono::milliseconds(100));
    if (take(bgr) > 0) {
      had_publisher_ = true;
      const CameraMode& m = config_.mode;
      if (m.width_px > 0 && (bgr.cols != m.width_px || bgr.rows != m.height_px)) {
        cv::resize(bgr, bgr, cv::Size(m.width_px, m.height_px), 0, 0, cv::INTER_AREA);
      }
      ++frames_;
      return true;
    }
    const bool publisher = has_publisher();
    had_publisher_ = had_publisher_ || publisher;
    if ((had_publisher_ && !publisher) || retries == 0) return false;
  }
  return false;
}

}  // namespace vbrl
