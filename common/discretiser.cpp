// discretiser.cpp: thresholds on the image features (derivations in discretiser.h).
#include "common/discretiser.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/field.h"
#include "common/field_lines.h"

namespace vbrl {
namespace {

// 0 Near, 1 Medium, 2 Far (ImageSize's order, discretiser.h).
int size_class(double measure, double near_above, double far_below) {
  if (measure > near_above) return int(ImageSize::kNear);
  if (measure < far_below) return int(ImageSize::kFar);
  return int(ImageSize::kMedium);
}

// Distance from (x, y) along the unit direction (dx, dy) to the edge of the field [0, S]^2,
// field units (0 when the point is outside).
double to_edge(double x, double y, double dx, double dy) {
  const auto axis = [](double p, double d) {
    if (std::abs(d) < 1e-12) return std::numeric_limits<double>::infinity();
    return ((d > 0.0 ? field::kSide : 0.0) - p) / d;
  };
  return std::max(0.0, std::min(axis(x, dx), axis(y, dy)));
}

constexpr int kTouching = 3;                  // BinnedState::ball_size T
constexpr int kStrongLeft = 3, kStrongRight = 4;  // BinnedState::goal_orient Lo+, Ro+

}  // namespace

Discretiser::Discretiser(const DiscretiserConfig& config, const CameraConfig& camera)
    : config_(config),
      width_px_(camera.image_width_px),
      height_px_(camera.image_height_px),
      tracker_(camera, config.odometry, config.layout.gate, PushConfig{.enabled = config.layout.push}, config.layout.wary) {
  if (config.layout.goalie) keeper_eye_.emplace(config.keeper_eye, config.layout.keeper_layout(), camera);
}

void Discretiser::reset() {
  ball_last_side_ = LostSide::kLeft;
  goal_last_side_ = LostSide::kLeft;
  ball_last_size_ = goal_last_size_ = -1;
  goal_last_orient_ = 0;
  tracker_.reset();
  ball_in_view_last_ = goal_in_view_last_ = false;
  reported_ = waiting_ = -1;
  if (keeper_eye_) keeper_eye_->reset();
}

// The first frame's state is reported at once; a new one once the next frame agrees.
int Discretiser::settled(int seen) {
  if (reported_ < 0 || seen == reported_ || seen == waiting_) {
    reported_ = seen;
    waiting_ = -1;
  } else {
    waiting_ = seen;
  }
  return reported_;
}

// The bin of the centroid among `bins` equal slices of the width; the centre bin is closed
// on both sides (boundaries left of the centre count as right of them, those right of it as
// left), so thirds read L when x < W/3, R when x > 2W/3.
int Discretiser::position(const BlobFeatures& blob, int bins) const {
  int pos = 0;
  for (int k = 1; k < bins; ++k) {
    const double boundary_px = k * width_px_ / bins;
    const bool left_of_centre = 2 * k < bins;
    pos += left_of_centre ? blob.centroid_x_px >= boundary_px : blob.centroid_x_px > boundary_px;
  }
  return pos;
}

int Discretiser::ball_size(const BlobFeatures& ball, bool touching) const {
  const double diameter_px = 2.0 * std::sqrt(ball.area_px2 / std::numbers::pi);
  if (touching && diameter_px > config_.ball_touch_diameter_frac * width_px_) return kTouching;
  return size_class(diameter_px, config_.ball_near_diameter_frac * width_px_,
                    config_.ball_far_diameter_frac * width_px_);
}

int Discretiser::goal_size(const BlobFeatures& goal) const {
  const double extent_px = goal.max_x_px - goal.min_x_px;
  const double mean_height_px = extent_px > 0.0 ? goal.area_px2 / extent_px : 0.0;
  return size_class(mean_height_px, config_.goal_near_height_frac * height_px_,
                    config_.goal_far_height_frac * height_px_);
}

int Discretiser::goal_orientation(const BlobFeatures& goal, int bins) const {
  const double left = goal.left_height_px, right = goal.right_height_px;
  const double strong = 1.0 + config_.orientation_tau_strong;
  if (bins == 5 && left > right * strong) return kStrongLeft;
  if (bins == 5 && right > left * strong) return kStrongRight;
  const double factor = 1.0 + config_.orientation_tau;
  if (left > right * factor) return int(GoalOrient::kLeft);
  if (right > left * factor) return int(GoalOrient::kRight);
  return int(GoalOrient::kFront);
}

// 0 left of the goal's mouth, 1 in it, 2 right of it (mouth = extent less the end fifths).
int Discretiser::relative(const BlobFeatures& ball, const BlobFeatures& goal) const {
  const double post_px = kEndStripFraction * (goal.max_x_px - goal.min_x_px);
  if (ball.centroid_x_px < goal.min_x_px + post_px) return 0;
  if (ball.centroid_x_px > goal.max_x_px - post_px) return 2;
  return 1;
}

// The keeper against the ball's line of sight (state_layout.h): 0 when no yellow blob meets the
// goal's extent (within a pixel: a keeper over a post ends where the goal's blob begins), else
// 1 left of the ball's centroid, 2 on it, 3 right of it. "On" widens the blob by the ball's
// radius at the keeper's depth: 3 / 16 of a 16-wide keeper seen face on.
int Discretiser::keeper(const BlobFeatures& ball, const BlobFeatures& goal, const BlobFeatures& robots) const {
  if (!robots.visible || robots.max_x_px < goal.min_x_px - 1.0 || robots.min_x_px > goal.max_x_px + 1.0) return 0;
  const double margin_px = kBallOverKeeperWidth * (robots.max_x_px - robots.min_x_px);
  if (robots.max_x_px + margin_px < ball.centroid_x_px) return 1;
  if (robots.min_x_px - margin_px > ball.centroid_x_px) return 3;
  return 2;
}

LostSide Discretiser::side_of(const BlobFeatures& blob) const {
  return blob.centroid_x_px < width_px_ / 2.0 ? LostSide::kLeft : LostSide::kRight;
}

// Left (0) for bearings >= 0; sector k covers |bearing| in [k, k + 1) * 180 / sectors degrees.
void Discretiser::bearing_sector(double bearing_deg, int sectors, int& side, int& sector) {
  side = bearing_deg >= 0.0 ? 0 : 1;
  sector = std::min(sectors - 1, int(std::abs(bearing_deg) * sectors / 180.0));
}

int Discretiser::wall() const {
  if (!tracker_.posts_known()) return 0;
  const RobotPose pose = tracker_.field_pose();
  const double theta = pose.heading_deg * std::numbers::pi / 180.0;
  const double c = std::cos(theta), s = std::sin(theta);
  const double ahead = to_edge(pose.x, pose.y, c, s), behind = to_edge(pose.x, pose.y, -c, -s);
  if (std::min(ahead, behind) >= config_.wall_near_units) return 0;
  return ahead <= behind ? 1 : 2;
}

BinnedState Discretiser::bin(const ImageFeatures& f, const StateLayout& layout) {
  if (layout.goalie) throw std::invalid_argument("Discretiser::bin: layout " + layout.name() + " is a goalkeeper's, which has no shooter bins");
  // The dead-reckoned memory is kept (move(), see_ball/see_goal) only for config_.layout.
  if (layout.bearing && layout.bearing != config_.layout.bearing)
    throw std::invalid_argument("Discretiser::bin: layout " + layout.name() + " needs bearing memory, but this discretiser keeps it for " +
                                config_.layout.name());
  BinnedState s;
  s.ball_visible = f.ball.visible;
  if (f.ball.visible) {
    s.ball_pos = position(f.ball, layout.positions);
    s.ball_size = ball_size(f.ball, layout.touching);
    ball_last_side_ = side_of(f.ball);
    ball_last_size_ = s.ball_size;
    if (config_.layout.bearing && (!config_.layout.confirm || ball_in_view_last_)) tracker_.see_ball(f.ball);
  } else if (layout.bearing) {
    if (tracker_.ball_known()) bearing_sector(tracker_.ball_bearing_deg(), layout.bearing, s.ball_lost, s.ball_sector);
  } else {
    s.ball_lost = int(ball_last_side_);
    s.ball_last_size = ball_last_size_;
  }
  s.goal_visible = f.goal.visible;
  if (f.goal.visible) {
    s.goal_pos = position(f.goal, layout.positions);
    s.goal_size = goal_size(f.goal);
    s.goal_orient = goal_orientation(f.goal, layout.orientations);
    goal_last_side_ = side_of(f.goal);
    goal_last_size_ = s.goal_size;
    goal_last_orient_ = s.goal_orient;
    if (config_.layout.bearing && (!config_.layout.confirm || goal_in_view_last_)) tracker_.see_goal(f.goal, f.ball);
  } else if (layout.bearing) {
    if (tracker_.goal_known()) bearing_sector(tracker_.goal_bearing_deg(), layout.bearing, s.goal_lost, s.goal_sector);
  } else {
    s.goal_lost = int(goal_last_side_);
    s.goal_last_size = goal_last_size_;
    s.goal_last_orient = goal_last_orient_;
  }
  if (layout.relative && f.ball.visible && f.goal.visible) s.rel = relative(f.ball, f.goal);
  if (layout.walls) s.wall = wall();
  if (layout.lines) s.line = f.line_band_px2 >= kLineNearMinPx2 ? 1 : 0;
  if (layout.keeper && f.ball.visible && f.goal.visible) s.keeper = keeper(f.ball, f.goal, f.robots);
  ball_in_view_last_ = f.ball.visible;
  goal_in_view_last_ = f.goal.visible;
  return s;
}

BinnedState Discretiser::discretise(const ImageFeatures& f) {
  constexpr StateLayout kPaper = StateLayout::paper();
  return kPaper.state(kPaper.index(bin(f, kPaper)));
}

}  // namespace vbrl
