#include "core/handeye/procedure.h"

#include <fmt/format.h>

#include <algorithm>
#include <random>

#include "core/errors.h"
#include "core/handeye/solver.h"

namespace camstick::handeye {

void CalibrationOptions::validate() const {
  if (!is_solver(solver)) {
    throw InputError(fmt::format("calibration.solver = '{}' (expected one of: {})", solver,
                                 fmt::join(solver_names(), ", ")));
  }
  if (set_count < 1) throw InputError(fmt::format("calibration.set_count = {} (expected at least 1)", set_count));
  if (set_size < motion.min_samples) {
    throw InputError(fmt::format("calibration.set_size = {} (expected at least min_samples = {})", set_size,
                                 motion.min_samples));
  }
  samples.validate();
  motion.validate();
  joint.validate();
}

std::string to_string(SetSelection selection) {
  switch (selection) {
    case SetSelection::kInterleaved: return "interleaved";
    case SetSelection::kContiguous: return "contiguous";
    case SetSelection::kRandom: return "random";
  }
  return "interleaved";
}

Pose HandEyeCalibration::X(int controller) const {
  if (joint) return controller == 1 ? joint->T_H1_C : joint->T_H2_C;
  return controllers.at(static_cast<size_t>(controller - 1)).combined.T;
}

bool sets_overlap(long sample_count, const CalibrationOptions& options) {
  return sample_count < static_cast<long>(options.set_count) * options.set_size;
}

std::vector<std::vector<int>> select_sets(long sample_count, const CalibrationOptions& options) {
  const long n_sets = options.set_count, size = options.set_size, needed = n_sets * size;
  if (sample_count < size) {
    throw InputError(fmt::format("{} usable samples for sets of {} (expected at least {}); lower "
                                 "calibration.set_size, or record longer",
                                 sample_count, size, size));
  }
  if (sample_count < needed) {
    // Too few for N disjoint sets: N sets of M distinct samples each, drawn at random
    // (seeded by selection_seed) and overlapping one another. Partial Fisher-Yates with
    // raw mt19937_64 draws, so that the sets are the same on every platform.
    std::mt19937_64 rng(options.selection_seed);
    std::vector<std::vector<int>> sets(static_cast<size_t>(n_sets));
    std::vector<int> order(static_cast<size_t>(sample_count));
    for (auto& set : sets) {
      for (long i = 0; i < sample_count; ++i) order[static_cast<size_t>(i)] = static_cast<int>(i);
      for (long i = 0; i < size; ++i) {
        const long j = i + static_cast<long>(rng() % static_cast<std::uint64_t>(sample_count - i));
        std::swap(order[static_cast<size_t>(i)], order[static_cast<size_t>(j)]);
      }
      set.assign(order.begin(), order.begin() + size);
      std::sort(set.begin(), set.end());
    }
    return sets;
  }
  // An even spread of N M of the samples over the recording.
  std::vector<int> chosen(static_cast<size_t>(needed));
  for (long p = 0; p < needed; ++p) chosen[static_cast<size_t>(p)] = static_cast<int>(p * sample_count / needed);
  std::vector<std::vector<int>> sets(static_cast<size_t>(n_sets));
  if (options.set_selection == SetSelection::kRandom) {
    // Fisher-Yates with the raw 64-bit draws of mt19937_64 (whose sequence the standard
    // fixes), not std::shuffle (whose algorithm it does not), so sets match everywhere.
    std::mt19937_64 rng(options.selection_seed);
    for (long i = needed - 1; i > 0; --i) {
      const long j = static_cast<long>(rng() % static_cast<std::uint64_t>(i + 1));
      std::swap(chosen[static_cast<size_t>(i)], chosen[static_cast<size_t>(j)]);
    }
  }
  for (long p = 0; p < needed; ++p) {
    const long set = options.set_selection == SetSelection::kContiguous ? p / size : p % n_sets;
    sets[static_cast<size_t>(set)].push_back(chosen[static_cast<size_t>(p)]);
  }
  for (auto& set : sets) std::sort(set.begin(), set.end());
  return sets;
}

HandEyeCalibration calibrate(const std::vector<HandEyeSample>& samples, const CalibrationOptions& options) {
  options.validate();
  HandEyeCalibration out;
  out.options = options;
  out.samples = static_cast<long>(samples.size());
  out.sets = select_sets(out.samples, options);
  out.overlapping_sets = sets_overlap(out.samples, options);
  for (size_t s = 0; s < out.sets.size(); ++s) {
    std::vector<Pose> T_W_H1, T_W_H2, T_C_B;
    for (int index : out.sets[s]) {
      const HandEyeSample& sample = samples[static_cast<size_t>(index)];
      T_W_H1.push_back(sample.T_W_H1);
      T_W_H2.push_back(sample.T_W_H2);
      T_C_B.push_back(sample.T_C_B);
    }
    for (int k = 0; k < 2; ++k) {
      SolveResult result;
      try {
        result = solve_handeye(k == 0 ? T_W_H1 : T_W_H2, T_C_B, options.solver, options.motion);
      } catch (const DegenerateInputError& e) {
        throw DegenerateInputError(fmt::format("set {} of {}, controller {}: {}", s + 1, out.sets.size(), k + 1,
                                               e.what()));
      }
      ControllerCalibration& c = out.controllers[static_cast<size_t>(k)];
      c.singles.push_back(result.X);
      c.pairs_used += result.pairs_used;
      c.pairs_small_rotation += result.pairs_small_rotation;
    }
  }
  for (ControllerCalibration& c : out.controllers) c.combined = combine_poses(c.singles);
  if (options.joint_refinement) {
    out.joint = refine_jointly(samples, out.controllers[0].combined.T, out.controllers[1].combined.T, options.joint);
  }
  return out;
}

}  // namespace camstick::handeye
