// ros2_robot.h: robot_emulator --ros2: the emulated robot as a ROS 2 robot's topics, as a
// TurtleBot-style driver stack offers them, with no ROS installed (ros2_topics.h): its camera on
// an image topic (sensor_msgs/msg/Image in a chosen encoding, or CompressedImage JPEG,
// ros2_image_encoder.h) with the sensor-data QoS, its odometry on /odom (nav_msgs/msg/Odometry),
// and its wheels from geometry_msgs/msg/Twist (or TwistStamped) on /cmd_vel (twist_drive.h
// rounds each Twist to a wheel command). Frames are queued with the time they are due to leave (the emulator's latency
// and jitter faults) and written by the robot's own thread, the newest of those due when it
// falls behind; the Twists arrive on Cyclone's. The
// field is taken as 1 field unit = 1 cm (its robot, 16 units across the wheels, is a TurtleBot 3
// Burger's 16 cm): odometry is in metres and radians, REP 103 (x forward, z up).
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/pose.h"
#include "robot_agent/emulator/motor_receiver.h"
#include "robot_agent/real/ros2_camera.h"
#include "robot_agent/real/twist_drive.h"

namespace vbrl {

struct Ros2RobotConfig {
  int domain = 0;                       // its ROS domain id
  ImageKind kind = ImageKind::kRaw;     // Image or CompressedImage
  std::string encoding = "bgr8";        // of an Image (ros2_image_encoder.h's kEmulatorEncodings)
  std::string camera_topic;             // empty: /camera/image_raw, or /camera/image_raw/compressed
  std::string cmd_vel_topic = "/cmd_vel";
  bool twist_stamped = false;           // takes geometry_msgs/msg/TwistStamped on it, not Twist
  std::string odom_topic = "/odom";
  TwistConfig twist;                    // to round Twists to wheel commands
};

class Ros2Robot {
 public:
  using Clock = std::chrono::steady_clock;
  using Hook = std::function<void(Clock::time_point)>;  // on the writing or the receiving thread
  // on_frame hears each frame written, on_command each good Twist arrive (line_latency.h).
  // Throws std::runtime_error naming the topic when a DDS call fails or a name is no ROS 2 name.
  Ros2Robot(const Ros2RobotConfig& config, Hook on_frame = {}, Hook on_command = {});
  ~Ros2Robot();
  Ros2Robot(const Ros2Robot&) = delete;
  Ros2Robot& operator=(const Ros2Robot&) = delete;

  // Queue one camera frame (its JPEG, as the MJPEG stream carries it) to be written at `due`.
  void publish(std::vector<unsigned char> jpeg, Clock::time_point due);
  // The pose now (field units, degrees) and the wheel command in force, as odometry.
  void odometry(const RobotPose& pose, WheelCommand in_force);

  MotorReceiver::InForce in_force() const;  // the last good Twist as a wheel command
  bool has_reader() const;                  // a camera reader is matched
  const std::string& camera_topic() const { return config_.camera_topic; }
  long long frames_sent() const { return sent_; }
  // Frames not written because a newer one was due too when the writer came to them (it fell
  // behind: raw images on a busy machine), as a camera drops frames rather than send them late.
  long long frames_superseded() const { return superseded_; }
  long long twists() const { return twists_; }          // good Twists applied
  long long zero_twists() const { return zero_twists_; }  // ... of which the zero Twist
  long long bad_twists() const { return bad_; }         // a value not finite: ignored

 private:
  struct Endpoints;
  struct Frame {
    Clock::time_point due;
    std::vector<unsigned char> jpeg;
  };
  void write_frames();  // the thread
  void write_one(const std::vector<unsigned char>& jpeg);
  void on_twist(const ros2::Twist& twist);

  Ros2RobotConfig config_;
  Hook on_frame_, on_command_;
  std::unique_ptr<Endpoints> endpoints_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Frame> queue_;
  MotorReceiver::InForce in_force_;
  std::atomic<long long> sent_{0}, superseded_{0}, twists_{0}, zero_twists_{0}, bad_{0};
  bool done_ = false;
  std::thread thread_;  // last: it uses everything above
};

}  // namespace vbrl
