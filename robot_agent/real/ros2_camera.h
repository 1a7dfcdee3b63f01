// ros2_camera.h: a ROS 2 robot's camera as a frame source (frame_source.h): a DDS reader of its
// sensor_msgs/msg/Image or CompressedImage topic, by the topic's ROS 2 name, on the robot's ROS
// domain, with the sensor-data QoS (ros2_topics.h). No ROS is needed: the topic and type names
// are rmw_cyclonedds' (docs/PROTOCOL.md "ROS 2 topics"). Each sample is turned into a BGR frame
// (ros2_image.h); one that is no usable image is refused: logged with the reason, counted and
// reported to on_refused (the body stops the wheels), never delivered. Used by real_agent
// (--ros2-camera) through real_body.h.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "robot_agent/real/frame_source.h"
#include "robot_agent/real/ros2_topics.h"

namespace vbrl {

enum class ImageKind { kRaw, kCompressed };  // sensor_msgs/msg/Image or sensor_msgs/msg/CompressedImage

// "raw" or "compressed"; "auto": compressed when the name's last token is "compressed", as
// image_transport names it (/camera/image_raw/compressed). Throws std::invalid_argument.
ImageKind image_kind(const std::string& choice, const std::string& topic);

struct Ros2CameraConfig {
  std::string topic = "/camera/image_raw";  // the ROS 2 topic name
  ImageKind kind = ImageKind::kRaw;
  int domain = 0;                           // the robot's ROS_DOMAIN_ID
  CameraMode mode;                          // frames scaled to this size (0: as they come)
  std::function<void(const std::string&)> on_refused;  // on the grabber's thread, with the reason
};

class Ros2Camera final : public FrameSource {
 public:
  // Joins the domain and subscribes; throws CameraError naming the topic when a DDS call fails
  // or the name is not a ROS 2 topic name.
  explicit Ros2Camera(const Ros2CameraConfig& config);
  ~Ros2Camera() override;

  // The newest image after the last one. False as soon as the topic has lost its publisher (a
  // camera node that left: the grabber then waits for it to come back, frame_grabber.h), and with
  // retries 0 (the grabber probing for it) after 0.1 s without an image; more retries change
  // nothing, since a DDS reader has nothing to read again. Before the first publisher appears,
  // and while one is matched but silent (a stalled camera, which the grabber's clock notices), it
  // waits. Refused samples are not frames.
  bool next(cv::Mat& bgr, int retries = 30) override;
  bool reopen() override { return true; }  // the reader stays: a publisher that returns is matched again
  void interrupt() override;

  const std::string& name() const override { return name_; }
  long long frames() const override { return frames_; }
  long long refused() const override { return refused_; }

 private:
  struct Readers;
  int take(cv::Mat& bgr);  // frames taken into bgr (the newest last); refused ones reported
  void refuse(const std::string& why);
  bool has_publisher() const;

  Ros2CameraConfig config_;
  std::string name_;   // "ros2:<topic> (<type>, domain <n>)"
  std::unique_ptr<Readers> readers_;
  bool had_publisher_ = false;
  std::atomic<bool> interrupted_{false};
  std::atomic<long long> frames_{0}, refused_{0};
  // The log of refusals: the 1st, 2nd, 4th, ... and, for at most kMaxReasonLogs, the first of
  // each new reason (so a second fault is named however many of the first came before).
  static constexpr int kMaxReasonLogs = 64;
  std::string last_refusal_;
  int reason_logs_ = 0;
};

}  // namespace vbrl
