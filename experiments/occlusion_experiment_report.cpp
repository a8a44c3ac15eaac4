// E7's report step: the table and the sentences from OcclusionResult alone.
#include <fmt/format.h>

#include <algorithm>

#include "experiments/occlusion_experiment.h"

namespace camstick::experiments {
ExperimentResult report_occlusion(const OcclusionResult& r) {
  ExperimentResult out;
  out.id = "E7";
  out.scenarios = {r.scenario_file};
  out.figures = r.figures;
  nlohmann::json layouts = nlohmann::json::array();
  std::string table;
  for (const LayoutOutcome& l : r.layouts) {
    nlohmann::json j;
    j["name"] = l.name;
    nlohmann::json stations = nlohmann::json::array();
    for (const Eigen::Vector3d& p : l.stations_W) stations.push_back({p.x(), p.y(), p.z()});
    j["stations_W_m"] = stations;
    if (!l.refused.empty()) {
      j["refused"] = l.refused;
      layouts.push_back(j);
      table += fmt::format("| {} | {} | refused: {} | | | | | |\n", l.name, l.stations_W.size(), l.refused);
      continue;
    }
    for (int c = 0; c < 2; ++c) {
      j[fmt::format("controller_{}", c + 1)] = {{"lost_percent", l.controller[c].lost_percent},
                                                {"outages", l.controller[c].outages},
                                                {"longest_s", l.controller[c].longest_s},
                                                {"mean_s", l.controller[c].mean_s}};
    }
    j["both_lost_percent"] = l.both_lost_percent;
    j["map_full_coverage_percent"] = l.map_full_coverage_percent;
    j["map_blind_percent"] = l.map_blind_percent;
    j["map_min_diodes"] = l.map_min_diodes;
    j["map_mean_diodes"] = l.map_mean_diodes;
    layouts.push_back(j);
    const auto controller = [](const ControllerOutages& o) {
      return fmt::format("{} % / {} / {} s", fixed(o.lost_percent, 1), o.outages, fixed(o.longest_s, 2));
    };
    table += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} / {} |\n", l.name, l.stations_W.size(),
                         controller(l.controller[0]), controller(l.controller[1]), fixed(l.both_lost_percent, 1),
                         fixed(l.map_full_coverage_percent, 0), fixed(l.map_blind_percent, 0),
                         fixed(l.map_min_diodes, 0), fixed(l.map_mean_diodes, 1));
  }
  out.json["layouts"] = layouts;
  out.json["duration_s"] = r.duration_s;
  out.json["min_diodes"] = r.min_diodes;
  out.json["grid_step_m"] = r.grid_step_m;
  Cited cite(out.json["cited"]);
  std::string md = fmt::format(
      "Dataset 1 of `lighthouse_square` ({} s of the square), the operator walking with the stick on the tank's near "
      "side; only the base stations change. A controller is lost at a tracking stamp when its tracker delivers no "
      "valid "
      "pose there (counted from its first fix). The map places the stick at the square's height and attitude on a {} m "
      "grid across the tank; per cell it counts the stations that see at least {} diodes (the solver's minimum) of "
      "both "
      "controllers, and the diodes of the worse-seen controller in view of all stations (the figure).\n\n",
      cite("duration_s", r.duration_s, 0), cite("grid_step_m", r.grid_step_m, 1),
      cite.count("min_diodes", r.min_diodes));
  md +=
      "| layout | stations | controller 1 lost / outages / longest | controller 2 lost / outages / longest | both lost "
      "% | "
      "map: all stations see both % | map: none sees % | map: min / mean diodes "
      "|\n|---|---|---|---|---|---|---|---|\n" +
      table + "\n";
  const LayoutOutcome& own = r.layouts.front();
  if (own.refused.empty()) {
    const double worst = std::max(own.controller[0].lost_percent, own.controller[1].lost_percent);
    md += fmt::format("- *The scenario's layout.* The worse controller is lost {} % of the time", fixed(worst, 1));
    // The other layouts against it, worded by the comparison.
    std::vector<std::string> parts;
    for (size_t k = 1; k < r.layouts.size(); ++k) {
      const LayoutOutcome& l = r.layouts[k];
      if (!l.refused.empty()) {
        parts.push_back(fmt::format("\"{}\" is refused by the simulator", l.name));
        continue;
      }
      const double other = std::max(l.controller[0].lost_percent, l.controller[1].lost_percent);
      parts.push_back(fmt::format("\"{}\" {} % ({} it, longest outage {} s)", l.name, fixed(other, 1),
                                  compared(other, worst, 1, "below", "above"),
                                  fixed(std::max(l.controller[0].longest_s, l.controller[1].longest_s), 2)));
    }
    md += parts.empty() ? ".\n" : fmt::format("; with the other layouts: {}.\n", fmt::join(parts, "; "));
  }
  if (!out.figures.empty()) md += fmt::format("\n![E7 occlusion map]({})\n", out.figures.front());
  out.markdown = md;
  return out;
}

}  // namespace camstick::experiments
