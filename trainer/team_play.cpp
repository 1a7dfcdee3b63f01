// team_play.cpp: the teammate's reports, the team's field and its episodes.
#include "trainer/team_play.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include "common/action_space.h"
#include "common/start_sampler.h"
#include "robot_agent/sim/geometric_camera.h"
#include "trainer/in_process_agent.h"
#include "trainer/in_process_channel.h"

namespace vbrl {

namespace {
// The robot's odometry is its own wheel kinematics (as SimRobot's).
DiscretiserConfig with_odometry(const SimRobotConfig& rc) {
  DiscretiserConfig d = rc.discretiser;
  d.odometry.wheel_speed = rc.physics.wheel_speed;
  return d;
}
}  // namespace

TeammatePlayer::TeammatePlayer(Learner& learner, const SimRobotConfig& rc, std::string agent_id)
    : camera_(rc.camera), discretiser_(with_odometry(rc), rc.camera), reports_(learner, std::move(agent_id), rc.repeat_cap) {}

void TeammatePlayer::begin(std::uint32_t episode, Mode mode) { reports_.begin(episode, mode); }

int TeammatePlayer::look(const SimWorld& world, int index) {
  const std::vector<RobotPose> others = world.poses_seen_by(index);
  return discretiser_.index(geometric_features(camera_, world.pose_of(index), world.ball_x(), world.ball_y(), others));
}

void TeammatePlayer::drive(SimWorld& world, int index) {
  if (!reports_.is_open()) {
    discretiser_.reset();
    reports_.open(look(world, index));
  } else {
    discretiser_.move(wheel_command(reports_.action()));  // the memory follows the last primitive's command, then the frame
    reports_.look(look(world, index));
  }
  world.other(index).wheels = wheel_command(reports_.action());
  reports_.hold();
}

void TeammatePlayer::finish(const SimWorld& world, int index, Outcome outcome) {
  if (!reports_.is_open()) throw std::logic_error("TeammatePlayer::finish: no episode open");
  discretiser_.move(wheel_command(reports_.action()));
  const bool ended = outcome == Outcome::kGoal || outcome == Outcome::kBallOut || outcome == Outcome::kRobotOut;
  // The team's goal, whoever pushed, rewards both.
  reports_.finish(look(world, index), outcome == Outcome::kGoal ? 1.0 : 0.0, ended, outcome == Outcome::kTruncated);
}

struct TeamField::Parts {
  Parts(Learner& learner, const SimRobotConfig& rc, const TeamConfig& config, Mode mode)
      : channel(learner), first(link(learner, mode), robot_config(rc, config), channel), mode(mode), rng(config.seed) {}

  static AgentLinkConfig link(const Learner& learner, Mode mode) {
    AgentLinkConfig l;
    l.agent_id = mode == Mode::kEval ? "eval" : "shooter";
    l.layout = learner.config().states;
    l.mode = mode == Mode::kEval ? AgentMode::kEval : AgentMode::kLearn;
    return l;
  }
  static SimRobotConfig robot_config(SimRobotConfig rc, const TeamConfig& config) {
    rc.keeper = config.keeper;
    return rc;
  }

