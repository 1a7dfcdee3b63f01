// line_motor_sink.cpp: serial port (termios) or UDP/TCP socket carrying the motor protocol.
#include "robot_agent/real/line_motor_sink.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace vbrl {
namespace {

int open_serial(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY);
  if (fd < 0) throw MotorError("motor sink " + path + ": " + std::strerror(errno));
  termios tio{};
  if (::tcgetattr(fd, &tio) == 0) {  // a real tty: 115200 8N1 raw; a plain file or fifo is fine too
    ::cfmakeraw(&tio);
    ::cfsetospeed(&tio, B115200);
    ::tcsetattr(fd, TCSANOW, &tio);
  }
  return fd;
}

int open_socket(const std::string& sink, int type) {
  const std::string rest = sink.substr(6);  // after "udp://" or "tcp://"
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos) throw MotorError("motor sink " + sink + ": expected HOST:PORT");
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = type;
  addrinfo* found = nullptr;
  if (const int rc = ::getaddrinfo(rest.substr(0, colon).c_str(), rest.substr(colon + 1).c_str(), &hints, &found); rc != 0) {
    throw MotorError("motor sink " + sink + ": " + gai_strerror(rc));
  }
  const int fd = ::socket(found->ai_family, found->ai_socktype, found->ai_protocol);
  const bool ok = fd >= 0 && ::connect(fd, found->ai_addr, found->ai_addrlen) == 0;
  const int err = errno;
  ::freeaddrinfo(found);
  if (!ok) {
    if (fd >= 0) ::close(fd);
    throw MotorError("motor sink " + sink + ": " + std::strerror(err));
  }
  return fd;
}

}  // namespace

LineMotorSink::LineMotorSink(const std::string& sink) : name_(sink) {
  if (sink.rfind("udp://", 0) == 0) fd_ = open_socket(sink, SOCK_DGRAM);
  else if (sink.rfind("tcp://", 0) == 0) fd_ = open_socket(sink, SOCK_STREAM);
  else if (sink.rfind("/dev/", 0) == 0 || sink.find('/') != std::string::npos) fd_ = open_serial(sink);
  else throw MotorError("motor sink " + sink + ": expected a serial device path, udp://HOST:PORT or tcp://HOST:PORT");
}

LineMotorSink::~LineMotorSink() {
  stop();
  if (fd_ >= 0) ::close(fd_);
}

void LineMotorSink::send(WheelCommand command) {
  const std::string line = motor_line(command);
  if (::send(fd_, line.data(), line.size(), MSG_NOSIGNAL) == ssize_t(line.size())) return;
  if (errno == ENOTSOCK && ::write(fd_, line.data(), line.size()) == ssize_t(line.size())) return;
  throw MotorError("motor sink " + name_ + ": " + std::strerror(errno));
}

void LineMotorSink::stop() noexcept {
  if (fd_ < 0) return;
  try {
    send({MotorCommand::kStop, MotorCommand::kStop});
  } catch (const MotorError&) {
  }
}

}  // namespace vbrl
