#pragma once
/// The committed baseline of `camstick regress` (results/baseline.json) and the
/// comparison against it. Schema "camstick-regress/1": {schema, commit, command, seeds,
/// accuracy: {"CASE.metric": {unit, mean, std, values}}, speed: {reference,
/// ratios: {benchmark: time / reference time}}}.
///
/// Verdicts. Accuracy (every quantity is an error: lower is better): a regression when
/// the mean rose by more than 3 standard errors of a difference of two means with the
/// baseline's seed spread, 3 s sqrt(2 / n) (n seeds, s the baseline's sample std), and
/// at least 1 % of the baseline mean (so a quantity that hardly varies over the seeds
/// does not flag rounding); "improved" for a fall beyond the same bound. Speed: the
/// benchmark's time as a ratio to the reference workload timed in the same run (so a
/// slower or busier machine scales both; each time is the fastest of interleaved
/// repetitions, regress_suite.h), a regression when the ratio grew by more than 15 %:
/// three times the largest change of an unchanged benchmark's ratio measured between two
/// days on the development VM (4.5 %; between consecutive runs about 1 %).
#include <optional>
#include <string>
#include <vector>

#include "experiments/regress/regress_suite.h"

namespace camstick::experiments::regress {

inline const char* const kBaselineSchema = "camstick-regress/1";

struct Baseline {
  std::string commit, command;
  AccuracyResult accuracy;
  std::optional<SpeedResult> speed;  ///< ratios only (reference_ns and ns are not stored)
};

/// Reads a baseline (InputError, one line, for a missing file, bad JSON or another schema).
Baseline read_baseline(const std::string& path);
/// Writes a baseline atomically.
void write_baseline(const std::string& path, const Baseline& baseline);

struct Row {
  std::string name, unit;
  std::string baseline, now, change;  ///< as printed
  std::string verdict;                ///< ok | REGRESSION | improved | new | missing
};

struct Comparison {
  std::vector<Row> rows;
  int regressions = 0;
};

Comparison compare(const Baseline& baseline, const AccuracyResult& accuracy, const std::optional<SpeedResult>& speed);

/// The comparison as an aligned text table.
std::string format_table(const Comparison& comparison);

}  // namespace camstick::experiments::regress
