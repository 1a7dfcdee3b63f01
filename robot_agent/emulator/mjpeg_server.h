// mjpeg_server.h: robot_emulator's camera on the network, as IP cameras serve it: MJPEG over
// HTTP (multipart/x-mixed-replace; boundary=frame, one image/jpeg part per frame) on loopback.
// One client at a time; any request path gets the stream; when the client goes, the next one
// that connects gets the frames from then on. Frames are queued with the time they are due
// to leave (the emulator's latency and jitter faults) and sent by the server's own thread;
// frames due while nobody is connected are discarded, not counted as sent.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace vbrl {

struct ServerError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class MjpegServer {
 public:
  using Clock = std::chrono::steady_clock;

  using SentHook = std::function<void(Clock::time_point)>;  // called on the server's thread
  // port 0: a free port the kernel picks; on_sent, when given, hears each frame's last byte
  // leave (line_latency.h). Throws ServerError.
  explicit MjpegServer(int port, SentHook on_sent = {});
  ~MjpegServer();
  MjpegServer(const MjpegServer&) = delete;
  MjpegServer& operator=(const MjpegServer&) = delete;

  int port() const { return port_; }
  // Queue one JPEG to be sent at `due` (after every frame queued before it).
  void publish(std::vector<unsigned char> jpeg, Clock::time_point due);
  bool has_client() const { return client_ >= 0; }
  long long frames_sent() const { return sent_; }
  long long clients() const { return clients_; }

 private:
  struct Frame {
    Clock::time_point due;
    std::vector<unsigned char> jpeg;
  };
  void serve();
  void accept_client();
  bool send_frame(const std::vector<unsigned char>& jpeg);
  void drop_client();

  int listen_fd_ = -1;
  int port_ = 0;
  std::atomic<int> client_{-1};
  std::atomic<long long> sent_{0}, clients_{0};
  std::atomic<bool> done_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Frame> queue_;
  Clock::time_point last_due_{};
  SentHook on_sent_;
  std::thread thread_;
};

}  // namespace vbrl
