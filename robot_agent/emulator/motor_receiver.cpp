// motor_receiver.cpp: the UDP socket, the pseudo-terminal and the strict line check.
#include "robot_agent/emulator/motor_receiver.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "robot_agent/real/motor_line.h"

namespace vbrl {
namespace {

int open_udp(int port, int& bound_port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw MotorInputError(std::string("motor input: socket: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw MotorInputError("motor input: cannot bind 127.0.0.1:" + std::to_string(port) + " (UDP): " + why);
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  bound_port = ntohs(addr.sin_port);
  return fd;
}

// A pseudo-terminal in raw mode (no echo, no CR/LF translation: the bytes written to the
// slave arrive unchanged). The slave stays open here too, so the master reads no EIO while
// no agent has it open.
void open_pty(int& master, int& slave, std::string& path) {
  master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
    throw MotorInputError(std::string("motor input: posix_openpt: ") + std::strerror(errno));
  }
  const char* name = ::ptsname(master);
  if (!name) throw MotorInputError(std::string("motor input: ptsname: ") + std::strerror(errno));
  path = name;
  slave = ::open(name, O_RDWR | O_NOCTTY);
  if (slave < 0) throw MotorInputError("motor input: cannot open " + path + ": " + std::strerror(errno));
  termios tio{};
  ::tcgetattr(slave, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(slave, TCSANOW, &tio);
}

}  // namespace

MotorReceiver::MotorReceiver(int udp_port, bool with_pty, LineHook on_line) : on_line_(std::move(on_line)) {
  udp_fd_ = open_udp(udp_port, udp_port_);
  if (with_pty) {
    try {
      open_pty(pty_master_, pty_slave_, pty_path_);
    } catch (...) {
      ::close(udp_fd_);
      if (pty_master_ >= 0) ::close(pty_master_);
      throw;
    }
  }
  thread_ = std::thread([this] { receive(); });
}

MotorReceiver::~MotorReceiver() {
  done_ = true;
  thread_.join();
  ::close(udp_fd_);
  if (pty_master_ >= 0) ::close(pty_master_);
  if (pty_slave_ >= 0) ::close(pty_slave_);
}

MotorReceiver::InForce MotorReceiver::in_force() const {
  std::lock_guard lock(mutex_);
  return in_force_;
}

void MotorReceiver::receive() {
  pollfd fds[2] = {{udp_fd_, POLLIN, 0}, {pty_master_, POLLIN, 0}};
  const nfds_t n = pty_master_ >= 0 ? 2 : 1;
  while (!done_) {
    if (::poll(fds, n, 50) <= 0) continue;
    if (fds[0].revents & POLLIN) read_udp();
    if (n == 2 && (fds[1].revents & POLLIN)) read_pty();
  }
}

// One datagram is one line: a datagram of any other length is bad (MSG_TRUNC gives the
// datagram's real length, so an oversized one is not mistaken for its first bytes).
void MotorReceiver::read_udp() {
  char buf[kMaxLineBytes];
  const ssize_t n = ::recv(udp_fd_, buf, sizeof buf, MSG_TRUNC | MSG_DONTWAIT);
  if (n < 0) return;
  if (std::size_t(n) > sizeof buf) {
    ++bad_;
    return;
  }
  line(std::string_view(buf, std::size_t(n)));
}

// A byte stream: a line ends at its LF; more than kMaxLineBytes before it is oversized.
void MotorReceiver::read_pty() {
  char buf[256];
  const ssize_t n = ::read(pty_master_, buf, sizeof buf);
  for (ssize_t i = 0; i < n; ++i) {
    if (!pty_oversized_) pty_partial_.push_back(buf[i]);
    if (pty_partial_.size() > kMaxLineBytes) {
      pty_oversized_ = true;
      pty_partial_.clear();
    }
    if (buf[i] != '\n') continue;
    if (pty_oversized_) ++bad_;
    else line(pty_partial_);
    pty_partial_.clear();
    pty_oversized_ = false;
  }
}

void MotorReceiver::line(std::string_view text) {
  const std::optional<WheelCommand> command = parse_motor_line(text);
  if (!command) {
    ++bad_;
    return;
  }
  const Clock::time_point now = Clock::now();
  {
    std::lock_guard lock(mutex_);
    in_force_ = {*command, now};
    ++applied_;
  }
  if (on_line_) on_line_(now);
}

}  // namespace vbrl
