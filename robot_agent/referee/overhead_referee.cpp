// overhead_referee.cpp: the rules of overhead_referee.h.
#include "robot_agent/referee/overhead_referee.h"

#include <cmath>

namespace vbrl {
namespace {

cv::Point2d centre(const BlobFeatures& b) { return {b.centroid_x_px, b.centroid_y_px}; }
bool inside(const cv::Rect2d& r, const cv::Point2d& p) { return p.x >= r.x && p.x <= r.x + r.width && p.y >= r.y && p.y <= r.y + r.height; }
cv::Rect2d grown(const cv::Rect2d& r, double by) { return {r.x - by, r.y - by, r.width + 2 * by, r.height + 2 * by}; }

}  // namespace

std::optional<RefereeSignal> OverheadReferee::see(const ImageFeatures& seen, double t_s) {
  if (!playing_) {
    if (!placed(seen, t_s)) return std::nullopt;
    playing_ = true;
    episode_began_s_ = t_s;
    return RefereeSignal::kReady;
  }
  if (episode_began_s_ < 0) episode_began_s_ = t_s;
  const std::optional<RefereeSignal> call = ending(seen, t_s);
  if (call) {
    playing_ = false;
    still_.clear();
  }
  return call;
}

std::optional<RefereeSignal> OverheadReferee::ending(const ImageFeatures& seen, double t_s) {
  const cv::Rect2d mouth = grown(config_.goal_px, config_.edge_px), field = grown(config_.field_px, -config_.edge_px);
  std::optional<RefereeSignal> now;
  if (seen.ball.visible && inside(mouth, centre(seen.ball))) now = RefereeSignal::kGoal;
  else if (seen.ball.visible && !inside(field, centre(seen.ball))) now = RefereeSignal::kBallOut;
  else if (seen.goal.visible && !inside(field, centre(seen.goal))) now = RefereeSignal::kRobotOut;
  seen_in_a_row_ = now && now == pending_ ? seen_in_a_row_ + 1 : now ? 1 : 0;
  pending_ = now;
  if (now && seen_in_a_row_ >= config_.confirm) return now;
  if (config_.episode_time_s > 0 && t_s - episode_began_s_ >= config_.episode_time_s) return RefereeSignal::kTimeUp;
  return std::nullopt;
}

bool OverheadReferee::placed(const ImageFeatures& seen, double t_s) {
  const bool on_field = seen.ball.visible && seen.goal.visible && inside(config_.field_px, centre(seen.ball)) &&
                        !inside(config_.goal_px, centre(seen.ball)) && inside(config_.field_px, centre(seen.goal));
  if (!on_field) {
    still_.clear();
    return false;
  }
  still_.push_back({t_s, centre(seen.ball), centre(seen.goal)});
  while (still_.size() > 1 && t_s - still_[1].t_s >= config_.ready_s) still_.pop_front();  // keep one frame older than ready_s
  if (t_s - still_.front().t_s < config_.ready_s) return false;
  for (const Sample& s : still_) {
    if (cv::norm(s.ball - still_.back().ball) > config_.still_px || cv::norm(s.robot - still_.back().robot) > config_.still_px) return false;
  }
  return true;
}

}  // namespace vbrl
