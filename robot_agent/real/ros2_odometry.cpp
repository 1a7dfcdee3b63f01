// ros2_odometry.cpp: the odometry reader, Odometry -> field pose, and the nearest pose to a time.
#include "robot_agent/real/ros2_odometry.h"

#include <spdlog/spdlog.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vbrl {

struct Ros2Odometry::Reader {
  Reader(const Ros2OdometryConfig& c, Ros2Odometry& odometry)
      : participant(c.domain, std::nullopt),
        reader(participant, ros2::dds_topic(c.topic).c_str(), ros2::command_qos(), [&odometry](const ros2::Odometry& o) { odometry.heard(o); }) {}
  dds::Participant participant;  // unsecured: a ROS 2 robot's domain is not vbrl's secured one
  dds::Reader<ros2::Odometry> reader;
};

Ros2Odometry::Ros2Odometry(const Ros2OdometryConfig& config)
    : config_(config), name_("ros2:" + config.topic + " (nav_msgs/msg/Odometry, domain " + std::to_string(config.domain) + ")") {
  try {
    reader_ = std::make_unique<Reader>(config_, *this);
  } catch (const std::exception& e) {  // a bad name (std::invalid_argument) or a DDS call (DdsError)
    throw std::runtime_error("odometry " + name_ + ": " + e.what());
  }
}

Ros2Odometry::~Ros2Odometry() { reader_.reset(); }  // no listener runs once the reader is gone

// Position in metres -> field units; heading from the orientation's yaw, the rotation about z
// of a unit quaternion q: yaw = atan2(2 (w z + x y), 1 - 2 (y^2 + z^2)) (normalised first).
std::optional<RobotPose> Ros2Odometry::pose_of(const ros2::Odometry& o) const {
  const auto& p = o.pose.pose.position;
  const auto& q = o.pose.pose.orientation;
  const double norm = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(norm) || norm < 1e-6) return std::nullopt;
  const double x = q.x / norm, y = q.y / norm, z = q.z / norm, w = q.w / norm;
  const double yaw_rad = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return RobotPose{p.x * config_.units_per_m, p.y * config_.units_per_m, yaw_rad * 180.0 / std::numbers::pi};
}

void Ros2Odometry::heard(const ros2::Odometry& odometry) {
  const auto now = Clock::now();
  const std::optional<RobotPose> pose = pose_of(odometry);
  if (!pose) {
    const long long n = ++refused_;
    if ((n & (n - 1)) == 0) spdlog::error("odometry {}: message refused: its pose is not finite or its orientation is no rotation ({} so far)", name_, n);
    return;
  }
  ++received_;
  std::lock_guard lock(mutex_);
  recent_.push_back({now, *pose});
  if (recent_.size() > kKept) recent_.pop_front();
}

std::optional<RobotPose> Ros2Odometry::pose_at(Clock::time_point t) const {
  std::lock_guard lock(mutex_);
  const Sample* nearest = nullptr;
  Clock::duration best = Clock::duration::max();
  for (const Sample& s : recent_) {
    const Clock::duration skew = s.arrived > t ? s.arrived - t : t - s.arrived;
    if (skew < best) best = skew, nearest = &s;
  }
  if (!nearest || best > std::chrono::duration<double>(config_.max_skew_s)) return std::nullopt;
  return nearest->pose;
}

}  // namespace vbrl
