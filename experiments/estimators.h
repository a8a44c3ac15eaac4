#pragma once
/// The estimators the experiments compare, read from the filter table
/// (core/fusion/filter_registry.h), so that a filter added there joins every comparison
/// with no other edit. Names are filter names, or smoother names ("rts-eskf",
/// core/fusion/rts_smoother.h Estimator) where a smoother is compared.
#include <string>
#include <vector>

namespace camstick::experiments {

/// The baselines (their E4 columns come first, beside their closed forms), in the table's order.
std::vector<std::string> baseline_filters();

/// E4's filter columns after the baselines: every other filter, in the table's order.
std::vector<std::string> compared_filters();

/// E9's estimators on the fitted vive-real noise: every filter but the reconstructions of
/// the paper's setup, in the table's order, then the smoother over each smoothable one.
std::vector<std::string> vive_real_estimators();

}  // namespace camstick::experiments
