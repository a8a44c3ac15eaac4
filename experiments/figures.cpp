#include "experiments/figures.h"

#include <fmt/format.h>

#include <unistd.h>

#include <atomic>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "core/io/atomic_file.h"
#include "core/system/spawn.h"

namespace camstick::experiments {

std::string draw_figure(const std::filesystem::path& out_dir, const std::string& png_name, const std::string& csv_text,
                        const std::string& script, const std::vector<std::string>& arguments) {
  const std::filesystem::path png = out_dir / png_name;
  const std::filesystem::path csv = std::filesystem::path(png).replace_extension(".csv");
  io::write_file_atomically(csv, csv_text);
  std::vector<std::string> argv = {std::string(CAMSTICK_SOURCE_DIR) + "/experiments/plots/" + script, csv.string(),
                                   png.string()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  run_plot_script(argv, "figure " + png.string());
  return png_name;
}

void run_plot_script(const std::vector<std::string>& arguments, const std::string& what) {
  static std::atomic<int> counter{0};
  const std::filesystem::path errors = std::filesystem::temp_directory_path() /
                                       fmt::format("camstick_plot_{}_{}.err", ::getpid(), counter++);
  system::SpawnOptions options;
  options.stderr_file = errors;
  const system::SpawnResult run = system::run_process(system::python_interpreter(CAMSTICK_PYTHON), arguments, options);
  std::string last;
  {
    std::ifstream in(errors);
    for (std::string line; std::getline(in, line);) {
      if (line.find_first_not_of(" \t") != std::string::npos) last = line;
    }
  }
  std::error_code ignored;
  std::filesystem::remove(errors, ignored);
  if (!run.exited_ok()) {
    throw std::runtime_error(fmt::format("{} failed ({}{}{})", what, run.describe(), last.empty() ? "" : ": ", last));
  }
}

std::string plot_error_over_time(const std::filesystem::path& out_dir, const std::string& png_name,
                                 const std::string& title, const std::string& y_label,
                                 const std::vector<TimeSeries>& curves, double window_from_s, double window_to_s) {
  std::string text = "series,t_s,value\n";
  std::vector<std::string> arguments = {title, y_label, fmt::format("{}", window_from_s),
                                        fmt::format("{}", window_to_s)};
  for (size_t k = 0; k < curves.size(); ++k) {
    for (size_t i = 0; i < curves[k].t_s.size(); ++i) {
      fmt::format_to(std::back_inserter(text), "{},{:.6f},{:.9g}\n", k, curves[k].t_s[i], curves[k].values[i]);
    }
    arguments.push_back(curves[k].label);
  }
  return draw_figure(out_dir, png_name, text, "error_over_time.py", arguments);
}

std::string plot_layout_maps(const std::filesystem::path& out_dir, const std::string& png_name,
                             const std::string& title, const std::string& colorbar_label, double vmax,
                             const std::vector<LayoutMap>& maps) {
  std::string text = "layout,x_m,y_m,value\n";
  std::vector<std::string> arguments = {title, colorbar_label, fmt::format("{}", vmax)};
  for (size_t k = 0; k < maps.size(); ++k) {
    for (const MapCell& c : maps[k].cells) {
      fmt::format_to(std::back_inserter(text), "{},{:.4f},{:.4f},{:.9g}\n", k, c.x_m, c.y_m, c.value);
    }
    arguments.push_back(maps[k].name);
  }
  return draw_figure(out_dir, png_name, text, "occlusion_map.py", arguments);
}

}  // namespace camstick::experiments
