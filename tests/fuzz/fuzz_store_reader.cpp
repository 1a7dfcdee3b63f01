// fuzz_store_reader.cpp: libFuzzer target for the store reader (server/store.h).
// Feeds: the bytes, written as a file, opened as qctl load and REQ_LOAD open another store
// (read_checkpoint_file, read-only) and as qserver opens its own (Store, read-write, then
// load_checkpoint; then the episode log, as learning_curve reads it); a checkpoint read is
// then taken by a Learner of the layout it names, as qserver resumes from it (restore) and
// REQ_LOAD takes it (replace_table).
// Must hold: every open ends in a StoreError, or in a checkpoint whose table has one row per
// state of its layout and only finite values; the Learner takes that checkpoint or refuses it
// with std::runtime_error (restore's documented error; replace_table's std::invalid_argument
// is one); never a crash (AddressSanitizer, UBSan), never another exception.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "server/learner.h"
#include "server/preset.h"
#include "server/store.h"

namespace vbrl {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void violated(const std::string& what) {
  std::fprintf(stderr, "%s\n", what.c_str());
  std::abort();
}

// A directory of this process's own, removed at exit; the input file and SQLite's side files
// (-wal, -shm, -journal) live in it, and are removed before every input so none carries over.
// (Held by a pointer never freed, so it outlives the exit handler that removes it.)
const fs::path& scratch_dir() {
  static const fs::path* const dir = [] {
    const auto* d = new fs::path(fs::temp_directory_path() / ("vbrl-fuzz-store-" + std::to_string(::getpid())));
    fs::create_directories(*d);
    std::atexit([] { fs::remove_all(scratch_dir()); });
    return d;
  }();
  return *dir;
}

std::string write_input(const std::uint8_t* data, std::size_t size) {
  const fs::path path = scratch_dir() / "store.sqlite";
  for (const char* side : {"", "-wal", "-shm", "-journal"}) fs::remove(path.string() + side);
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path.string();
}

void check_checkpoint(const Checkpoint& c) {
  if (c.q.rows() != c.states.count()) violated("a checkpoint's table does not match its layout's state count");
  if (!c.q.allFinite()) violated("a checkpoint holds a non-finite Q value");
  LearnerConfig config = preset_config("paper");
  config.states = c.states;
  try {
    Learner(config).restore(c);
  } catch (const std::runtime_error&) {  // a document the Learner refuses
  }
  try {
    Learner(config).replace_table(c);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
}

void open_read_only(const std::string& path) {
  try {
    check_checkpoint(read_checkpoint_file(path));
  } catch (const StoreError&) {
  }
}

void open_read_write(const std::string& path) {
  try {
    const Store store(path);
    if (const std::optional<Checkpoint> c = store.load_checkpoint()) check_checkpoint(*c);
    store.episodes(false);  // the episode log, as learning_curve reads it
    store.episodes(true);
  } catch (const StoreError&) {
  }
}

}  // namespace
}  // namespace vbrl

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vbrl::open_read_only(vbrl::write_input(data, size));
  vbrl::open_read_write(vbrl::write_input(data, size));
  return 0;
}
