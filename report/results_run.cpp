// results_run.cpp: reading a reproduce.sh run directory (manifest, JSON lines, CSVs, times).
#include "report/results_run.h"

#include <cassert>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "report/results_manifest.h"
#include "report/trace_csv.h"

namespace vbrl::report {

namespace {

std::vector<std::string> read_lines(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

// Every key of the schema (results_manifest.h) is present, and a Number key holds a number.
void check_complete(const std::map<std::string, std::string>& manifest, const std::string& file) {
  for (const ManifestKey& key : manifest_keys()) {
    const auto it = manifest.find(key.name);
    if (it == manifest.end()) throw InputError(file + ": no key " + key.name + " (" + key.meaning + ")");
    if (key.kind == ManifestKey::Kind::Number) parse_csv_number(it->second, file + ": " + key.name + " (" + key.meaning + ")");
  }
}

}  // namespace

RunDirectory::RunDirectory(std::string root) : root_(std::move(root)) {
  const std::string file = path("manifest.txt");
  int number = 0;
  for (const std::string& line : read_lines(file)) {
    ++number;
    if (line.empty()) continue;
    const std::string where = file + ":" + std::to_string(number);
    const auto eq = line.find('=');
    if (eq == std::string::npos) throw InputError(where + ": no '=' in \"" + line + "\"");
    const std::string key = line.substr(0, eq);
    if (!find_manifest_key(key)) {
      throw InputError(where + ": unknown key " + key + " (the keys are listed in report/results_manifest.cpp)");
    }
    if (!manifest_.emplace(key, line.substr(eq + 1)).second) throw InputError(where + ": key " + key + " given twice");
  }
  check_complete(manifest_, file);
}

bool RunDirectory::exists(const std::string& relative) const { return std::filesystem::exists(path(relative)); }

const std::string& RunDirectory::setting(const std::string& key) const {
  assert(find_manifest_key(key) && "a manifest key the schema (results_manifest.cpp) does not list");
  const auto it = manifest_.find(key);
  if (it == manifest_.end()) throw InputError(path("manifest.txt") + ": no " + key);
  return it->second;
}

std::vector<std::string> RunDirectory::list(const std::string& key) const {
  std::istringstream in(setting(key));
  std::vector<std::string> items;
  for (std::string item; in >> item;) items.push_back(item);
  return items;
}

// The learner's config as qserver logs it: "] role NAME: state layout ..., config {...}" for its
// first role (since roles, issue 29), "] config {...}" before.
std::string RunDirectory::logged_config(const std::string& log) const {
  std::istringstream in(text(log));
  for (std::string line; std::getline(in, line);) {
    if (const auto at = line.find("] config {"); at != std::string::npos) return line.substr(line.find('{', at));
    if (line.find("] role ") == std::string::npos) continue;
    if (const auto at = line.find(", config {"); at != std::string::npos) return line.substr(line.find('{', at));
  }
  throw InputError(path(log) + ": no \"config {...}\" line (qserver's \"role NAME: ..., config {...}\")");
}

long RunDirectory::integer(const std::string& key) const {
  return std::lround(parse_csv_number(setting(key), path("manifest.txt") + ": " + key));
}

nlohmann::json RunDirectory::json(const std::string& relative) const { return read_json_line(path(relative)); }

nlohmann::json read_json_line(const std::string& file) {
  const std::vector<std::string> lines = read_lines(file);
  for (auto it = lines.rbegin(); it != lines.rend(); ++it) {
    if (it->empty()) continue;
    try {
      return nlohmann::json::parse(*it);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(file + ": last line is not JSON: " + e.what());
    }
  }
  throw InputError(file + ": empty");
}

std::string RunDirectory::text(const std::string& relative) const {
  std::ifstream in(path(relative));
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

std::vector<std::vector<std::string>> RunDirectory::csv(const std::string& relative) const {
  return read_csv_file(path(relative));
}

std::vector<std::vector<std::string>> read_csv_file(const std::string& file) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& line : read_lines(file))
    if (!line.empty()) rows.push_back(split_csv_line(line));
  return rows;
}

double RunDirectory::seconds(const std::string& relative) const {
  const std::string file = path(relative + ".time");
  const std::vector<std::string> lines = read_lines(file);
  if (lines.size() < 2) throw InputError(file + ": expected a start and an end time");
  return parse_csv_number(lines[1], file + ":2") - parse_csv_number(lines[0], file + ":1");
}

double number_at(const nlohmann::json& json, const std::string& key, const std::string& where) {
  const auto it = json.find(key);
  if (it == json.end() || !it->is_number()) throw InputError(where + ": no number \"" + key + "\"");
  return it->get<double>();
}

}  // namespace vbrl::report
