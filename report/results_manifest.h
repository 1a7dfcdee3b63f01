// results_manifest.h: the schema of a reproduce.sh run's manifest.txt, the contract between
// deploy/reproduce.sh (which writes one KEY=value line per key) and results_report (which
// renders RESULTS.md from it). Every key the renderer reads is listed here with its kind and
// meaning; RunDirectory (results_run.h) refuses a manifest that lacks one of them, has a key
// not listed, or a Number key whose value is not a number, naming the key. `results_report
// manifest-keys` prints the names, one a line, in this order: the order reproduce.sh writes.
#pragma once

#include <span>
#include <string>

namespace vbrl::report {

struct ManifestKey {
  enum class Kind {
    Text,    // any text, may be empty
    List,    // space-separated words, may be empty ("1 2 3")
    Number,  // one decimal number
  };
  const char* name;
  Kind kind;
  const char* meaning;  // what the value is, with its unit
};

// Every key of manifest.txt, in the order reproduce.sh writes them.
std::span<const ManifestKey> manifest_keys();

// The key named name, or nullptr for a name the schema does not list.
const ManifestKey* find_manifest_key(const std::string& name);

}  // namespace vbrl::report
