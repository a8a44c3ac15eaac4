#include "core/io/text_input.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "core/errors.h"

namespace camstick::io {

std::string_view strip_bom(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  return text.substr(0, kBom.size()) == kBom ? text.substr(kBom.size()) : text;
}

std::vector<TextLine> split_lines(std::string_view text) {
  text = strip_bom(text);
  std::vector<TextLine> lines;
  int number = 0;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({++number, std::string(line)});
    start = end + 1;
  }
  return lines;
}

std::string trim(std::string_view text) {
  const size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const size_t last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

namespace {
/// from_chars takes '-' but not '+': drop a '+' that starts a number.
std::string_view without_plus(std::string_view text) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  return text;
}
}  // namespace

std::optional<double> parse_number(std::string_view text) {
  text = without_plus(text);
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parse_integer(std::string_view text) {
  text = without_plus(text);
  if (text.empty()) return std::nullopt;
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

double seconds_from_ns(std::int64_t ns) {
  const std::int64_t whole = ns / 1000000000;
  const std::int64_t fraction = ns % 1000000000;
  // fraction / 1e9 is one correctly rounded division: the double nearest the decimal.
  return static_cast<double>(whole) + static_cast<double>(fraction) / 1e9;
}

std::int64_t ns_from_seconds(double t_s) { return std::llround(t_s * 1e9); }

void parse_finite_fields(const std::string& line, double* values, int count, const std::string& source_name,
                         int line_number) {
  const auto where = [&] { return fmt::format("{}:{}: ", source_name, line_number); };
  size_t begin = 0;
  for (int field = 0; field < count; ++field) {
    const size_t comma = line.find(',', begin);
    const bool last = field == count - 1;
    if ((comma == std::string::npos) != last) {
      throw InputError(where() + fmt::format("'{}' (expected {} comma-separated numbers)", line, count));
    }
    const std::string cell = trim(std::string_view(line).substr(begin, last ? std::string::npos : comma - begin));
    const auto value = parse_number(cell);
    if (!value || !std::isfinite(*value)) {
      throw InputError(where() + fmt::format("field {} '{}' (expected a finite number)", field + 1, cell));
    }
    values[field] = *value;
    begin = comma + 1;
  }
}

}  // namespace camstick::io
