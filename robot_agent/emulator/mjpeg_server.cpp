// mjpeg_server.cpp: the listening socket, the HTTP response head and one part per frame.
#include "robot_agent/emulator/mjpeg_server.h"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>

namespace vbrl {
namespace {

using namespace std::chrono_literals;
constexpr std::size_t kMaxQueued = 90;  // 3 s of frames at 30 /s; older ones go first

bool send_all(int fd, const void* data, std::size_t size) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd, p, size, MSG_NOSIGNAL);
    if (n <= 0) return false;
    p += n;
    size -= std::size_t(n);
  }
  return true;
}

// Reads the client's request head (up to the blank line) for at most 1 s; its content is
// not looked at: every path gets the stream.
void read_request(int fd) {
  std::string head;
  char buf[512];
  const auto until = std::chrono::steady_clock::now() + 1s;
  while (head.find("\r\n\r\n") == std::string::npos && head.size() < 16384 && std::chrono::steady_clock::now() < until) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return;
    head.append(buf, std::size_t(n));
  }
}

}  // namespace

MjpegServer::MjpegServer(int port, SentHook on_sent) : on_sent_(std::move(on_sent)) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
  if (listen_fd_ < 0) throw ServerError(std::string("camera server: socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(listen_fd_, 4) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw ServerError("camera server: cannot listen on 127.0.0.1:" + std::to_string(port) + " (TCP): " + why);
  }
  socklen_t len = sizeof addr;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  thread_ = std::thread([this] { serve(); });
}

MjpegServer::~MjpegServer() {
  done_ = true;
  wake_.notify_all();
  thread_.join();
  drop_client();
  ::close(listen_fd_);
}

void MjpegServer::publish(std::vector<unsigned char> jpeg, Clock::time_point due) {
  std::lock_guard lock(mutex_);
  last_due_ = std::max(last_due_, due);  // frames leave in order: a late one holds back the next
  queue_.push_back({last_due_, std::move(jpeg)});
  if (queue_.size() > kMaxQueued) queue_.pop_front();
  wake_.notify_all();
}

// The server's thread: accept a client when there is none, send each frame when it is due.
void MjpegServer::serve() {
  while (!done_) {
    if (client_ < 0) accept_client();
    std::unique_lock lock(mutex_);
    if (queue_.empty()) {
      wake_.wait_for(lock, 20ms);
      continue;
    }
    if (Clock::now() < queue_.front().due) {
      wake_.wait_until(lock, std::min(queue_.front().due, Clock::now() + 20ms));
      continue;
    }
    Frame frame = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    if (client_ >= 0 && send_frame(frame.jpeg)) {
      ++sent_;
      if (on_sent_) on_sent_(Clock::now());
    }
  }
}

void MjpegServer::accept_client() {
  pollfd p{listen_fd_, POLLIN, 0};
  if (::poll(&p, 1, 0) <= 0) return;
  const int fd = ::accept(listen_fd_, nullptr, nullptr);
  if (fd < 0) return;
  timeval tv{1, 0};  // a client that stops reading for 1 s is dropped
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  read_request(fd);
  const std::string head =
      "HTTP/1.0 200 OK\r\nCache-Control: no-cache\r\nConnection: close\r\n"
      "Content-Type: multipart/x-mixed-replace; boundary=frame\r\n\r\n";
  if (!send_all(fd, head.data(), head.size())) {
    ::close(fd);
    return;
  }
  client_ = fd;
  ++clients_;
}

bool MjpegServer::send_frame(const std::vector<unsigned char>& jpeg) {
  const std::string part = "--frame\r\nContent-Type: image/jpeg\r\nContent-Length: " + std::to_string(jpeg.size()) + "\r\n\r\n";
  if (send_all(client_, part.data(), part.size()) && send_all(client_, jpeg.data(), jpeg.size()) && send_all(client_, "\r\n", 2)) {
    return true;
  }
  drop_client();
  return false;
}

void MjpegServer::drop_client() {
  const int fd = client_.exchange(-1);
  if (fd >= 0) ::close(fd);
}

}  // namespace vbrl
