#pragma once
/// Figures of the issue-10 experiments (E7, E8) beside common.h's deviation plot: the
/// data goes to a CSV beside the PNG, and a script of experiments/plots/ draws it with
/// /usr/bin/python3 (matplotlib), spawned with an argument vector. Each throws
/// std::runtime_error when the plot fails and returns the PNG's name.
#include <filesystem>
#include <string>
#include <vector>

#include "experiments/common.h"

namespace camstick::experiments {

/// Runs a plot script with /usr/bin/python3 (argument vector, no shell). Its stderr is
/// kept aside: on a failure (a full disk, a broken matplotlib) the std::runtime_error
/// names `what` and the script's last error line, instead of a Python traceback on the
/// user's terminal.
void run_plot_script(const std::vector<std::string>& arguments, const std::string& what);

/// Writes `csv_text` to out_dir/<png stem>.csv and runs experiments/plots/SCRIPT CSV PNG
/// ARGUMENTS... (argument vector, no shell); returns png_name. Every figure goes through it.
std::string draw_figure(const std::filesystem::path& out_dir, const std::string& png_name, const std::string& csv_text,
                        const std::string& script, const std::vector<std::string>& arguments);

/// Curves (e.g. translation error in mm over time in s) in one log-scaled panel, with
/// the time window [window_from_s, window_to_s) shaded (NaN: none).
std::string plot_error_over_time(const std::filesystem::path& out_dir, const std::string& png_name,
                                 const std::string& title, const std::string& y_label,
                                 const std::vector<TimeSeries>& curves, double window_from_s, double window_to_s);

/// One value per cell of an x-y grid over the tank (m), one panel per layout.
struct MapCell {
  double x_m = 0.0, y_m = 0.0, value = 0.0;
};
struct LayoutMap {
  std::string name;
  std::vector<MapCell> cells;
};
std::string plot_layout_maps(const std::filesystem::path& out_dir, const std::string& png_name,
                             const std::string& title, const std::string& colorbar_label, double vmax,
                             const std::vector<LayoutMap>& maps);

}  // namespace camstick::experiments
