#include "core/handeye/options.h"

#include <limits>
#include <set>

#include "core/errors.h"
#include "core/handeye/refine_options.h"
#include "core/handeye/solver.h"

namespace camstick::handeye {

CalibrationOptions read_calibration_options(io::YamlMap& m) {
  CalibrationOptions o;
  if (m.has("solver")) {
    const auto& names = solver_names();
    o.solver = m.choice("solver", std::set<std::string>(names.begin(), names.end()));
  }
  o.set_count = static_cast<int>(m.integer_or("set_count", o.set_count, 1, 100000));
  o.set_size = static_cast<int>(m.integer_or("set_size", o.set_size, 3, 100000));
  if (m.has("set_selection")) {
    const std::string s = m.choice("set_selection", {"interleaved", "contiguous", "random"});
    o.set_selection = s == "random" ? SetSelection::kRandom
                      : s == "contiguous" ? SetSelection::kContiguous
                                          : SetSelection::kInterleaved;
  }
  o.selection_seed = static_cast<std::uint64_t>(
      m.integer_or("selection_seed", static_cast<long>(o.selection_seed), 0, std::numeric_limits<long>::max()));
  o.samples.max_tracking_gap_s = m.number_or("max_tracking_gap_s", o.samples.max_tracking_gap_s, 1e-6, 10.0);
  if (m.has("pair_selection")) {
    o.motion.pair_selection = m.choice("pair_selection", {"all", "consecutive"}) == "consecutive"
                                  ? PairSelection::kConsecutive
                                  : PairSelection::kAll;
  }
  o.motion.min_samples = static_cast<int>(m.integer_or("min_samples", o.motion.min_samples, 3, 100000));
  o.motion.min_pair_rotation_deg = m.number_or("min_pair_rotation_deg", o.motion.min_pair_rotation_deg, 0.0, 90.0);
  o.motion.min_rotation_deg = m.number_or("min_rotation_deg", o.motion.min_rotation_deg, 0.0, 180.0);
  o.motion.min_axis_spread_deg = m.number_or("min_axis_spread_deg", o.motion.min_axis_spread_deg, 0.0, 45.0);
  if (m.has("joint_refinement")) {
    io::YamlMap j = m.map("joint_refinement");
    o.joint_refinement = j.boolean_or("enabled", o.joint_refinement);
    if (j.has("robust_loss")) o.joint.robust_loss = j.choice("robust_loss", {"huber", "cauchy", "none"});
    o.joint.robust_scale = j.number_or("robust_scale", o.joint.robust_scale, 1e-6, 1e6);
    o.joint.tracker_translation_sigma_m =
        j.number_or("tracker_translation_sigma_m", o.joint.tracker_translation_sigma_m, 1e-9, 1.0);
    o.joint.tracker_rotation_sigma_deg =
        j.number_or("tracker_rotation_sigma_deg", o.joint.tracker_rotation_sigma_deg, 1e-9, 90.0);
    o.joint.vision_translation_sigma_m =
        j.number_or("vision_translation_sigma_m", o.joint.vision_translation_sigma_m, 1e-9, 1.0);
    o.joint.vision_rotation_sigma_deg =
        j.number_or("vision_rotation_sigma_deg", o.joint.vision_rotation_sigma_deg, 1e-9, 90.0);
    o.joint.max_iterations = static_cast<int>(j.integer_or("max_iterations", o.joint.max_iterations, 1, 100000));
    j.finish();
  }
  if (m.has("refine")) {
    // `camstick refine`'s options (refine_options.h): checked here, read there.
    io::YamlMap refine = m.map("refine");
    RecordingRefinementOptions unused;
    read_refine_options(refine, unused);
  }
  m.finish();
  if (o.set_size < o.motion.min_samples) {
    m.fail("set_size", std::to_string(o.set_size), "at least min_samples = " + std::to_string(o.motion.min_samples));
  }
  o.validate();
  return o;
}

CalibrationOptions read_calibration_options(const YAML::Node& node, const std::string& file,
                                            const std::string& prefix) {
  if (!node || node.IsNull()) return CalibrationOptions{};
  if (!node.IsMap()) {
    throw InputError(file + ": key '" + prefix + "' is not a mapping (expected 'key: value' calibration options)");
  }
  io::YamlMap m(node, file, prefix);
  return read_calibration_options(m);
}

}  // namespace camstick::handeye
