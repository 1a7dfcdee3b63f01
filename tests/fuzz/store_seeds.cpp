// store_seeds.cpp: writes the store fuzzer's seed corpus (fuzz_store_reader.cpp) into DIR: a
// store with no checkpoint and one holding a fresh paper-layout checkpoint, the two kinds of
// file qserver leaves behind, for the fuzzer to mutate (it would not find SQLite's format and
// vbrl's schema from nothing). deploy/fuzz.sh runs it when the corpus is empty.
#include <cstdio>
#include <filesystem>

#include "server/learner.h"
#include "server/preset.h"
#include "server/store.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: store_seeds DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  try {
    vbrl::Store((dir / "empty.sqlite").string());
    vbrl::Store((dir / "paper.sqlite").string()).save_checkpoint(vbrl::Learner(vbrl::preset_config("paper")).checkpoint());
  } catch (const vbrl::StoreError& e) {
    std::fprintf(stderr, "store_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
