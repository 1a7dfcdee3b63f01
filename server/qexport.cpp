// qexport: writes a qserver store's learning curve, episode log and Q table as CSV files
// (store_export.h: curve.csv, episodes.csv, table.csv) into a directory, for plotting with
// other tools. It reads the SQLite store file itself, read-only, so it needs no running server
// and can run beside a live one (the table is then the last checkpoint, at most
// qserver --checkpoint-period old). Everything is read and checked before any file is written:
// a missing, foreign or damaged store writes nothing.
// Exit status: 0 written, 1 the store is unreadable, damaged or holds no checkpoint, or a file
// cannot be written (the reason on stderr).
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "server/store.h"
#include "server/store_export.h"

namespace {

struct ExportOptions {
  std::string store_path;
  std::filesystem::path out_dir;
  int window = 200;  // learning episodes in curve.csv's moving success rate
};

void write_file(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw std::runtime_error("cannot open " + path.string() + " for writing");
  write(out);
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
  std::cout << path.string() << '\n';
}

int run(const ExportOptions& o) {
  try {
    const vbrl::Store store(o.store_path, vbrl::Store::Mode::kReadOnly);
    const std::optional<vbrl::Checkpoint> checkpoint = store.load_checkpoint();
    if (!checkpoint) throw vbrl::StoreError("store " + o.store_path + ": holds no checkpoint, so no table to export");
    const std::vector<vbrl::EpisodeRecord> learning = store.episodes(false);
    const std::vector<vbrl::EpisodeRecord> all = store.all_episodes();
    std::error_code ec;
    std::filesystem::create_directories(o.out_dir, ec);
    if (ec) throw std::runtime_error("cannot create directory " + o.out_dir.string() + ": " + ec.message());
    write_file(o.out_dir / "curve.csv", [&](std::ostream& out) { vbrl::write_curve_csv(learning, o.window, out); });
    write_file(o.out_dir / "episodes.csv", [&](std::ostream& out) { vbrl::write_episodes_csv(all, out); });
    write_file(o.out_dir / "table.csv", [&](std::ostream& out) { vbrl::write_table_csv(*checkpoint, out); });
  } catch (const std::exception& e) {  // StoreError or a failed write
    std::cerr << "qexport: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ExportOptions options;
  CLI::App app{"qexport: write a vbrl store's learning curve, episode log and Q table as CSV "
               "(curve.csv, episodes.csv, table.csv)"};
  app.add_option("--store", options.store_path, "SQLite store written by qserver (opened read-only)")->required();
  app.add_option("--out", options.out_dir, "directory to write the three CSV files into (created if missing; files replaced)")
      ->required();
  app.add_option("--window", options.window, "learning episodes in curve.csv's moving success rate")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  return run(options);
}
