// plot_script.h: runs report/plots.py, the matplotlib script that draws every vbrl figure from
// a CSV file (learning_curve, draw_paths; deploy/reproduce.sh calls it directly). The script is
// looked for beside the running binary's bin/ folder, at ../share/vbrl/plots.py: where
// `cmake --install` puts it (cmake/vbrl_install.cmake) and where the build copies it
// (build/share/vbrl/, report/CMakeLists.txt), so build tree and installation work alike.
#pragma once

#include <string>
#include <vector>

namespace vbrl::report {

// <directory of /proc/self/exe>/../share/vbrl/plots.py; throws InputError naming that path
// (and that python3-matplotlib draws the figures) when there is no file there.
std::string plot_script_path();

// Runs `/usr/bin/python3 <plot_script_path()> figure arguments...` (Debian's python3, which has
// python3-matplotlib) with stdout discarded and stderr
// passed through; returns its exit status, or throws InputError when python3 cannot be started
// or is killed by a signal. The arguments go to the process as they are: no shell, no quoting.
int run_plot_script(const std::string& figure, const std::vector<std::string>& arguments);

}  // namespace vbrl::report
