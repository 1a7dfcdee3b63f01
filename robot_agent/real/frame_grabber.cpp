// frame_grabber.cpp: the reading thread and the hand-over of the latest frame.
#include "robot_agent/real/frame_grabber.h"

#include <algorithm>

namespace vbrl {

struct FrameGrabber::Shared {
  std::unique_ptr<FrameSource> source;
  Clock::duration file_period{};
  double reconnect_s = 0;
  long long reconnects = 0;
  bool reconnecting = false;  // the thread is opening the source again: no stall meanwhile
  std::function<void()> on_frame;
  std::mutex mutex;
  std::condition_variable changed;
  Frame latest;              // guarded by mutex
  long long taken = 0;       // number of the last frame handed out
  long long dropped = 0;     // frames too old when asked for
  bool ended = false;
  bool stopping = false;
  bool finished = false;     // the thread has returned
};

// A live source that dropped: open it again with back-off until it delivers a frame, the time
// runs out or the grabber stops.
bool FrameGrabber::reconnect(const std::shared_ptr<Shared>& s, cv::Mat& bgr) {
  const auto give_up = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s->reconnect_s));
  auto wait = std::chrono::milliseconds(100);
  const auto mark = [&](bool on) {
    std::lock_guard lock(s->mutex);
    s->reconnecting = on;
  };
  mark(true);
  const bool back = reopen_until(s, bgr, give_up, wait);
  mark(false);
  return back;
}

bool FrameGrabber::reopen_until(const std::shared_ptr<Shared>& s, cv::Mat& bgr, Clock::time_point give_up, std::chrono::milliseconds wait) {
  while (Clock::now() + wait < give_up) {
    std::this_thread::sleep_for(wait);
    {
      std::lock_guard lock(s->mutex);
      if (s->stopping) return false;
    }
    if (s->source->reopen() && s->source->next(bgr, 0)) {
      std::lock_guard lock(s->mutex);
      ++s->reconnects;
      return true;
    }
    wait = std::min(2 * wait, std::chrono::milliseconds(2000));
  }
  return false;
}

void FrameGrabber::read_frames(const std::shared_ptr<Shared>& s) {
  auto due = FrameGrabber::Clock::now();
  for (long long n = 1;; ++n) {
    if (s->source->is_file()) {
      std::this_thread::sleep_until(due);
      due += s->file_period;
    }
    cv::Mat bgr;
    bool got = s->source->next(bgr);
    if (!got && !s->source->is_file()) got = reconnect(s, bgr);
    std::lock_guard lock(s->mutex);
    if (s->stopping || !got) {
      s->ended = !got;
      s->finished = true;
      s->changed.notify_all();
      return;
    }
    s->latest = {std::move(bgr), FrameGrabber::Clock::now(), n};
    if (s->on_frame) s->on_frame();
    s->changed.notify_all();
  }
}

FrameGrabber::FrameGrabber(std::unique_ptr<FrameSource> source, double replay_fps, double reconnect_s, std::function<void()> on_frame)
    : shared_(std::make_shared<Shared>()) {
  shared_->reconnect_s = reconnect_s;
  const double rate = replay_fps > 0 ? replay_fps : source->fps() > 0 ? source->fps() : 30.0;
  shared_->file_period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
  shared_->source = std::move(source);
  shared_->on_frame = std::move(on_frame);
  thread_ = std::thread([s = shared_] { read_frames(s); });
}

FrameGrabber::~FrameGrabber() {
  std::unique_lock lock(shared_->mutex);
  shared_->stopping = true;
  shared_->source->interrupt();  // a read blocked in a source that can be woken returns
  const bool done = shared_->changed.wait_for(lock, std::chrono::milliseconds(300), [this] { return shared_->finished; });
  lock.unlock();
  if (done) thread_.join();
  else thread_.detach();  // blocked in a read of a stalled camera: it holds its own share of the state
}

FrameGrabber::Got FrameGrabber::next(Frame& out, Clock::duration max_age, Clock::duration stall) {
  std::unique_lock lock(shared_->mutex);
  auto give_up = Clock::now() + stall;
  for (;;) {
    const bool fresh = shared_->changed.wait_until(lock, give_up, [this] { return shared_->latest.number > shared_->taken || shared_->ended; });
    if (!fresh && shared_->reconnecting) {  // not a stall: the source is being opened again
      give_up = Clock::now() + stall;
      continue;
    }
    if (!fresh) return Got::kStalled;
    if (shared_->latest.number <= shared_->taken) return Got::kEnded;
    shared_->dropped += shared_->latest.number - shared_->taken - 1;  // overtaken before anyone asked
    shared_->taken = shared_->latest.number;
    if (Clock::now() - shared_->latest.arrived > max_age) {  // it waited: a newer one is due
      ++shared_->dropped;
      continue;
    }
    out = shared_->latest;
    return Got::kFrame;
  }
}

long long FrameGrabber::reconnects() const {
  std::lock_guard lock(shared_->mutex);
  return shared_->reconnects;
}

long long FrameGrabber::refused() const { return shared_->source->refused(); }  // the source's own count, thread-safe

long long FrameGrabber::dropped_stale() const {
  std::lock_guard lock(shared_->mutex);
  return shared_->dropped;
}

}  // namespace vbrl
