// ros2_robot.cpp: the camera, odometry and cmd_vel endpoints and the frame-writing thread.
#include "robot_agent/emulator/ros2_robot.h"

#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <spdlog/spdlog.h>

#include "robot_agent/emulator/ros2_image_encoder.h"

namespace vbrl {
namespace {

constexpr double kMetresPerFieldUnit = 0.01;  // 1 field unit = 1 cm (ros2_robot.h)

std::string default_camera_topic(ImageKind kind) { return kind == ImageKind::kRaw ? "/camera/image_raw" : "/camera/image_raw/compressed"; }

}  // namespace

struct Ros2Robot::Endpoints {
  Endpoints(const Ros2RobotConfig& c, Ros2Robot& robot)
      : participant(c.domain, std::nullopt), odom(participant, ros2::dds_topic(c.odom_topic).c_str(), ros2::command_qos()) {
    const std::string camera = ros2::dds_topic(c.camera_topic), cmd = ros2::dds_topic(c.cmd_vel_topic);
    if (c.kind == ImageKind::kRaw) raw.emplace(participant, camera.c_str(), ros2::sensor_data_qos());
    else compressed.emplace(participant, camera.c_str(), ros2::sensor_data_qos());
    if (c.twist_stamped) stamped.emplace(participant, cmd.c_str(), ros2::command_qos(), [&robot](const ros2::TwistStamped& t) { robot.on_twist(t.twist); });
    else plain.emplace(participant, cmd.c_str(), ros2::command_qos(), [&robot](const ros2::Twist& t) { robot.on_twist(t); });
  }
  dds::Participant participant;
  std::optional<dds::Writer<ros2::Image>> raw;
  std::optional<dds::Writer<ros2::CompressedImage>> compressed;
  std::optional<dds::Reader<ros2::Twist>> plain;  // cmd_vel, as Twist or as TwistStamped
  std::optional<dds::Reader<ros2::TwistStamped>> stamped;
  dds::Writer<ros2::Odometry> odom;
};

Ros2Robot::Ros2Robot(const Ros2RobotConfig& config, Hook on_frame, Hook on_command)
    : config_(config), on_frame_(std::move(on_frame)), on_command_(std::move(on_command)) {
  if (config_.camera_topic.empty()) config_.camera_topic = default_camera_topic(config_.kind);
  check_twist_config(config_.twist);
  try {
    endpoints_ = std::make_unique<Endpoints>(config_, *this);
  } catch (const std::exception& e) {
    throw std::runtime_error("ROS 2 robot (camera " + config_.camera_topic + ", " + config_.cmd_vel_topic + ", " + config_.odom_topic +
                             ", domain " + std::to_string(config_.domain) + "): " + e.what());
  }
  thread_ = std::thread([this] { write_frames(); });
}

Ros2Robot::~Ros2Robot() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  thread_.join();
  endpoints_.reset();  // before the mutex the Twist listener locks
}

void Ros2Robot::publish(std::vector<unsigned char> jpeg, Clock::time_point due) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back({due, std::move(jpeg)});
  }
  wake_.notify_all();
}

void Ros2Robot::write_frames() {
  std::unique_lock lock(mutex_);
  while (!done_) {
    if (queue_.empty()) {
      wake_.wait(lock);
      continue;
    }
    if (Clock::now() < queue_.front().due) {
      wake_.wait_until(lock, queue_.front().due);
      continue;
    }
    // A camera driver that falls behind captures fewer frames; it never sends an old one as
    // new. So of the frames due by now only the newest is written; the rest are superseded.
    const auto now = Clock::now();
    while (queue_.size() > 1 && queue_[1].due <= now) {
      queue_.pop_front();
      ++superseded_;
    }
    Frame frame = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    write_one(frame.jpeg);
    lock.lock();
  }
}

void Ros2Robot::write_one(const std::vector<unsigned char>& jpeg) {
  EncodedImage encoded;
  try {
    if (config_.kind == ImageKind::kCompressed) {
      encode_compressed(jpeg, encoded);
      endpoints_->compressed->write(encoded.compressed);
    } else {
      encode_raw(cv::imdecode(jpeg, cv::IMREAD_COLOR), config_.encoding, encoded);
      endpoints_->raw->write(encoded.image);
    }
  } catch (const std::exception& e) {  // a DDS write that failed (the domain going away), or an odd-width 4:2:2 frame
    spdlog::error("robot_emulator: camera {}: frame not written: {}", config_.camera_topic, e.what());
    return;
  }
  ++sent_;
  if (on_frame_) on_frame_(Clock::now());
}

// Pose in the odom frame: position in metres, heading as a rotation about z (w = cos(h/2),
// z = sin(h/2)); twist in the robot's frame from the wheel command in force (twist_drive.h).
void Ros2Robot::odometry(const RobotPose& pose, WheelCommand in_force) {
  ros2::Odometry o{};
  o.header.stamp = ros2::stamp_now();
  std::string frame = "odom", child = "base_footprint";
  o.header.frame_id = frame.data();
  o.child_frame_id = child.data();
  const double heading_rad = pose.heading_deg * std::numbers::pi / 180.0;
  o.pose.pose.position.x = pose.x * kMetresPerFieldUnit;
  o.pose.pose.position.y = pose.y * kMetresPerFieldUnit;
  o.pose.pose.orientation.z = std::sin(heading_rad / 2);
  o.pose.pose.orientation.w = std::cos(heading_rad / 2);
  o.twist.twist = twist_for(in_force, config_.twist);
  try {
    endpoints_->odom.write(o);
  } catch (const dds::DdsError& e) {
    spdlog::error("robot_emulator: odometry {}: not written: {}", config_.odom_topic, e.what());
  }
}

void Ros2Robot::on_twist(const ros2::Twist& twist) {
  const std::optional<WheelCommand> wheels = wheels_for(twist, config_.twist);
  if (!wheels) {
    ++bad_;
    return;
  }
  const auto now = Clock::now();
  {
    std::lock_guard lock(mutex_);
    in_force_ = {*wheels, now};
  }
  ++twists_;
  if (is_zero(twist)) ++zero_twists_;
  if (on_command_) on_command_(now);
}

MotorReceiver::InForce Ros2Robot::in_force() const {
  std::lock_guard lock(mutex_);
  return in_force_;
}

bool Ros2Robot::has_reader() const {
  return (endpoints_->raw ? endpoints_->raw->matched() : endpoints_->compressed->matched()) > 0;
}

}  // namespace vbrl
