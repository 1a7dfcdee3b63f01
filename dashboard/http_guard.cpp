// http_guard.cpp: connections served under a deadline per request, on a pool that makes room
// by cutting the connection that has waited longest for a request, and requests refused from
// their headers when their body or their ranges are unbounded.
#include "dashboard/http_guard.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace vbrl::dashboard {

using Clock = std::chrono::steady_clock;

// One accepted connection, on the stack of the worker that serves it.
struct GuardedServer::Connection {
  socket_t sock;
  Clock::time_point deadline{};       // the current request must have been read whole by then
  Clock::time_point waiting_since{};  // when it began to wait for its current request
  bool waiting = true;                // its current request's headers are not in yet: it may be cut
  bool cut = false;                   // shut down to make room for a new connection
  bool close_after = false;           // closed after the current response (close_after_response)
  bool deadline_passed = false;       // a read found the deadline passed
  std::size_t request_bytes = 0;      // bytes read of the current request
  std::size_t ranges_asked = 0;       // byte ranges the current request asked for, when more than one
};

namespace {

using Connection = GuardedServer::Connection;

thread_local Connection* tl_connection = nullptr;  // the connection this worker serves
thread_local bool tl_refuse_now = false;           // set while a connection is refused without being served
thread_local bool tl_was_cut = false;              // the connection this worker served last was cut

// Waits until `sock` has `events` or `until` passes; false on timeout or error.
bool wait_for(socket_t sock, short events, Clock::time_point until) {
  for (;;) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(until - Clock::now());
    if (left.count() <= 0) return false;
    pollfd p{sock, events, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::min<std::int64_t>(left.count(), 1000)));
    if (n > 0) return true;
    if (n < 0 && errno != EINTR) return false;
  }
}

std::string address_text(const sockaddr_storage& a, int& port) {
  char text[INET6_ADDRSTRLEN] = {0};
  if (a.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
    inet_ntop(AF_INET, &v4.sin_addr, text, sizeof text);
    port = ntohs(v4.sin_port);
  } else if (a.ss_family == AF_INET6) {
    const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
    inet_ntop(AF_INET6, &v6.sin6_addr, text, sizeof text);
    port = ntohs(v6.sin6_port);
  }
  return text;
}

// cpp-httplib's Stream over one connection: every read is bounded by the request's deadline
// (not only by a per-read timeout), every write by write_timeout; reads are buffered, since
// the request line and headers are read a byte at a time.
class GuardedStream final : public httplib::Stream {
 public:
  GuardedStream(Connection& c, std::chrono::milliseconds write_timeout) : c_(c), write_timeout_(write_timeout) {}

  bool is_readable() const override { return begin_ != end_ || wait_readable(); }
  bool is_writable() const override { return wait_for(c_.sock, POLLOUT, Clock::now() + write_timeout_); }

  ssize_t read(char* ptr, std::size_t size) override {
    if (begin_ == end_) {
      const ssize_t filled = fill();
      if (filled <= 0) return filled;
    }
    const std::size_t n = std::min(size, end_ - begin_);
    std::memcpy(ptr, buffer_ + begin_, n);
    begin_ += n;
    c_.request_bytes += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, std::size_t size) override {
    if (!is_writable()) return -1;
    ssize_t n;
    do n = ::send(c_.sock, ptr, size, MSG_NOSIGNAL);
    while (n < 0 && errno == EINTR);
    return n;
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    if (::getpeername(c_.sock, reinterpret_cast<sockaddr*>(&a), &len) == 0) ip = address_text(a, port);
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    if (::getsockname(c_.sock, reinterpret_cast<sockaddr*>(&a), &len) == 0) ip = address_text(a, port);
  }
  socket_t socket() const override { return c_.sock; }

 private:
  bool wait_readable() const {
    if (wait_for(c_.sock, POLLIN, c_.deadline)) return true;
    c_.deadline_passed = Clock::now() >= c_.deadline;
    return false;
  }
  // Reads what the socket has into the empty buffer: its size, 0 at the end of the stream,
  // -1 on an error or once the deadline passed.
  ssize_t fill() {
    if (!wait_readable()) return -1;
    ssize_t n;
    do n = ::recv(c_.sock, buffer_, sizeof buffer_, 0);
    while (n < 0 && errno == EINTR);
    begin_ = 0;
    end_ = n > 0 ? static_cast<std::size_t>(n) : 0;
    return n;
  }

