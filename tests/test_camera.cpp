// test_camera.cpp: the pinhole model and the camera's placement on the robot (camera.h).
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "common/camera.h"

namespace vbrl {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Robot at (100, 50) facing the goal (+y): the camera sits at (100, 58, 5).
const RobotPose kFacingGoal{100.0, 50.0, 90.0};

Eigen::Vector2d pixel_of(const CameraConfig& c, const RobotPose& r, const Eigen::Vector3d& p) {
  const auto px = camera_to_pixel(c, CameraView(c, r).to_camera(p));
  EXPECT_TRUE(px.has_value());
  return px.value_or(Eigen::Vector2d::Zero());
}

TEST(Camera, FocalLengthFromTheVisualAngle) {
  EXPECT_NEAR(focal_length_px(CameraConfig{}), 160.0 / std::tan(18.0 * kDeg), 1e-9);
  EXPECT_NEAR(focal_length_px(CameraConfig{}), 492.43, 0.01);
}

TEST(Camera, CameraSitsAheadOfTheRobotCentreAtItsHeight) {
  const CameraView view(CameraConfig{}, kFacingGoal);
  EXPECT_NEAR((view.centre() - Eigen::Vector3d(100.0, 58.0, 5.0)).norm(), 0.0, 1e-12);
  // The robot's centre is 8 behind the camera and 5 below it: camera frame (0, 5, -8).
  const Eigen::Vector3d c = view.to_camera({100.0, 50.0, 0.0});
  EXPECT_NEAR((c - Eigen::Vector3d(0.0, 5.0, -8.0)).norm(), 0.0, 1e-12);
}

TEST(Camera, PointOnTheAxisLandsOnThePrincipalPoint) {
  const CameraConfig c;
  const Eigen::Vector2d p = pixel_of(c, kFacingGoal, {100.0, 150.0, 5.0});
  EXPECT_NEAR(p.x(), 160.0, 1e-9);
  EXPECT_NEAR(p.y(), 120.0, 1e-9);
}

TEST(Camera, PointAtHalfTheVisualAngleLandsOnTheImageEdge) {
  const CameraConfig c;
  const double d = 100.0;  // ahead of the camera
  // Facing +y, the image's right is +x: 18 deg to the right is x offset d tan(18 deg).
  const double side = d * std::tan(18.0 * kDeg);
  const Eigen::Vector2d right = pixel_of(c, kFacingGoal, {100.0 + side, 58.0 + d, 5.0});
  EXPECT_NEAR(right.x(), 320.0, 1e-9);
  EXPECT_NEAR(right.y(), 120.0, 1e-9);
  const Eigen::Vector2d left = pixel_of(c, kFacingGoal, {100.0 - side, 58.0 + d, 5.0});
  EXPECT_NEAR(left.x(), 0.0, 1e-9);
}

TEST(Camera, PointBelowTheCameraLandsBelowTheCentreRow) {
  const CameraConfig c;
  const Eigen::Vector2d ground = pixel_of(c, kFacingGoal, {100.0, 108.0, 0.0});
  // 5 below the axis at depth 50: v = 120 + f 5 / 50.
  EXPECT_NEAR(ground.y(), 120.0 + focal_length_px(c) * 0.1, 1e-9);
  EXPECT_NEAR(ground.x(), 160.0, 1e-9);
  EXPECT_LT(pixel_of(c, kFacingGoal, {100.0, 108.0, 9.0}).y(), 120.0);
}

TEST(Camera, HeadingTurnsTheView) {
  const CameraConfig c;
  // Facing +x from (50, 100): the camera is at (58, 100, 5); the goal side (+y) is on the left.
  const RobotPose facing_x{50.0, 100.0, 0.0};
  EXPECT_NEAR(pixel_of(c, facing_x, {158.0, 100.0, 5.0}).x(), 160.0, 1e-9);
  EXPECT_LT(pixel_of(c, facing_x, {158.0, 110.0, 5.0}).x(), 160.0);
  EXPECT_GT(pixel_of(c, facing_x, {158.0, 90.0, 5.0}).x(), 160.0);
}

TEST(Camera, PointsBehindOrOnTheNearPlaneAreNotProjected) {
  const CameraConfig c;
  const CameraView view(c, kFacingGoal);
  EXPECT_FALSE(camera_to_pixel(c, view.to_camera({100.0, 40.0, 5.0})).has_value());
  EXPECT_FALSE(camera_to_pixel(c, view.to_camera({100.0, 58.0, 5.0})).has_value());
  EXPECT_FALSE(camera_to_pixel(c, {0.0, 0.0, kNearPlaneDepth}).has_value());
  EXPECT_TRUE(camera_to_pixel(c, {0.0, 0.0, 2.0 * kNearPlaneDepth}).has_value());
}

}  // namespace
}  // namespace vbrl
