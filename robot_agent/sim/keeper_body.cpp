// keeper_body.cpp: the keeper's view, bins, slide and reward (see the header).
#include "robot_agent/sim/keeper_body.h"

#include "common/action_space.h"
#include "common/field.h"
#include "common/scene_projection.h"
#include "robot_agent/sim/geometric_camera.h"
#include "robot_agent/sim/keeper_script.h"

namespace vbrl {

double keeper_slide_fraction(int action) { return keeper_slide_fraction(wheel_command(action)); }

namespace {
BlobFeatures blob_of(const ConvexPolygon& polygon) {
  BlobFeatures b;
  if (polygon.empty()) return b;
  const AreaMoments m = area_moments(polygon);
  b.area_px2 = m.area;
  b.visible = m.area >= kMinBlobAreaPx2;
  if (m.area > 0) b.centroid_x_px = m.centroid().x(), b.centroid_y_px = m.centroid().y();
  return b;
}
}  // namespace

KeeperView keeper_view(const CameraConfig& camera, const SimWorld& world, int keeper_index) {
  const RobotPose& keeper = world.pose_of(keeper_index);
  KeeperView v;
  v.ball = geometric_features(camera, keeper, world.ball_x(), world.ball_y(), world.poses_seen_by(keeper_index)).ball;
  v.shooter = blob_of(project_robot(CameraView(camera, keeper), world.pose_of(0)));
  return v;
}

namespace {
KeeperEyeConfig eye_config(const KeeperBodyConfig& c) {
  return {.near_depth = c.near_depth, .far_depth = c.far_depth, .top_speed = c.top_speed, .start_x = keeper_start_pose().x};
}
}  // namespace

KeeperBody::KeeperBody(const KeeperBodyConfig& config) : config_(config), eye_(eye_config(config), config.layout, config.camera) {}

int KeeperBody::look(const SimWorld& world, int keeper_index) {
  const KeeperView view = keeper_view(config_.camera, world, keeper_index);
  return eye_.look(view.ball, view.shooter);
}

void KeeperBody::command(SimWorld& world, int keeper_index, int action) {
  world.other(keeper_index).slide_speed = eye_.slide(wheel_command(action), field::kPrimitiveSeconds);
}

}  // namespace vbrl
