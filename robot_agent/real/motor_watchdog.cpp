// motor_watchdog.cpp: the health rule and the watching thread.
#include "robot_agent/real/motor_watchdog.h"

namespace vbrl {
namespace {

constexpr WheelCommand kStopLine{MotorCommand::kStop, MotorCommand::kStop};

bool is_stop(const WheelCommand& c) { return c.left == MotorCommand::kStop && c.right == MotorCommand::kStop; }

std::chrono::steady_clock::duration seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

MotorWatchdog::MotorWatchdog(MotorSink& sink, const WatchdogConfig& config)
    : sink_(sink), config_(config), thread_([this] { watch(); }) {}

MotorWatchdog::~MotorWatchdog() {
  {
    std::lock_guard lock(mutex_);
    quitting_ = true;
  }
  wake_.notify_all();
  thread_.join();
  sink_.stop();
}

bool MotorWatchdog::healthy_locked(Clock::time_point now) const {
  if (tripped_ || refused_ || (config_.stop_signal && *config_.stop_signal)) return false;
  if (server_lost_ && server_lost_()) return false;
  if (now - last_frame_ > seconds(config_.frame_timeout_s)) return false;
  return !(awaiting_ && now - report_at_ > seconds(config_.answer_timeout_s));
}

void MotorWatchdog::write_locked(WheelCommand command) {
  line_ = command;
  written_at_ = Clock::now();
  if (is_stop(command)) sink_.stop();
  else sink_.send(command);
}

void MotorWatchdog::drive(WheelCommand command) {
  std::lock_guard lock(mutex_);
  write_locked(healthy_locked(Clock::now()) ? command : kStopLine);
}

void MotorWatchdog::stop() {
  std::lock_guard lock(mutex_);
  write_locked(kStopLine);
}

void MotorWatchdog::trip() {
  std::lock_guard lock(mutex_);
  tripped_ = true;
  write_locked(kStopLine);
}

void MotorWatchdog::frame_arrived() {
  std::lock_guard lock(mutex_);
  last_frame_ = Clock::now();
  refused_ = false;
}

void MotorWatchdog::frame_refused() {
  std::lock_guard lock(mutex_);
  refused_ = true;
  write_locked(kStopLine);
}

void MotorWatchdog::report_sent() {
  std::lock_guard lock(mutex_);
  awaiting_ = true;
  report_at_ = Clock::now();
}

void MotorWatchdog::answered() {
  std::lock_guard lock(mutex_);
  awaiting_ = false;
}

void MotorWatchdog::watch_server(std::function<bool()> server_lost) {
  std::lock_guard lock(mutex_);
  server_lost_ = std::move(server_lost);
}

void MotorWatchdog::watch() {
  std::unique_lock lock(mutex_);
  while (!quitting_) {
    wake_.wait_for(lock, seconds(config_.period_s));
    if (quitting_) return;
    const auto now = Clock::now();
    try {
      if (!is_stop(line_) && !healthy_locked(now)) {
        write_locked(kStopLine);
        ++watchdog_stops_;
      } else if (now - written_at_ >= seconds(config_.heartbeat_s)) {
        write_locked(line_);  // the heartbeat: the line in force again
      }
    } catch (const MotorError&) {  // the sink failed: the control loop's next drive() reports it
      tripped_ = true;
    }
  }
}

}  // namespace vbrl
