#pragma once
/// The report's number check: every number in a sentence of paper_sim.md must be a
/// number of the run (somewhere in paper_sim.json) or a paper value
/// (paper::values_json()), and every "Table N", "Fig. N" and "Sec. N" must be in the
/// paper's catalogue (experiments/paper_values.h). Table rows are not checked (they are
/// printed from the same JSON); code spans (`...`) are names, not numbers.
///
/// A number matches when a JSON number printed with the same count of decimals gives the
/// same digits (signs ignored; "95 %" also matches 0.95; "3e-05" matches at 3 significant
/// digits). Known weakness: small integers such as dataset ids are always in the JSON, so
/// a literal 1..5 cannot be caught.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace camstick::experiments {

struct ReportViolation {
  int line = 0;          ///< 1-based line of the Markdown
  std::string token;     ///< the number or reference as written
  std::string sentence;  ///< the line it is in
};

/// The numbers of the prose of `markdown` that are neither in `result` nor in `paper_values`.
std::vector<ReportViolation> unexplained_numbers(const std::string& markdown, const nlohmann::json& result,
                                                 const nlohmann::json& paper_values);

/// The "Table N", "Fig. N" and "Sec. N.M" references of `markdown` (prose and tables) that
/// are not in the paper's catalogue.
std::vector<ReportViolation> unknown_paper_references(const std::string& markdown);

/// Every reference of `markdown` as written ("Table 3", ...), for the tests.
std::vector<std::string> paper_references(const std::string& markdown);

}  // namespace camstick::experiments
