// results_run.h: one run directory of deploy/reproduce.sh as results_report reads it: the
// manifest (manifest.txt, one KEY=value a line: the run's configuration) and the raw files
// the binaries wrote under it (JSON lines of sim_agent, qrefine, learn_in_process, expert_copy
// and orbit_table; CSVs; traces; NAME.time files holding a start and an end time, s since the
// epoch). Every failure is an InputError naming the file and what was wrong with it.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vbrl::report {

class RunDirectory {
 public:
  // Reads root/manifest.txt. Throws InputError, naming the file, line and key, if it is
  // missing, has a line without '=', a key twice, a key the schema (results_manifest.h) does
  // not list, lacks one it lists, or a Number key's value is not a number.
  explicit RunDirectory(std::string root);

  const std::string& root() const { return root_; }
  std::string path(const std::string& relative) const { return root_ + "/" + relative; }
  bool exists(const std::string& relative) const;

  // A manifest value; key must be one of results_manifest.h's (asserted).
  const std::string& setting(const std::string& key) const;
  // A manifest value split on spaces: "1 2 3" -> {"1", "2", "3"}.
  std::vector<std::string> list(const std::string& key) const;
  long integer(const std::string& key) const;

  // The last non-empty line of a file, parsed as JSON (the summary line the binaries print).
  nlohmann::json json(const std::string& relative) const;
  // The whole file; "" for a file that does not exist.
  std::string text(const std::string& relative) const;
  // The rows of a CSV file, header included, split by split_csv_line.
  std::vector<std::vector<std::string>> csv(const std::string& relative) const;
  // End minus start of a NAME.time file (relative without ".time"), seconds.
  double seconds(const std::string& relative) const;
  // The learning configuration a qserver log names at start-up: the JSON text of its
  // "[info] config {...}" line (not of "effective config {...}", the options); throws
  // InputError if there is none.
  std::string logged_config(const std::string& log) const;

 private:
  std::string root_;
  std::map<std::string, std::string> manifest_;
};

// The last non-empty line of a file as JSON, and a CSV file's rows, for files named directly.
nlohmann::json read_json_line(const std::string& file);
std::vector<std::vector<std::string>> read_csv_file(const std::string& file);

// json[key] as a number; throws InputError naming where (a file) if it is absent or not one.
double number_at(const nlohmann::json& json, const std::string& key, const std::string& where);

}  // namespace vbrl::report
