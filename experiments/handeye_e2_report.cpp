// E2's report step: our hand-eye table beside the paper's, the solver, set-selection and
// amplitude variants of dataset 1, and why ours and the paper's differ.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/units.h"
#include "core/version.h"
#include "experiments/handeye_e2.h"
#include "experiments/paper_values.h"

namespace camstick::experiments {
namespace {

/// The quantities of the table, in the order of its columns: key stem, our value (m or
/// rad) and the paper's column.
struct Quantity {
  const char* key;
  double (*ours_m)(const HandEyeTable&);
  double (*ours_rad)(const HandEyeTable&);
  double paper::HandEyeRow::*paper;  ///< nullptr: the paper has no such column
};

const Quantity kQuantities[] = {
    {"handeye_single", [](const HandEyeTable& t) { return t.handeye_single_m; },
     [](const HandEyeTable& t) { return t.handeye_single_rad; }, &paper::HandEyeRow::tf_single},
    {"handeye_combined", [](const HandEyeTable& t) { return t.handeye_combined_m; },
     [](const HandEyeTable& t) { return t.handeye_combined_rad; }, &paper::HandEyeRow::tf_op},
    {"handeye_joint", [](const HandEyeTable& t) { return t.handeye_joint_m; },
     [](const HandEyeTable& t) { return t.handeye_joint_rad; }, nullptr},
    {"camera1_single", [](const HandEyeTable& t) { return t.camera_single_m[0]; },
     [](const HandEyeTable& t) { return t.camera_single_rad[0]; }, &paper::HandEyeRow::c1_single},
    {"camera1_combined", [](const HandEyeTable& t) { return t.camera_combined_m[0]; },
     [](const HandEyeTable& t) { return t.camera_combined_rad[0]; }, &paper::HandEyeRow::c1_op},
    {"camera1_joint", [](const HandEyeTable& t) { return t.camera_joint_m[0]; },
     [](const HandEyeTable& t) { return t.camera_joint_rad[0]; }, nullptr},
    {"camera2_single", [](const HandEyeTable& t) { return t.camera_single_m[1]; },
     [](const HandEyeTable& t) { return t.camera_single_rad[1]; }, &paper::HandEyeRow::c2_single},
    {"camera2_combined", [](const HandEyeTable& t) { return t.camera_combined_m[1]; },
     [](const HandEyeTable& t) { return t.camera_combined_rad[1]; }, &paper::HandEyeRow::c2_op},
    {"camera2_joint", [](const HandEyeTable& t) { return t.camera_joint_m[1]; },
     [](const HandEyeTable& t) { return t.camera_joint_rad[1]; }, nullptr},
};

double paper_mean(double paper::HandEyeRow::*column, const paper::HandEyeRow (&rows)[5]) {
  double sum = 0.0;
  for (const auto& row : rows) sum += row.*column;
  return sum / 5.0;
}

std::string variant_row(const HandEyeVariant& v) {
  if (!v.ok) return fmt::format("| {} | fails: {} | | | | | | | |\n", v.label, v.error);
  const HandEyeTable& t = v.table;
  return fmt::format(
      "| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", v.label, fixed(t.camera_single_m[0] * units::kMmPerM),
      fixed(t.camera_combined_m[0] * units::kMmPerM), fixed(t.camera_single_rad[0] * units::kDegPerRad, 3),
      fixed(t.camera_combined_rad[0] * units::kDegPerRad, 3), fixed(t.camera_single_m[1] * units::kMmPerM),
      fixed(t.camera_combined_m[1] * units::kMmPerM), fixed(t.camera_single_rad[1] * units::kDegPerRad, 3),
      fixed(t.camera_combined_rad[1] * units::kDegPerRad, 3));
}

/// The dataset tables and their sums, which the prose reads.
struct DatasetTables {
  std::string rows_mm, rows_deg;
  std::vector<double> sums_mm, sums_deg;
  double sum_target_mm = 0, sum_target_deg = 0, sum_sigma_mm[2] = {0, 0}, sum_sigma_deg[2] = {0, 0}, sum_chi2 = 0;
  int used_sets = 0, used_size = 0;
  long used_samples = 0;
  double count = 0;
  nlohmann::json paper_json, means;
};

/// The tables of every dataset, the paper's values and the means, into `result`'s JSON.
DatasetTables dataset_tables(const HandEyeE2Result& r, ExperimentResult& result) {
  const ScenarioFacts& scenario = r.scenario;
  nlohmann::json datasets = nlohmann::json::array();
  std::string rows_mm, rows_deg;
  std::vector<double> sums_mm(std::size(kQuantities), 0.0), sums_deg(std::size(kQuantities), 0.0);
  double sum_target_mm = 0, sum_target_deg = 0, sum_sigma_mm[2] = {0, 0}, sum_sigma_deg[2] = {0, 0}, sum_chi2 = 0;
  int used_sets = 0, used_size = 0;
  long used_samples = 0;
  for (int index = 1; index <= static_cast<int>(r.datasets.size()); ++index) {
    const HandEyeTable& t = r.datasets[index - 1];
    nlohmann::json row;
    row["id"] = index;
    row["samples"] = t.samples;
    row["sets"] = t.sets;
    row["set_size"] = t.set_size;
    row["rejected"] = t.rejected;
    std::string cells_mm, cells_deg;
    for (size_t q = 0; q < std::size(kQuantities); ++q) {
      const double mm = kQuantities[q].ours_m(t) * units::kMmPerM, deg = kQuantities[q].ours_rad(t) * units::kDegPerRad;
      row[fmt::format("{}_mm", kQuantities[q].key)] = mm;
      row[fmt::format("{}_deg", kQuantities[q].key)] = deg;
      sums_mm[q] += mm;
      sums_deg[q] += deg;
      cells_mm += " " + fixed(mm) + " |";
      cells_deg += " " + fixed(deg, 3) + " |";
    }
    row["target_joint_mm"] = t.target_joint_m * units::kMmPerM;
    row["target_joint_deg"] = t.target_joint_rad * units::kDegPerRad;
    row["joint_sigma_camera1_mm"] = t.joint_sigma_m[0] * units::kMmPerM;
    row["joint_sigma_camera2_mm"] = t.joint_sigma_m[1] * units::kMmPerM;
    row["joint_sigma_camera1_deg"] = t.joint_sigma_rad[0] * units::kDegPerRad;
    row["joint_sigma_camera2_deg"] = t.joint_sigma_rad[1] * units::kDegPerRad;
    row["joint_chi2_per_dof"] = t.joint_chi2_per_dof;
    datasets.push_back(row);
    sum_target_mm += t.target_joint_m * units::kMmPerM;
    sum_target_deg += t.target_joint_rad * units::kDegPerRad;
    for (int c = 0; c < 2; ++c) {
      sum_sigma_mm[c] += t.joint_sigma_m[c] * units::kMmPerM;
      sum_sigma_deg[c] += t.joint_sigma_rad[c] * units::kDegPerRad;
    }
    sum_chi2 += t.joint_chi2_per_dof;
    used_sets = t.sets;
    used_size = t.set_size;
    used_samples += t.samples;
    rows_mm += fmt::format("| {} | {} | {} |{}\n", index, t.samples, t.sets, cells_mm);
    rows_deg += fmt::format("| {} |{}\n", index, cells_deg);
  }
  const double count = scenario.dataset_count;

  nlohmann::json paper_json, paper_rows = nlohmann::json::array();
  for (const Quantity& q : kQuantities) {
    if (!q.paper) continue;
    paper_json[fmt::format("{}_mm", q.key)] = paper_mean(q.paper, paper::kSimHandEyeMm);
    paper_json[fmt::format("{}_deg", q.key)] = paper_mean(q.paper, paper::kSimHandEyeDeg);
  }
  for (int i = 0; i < 5; ++i) {
    nlohmann::json row{{"id", i + 1}};
    for (const Quantity& q : kQuantities) {
      if (!q.paper) continue;
      row[fmt::format("{}_mm", q.key)] = paper::kSimHandEyeMm[i].*q.paper;
      row[fmt::format("{}_deg", q.key)] = paper::kSimHandEyeDeg[i].*q.paper;
    }
    paper_rows.push_back(row);
  }
  nlohmann::json means;
  for (size_t q = 0; q < std::size(kQuantities); ++q) {
    means[fmt::format("{}_mm", kQuantities[q].key)] = sums_mm[q] / count;
    means[fmt::format("{}_deg", kQuantities[q].key)] = sums_deg[q] / count;
  }
  result.json["datasets"] = datasets;
  result.json["paper"] = paper_json;
  result.json["paper_datasets"] = paper_rows;
  means["target_joint_mm"] = sum_target_mm / count;
  means["target_joint_deg"] = sum_target_deg / count;
  means["joint_sigma_camera1_mm"] = sum_sigma_mm[0] / count;
  means["joint_sigma_camera2_mm"] = sum_sigma_mm[1] / count;
  means["joint_sigma_camera1_deg"] = sum_sigma_deg[0] / count;
  means["joint_sigma_camera2_deg"] = sum_sigma_deg[1] / count;
  means["joint_chi2_per_dof"] = sum_chi2 / count;
  result.json["mean"] = means;
  DatasetTables t;
  t.rows_mm = std::move(rows_mm);
  t.rows_deg = std::move(rows_deg);
  t.sums_mm = std::move(sums_mm);
  t.sums_deg = std::move(sums_deg);
  t.sum_target_mm = sum_target_mm;
  t.sum_target_deg = sum_target_deg;
  for (int c = 0; c < 2; ++c) t.sum_sigma_mm[c] = sum_sigma_mm[c], t.sum_sigma_deg[c] = sum_sigma_deg[c];
  t.sum_chi2 = sum_chi2;
  t.used_sets = used_sets;
  t.used_size = used_size;
  t.used_samples = used_samples;
  t.count = count;
  t.paper_json = std::move(paper_json);
  t.means = std::move(means);
  return t;
}

/// The variants of dataset 1: every solver, the set selections, the motion's amplitude.
struct VariantTables {
  std::string solver_rows, selection_rows, amplitude_rows;
  nlohmann::json solvers_json;
  std::vector<double> amplitude_singles_mm;  ///< per amplitude, the mean single error of both controllers
};

/// The variant tables, into `result`'s JSON too.
VariantTables variant_tables(const HandEyeE2Result& r, ExperimentResult& result) {
  // Every solver, the set selections and the motion's amplitude on dataset 1.
  std::string solver_rows;
  nlohmann::json solvers_json;
  for (const HandEyeVariant& v : r.solvers) {
    solver_rows += variant_row(v);
    if (v.ok) {
      solvers_json[v.label] = {{"camera1_single_mm", v.table.camera_single_m[0] * units::kMmPerM},
                               {"camera1_combined_mm", v.table.camera_combined_m[0] * units::kMmPerM},
                               {"camera1_single_deg", v.table.camera_single_rad[0] * units::kDegPerRad},
                               {"camera2_single_mm", v.table.camera_single_m[1] * units::kMmPerM},
                               {"camera2_combined_mm", v.table.camera_combined_m[1] * units::kMmPerM},
                               {"camera2_single_deg", v.table.camera_single_rad[1] * units::kDegPerRad}};
    }
  }
  std::string selection_rows;
  for (const HandEyeVariant* selection : {&r.contiguous_selection, &r.random_selection}) {
    const HandEyeVariant& v = *selection;
    selection_rows += variant_row(v);
    const std::string name = selection == &r.contiguous_selection ? "contiguous" : "random";
    nlohmann::json& sj = result.json["set_selection_dataset1"][name];
    sj["ok"] = v.ok;
    if (v.ok) {
      sj["camera1_combined_mm"] = v.table.camera_combined_m[0] * units::kMmPerM;
      sj["camera2_combined_mm"] = v.table.camera_combined_m[1] * units::kMmPerM;
    } else {
      sj["error"] = v.error;
    }
  }
  std::string amplitude_rows;
  const std::vector<double>& amplitudes_deg = r.amplitudes_deg;
  std::vector<double> amplitude_singles_mm;
  for (size_t a = 0; a < r.amplitudes.size(); ++a) {
    const HandEyeVariant& v = r.amplitudes[a];
    amplitude_rows += variant_row(v);
    amplitude_singles_mm.push_back(
        v.ok ? 0.5 * (v.table.camera_single_m[0] + v.table.camera_single_m[1]) * units::kMmPerM : 0.0);
    result.json["amplitude_dataset1"].push_back(
        {{"amplitude_deg", amplitudes_deg[a]}, {"ok", v.ok}, {"camera_single_mm", amplitude_singles_mm.back()}});
  }
  result.json["solvers_dataset1"] = solvers_json;
  return {std::move(solver_rows), std::move(selection_rows), std::move(amplitude_rows), std::move(solvers_json),
          std::move(amplitude_singles_mm)};
}

/// The tables of the section: ours in mm and deg, the paper's, the means side by side, the
/// joint refinement, the variants.
std::string tables_markdown(const HandEyeE2Result& r, const DatasetTables& t, const VariantTables& v, Cited& cite) {
  const ScenarioFacts& scenario = r.scenario;
  const std::string &rows_mm = t.rows_mm, &rows_deg = t.rows_deg;
  const std::vector<double>&sums_mm = t.sums_mm, &sums_deg = t.sums_deg;
  const double count = t.count, sum_target_mm = t.sum_target_mm, sum_target_deg = t.sum_target_deg;
  const double(&sum_sigma_mm)[2] = t.sum_sigma_mm;
  const double(&sum_sigma_deg)[2] = t.sum_sigma_deg;
  const double sum_chi2 = t.sum_chi2;
  const int used_sets = t.used_sets, used_size = t.used_size;
  const long used_samples = t.used_samples;
  const auto mean_of = [&](const char* key) { return t.means.at(key).get<double>(); };
  const auto paper_of = [&](const char* key) { return t.paper_json.at(key).get<double>(); };
  const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  const bool tracker = scenario.tracker_noise_sigma_m && scenario.tracker_noise_sigma_rad;
  const std::string &solver_rows = v.solver_rows, &selection_rows = v.selection_rows,
                    &amplitude_rows = v.amplitude_rows;
  std::string md;
  md += fmt::format(
      "Scenario `{}`: {} datasets of {} s at {:g} Hz images, {} usable samples in all; tracker noise {} mm and "
      "{} deg per axis, target-pose noise {:g} mm and {:g} deg per axis (body-frame perturbations; the paper's "
      "are {:g} mm and {:g} deg for both, {}); oracle vision (T_C_B is "
      "the true pose with that noise; the rendered pipeline replaces it later). Procedure: solver `{}`, "
      "{} sets of {} samples ({} over the whole recording), equal-weight Ceres combination per controller, "
      "then the joint refinement of X_1, X_2 and T_W_B over all samples (robust {} loss).\n\n",
      scenario.name, scenario.dataset_count, fmt::join(scenario.durations_s, "/"), scenario.camera_hz, used_samples,
      tracker ? fmt::format("{:g}", *scenario.tracker_noise_sigma_m * units::kMmPerM) : "-",
      tracker ? fmt::format("{:g}", *scenario.tracker_noise_sigma_rad * units::kDegPerRad) : "-", r.vision_noise_mm,
      r.vision_noise_deg, paper::kNoiseMm, paper::kNoiseDeg, paper::ref(paper::Section::kHandEyeAnalysis), r.solver,
      used_sets, used_size, r.set_selection, r.robust_loss);
  // The paper's own table on the order of eps_TF and eps_C, over all five datasets.
  int tf_below_both = 0;
  for (const paper::HandEyeRow& r : paper::kSimHandEyeMm) {
    if (r.tf_single < r.c1_single && r.tf_single < r.c2_single) ++tf_below_both;
  }
  const double p_tf = paper_mean(&paper::HandEyeRow::tf_single, paper::kSimHandEyeMm);
  const double p_c1 = paper_mean(&paper::HandEyeRow::c1_single, paper::kSimHandEyeMm);
  const double p_c2 = paper_mean(&paper::HandEyeRow::c2_single, paper::kSimHandEyeMm);
  double p_op_lo = 1e9, p_op_hi = 0.0;
  for (const paper::HandEyeRow& r : paper::kSimHandEyeMm) {
    p_op_lo = std::min({p_op_lo, r.c1_op, r.c2_op});
    p_op_hi = std::max({p_op_hi, r.c1_op, r.c2_op});
  }
  const double tracker_at_camera_mm = r.tracker_at_camera_mm;
  const double ours_tf = sums_mm[0] / count, ours_c1 = sums_mm[3] / count, ours_c2 = sums_mm[6] / count;
  md += fmt::format(
      "**What the columns are (our reading of the paper).** The paper's epsilon_TF is \"the average rigid "
      "transformation between the camera poses\" of the {} calibrations: for calibration k the two "
      "propagated camera poses are T_W_H1 X_1k and T_W_H2 X_2k, and the transform between them, "
      "T_C1_C2 = X_1k^-1 T_H1_H2 X_2k (true T_H1_H2), is the identity for a perfect pair; epsilon_TF is its "
      "translation norm and angle (keys `handeye_*`). epsilon_Ci is \"the deviation of the individual "
      "camera poses from the ground truth pose\": T_W_Hi X_ik with the true controller pose against the "
      "true camera pose, which equals the error of X_ik against the true X_i exactly (a rotation of the "
      "translation difference; keys `camera1_*`, `camera2_*`). The paper's table does not decide between "
      "readings by the order of the columns: its epsilon_TF is below both epsilon_C in {} of its 5 datasets, and "
      "its mean {} mm is {} epsilon_C1's {} mm and {} epsilon_C2's {} mm. Ours ({} mm) is {} epsilon_C1 ({} mm) "
      "and {} epsilon_C2 ({} mm). What does decide: with the measured (noisy) controller poses instead of the true "
      "ones, epsilon_C would contain the tracker noise carried to the camera ({} mm on its own, through X_1) and "
      "could not drop to the paper's {}-{} mm after the optimization.\n\n",
      paper::kHandEyeSetCount, cite.count("paper_tf_below_both_c_datasets", tf_below_both), fixed(p_tf),
      compared(p_tf, p_c1, 2), fixed(p_c1), compared(p_tf, p_c2, 2), fixed(p_c2), fixed(ours_tf),
      compared(ours_tf, ours_c1, 2), fixed(ours_c1), compared(ours_tf, ours_c2, 2), fixed(ours_c2),
      cite("tracker_noise_at_camera_mm", tracker_at_camera_mm), fixed(p_op_lo), fixed(p_op_hi));
  md +=
      "Ours, mm (single = mean over the sets, combined = the Ceres combination, joint = the joint "
      "refinement):\n\n"
      "| dataset | samples | sets | TF single | TF combined | TF joint | C1 single | C1 combined | C1 joint | "
      "C2 single | C2 combined | C2 joint |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n" +
      rows_mm;
  md += fmt::format(
      "| **mean** | | | **{}** | **{}** | **{}** | **{}** | **{}** | **{}** | **{}** | **{}** | **{}** |\n\n",
      fixed(sums_mm[0] / count), fixed(sums_mm[1] / count), fixed(sums_mm[2] / count), fixed(sums_mm[3] / count),
      fixed(sums_mm[4] / count), fixed(sums_mm[5] / count), fixed(sums_mm[6] / count), fixed(sums_mm[7] / count),
      fixed(sums_mm[8] / count));
  md +=
      "Ours, deg:\n\n| dataset | TF single | TF combined | TF joint | C1 single | C1 combined | C1 joint | "
      "C2 single | C2 combined | C2 joint |\n|---|---|---|---|---|---|---|---|---|---|\n" +
      rows_deg;
  md += fmt::format("| **mean** | **{}** | **{}** | **{}** | **{}** | **{}** | **{}** | **{}** | **{}** | **{}** |\n\n",
                    fixed(sums_deg[0] / count, 3), fixed(sums_deg[1] / count, 3), fixed(sums_deg[2] / count, 3),
                    fixed(sums_deg[3] / count, 3), fixed(sums_deg[4] / count, 3), fixed(sums_deg[5] / count, 3),
                    fixed(sums_deg[6] / count, 3), fixed(sums_deg[7] / count, 3), fixed(sums_deg[8] / count, 3));
  md += "The paper's table (simulated, " + paper::ref(paper::Table::kSimHandEye) +
        "; \"op\" = after its optimization, i.e. our combination):\n\n"
        "| dataset | eps_TF [mm] | eps_TF_op [mm] | eps_C1 [mm] | eps_C1_op [mm] | eps_C2 [mm] | eps_C2_op [mm] | "
        "eps_TF [deg] | eps_TF_op [deg] | eps_C1 [deg] | eps_C1_op [deg] | eps_C2 [deg] | eps_C2_op [deg] |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (int i = 0; i < 5; ++i) {
    const auto& a = paper::kSimHandEyeMm[i];
    const auto& b = paper::kSimHandEyeDeg[i];
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", i + 1, fixed(a.tf_single),
                      fixed(a.tf_op), fixed(a.c1_single), fixed(a.c1_op), fixed(a.c2_single), fixed(a.c2_op),
                      fixed(b.tf_single), fixed(b.tf_op), fixed(b.c1_single), fixed(b.c1_op), fixed(b.c2_single),
                      fixed(b.c2_op));
  }
  md +=
      "\nMeans side by side (ours over our datasets, the paper's over its five):\n\n"
      "| quantity | ours single | ours combined | ours joint | ours single/combined | paper single | paper op | "
      "paper single/op |\n|---|---|---|---|---|---|---|---|\n";
  const char* stems[] = {"handeye", "camera1", "camera2"};
  const char* names[] = {"eps_TF", "eps_C1", "eps_C2"};
  for (int s = 0; s < 3; ++s) {
    for (const char* unit : {"mm", "deg"}) {
      const int decimals = std::string(unit) == "mm" ? 2 : 3;
      const double single = mean_of(fmt::format("{}_single_{}", stems[s], unit).c_str());
      const double combined = mean_of(fmt::format("{}_combined_{}", stems[s], unit).c_str());
      const double joint = mean_of(fmt::format("{}_joint_{}", stems[s], unit).c_str());
      const double p_single = paper_of(fmt::format("{}_single_{}", stems[s], unit).c_str());
      const double p_op = paper_of(fmt::format("{}_combined_{}", stems[s], unit).c_str());
      md +=
          fmt::format("| {} [{}] | {} | {} | {} | {:.1f}x | {} | {} | {:.1f}x |\n", names[s], unit,
                      fixed(single, decimals), fixed(combined, decimals), fixed(joint, decimals),
                      ratio(single, combined), fixed(p_single, decimals), fixed(p_op, decimals), ratio(p_single, p_op));
    }
  }
  md += fmt::format(
      "\nJoint refinement: T_W_B within {} mm / {} deg of the truth on average; its predicted 1-sigma per axis "
      "(the covariance, scaled by chi2/dof) is {} mm / {} deg for X_1 and {} mm / {} deg for X_2; chi2/dof "
      "{}.\n\n",
      fixed(sum_target_mm / count), fixed(sum_target_deg / count, 3), fixed(sum_sigma_mm[0] / count, 3),
      fixed(sum_sigma_deg[0] / count, 4), fixed(sum_sigma_mm[1] / count, 3), fixed(sum_sigma_deg[1] / count, 4),
      fixed(sum_chi2 / count, 3));
  md +=
      "Every solver on dataset 1 (same sets, no joint refinement), camera-pose errors:\n\n"
      "| solver | C1 single [mm] | C1 combined [mm] | C1 single [deg] | C1 combined [deg] | C2 single [mm] | "
      "C2 combined [mm] | C2 single [deg] | C2 combined [deg] |\n|---|---|---|---|---|---|---|---|---|\n" +
      solver_rows;
  md += fmt::format(
            "\nSet selection (solver `{}`, dataset 1):\n\n| sets | C1 single [mm] | C1 combined [mm] | "
            "C1 single [deg] | C1 combined [deg] | C2 single [mm] | C2 combined [mm] | C2 single [deg] | "
            "C2 combined [deg] |\n|---|---|---|---|---|---|---|---|---|\n",
            r.solver) +
        variant_row(r.scenario_selection) + selection_rows;
  md += fmt::format(
            "\nAmplitude of the calibration motion (azimuth, elevation and roll alike; dataset 1, solver "
            "`{}`):\n\n| motion | C1 single [mm] | C1 combined [mm] | C1 single [deg] | C1 combined [deg] | "
            "C2 single [mm] | C2 combined [mm] | C2 single [deg] | C2 combined [deg] |\n"
            "|---|---|---|---|---|---|---|---|---|\n",
            r.solver) +
        amplitude_rows;
  return md;
}