  InProcessChannel channel;
  InProcessAgent first;
  Mode mode;
  std::optional<TeammatePlayer> mate;
  std::optional<KeeperScript> script;
  int keeper_index = 0, mate_index = 0;
  std::mt19937_64 rng;
};

TeamField::TeamField(Learner& learner, const SimRobotConfig& rc, const TeamConfig& config, Mode mode)
    : parts_(std::make_unique<Parts>(learner, rc, config, mode)) {
  if (config.shooters != 1 && config.shooters != 2) throw std::invalid_argument("TeamField: 1 or 2 shooters");
  if (config.shooters == 1) return;
  Parts& p = *parts_;
  SimBody& body = p.first.robot().body();
  p.keeper_index = config.keeper ? 1 : 0;
  if (config.keeper) p.script.emplace(*config.keeper, rc.physics);
  FieldRobot mate;
  mate.agent_id = 2;
  mate.out_ends_episode = true;
  p.mate_index = body.world().add_robot(mate);
  p.mate.emplace(learner, rc, mode == Mode::kEval ? "eval-mate" : "mate");
  // The script slides the keeper first (as SimBody would without a driver), then the teammate decides.
  body.drive_keeper([&p](SimWorld& world, int) {
    if (p.script) p.script->command(world, p.keeper_index);
    p.mate->drive(world, p.mate_index);
  });
}

TeamField::~TeamField() = default;

// Anywhere on the field (d = 1's robot), clear of the first robot, the ball and the keeper:
// centres 30, 16 and 30 field units apart.
void TeamField::place_teammate(const StartConfig& start) {
  Parts& p = *parts_;
  const RobotPose keeper = keeper_start_pose();
  for (;;) {
    const RobotPose pose = sample_start(1.0, p.rng).robot;
    const bool clear = std::hypot(pose.x - start.robot.x, pose.y - start.robot.y) >= 30 &&
                       std::hypot(pose.x - start.ball_x, pose.y - start.ball_y) >= 16 &&
                       (!p.script || std::hypot(pose.x - keeper.x, pose.y - keeper.y) >= 30);
    if (!clear) continue;
    FieldRobot& mate = p.first.robot().body().world().other(p.mate_index);
    mate.pose = pose;
    mate.wheels = {MotorCommand::kStop, MotorCommand::kStop};
    return;
  }
}

void TeamField::play(std::uint32_t episode, const StartConfig& start, std::uint64_t noise_seed, TeamTally& tally) {
  Parts& p = *parts_;
  if (p.mate) {
    place_teammate(start);
    p.mate->begin(episode, p.mode);
  }
  p.first.begin(episode, start, noise_seed);
  Outcome outcome = Outcome::kRunning;
  while (p.first.has_action()) {
    const ActionResult r = p.first.step();
    if (r.terminated || r.truncated) {
      outcome = r.outcome;
      break;
    }
  }
  if (outcome == Outcome::kRunning) throw std::runtime_error("team_play: the learner left the first shooter's report unanswered");
  const SimWorld& world = p.first.robot().world();
  if (p.mate) {
    p.mate->finish(world, p.mate_index, outcome);
    const long long contacts = world.contact_substeps(0, p.mate_index);
    tally.contact_substeps += contacts;
    tally.contact_episodes += contacts > 0;
  }
  ++tally.episodes;
  tally.goals += outcome == Outcome::kGoal;
  tally.primitives += world.primitives();
}

void TeamField::learn(std::uint32_t n, TeamTally& tally) {
  Parts& p = *parts_;
  if (p.mode != Mode::kLearn) throw std::logic_error("TeamField::learn on a greedy field");
  const std::optional<MissionAnswer> mission = p.channel.learner().on_mission_request("shooter", n, nullptr);
  if (!mission) throw std::runtime_error("team_play: the learner refused the first shooter's episode " + std::to_string(n) + " mission");
  play(n, mission->start, std::uint64_t(n) * 7919 + 1, tally);
}

void TeamField::evaluate(const StartConfig& start, int j, TeamTally& tally) {
  if (parts_->mode != Mode::kEval) throw std::logic_error("TeamField::evaluate on a learning field");
  play(std::uint32_t(1000000 + j), start, std::uint64_t(j) + 1, tally);
}

TeamTally learn_team(Learner& learner, const SimRobotConfig& rc, const TeamConfig& config, long long episodes) {
  TeamField field(learner, rc, config, Mode::kLearn);
  TeamTally tally;
  for (long long n = 1; n <= episodes; ++n) field.learn(std::uint32_t(n), tally);
  return tally;
}

TeamTally evaluate_team(Learner& learner, const SimRobotConfig& rc, const TeamConfig& config, double d, int starts, std::uint64_t seed) {
  TeamField field(learner, rc, config, Mode::kEval);
  std::mt19937_64 rng(seed);
  TeamTally tally;
  for (int j = 0; j < starts; ++j) field.evaluate(sample_start(d, rng), j, tally);
  return tally;
}

}  // namespace vbrl
