#pragma once
/// One run of a sweep point: dataset 1 of the point's scenario simulated with the run's
/// seed, its target poses from the oracle (the scenario's T_C_B noise) or rendered and
/// detected (render/, core/vision), then optionally the hand-eye calibration
/// (core/handeye, E2's scoring) and the fusion (core/fusion) with the truth's or the
/// estimated X_1, X_2, from one or both controllers. A pure function of its arguments, so
/// any thread or rank computes the same outcome.
#include <cstdint>

#include "experiments/sweep/sweep_metrics.h"
#include "experiments/sweep/sweep_points.h"

namespace camstick::experiments::sweep {

RunOutcome run_point(const SweepDefinition& sweep, const SweepPoint& point, std::uint64_t seed);

}  // namespace camstick::experiments::sweep
