#pragma once
/// The points of a sweep: one value per axis (from the grid, or drawn by random or
/// Latin-hypercube sampling with the sweep's seed), the scenario overrides and the
/// pipeline they give, and the seed of each run. Everything here is a function of the
/// sweep definition alone, so every rank and every thread sees the same points.
#include <cstdint>
#include <string>
#include <vector>

#include "experiments/sweep/sweep_definition.h"
#include "sim/scenario.h"

namespace camstick::experiments::sweep {

struct SweepPoint {
  std::size_t index = 0;                    ///< 0-based, the order of the results
  std::vector<std::string> values;          ///< one per axis, as YAML scalar text
  std::vector<config::Override> overrides;  ///< fixed overrides, then the axes' scenario keys
  Pipeline pipeline;                        ///< the sweep's pipeline with the axes' pipeline.* settings
};

/// Every point, in result order: grid (the last axis varies fastest), or sample_count
/// draws (random: each axis independently; Latin hypercube: one draw in each of
/// sample_count equal strata per axis, strata shuffled per axis).
std::vector<SweepPoint> make_points(const SweepDefinition& sweep);

/// Seed of run `seed_index` (0-based) of `point`: splitmix64 of the sweep seed and the
/// seed index (common seeds: every point sees the same noise draws, so differences
/// between points are the parameters' and not the draws'), or of the sweep seed, the point
/// index and the seed index (per_point).
std::uint64_t run_seed(const SweepDefinition& sweep, std::size_t point_index, int seed_index);

/// The scenario of a run: the base scenario with the point's overrides and the run's seed.
sim::Scenario point_scenario(const SweepDefinition& sweep, const SweepPoint& point, std::uint64_t seed);

/// Checks that the point's scenario loads strictly, its pipeline is consistent and it
/// produces every metric of the sweep (InputError naming the axis and key otherwise).
void check_point(const SweepDefinition& sweep, const SweepPoint& point);

}  // namespace camstick::experiments::sweep