  Connection& c_;
  std::chrono::milliseconds write_timeout_;
  char buffer_[4096];
  std::size_t begin_ = 0, end_ = 0;
};

// A connection refused before any of it is read: one short 503, then closed.
void refuse_connection(socket_t sock) {
  static constexpr char kBusy[] =
      "HTTP/1.1 503 Service Unavailable\r\nContent-Type: application/json\r\nConnection: close\r\nContent-Length: 43\r\n\r\n"
      "{\"error\":\"the dashboard has no room, retry\"}";
  [[maybe_unused]] const ssize_t sent = ::send(sock, kBusy, sizeof kBusy - 1, MSG_DONTWAIT | MSG_NOSIGNAL);
}

}  // namespace

// The open connections, so the pool can cut the one that has waited longest for a request.
class GuardedServer::Connections {
 public:
  explicit Connections(Refusals& refusals) : refusals_(refusals) {}

  void add(Connection& c) {
    std::lock_guard lock(mutex_);
    open_.push_back(&c);
  }
  // Before the descriptor is closed, so that no cut shuts down a descriptor reused since.
  void remove(Connection& c) {
    std::lock_guard lock(mutex_);
    std::erase(open_, &c);
  }
  void start_waiting(Connection& c, Clock::time_point now, std::chrono::milliseconds deadline) {
    std::lock_guard lock(mutex_);
    c.waiting = true;
    c.waiting_since = now;
    c.deadline = now + deadline;
    c.request_bytes = 0;
    c.ranges_asked = 0;
  }
  void stop_waiting(Connection& c) {
    std::lock_guard lock(mutex_);
    c.waiting = false;
  }
  // Cuts the connection that has waited longest for its request; false when none waits.
  bool cut_longest_waiting() {
    std::lock_guard lock(mutex_);
    Connection* oldest = nullptr;
    for (Connection* c : open_) {
      if (c->waiting && !c->cut && (!oldest || c->waiting_since < oldest->waiting_since)) oldest = c;
    }
    if (!oldest) return false;
    oldest->cut = true;
    ::shutdown(oldest->sock, SHUT_RDWR);  // its worker's poll returns, its read ends the connection
    ++refusals_.evicted;
    return true;
  }
  void cut_all() {
    std::lock_guard lock(mutex_);
    for (Connection* c : open_) ::shutdown(c->sock, SHUT_RDWR);
  }

 private:
  Refusals& refusals_;
  std::mutex mutex_;
  std::vector<Connection*> open_;
};

namespace {

// cpp-httplib's task queue, called by its accept loop with one job per accepted connection.
// A job that would wait for a worker first makes room: of the connections waiting longest for
// a request, as many are cut as there are jobs queued beyond the idle workers and the workers
// a cut is freeing. Past max_waiting queued jobs, a connection is refused on the accept thread.
class WorkerPool final : public httplib::TaskQueue {
 public:
  WorkerPool(std::size_t workers, std::size_t max_waiting, GuardedServer::Connections& connections)
      : max_waiting_(max_waiting), idle_(workers), connections_(connections) {
    for (std::size_t i = 0; i < workers; ++i) threads_.emplace_back([this] { work(); });
  }

  void enqueue(std::function<void()> job) override {
    std::unique_lock lock(mutex_);
    // A worker for every queued job and this one, counting those a cut is freeing already: the
    // queue must not wait for the request deadline of the connections ahead of it.
    const std::size_t freeing = idle_ + cuts_in_flight_;
    if (jobs_.size() + 1 > freeing) {
      // Under the pool's lock, so that a cut worker cannot finish before it is counted (the
      // table's lock is taken inside this one, never the other way round).
      for (std::size_t wanted = jobs_.size() + 1 - freeing; wanted > 0 && connections_.cut_longest_waiting(); --wanted) ++cuts_in_flight_;
    }
    if (jobs_.size() >= idle_ + max_waiting_) {
      lock.unlock();
      run_refusing(job);
      return;
    }
    jobs_.push_back(std::move(job));
    lock.unlock();
    ready_.notify_one();
  }

  void shutdown() override {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    connections_.cut_all();
    ready_.notify_all();
    for (std::thread& t : threads_) t.join();
  }

 private:
  static void run_refusing(const std::function<void()>& job) {
    tl_refuse_now = true;
    job();
    tl_refuse_now = false;
  }
  void work() {
    for (;;) {
      std::function<void()> job;
      bool stopping = false;
      {
        std::unique_lock lock(mutex_);
        ready_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
        if (jobs_.empty()) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
        stopping = stopping_;
        --idle_;
      }
      tl_was_cut = false;
      if (stopping) {
        run_refusing(job);  // stopping: queued connections are closed, not served
      } else {
        job();
      }
      std::lock_guard lock(mutex_);
      ++idle_;
      if (tl_was_cut && cuts_in_flight_ > 0) --cuts_in_flight_;
    }
  }

