// server_node.cpp: qserver's parts built in order, stopped in order, and the periodic tick.
#include "server/server_node.h"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>
#include <malloc.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <vector>

namespace vbrl {
namespace {

// "qserver-<host>-<hash of the store's absolute path>": the same for a server restarted on its
// store, so agents riding through the restart recognise it (robot_agent/link/agent_channel.h).
std::string server_id_for(const std::string& store_path) {
  char host[64] = {0};
  gethostname(host, sizeof host - 1);
  std::string h(host);
  if (h.size() > 40) h.resize(40);
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a
  for (const unsigned char c : std::filesystem::absolute(store_path).lexically_normal().string()) hash = (hash ^ c) * 1099511628211ull;
  return fmt::format("qserver-{}-{:08x}", h, std::uint32_t(hash ^ (hash >> 32)));
}

ControlFiles control_files_for(const ServerOptions& o) {
  const std::filesystem::path dir =
      o.control_dir.empty() ? std::filesystem::absolute(o.store_path).parent_path() : std::filesystem::path(o.control_dir);
  return ControlFiles(dir, o.store_path);
}

}  // namespace

ServerNode::ServerNode(const ServerOptions& options, const std::vector<RoleSpec>& roles)
    : roles_(roles),
      checkpointer_({options.store_path, options.checkpoint_period_s, options.episode_log_rows}, roles_, options.settings),
      control_files_(control_files_for(options)),
      server_id_(server_id_for(options.store_path)),
      started_(std::chrono::steady_clock::now()),
      participant_(options.domain),
      status_writer_(participant_, topics::kStatus, topics::status_qos()),
      ros2_status_(participant_, options.domain, options.ros2_domain),
      owners_(options.owners),
      routes_(participant_, owners_, options.max_reply_partitions),
      release_(owners_, roles_),
      answers_(participant_, mutex_, roles_, owners_, routes_, release_),
      missions_(participant_, mutex_, roles_, owners_, routes_, release_, answers_),
      control_(participant_, mutex_, roles_, answers_, checkpointer_, control_files_,
               [this] { return status_json(status_locked(StatusDetail::kWithTable)); }) {
  for (std::size_t i = 0; i < roles_.size(); ++i) {
    const LearnerConfig& config = roles_.learner(i).config();
    spdlog::info("role {}: state layout '{}', {} states, config {}", roles_.name(i), config.states.name(), config.states.count(),
                 to_json(config).dump());
  }
  spdlog::info("checkpoint every {} s; control requests save and load only in {}", options.checkpoint_period_s,
               control_files_.dir().string());
  {
    std::lock_guard lock(mutex_);  // the state thread runs already
    publish_status_locked();  // agents asking for the layout need not wait for a tick
  }
  spdlog::info("listening on DDS domain {} ({}); status also on ROS 2 topic /vbrl/status, domain {}", options.domain,
               participant_.uses_default_config() ? "loopback-only default config" : "CYCLONEDDS_URI", ros2_status_.domain());
}

ServerNode::~ServerNode() { stop_listening(); }

// The readers go in the order their listeners depend on one another: the control and mission
// listeners answer waiting state reports through the answer path, which goes last.
void ServerNode::stop_listening() {
  control_.stop();
  missions_.stop();
  answers_.stop();
}

StatusSnapshot ServerNode::status_locked(StatusDetail detail) const {
  StatusSnapshot s = roles_status(roles_, detail);
  s.server_id = server_id_;
  s.uptime_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  s.participants = owners_.participants();
  s.owned_agent_ids = owners_.agents();
  s.agents_freed = release_.freed();
  s.reply_partitions = routes_.open();
  for (const AdmissionCounts* refused : {&owners_.refused(), &routes_.refused(), &answers_.refused(), &missions_.refused()}) {
    add_refusals(s, *refused);
  }
  s.control_refused = control_.refused();
  s.control_rate_limited = control_.rate_limited();
  s.control_wrong_topic = control_.wrong_topic();
  return s;
}

void ServerNode::publish_status_locked() {
  const StatusMessage status(status_locked(StatusDetail::kCounters));
  status_writer_.write(status.sample);
  ros2_status_.publish(status.sample);
}

void ServerNode::tick(bool final) {
  // Declared before the lock, so destroyed after the unlock: see reply_routes.h.
  std::vector<ReplyRoutes::Retired> retired;
  std::vector<std::vector<EpisodeRecord>> finished;  // by role
  std::optional<Checkpointer::Taken> due;
  {
    std::lock_guard lock(mutex_);
    const auto now = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < roles_.size(); ++i) {
      Learner& learner = roles_.learner(i);
      learner.set_wall_clock(learner.wall_offset() + std::chrono::duration<double>(now - started_).count());
      finished.push_back(learner.drain_finished());
    }
    routes_.prune(10.0, now);
    retired = routes_.take_retired();
    release_.expire_idle(now);
    publish_status_locked();
    due = checkpointer_.take_if_due_locked(roles_, now, final);
  }
  for (std::size_t i = 0; i < finished.size(); ++i) checkpointer_.append_episodes(i, finished[i]);
  if (due) checkpointer_.write(*due);
  control_.take_retired_replies().clear();  // here, not on the control listener's thread
  ::malloc_trim(0);  // what a burst of requests and replies took goes back to the system
}

ServerNode::Progress ServerNode::progress() {
  std::lock_guard lock(mutex_);
  const StatusSnapshot s = status_locked(StatusDetail::kCounters);
  return {s.learn_episodes, progress_detail(s),
          fmt::format("checkpoint copy {:.2f} ms write {:.1f} ms", checkpointer_.copy_ms(), checkpointer_.write_ms())};
}

}  // namespace vbrl
