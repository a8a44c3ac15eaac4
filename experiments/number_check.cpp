#include "experiments/number_check.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "experiments/paper_values.h"

namespace camstick::experiments {
namespace {

void collect_numbers(const nlohmann::json& j, std::vector<double>& out) {
  if (j.is_number()) {
    out.push_back(std::abs(j.get<double>()));
  } else if (j.is_array() || j.is_object()) {
    for (const auto& item : j) collect_numbers(item, out);
  }
}

/// The known numbers printed at each count of decimals, built on demand.
class KnownNumbers {
 public:
  explicit KnownNumbers(std::vector<double> values) : values_(std::move(values)) {}

  bool contains(const std::string& token, bool percent) {
    const bool exponent = token.find_first_of("eE") != std::string::npos;
    if (exponent) {
      const double t = std::stod(token);
      for (double v : values_) {
        if (std::abs(v - t) <= 5e-3 * std::abs(t) || (percent && std::abs(100 * v - t) <= 5e-3 * std::abs(t)))
          return true;
      }
      return false;
    }
    const size_t dot = token.find('.');
    const int decimals = dot == std::string::npos ? 0 : static_cast<int>(token.size() - dot - 1);
    auto& printed = printed_[decimals];
    if (printed.empty()) {
      for (double v : values_) {
        printed.insert(fmt::format("{:.{}f}", v, decimals));
        printed.insert(fmt::format("{:.{}f}", 100.0 * v, decimals) + "%");
      }
    }
    return printed.count(token) > 0 || (percent && printed.count(token + "%") > 0);
  }

 private:
  std::vector<double> values_;
  std::map<int, std::set<std::string>> printed_;
};

bool is_table_or_image(const std::string& line) {
  const size_t first = line.find_first_not_of(' ');
  if (first == std::string::npos) return true;
  return line[first] == '|' || line.compare(first, 2, "![") == 0;
}

/// The line without code spans and without the paper references (checked separately).
std::string prose_of(const std::string& line) {
  static const std::regex code("`[^`]*`");
  static const std::regex references("(Table|Fig\\.|Sec\\.) [0-9]+(\\.[0-9]+)*[a-z]?");
  return std::regex_replace(std::regex_replace(line, code, " "), references, " ");
}

const std::regex& reference_pattern() {
  static const std::regex r("(Table|Tables|Fig\\.|Figs\\.|Figure|Sec\\.|Section) ([0-9]+(\\.[0-9]+)*)");
  return r;
}

}  // namespace

std::vector<ReportViolation> unexplained_numbers(const std::string& markdown, const nlohmann::json& result,
                                                 const nlohmann::json& paper_values) {
  std::vector<double> values;
  collect_numbers(result, values);
  collect_numbers(paper_values, values);
  KnownNumbers known(std::move(values));
  // A number not glued to a name (X_1, H2, e1_tracking, 5ac49cc) on either side; a ratio's
  // trailing "x" is allowed.
  static const std::regex number("[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?");
  std::vector<ReportViolation> violations;
  std::istringstream in(markdown);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (is_table_or_image(line)) continue;
    const std::string text = prose_of(line);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) {
      const size_t begin = static_cast<size_t>(it->position()), end = begin + static_cast<size_t>(it->length());
      const auto name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
      if (begin > 0 && (name_char(text[begin - 1]) || text[begin - 1] == '.')) continue;
      if (end < text.size() && name_char(text[end]) &&
          !(text[end] == 'x' && (end + 1 == text.size() || !name_char(text[end + 1])))) {
        continue;
      }
      size_t after = end;
      while (after < text.size() && text[after] == ' ') ++after;
      const bool percent = after < text.size() && text[after] == '%';
      const std::string token = it->str();
      if (!known.contains(token, percent)) violations.push_back({line_number, token, line});
    }
  }
  return violations;
}

std::vector<std::string> paper_references(const std::string& markdown) {
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(markdown.begin(), markdown.end(), reference_pattern());
       it != std::sregex_iterator(); ++it) {
    out.push_back(it->str());
  }
  return out;
}

std::vector<ReportViolation> unknown_paper_references(const std::string& markdown) {
  std::set<std::string> known;
  for (const auto* catalogue : {&paper::tables(), &paper::figures(), &paper::sections()}) {
    for (const paper::Reference& r : *catalogue) known.insert(r.text);
  }
  std::vector<ReportViolation> violations;
  std::istringstream in(markdown);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string text = std::regex_replace(line, std::regex("`[^`]*`"), " ");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), reference_pattern()); it != std::sregex_iterator();
         ++it) {
      if (!known.count(it->str())) violations.push_back({line_number, it->str(), line});
    }
  }
  return violations;
}

}  // namespace camstick::experiments
