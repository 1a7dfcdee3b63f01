// results_render.h: docs/RESULTS.md, written whole from a reproduce.sh run directory: the
// header (command, commit, time, machine), a summary, how it was measured, where issue 3's
// targets stand, and sections 1 to 14. Every number is computed here from the raw files
// (results_figures.h); nothing is copied by hand.
#pragma once

#include <ctime>
#include <string>

#include "report/results_run.h"

namespace vbrl::report {

// The markdown of RESULTS.md; written_at is the time the header gives (UTC). Throws InputError
// for a raw file that is missing or malformed.
std::string render_results(const RunDirectory& run, std::time_t written_at);

// Sections 1 to 6 (the paper's experiments and the presets) and 7 to 13 (beyond the paper).
std::string render_paper_sections(const RunDirectory& run);
std::string render_track_sections(const RunDirectory& run);
// Section 14, several robots: shooters against scripted keepers and the learning goalkeeper.
std::string render_keeper_section(const RunDirectory& run);
// Section 14's co-learning figure as the plot CSV (x,series,seed,y,panel): per co-learning
// curve row of exp14/colearn-sSEED-SCHEME.csv, the learning episodes' goals and saves and the
// greedy goals at d = 1; one panel per scheme.
std::string colearn_curve_csv(const RunDirectory& run);

// The options of the policy search for a preset's tables with an option prefix ("--" for
// qrefine, "--search-" for learn_in_process), as reproduce.sh passes them.
std::string search_options(const RunDirectory& run, const std::string& preset, const std::string& prefix);

}  // namespace vbrl::report
