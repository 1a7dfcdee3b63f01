// ros2_odometry.h: a ROS 2 robot's odometry (nav_msgs/msg/Odometry, real_agent --ros2-odom) as
// poses on a clock, so that the real body can tell the bearing layouts' dead reckoning
// (last_seen_tracker.h) how far the robot moved between two camera frames, measured, in place
// of what its commands should have done. A DDS reader of the topic by its ROS 2 name, on the
// robot's ROS domain, with ROS 2's default (reliable) profile, which a robot's odometry
// publisher matches whatever it publishes with (ros2_topics.h). No ROS is needed.
//
// Matching a frame: each message is kept with the steady-clock time it arrived; a frame takes
// the pose that arrived nearest its own arrival, if within max_skew_s. Odometry comes at the
// robot's own rate (robot_emulator --ros2: with every frame; a TurtleBot: 20-30 Hz), so the
// nearest is at most half an odometry period off. A message whose pose is not finite or whose
// orientation is no rotation (a zero quaternion) is refused, logged and counted.
#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "common/pose.h"
#include "robot_agent/real/ros2_topics.h"

namespace vbrl {

struct Ros2OdometryConfig {
  std::string topic = "/odom";  // the ROS 2 topic name
  int domain = 0;               // the robot's ROS_DOMAIN_ID
  // Field units per metre of the odometry frame: 100 for 1 field unit = 1 cm (robot_emulator
  // --ros2, and a field built to the paper's scale).
  double units_per_m = 100.0;
  double max_skew_s = 0.1;      // odometry further than this in time from a frame does not measure it
};

class Ros2Odometry {
 public:
  using Clock = std::chrono::steady_clock;
  // Joins the domain and subscribes; throws std::runtime_error naming the topic when a DDS call
  // fails or the name is not a ROS 2 topic name.
  explicit Ros2Odometry(const Ros2OdometryConfig& config);
  ~Ros2Odometry();

  // The pose (field units, the odometry frame) that arrived nearest `t`, within max_skew_s;
  // none when no odometry came near then.
  std::optional<RobotPose> pose_at(Clock::time_point t) const;
  long long received() const { return received_; }
  long long refused() const { return refused_; }
  const std::string& name() const { return name_; }

 private:
  struct Reader;
  void heard(const ros2::Odometry& odometry);
  std::optional<RobotPose> pose_of(const ros2::Odometry& odometry) const;

  struct Sample {
    Clock::time_point arrived;
    RobotPose pose;
  };
  static constexpr std::size_t kKept = 64;  // about 2 s of odometry at 30 Hz

  Ros2OdometryConfig config_;
  std::string name_;  // "ros2:<topic> (nav_msgs/msg/Odometry, domain <n>)"
  mutable std::mutex mutex_;  // guards recent_; before the reader whose listener takes it
  std::deque<Sample> recent_;  // newest last
  std::atomic<long long> received_{0}, refused_{0};
  std::unique_ptr<Reader> reader_;
};

}  // namespace vbrl
