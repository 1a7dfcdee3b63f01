// control_files.h: the files a control request may touch (REQ_SAVE, REQ_LOAD; qctl save --path,
// qctl load). Any DDS peer can send those requests, so the files are confined: plain names
// inside one directory the operator chose (qserver --control-dir, default the store's own
// directory), regular files only, opened without blocking (a FIFO never freezes the server),
// saved only into new files (never over the live store or any other file). A refusal says
// the same for a name that is not allowed, a file that is not there and one that is not a
// regular file, so a peer learns nothing about which paths exist. Used by the control service
// (control_service.h).
//
// Out of reach of a DDS peer, and so not guarded: a local user who can write into the control
// directory could swap a checked file for a FIFO between the check and SQLite's open.
#pragma once

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "server/store.h"

namespace vbrl {

// A control request's file refused; what() is safe to send back to the requester.
class ControlFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ControlFiles {
 public:
  static constexpr std::size_t kMaxNameLength = 64;
  // A locked file fails a control request after this long rather than holding the server.
  static constexpr std::chrono::milliseconds kBusyTimeout{100};

  // dir: the control directory (must exist and be a directory: std::invalid_argument naming
  // it); live_store: the server's own store, never written through here.
  ControlFiles(const std::filesystem::path& dir, const std::filesystem::path& live_store);

  const std::filesystem::path& dir() const { return dir_; }

  // True for a name a request may use: 1..kMaxNameLength characters of [A-Za-z0-9._-], not
  // starting with '.' (so neither ".." nor a hidden file), not ending in a SQLite side file's
  // suffix (-wal, -shm, -journal).
  static bool valid_name(const std::string& name);

  // The checkpoint stored in file `name` of the directory. ControlFileError when the name is
  // refused or names no regular file; StoreError (naming the file) when it is no readable store.
  Checkpoint read(const std::string& name) const;

  // Writes `checkpoint` into a new store `name` in the directory; returns its path.
  // ControlFileError when the name is refused or the file exists (nothing is written then);
  // StoreError when the write fails (the new file is removed).
  std::filesystem::path save(const std::string& name, const Checkpoint& checkpoint) const;

 private:
  std::filesystem::path dir_;         // absolute, canonical
  std::filesystem::path live_store_;  // absolute
};

}  // namespace vbrl
