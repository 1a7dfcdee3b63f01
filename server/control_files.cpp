// control_files.cpp: name checks and non-blocking opens of the control directory's files
// (control_files.h).
#include "server/control_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <system_error>

namespace vbrl {
namespace {

namespace fs = std::filesystem;

// One text for every refused load: a missing file, a refused name, a directory, a FIFO or a
// symbolic link all read the same.
ControlFileError no_store(const std::string& name) {
  return ControlFileError("cannot load '" + name + "': no regular store file of that name in the server's control directory");
}

ControlFileError cannot_save(const std::string& name) {
  return ControlFileError("cannot save to '" + name + "': a request saves only into a new file of the server's control directory, named by 1.." +
                          std::to_string(ControlFiles::kMaxNameLength) + " characters of A-Z a-z 0-9 . _ - (not starting with '.')");
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// An open file descriptor, closed on scope exit.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

bool same_file(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

}  // namespace

ControlFiles::ControlFiles(const fs::path& dir, const fs::path& live_store) : live_store_(fs::absolute(live_store)) {
  std::error_code ec;
  dir_ = fs::canonical(dir, ec);
  if (ec || !fs::is_directory(dir_)) {
    throw std::invalid_argument("control directory '" + dir.string() + "' is not a directory" + (ec ? ": " + ec.message() : ""));
  }
}

bool ControlFiles::valid_name(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength || name.front() == '.') return false;
  const bool plain = std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '.' || c == '_' || c == '-';
  });
  const std::array<const char*, 3> side_files = {"-wal", "-shm", "-journal"};
  return plain && std::none_of(side_files.begin(), side_files.end(), [&](const char* s) { return ends_with(name, s); });
}

// O_NONBLOCK: opening a FIFO returns at once instead of waiting for a writer; O_NOFOLLOW: a
// symbolic link (which could point anywhere) is refused. fstat then proves a regular file
// before SQLite opens the path; the descriptor, kept open, is compared with the path after
// the read, so a file swapped meanwhile is refused too.
Checkpoint ControlFiles::read(const std::string& name) const {
  if (!valid_name(name)) throw no_store(name);
  const fs::path path = dir_ / name;
  const Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC));
  struct stat opened {};
  if (fd.get() < 0 || ::fstat(fd.get(), &opened) != 0 || !S_ISREG(opened.st_mode)) throw no_store(name);
  Checkpoint checkpoint = read_checkpoint_file(path.string(), kBusyTimeout);
  struct stat now {};
  if (::lstat(path.c_str(), &now) != 0 || !same_file(opened, now)) throw no_store(name);
  return checkpoint;
}

// O_CREAT | O_EXCL creates the file or fails: an existing file, the live store included, is
// never opened for writing, and a symbolic link in its place is not followed.
fs::path ControlFiles::save(const std::string& name, const Checkpoint& checkpoint) const {
  if (!valid_name(name)) throw cannot_save(name);
  const fs::path path = dir_ / name;
  if (path == live_store_) throw cannot_save(name);
  {
    const Fd fd(::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC, 0644));
    if (fd.get() < 0) throw cannot_save(name);
  }
  try {
    Store(path.string(), Store::Mode::kReadWrite, kBusyTimeout).save_checkpoint(checkpoint);
  } catch (const StoreError&) {
    std::error_code ignored;
    fs::remove(path, ignored);
    throw;
  }
  return path;
}

}  // namespace vbrl