  const std::size_t max_waiting_;
  std::size_t idle_;                // workers not serving a connection
  std::size_t cuts_in_flight_ = 0;  // workers whose connection was cut, not free yet
  GuardedServer::Connections& connections_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  std::vector<std::thread> threads_;
};

void refuse_request(httplib::Response& res, int status, const std::string& what) {
  res.status = status;
  res.set_header("Cache-Control", "no-store");
  res.set_content(nlohmann::json{{"error", what}}.dump(), "application/json");
}

}  // namespace

GuardedServer::GuardedServer(HttpLimits limits, Refusals& refusals)
    : limits_(limits), refusals_(refusals), connections_(std::make_unique<Connections>(refusals)) {
  new_task_queue = [this] { return new WorkerPool(limits_.workers, limits_.max_waiting, *connections_); };
  set_payload_max_length(limits_.max_payload_bytes);  // a second line: refuse_unbounded sees a body first
  set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) { return refuse_unbounded(req, res); });
}

GuardedServer::~GuardedServer() = default;

void GuardedServer::close_after_response() {
  if (tl_connection) tl_connection->close_after = true;
}

// Runs on the headers, before any of the body is read.
httplib::Server::HandlerResponse GuardedServer::refuse_unbounded(const httplib::Request& req, httplib::Response& res) {
  const std::string length_text = req.get_header_value("Content-Length");
  std::size_t length = 0;
  const auto [end, ec] = std::from_chars(length_text.data(), length_text.data() + length_text.size(), length);
  const bool stated = ec == std::errc() && end == length_text.data() + length_text.size();
  if (req.has_header("Transfer-Encoding") || (req.has_header("Content-Length") && (!stated || length > limits_.max_payload_bytes))) {
    ++refusals_.payloads;
    close_after_response();  // the body is never read: the connection cannot carry another request
    refuse_request(res, 413, "a request body of at most " + std::to_string(limits_.max_payload_bytes) +
                                 " bytes, with its Content-Length, is taken (this one: '" + length_text + "')");
    return HandlerResponse::Handled;
  }
  if (tl_connection && tl_connection->ranges_asked > 1) {
    ++refusals_.ranges;
    refuse_request(res, 416, "one byte range per request is served, not " + std::to_string(tl_connection->ranges_asked));
    return HandlerResponse::Handled;
  }
  return HandlerResponse::Unhandled;
}

// The headers are in: the connection may no longer be cut to make room. Several byte ranges
// are taken off the request (cpp-httplib would otherwise cut even the refusal into them) and
// refused by refuse_unbounded.
void GuardedServer::headers_read(Connection& c, httplib::Request& req) {
  connections_->stop_waiting(c);
  if (req.ranges.size() > 1) {
    c.ranges_asked = req.ranges.size();
    req.ranges.clear();
  }
}

bool GuardedServer::bind(const std::string& host, int port) {
  if (!bind_to_port(host, port)) return false;
  return ::listen(svr_sock_, kListenBacklog) == 0;  // cpp-httplib listens with a backlog of 5
}

bool GuardedServer::process_and_close_socket(socket_t sock) {
  if (tl_refuse_now) {
    ++refusals_.connections;
    refuse_connection(sock);
    ::close(sock);
    return false;
  }
  Connection c{sock};
  connections_->add(c);
  tl_connection = &c;
  GuardedStream stream(c, limits_.write_timeout);
  for (std::size_t n = 0; n < limits_.max_requests_per_connection; ++n) {
    connections_->start_waiting(c, Clock::now(), limits_.request_deadline);
    bool client_closes = false;
    const bool last = n + 1 == limits_.max_requests_per_connection;
    const bool answered = process_request(stream, last, client_closes, [&](httplib::Request& req) { headers_read(c, req); });
    if (c.deadline_passed && c.request_bytes > 0) ++refusals_.slow_requests;  // an idle keep-alive is not counted
    if (!answered || client_closes || c.close_after || c.cut || c.deadline_passed) break;
  }
  tl_connection = nullptr;
  connections_->remove(c);
  tl_was_cut = c.cut;
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return true;
}

}  // namespace vbrl::dashboard