/// "**Why ours and the paper's differ.**": the combination's factor, the single errors, the
/// solver, the joint refinement, the set selection; the scenario's amplitude into `json`.
std::string discussion_markdown(const HandEyeE2Result& r, const DatasetTables& t, const VariantTables& v, Cited& cite,
                                nlohmann::json& json) {
  const ScenarioFacts& scenario = r.scenario;
  const std::vector<double>&sums_mm = t.sums_mm, &sums_deg = t.sums_deg;
  const double count = t.count, sum_chi2 = t.sum_chi2;
  const int used_sets = t.used_sets, used_size = t.used_size;
  const auto paper_of = [&](const char* key) { return t.paper_json.at(key).get<double>(); };
  const double sqrt_n = std::sqrt(static_cast<double>(used_sets));
  const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  const std::vector<double>& amplitudes_deg = r.amplitudes_deg;
  const std::vector<double>& amplitude_singles_mm = v.amplitude_singles_mm;
  const nlohmann::json& solvers_json = v.solvers_json;
  std::string md;
  // Which amplitudes bracket the paper's single error (mean of both controllers, mm).
  const double paper_single_mm = 0.5 * (paper_of("camera1_single_mm") + paper_of("camera2_single_mm"));
  std::string bracket = "none of the amplitudes tried brackets it";
  for (size_t a = 0; a + 1 < amplitude_singles_mm.size(); ++a) {
    const double lo = amplitude_singles_mm[a], hi = amplitude_singles_mm[a + 1];
    if (lo > 0 && hi > 0 && lo >= paper_single_mm && hi <= paper_single_mm) {
      bracket = fmt::format("a motion between +-{:g} and +-{:g} deg would match it", amplitudes_deg[a],
                            amplitudes_deg[a + 1]);
    }
  }
  // The scenario's own amplitude and its row of the amplitude table (if it is one of them).
  const double scenario_amplitude = r.scenario_amplitude_deg;
  std::string scenario_amplitude_text = "the scenario's amplitude is not among those tried";
  for (size_t a = 0; a < amplitudes_deg.size(); ++a) {
    if (amplitudes_deg[a] == scenario_amplitude && amplitude_singles_mm[a] > 0) {
      scenario_amplitude_text = fmt::format("the scenario's +-{:g} deg about three axes gives {} mm",
                                            scenario_amplitude, fixed(amplitude_singles_mm[a]));
    }
  }
  json["scenario_amplitude_deg"] = scenario_amplitude;
  const auto solver_value = [&](const char* solver, const char* key) {
    return solvers_json.contains(solver) ? solvers_json[solver][key].get<double>() : 0.0;
  };
  const auto solver_text = [&](const char* solver, const char* key, int decimals) {
    return solvers_json.contains(solver) ? fixed(solvers_json[solver][key].get<double>(), decimals) : std::string("-");
  };
  // Do our Tsai-Lenz and OpenCV's agree to the digits shown?
  bool tsai_agree = solvers_json.contains("tsai") && solvers_json.contains("opencv_tsai");
  if (tsai_agree) {
    for (const char* key : {"camera1_single_mm", "camera1_combined_mm", "camera2_single_mm", "camera2_combined_mm"}) {
      tsai_agree = tsai_agree && fixed(solver_value("tsai", key)) == fixed(solver_value("opencv_tsai", key));
    }
  }
  // A Maxwell-distributed norm (3-D isotropic Gaussian error) has std/mean =
  // sqrt(3 - 8/pi) / (2 sqrt(2/pi)); the mean over D datasets scatters by that / sqrt(D).
  const double maxwell_ratio = std::sqrt(3.0 - 8.0 / M_PI) / (2.0 * std::sqrt(2.0 / M_PI));
  const double relative_scatter = maxwell_ratio / std::sqrt(count);
  const double factor_c1 = ratio(sums_mm[3], sums_mm[4]), factor_c2 = ratio(sums_mm[6], sums_mm[7]);
  cite("combination_factor_c1_mm", factor_c1, 1);
  cite("combination_factor_c2_mm", factor_c2, 1);
  const double paper_factor_c1 = ratio(paper_of("camera1_single_mm"), paper_of("camera1_combined_mm"));
  const double paper_factor_c2 = ratio(paper_of("camera2_single_mm"), paper_of("camera2_combined_mm"));
  md += fmt::format(
      "\n**Why ours and the paper's differ.**\n\n"
      "- *The factor of the combination.* Our sets are disjoint and their noise independent, so for unbiased "
      "singles the combined error is sqrt({}) = {} times smaller than a single's in expectation (the test "
      "HandEyeCombination.ImprovesOnTheSinglesBySqrtN asserts it). Ours is {:.1f}x (eps_C1) and {:.1f}x (eps_C2) in "
      "mm, the paper's \"approx. {:g}\" ({}x and {}x). Each dataset's combined error is one draw of the norm of a "
      "3-D Gaussian, whose std is {} % of its mean, so over {} datasets the factor scatters by about +-{} % "
      "(1 sigma).\n"
      "- *The single errors.* Ours are {} mm / {} deg (eps_C, both controllers), the paper's {} mm / {} deg. "
      "A single calibration's error scales with the noise over the rotation the motion offers, and the paper does "
      "not describe its calibration motion. The amplitude table shows the dependence: {}; {}.\n",
      used_sets, cite("sqrt_sets", sqrt_n), factor_c1, factor_c2, paper::kHandEyeOptimizationFactor,
      cite("paper_factor_c1_mm", paper_factor_c1, 1), cite("paper_factor_c2_mm", paper_factor_c2, 1),
      cite("maxwell_std_over_mean_percent", 100.0 * maxwell_ratio, 0), scenario.dataset_count,
      cite("factor_scatter_percent", 100.0 * relative_scatter, 0),
      cite("camera_single_mean_mm", 0.5 * (sums_mm[3] + sums_mm[6]) / count),
      cite("camera_single_mean_deg", 0.5 * (sums_deg[3] + sums_deg[6]) / count, 3),
      cite("paper_camera_single_mean_mm", paper_single_mm),
      cite("paper_camera_single_mean_deg", 0.5 * (paper_of("camera1_single_deg") + paper_of("camera2_single_deg")), 3),
      scenario_amplitude_text, bracket);
  md += fmt::format(
      "- *The solver.* The paper cites Tsai-Lenz; it does not say which implementation it ran. Tsai-Lenz solves "
      "for tan(theta/2) n of X's rotation, which is singular at theta = 180 deg, and our X_1 rotates by {} deg "
      "(X_2 by {} deg), because the controllers are turned {} deg to each other and the camera looks sideways. "
      "In the solver table Tsai-Lenz{} is off by {} deg on X_1 and by {} deg on X_2. OpenCV's Andreff estimates "
      "the nine rotation entries and the translation in one linear system and projects the rotation afterwards, "
      "so rotation noise leaks into its translation: its combined X is {} mm / {} mm off (C1 / C2). The scenario "
      "uses `{}` (a choice).\n",
      cite("x1_angle_deg", r.x1_angle_deg), cite("x2_angle_deg", r.x2_angle_deg),
      cite("controllers_angle_deg", r.controllers_angle_deg, 1),
      tsai_agree ? " (ours and OpenCV's agree to the digits shown)" : "", solver_text("tsai", "camera1_single_deg", 2),
      solver_text("tsai", "camera2_single_deg", 3), solver_text("opencv_andreff", "camera1_combined_mm", 2),
      solver_text("opencv_andreff", "camera2_combined_mm", 2), r.solver);
  const double joint_c1 = sums_mm[5] / count, joint_c2 = sums_mm[8] / count;
  const double comb_c1 = sums_mm[4] / count, comb_c2 = sums_mm[7] / count;
  const double joint_tf = sums_mm[2] / count, comb_tf = sums_mm[1] / count;
  md += fmt::format(
      "- *The joint refinement* uses every sample once and weights each residual by its predicted covariance: "
      "{} mm / {} deg on eps_C1 and {} mm / {} deg on eps_C2, {} / {} the combination's {} / {} mm on the mean "
      "(on single datasets the two can swap, both being one draw; the test "
      "HandEyeJointRefinement.IsAtLeastAsGoodAsTheCombination asserts the order over many draws). Its eps_TF "
      "({} mm) is {} the combination's ({} mm): X_1 and X_2 are estimated together with one T_W_B, which ties "
      "both to the same images. The paper has no such column. Its chi2/dof is {} (1 when the whitening matches the "
      "noise; an interpolated controller pose carries (1 - a)^2 + a^2 of one sample's variance, which the weights "
      "include).\n",
      fixed(joint_c1), fixed(sums_deg[5] / count, 3), fixed(joint_c2), fixed(sums_deg[8] / count, 3),
      compared(joint_c1, comb_c1, 2), compared(joint_c2, comb_c2, 2), fixed(comb_c1), fixed(comb_c2), fixed(joint_tf),
      compared(joint_tf, comb_tf, 2), fixed(comb_tf), fixed(sum_chi2 / count, 3));
  const HandEyeVariant& contiguous = r.contiguous_selection;
  const HandEyeVariant& random = r.random_selection;
  md += fmt::format("- *Set selection.* Contiguous sets of {} consecutive samples cover {} s of motion each: {}. ",
                    used_size, cite("contiguous_set_span_s", used_size / scenario.camera_hz, 1),
                    contiguous.ok ? "the calibration accepted them (see the table for their error)"
                                  : "the calibration rejected them (the table gives the reason), where a solver would "
                                    "otherwise return a poorly determined X");
  if (random.ok) {
    md += fmt::format("Random disjoint sets give {} / {} mm combined (C1 / C2), interleaved ones {} / {} mm.\n",
                      fixed(random.table.camera_combined_m[0] * units::kMmPerM),
                      fixed(random.table.camera_combined_m[1] * units::kMmPerM),
                      solver_text(r.solver.c_str(), "camera1_combined_mm", 2),
                      solver_text(r.solver.c_str(), "camera2_combined_mm", 2));
  } else {
    md += "The calibration rejected random sets too (see the table).\n";
  }
  md += fmt::format("\nCommit `{}`.\n", git_commit());
  return md;
}

}  // namespace

ExperimentResult report_handeye_e2(const HandEyeE2Result& r) {
  const ScenarioFacts& scenario = r.scenario;
  ExperimentResult result;
  result.scenarios = {scenario.file};
  const DatasetTables tables = dataset_tables(r, result);
  const VariantTables variants = variant_tables(r, result);
  result.json["scenario"] = scenario_json(scenario);
  result.json["vision_noise_mm"] = r.vision_noise_mm;
  result.json["vision_noise_deg"] = r.vision_noise_deg;
  result.json["used_samples"] = tables.used_samples;
  result.json["used_sets"] = tables.used_sets;
  result.json["used_set_size"] = tables.used_size;
  Cited cite(result.json["cited"]);
  std::string md = tables_markdown(r, tables, variants, cite);
  md += discussion_markdown(r, tables, variants, cite, result.json);
  result.markdown = md;
  return result;
}

}  // namespace camstick::experiments
